#pragma once
// DrlPlanner: the learned local planner. Each call builds the observation
// exactly as the training environment did (learning/env/agent_io.h, with
// the ObservationSpec stored in the model file), runs the exported policy
// without torch (PolicyModel, ~tens of microseconds) and maps its mean
// action to (v, w) within the robot's velocity limits.
//
// Create: NotFound / DataLoss for the model file, InvalidArgument when the
// model is not a 2-D Gaussian local-planner policy. A scan whose beam count
// the model's pooled scan size does not divide gives an infeasible result
// (stop command), not an error.

#include <memory>
#include <optional>

#include "absl/status/statusor.h"
#include "learning/planners/drl/drl_config.pb.h"
#include "learning/ppo/policy_model.h"
#include "planning/local/local_planner.h"
#include "proto/local_planner_config.pb.h"

namespace aio {

class DrlPlanner : public LocalPlanner {
 public:
  static absl::StatusOr<std::unique_ptr<LocalPlanner>> Create(
      const proto::LocalPlannerConfig& config, const RobotModel& robot);
  std::unique_ptr<LocalPlanner> Clone() const override {
    return std::make_unique<DrlPlanner>(*this);
  }

  // Forgets the last command: the next call (an episode's first, or the
  // first after a switching planner hands it the robot) takes the robot's
  // measured velocity as the last command, which is what the command the
  // robot last executed was — whoever issued it. (A zero last command while
  // the robot moves at full speed is a state the policy never saw.)
  void Reset() override { last_command_.reset(); }

 private:
  DrlPlanner(std::string name, const RobotModel& robot,
             const learning::DrlConfig& config, PolicyModel model,
             const learning::ObservationSpec& obs_spec)
      : LocalPlanner(std::move(name), robot),
        config_(config),
        model_(std::move(model)),
        obs_spec_(obs_spec),
        observation_(model_.observation_size()) {}

  LocalPlanResult DoPlan(const LocalPlanInput& input) override;

  learning::DrlConfig config_;
  PolicyModel model_;
  learning::ObservationSpec obs_spec_;
  std::vector<float> observation_;
  std::optional<Twist> last_command_;
};

}  // namespace aio
