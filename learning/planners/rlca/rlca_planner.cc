#include "learning/planners/rlca/rlca_planner.h"

#include <cmath>

#include "absl/strings/str_cat.h"
#include "core/status_macros.h"
#include "learning/planners/common/learned_model.h"
#include "learning/planners/rlca/safety_policy.h"
#include "planning/local/local_planner_registry.h"

namespace aio {

absl::StatusOr<std::unique_ptr<LocalPlanner>> RlcaPlanner::Create(
    const proto::LocalPlannerConfig& config, const RobotModel& robot) {
  const learning::RlcaConfig& c = config.rlca();
  if (!(c.prediction_horizon_s() >= 0.0) || !(c.history_reset_gap_s() > 0.0)) {
    return absl::InvalidArgumentError(
        absl::StrCat("rlca.prediction_horizon_s = ", c.prediction_horizon_s(),
                     ", rlca.history_reset_gap_s = ", c.history_reset_gap_s(),
                     ": need horizon >= 0 and gap > 0"));
  }
  const absl::Status safety = ValidateRlcaSafety(c.safety(), "rlca.safety");
  if (!safety.ok()) return safety;
  ASSIGN_OR_RETURN(
      PolicyModel model,
      LoadLearnedPlannerModel(
          "rlca", c.model_path(),
          [](const learning::ObservationSpec& s) {
            return s.scan_history_frames() >= 1;
          },
          "scan_history_frames >= 1"));
  return std::unique_ptr<LocalPlanner>(
      new RlcaPlanner(LocalPlannerLabel(config), robot, c, std::move(model)));
}

RlcaPlanner::RlcaPlanner(std::string name, const RobotModel& robot,
                         const learning::RlcaConfig& config, PolicyModel model)
    : LocalPlanner(std::move(name), robot),
      config_(config),
      model_(std::move(model)),
      obs_spec_(model_.observation_spec()),
      history_(obs_spec_.scan_history_frames(), model_.layout().scan_sizes(0)),
      observation_(model_.observation_size()) {}

void RlcaPlanner::Reset() {
  history_.Clear();
  last_command_ = Twist();
}

LocalPlanResult RlcaPlanner::DoPlan(const LocalPlanInput& input) {
  LocalPlanResult result;
  const int beams = history_.beams();
  if (input.scan->size() < beams || input.scan->size() % beams != 0) {
    result.termination = PlanTermination::kInfeasible;
    result.trajectory = {input.pose};
    return result;
  }
  if (!history_.empty() &&
      (input.time_s < last_time_s_ ||
       input.time_s - last_time_s_ > config_.history_reset_gap_s())) {
    history_.Clear();
  }
  history_.Push(*input.scan);
  last_time_s_ = input.time_s;
  LocalObservationInput in = ObservationInputFor(input);
  in.last_command = last_command_;
  in.scan_history = &history_;
  BuildLocalObservation(obs_spec_, model_.layout(), robot(), in,
                        observation_.data());
  float action[2];
  model_.Act(observation_.data(), action);
  result.command = ApplyRlcaSafety(config_.safety(), *input.scan, robot(),
                                   ActionToTwist(action, robot()))
                       .command;
  last_command_ = result.command;
  result.iterations = 1;
  result.trajectory = PredictConstantTwist(input.pose, result.command,
                                           config_.prediction_horizon_s());
  return result;
}

AIO_REGISTER_LOCAL_PLANNER(kRlca, "rlca", &RlcaPlanner::Create);

}  // namespace aio
