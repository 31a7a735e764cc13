#pragma once
// RlcaPlanner: the RLCA-style learned local planner (Long et al. 2018). Each
// call pushes the sensor scan into a ScanHistory, builds the observation
// exactly as the training environment did (learning/env/agent_io.h, with
// the ObservationSpec stored in the model file: the last K min-pooled
// scans, subgoal and goal (rho, theta), velocity (v, w)), runs the exported
// policy without torch (PolicyModel) and maps its mean action to (v, w);
// then the hand-coded safety policy (safety_policy.h, config rlca.safety)
// slows down or stops and turns near obstacles.
//
// Create: NotFound / DataLoss naming rlca.model_path and the file,
// InvalidArgument when the model is not a 2-D Gaussian local-planner policy
// over at least one scan, or for a bad safety / horizon field. A scan whose
// beam count the model's pooled scan size does not divide gives an
// infeasible result (stop command), not an error. A gap between calls
// longer than history_reset_gap_s restarts the scan history.

#include <memory>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "learning/env/agent_io.h"
#include "learning/planners/rlca/rlca_config.pb.h"
#include "learning/ppo/policy_model.h"
#include "planning/local/local_planner.h"
#include "proto/local_planner_config.pb.h"

namespace aio {

class RlcaPlanner : public LocalPlanner {
 public:
  static absl::StatusOr<std::unique_ptr<LocalPlanner>> Create(
      const proto::LocalPlannerConfig& config, const RobotModel& robot);
  std::unique_ptr<LocalPlanner> Clone() const override {
    return std::make_unique<RlcaPlanner>(*this);
  }

  void Reset() override;

 private:
  RlcaPlanner(std::string name, const RobotModel& robot,
              const learning::RlcaConfig& config, PolicyModel model);

  LocalPlanResult DoPlan(const LocalPlanInput& input) override;

  learning::RlcaConfig config_;
  PolicyModel model_;
  learning::ObservationSpec obs_spec_;
  ScanHistory history_;
  std::vector<float> observation_;
  Twist last_command_;
  double last_time_s_ = 0.0;
};

}  // namespace aio
