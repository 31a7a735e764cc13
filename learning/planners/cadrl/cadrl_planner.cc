#include "learning/planners/cadrl/cadrl_planner.h"

#include "absl/strings/str_cat.h"
#include "core/status_macros.h"
#include "learning/planners/common/learned_model.h"
#include "learning/env/agent_io.h"
#include "planning/local/local_planner_registry.h"

namespace aio {

absl::StatusOr<std::unique_ptr<LocalPlanner>> CadrlPlanner::Create(
    const proto::LocalPlannerConfig& config, const RobotModel& robot) {
  const learning::CadrlConfig& c = config.cadrl();
  RETURN_IF_ERROR(CheckPredictionHorizon("cadrl", c.prediction_horizon_s()));
  ASSIGN_OR_RETURN(
      PolicyModel model,
      LoadLearnedPlannerModel(
          "cadrl", c.model_path(),
          [](const learning::ObservationSpec& s) {
            return s.scan_history_frames() == 0 && s.nearest_agents() >= 1 &&
                   !s.include_last_action();
          },
          "scan_history_frames 0, nearest_agents >= 1, no last action"));
  return std::unique_ptr<LocalPlanner>(
      new CadrlPlanner(LocalPlannerLabel(config), robot, c, std::move(model)));
}

LocalPlanResult CadrlPlanner::DoPlan(const LocalPlanInput& input) {
  LocalPlanResult result;
  LocalObservationInput in = ObservationInputFor(input);  // scan unused
  BuildLocalObservation(obs_spec_, model_.layout(), robot(), in,
                        observation_.data());
  float action[2];
  model_.Act(observation_.data(), action);
  result.command = ActionToTwist(action, robot());
  result.iterations = 1;
  result.trajectory = PredictConstantTwist(input.pose, result.command,
                                           config_.prediction_horizon_s());
  return result;
}

AIO_REGISTER_LOCAL_PLANNER(kCadrl, "cadrl", &CadrlPlanner::Create);

}  // namespace aio
