#pragma once
// CadrlPlanner: the CADRL-style learned local planner (Everett et al.
// 2018). Each call builds the observation exactly as the training
// environment did (learning/env/agent_io.h, with the ObservationSpec stored
// in the model file): robot state (subgoal rho, theta; v, w; radius,
// preferred speed) and the N nearest agents of LocalPlanInput::obstacles
// (known exactly, the simulator's ground truth in this framework) in the
// robot frame; no scan. It runs the exported MLP policy without torch
// (PolicyModel) and maps its mean action to (v, w) within the limits.
//
// Create: NotFound / DataLoss naming cadrl.model_path and the file,
// InvalidArgument when the model is not a 2-D Gaussian local-planner policy
// over agents without a scan (scan_history_frames 0, nearest_agents > 0),
// or for a bad horizon. Stateless between calls.

#include <memory>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "learning/planners/cadrl/cadrl_config.pb.h"
#include "learning/ppo/policy_model.h"
#include "planning/local/local_planner.h"
#include "proto/local_planner_config.pb.h"

namespace aio {

class CadrlPlanner : public LocalPlanner {
 public:
  static absl::StatusOr<std::unique_ptr<LocalPlanner>> Create(
      const proto::LocalPlannerConfig& config, const RobotModel& robot);
  std::unique_ptr<LocalPlanner> Clone() const override {
    return std::make_unique<CadrlPlanner>(*this);
  }

 private:
  CadrlPlanner(std::string name, const RobotModel& robot,
               const learning::CadrlConfig& config, PolicyModel model)
      : LocalPlanner(std::move(name), robot),
        config_(config),
        model_(std::move(model)),
        obs_spec_(model_.observation_spec()),
        observation_(model_.observation_size()) {}

  LocalPlanResult DoPlan(const LocalPlanInput& input) override;

  learning::CadrlConfig config_;
  PolicyModel model_;
  learning::ObservationSpec obs_spec_;
  std::vector<float> observation_;
};

}  // namespace aio
