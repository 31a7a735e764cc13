#include "learning/planners/drl/drl_planner.h"

#include "core/status_macros.h"
#include "learning/env/agent_io.h"
#include "learning/planners/common/learned_model.h"
#include "planning/local/local_planner_registry.h"

namespace aio {

absl::StatusOr<std::unique_ptr<LocalPlanner>> DrlPlanner::Create(
    const proto::LocalPlannerConfig& config, const RobotModel& robot) {
  const learning::DrlConfig& c = config.drl();
  RETURN_IF_ERROR(CheckPredictionHorizon("drl", c.prediction_horizon_s()));
  // One scan and no agents: an RLCA (scan history) or CADRL (agents) model
  // needs its own planner.
  ASSIGN_OR_RETURN(
      PolicyModel model,
      LoadLearnedPlannerModel(
          "drl", c.model_path(),
          [](const learning::ObservationSpec& s) {
            return s.scan_history_frames() == 1 && s.nearest_agents() == 0;
          },
          "one scan and no agents; use the rlca or cadrl planner for it"));
  const learning::ObservationSpec spec_copy = model.observation_spec();
  return std::unique_ptr<LocalPlanner>(new DrlPlanner(
      LocalPlannerLabel(config), robot, c, std::move(model), spec_copy));
}

LocalPlanResult DrlPlanner::DoPlan(const LocalPlanInput& input) {
  LocalPlanResult result;
  const int beams = model_.layout().scan_sizes(0);
  if (input.scan->size() < beams || input.scan->size() % beams != 0) {
    result.termination = PlanTermination::kInfeasible;
    result.trajectory = {input.pose};
    return result;
  }
  LocalObservationInput in = ObservationInputFor(input);
  in.last_command = last_command_.value_or(input.velocity);
  BuildLocalObservation(obs_spec_, model_.layout(), robot(), in,
                        observation_.data());
  float action[2];
  model_.Act(observation_.data(), action);
  result.command = ActionToTwist(action, robot());
  last_command_ = result.command;
  result.iterations = 1;
  result.trajectory = PredictConstantTwist(input.pose, result.command,
                                           config_.prediction_horizon_s());
  return result;
}

AIO_REGISTER_LOCAL_PLANNER(kDrl, "drl", &DrlPlanner::Create);

}  // namespace aio
