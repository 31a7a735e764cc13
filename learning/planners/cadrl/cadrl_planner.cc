#include "learning/planners/cadrl/cadrl_planner.h"

#include "absl/strings/str_cat.h"
#include "core/file_io.h"
#include "learning/env/agent_io.h"
#include "planning/local/local_planner_registry.h"

namespace aio {
namespace {

absl::Status CheckCadrlModel(const PolicyModel& m, const std::string& path) {
  const learning::ObservationSpec& spec = m.observation_spec();
  if (m.action_space().kind() != learning::ActionSpace::GAUSSIAN ||
      m.action_space().size() != 2 ||
      spec.kind() != learning::ObservationSpec::LOCAL_PLANNER ||
      spec.scan_history_frames() != 0 || spec.nearest_agents() < 1 ||
      spec.include_last_action()) {
    return absl::InvalidArgumentError(absl::StrCat(
        "cadrl.model_path: ", path,
        ": not a CADRL policy (need a 2-D Gaussian action, observation kind "
        "LOCAL_PLANNER, scan_history_frames 0, nearest_agents >= 1, no last "
        "action)"));
  }
  const absl::Status layout = CheckModelLayout(spec, m.layout());
  if (!layout.ok()) {
    return absl::InvalidArgumentError(
        absl::StrCat("cadrl.model_path: ", path, ": ", layout.message()));
  }
  return absl::OkStatus();
}

}  // namespace

absl::StatusOr<std::unique_ptr<LocalPlanner>> CadrlPlanner::Create(
    const proto::LocalPlannerConfig& config, const RobotModel& robot) {
  const learning::CadrlConfig& c = config.cadrl();
  if (!(c.prediction_horizon_s() >= 0.0)) {
    return absl::InvalidArgumentError(
        absl::StrCat("cadrl.prediction_horizon_s = ", c.prediction_horizon_s(),
                     ": must be >= 0"));
  }
  const std::string path = ResolveInputPath(c.model_path());
  absl::StatusOr<PolicyModel> model = PolicyModel::Load(path);
  if (!model.ok()) {
    return absl::Status(
        model.status().code(),
        absl::StrCat("cadrl.model_path: ", model.status().message()));
  }
  const absl::Status ok = CheckCadrlModel(*model, path);
  if (!ok.ok()) return ok;
  return std::unique_ptr<LocalPlanner>(
      new CadrlPlanner(LocalPlannerLabel(config), robot, c, *std::move(model)));
}

LocalPlanResult CadrlPlanner::DoPlan(const LocalPlanInput& input) {
  LocalPlanResult result;
  LocalObservationInput in;
  in.scan = input.scan;  // unused: the model has no scan
  in.pose = input.pose;
  in.subgoal = input.subgoal.position();
  in.goal = input.goal.position();
  in.velocity = input.velocity;
  in.agents = input.obstacles;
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
