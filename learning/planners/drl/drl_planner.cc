#include "learning/planners/drl/drl_planner.h"

#include <cmath>

#include "absl/strings/str_cat.h"
#include "core/file_io.h"
#include "learning/env/agent_io.h"
#include "planning/local/local_planner_registry.h"

namespace aio {

absl::StatusOr<std::unique_ptr<LocalPlanner>> DrlPlanner::Create(
    const proto::LocalPlannerConfig& config, const RobotModel& robot) {
  const learning::DrlConfig& c = config.drl();
  if (!(c.prediction_horizon_s() >= 0.0)) {
    return absl::InvalidArgumentError(
        absl::StrCat("drl.prediction_horizon_s = ", c.prediction_horizon_s(),
                     ": must be >= 0"));
  }
  const std::string path = ResolveInputPath(c.model_path());
  absl::StatusOr<PolicyModel> model = PolicyModel::Load(path);
  if (!model.ok()) {
    return absl::Status(
        model.status().code(),
        absl::StrCat("drl.model_path: ", model.status().message()));
  }
  const learning::ObservationSpec& obs_spec = model->observation_spec();
  if (model->action_space().kind() != learning::ActionSpace::GAUSSIAN ||
      model->action_space().size() != 2 ||
      obs_spec.kind() != learning::ObservationSpec::LOCAL_PLANNER) {
    return absl::InvalidArgumentError(absl::StrCat(
        "drl.model_path: ", path,
        ": not a local-planner policy (need a 2-D Gaussian action and "
        "observation kind LOCAL_PLANNER)"));
  }
  // One scan and no agents: an RLCA (scan history) or CADRL (agents) model
  // needs its own planner.
  if (obs_spec.scan_history_frames() != 1 || obs_spec.nearest_agents() != 0 ||
      model->layout().scan_sizes_size() != 1) {
    return absl::InvalidArgumentError(absl::StrCat(
        "drl.model_path: ", path, ": a DRL policy sees one scan and no agents ",
        "(this model: scan_history_frames = ", obs_spec.scan_history_frames(),
        ", nearest_agents = ", obs_spec.nearest_agents(),
        "); use the rlca or cadrl planner for it"));
  }
  if (absl::Status s = CheckModelLayout(obs_spec, model->layout()); !s.ok()) {
    return absl::InvalidArgumentError(
        absl::StrCat("drl.model_path: ", path, ": ", s.message()));
  }
  const learning::ObservationSpec spec_copy = obs_spec;
  return std::unique_ptr<LocalPlanner>(new DrlPlanner(
      LocalPlannerLabel(config), robot, c, *std::move(model), spec_copy));
}

LocalPlanResult DrlPlanner::DoPlan(const LocalPlanInput& input) {
  LocalPlanResult result;
  const int beams = model_.layout().scan_sizes(0);
  if (input.scan->size() < beams || input.scan->size() % beams != 0) {
    result.termination = PlanTermination::kInfeasible;
    result.trajectory = {input.pose};
    return result;
  }
  LocalObservationInput in;
  in.scan = input.scan;
  in.pose = input.pose;
  in.subgoal = input.subgoal.position();
  in.goal = input.goal.position();
  in.last_command = last_command_;
  in.velocity = input.velocity;
  BuildLocalObservation(obs_spec_, model_.layout(), robot(), in,
                        observation_.data());
  float action[2];
  model_.Act(observation_.data(), action);
  result.command = ActionToTwist(action, robot());
  last_command_ = result.command;
  result.iterations = 1;
  // Constant-command unicycle prediction, 0.1 s steps.
  Pose2 p = input.pose;
  result.trajectory.push_back(p);
  const int steps =
      static_cast<int>(std::round(config_.prediction_horizon_s() / 0.1));
  for (int k = 0; k < steps; ++k) {
    p.x += result.command.v * std::cos(p.theta) * 0.1;
    p.y += result.command.v * std::sin(p.theta) * 0.1;
    p.theta = WrapAngle(p.theta + result.command.w * 0.1);
    result.trajectory.push_back(p);
  }
  return result;
}

AIO_REGISTER_LOCAL_PLANNER(kDrl, "drl", &DrlPlanner::Create);

}  // namespace aio
