#include "learning/planners/rlca/rlca_planner.h"

#include <cmath>

#include "absl/strings/str_cat.h"
#include "core/file_io.h"
#include "learning/planners/rlca/safety_policy.h"
#include "planning/local/local_planner_registry.h"

namespace aio {
namespace {

absl::Status CheckRlcaModel(const PolicyModel& m, const std::string& path) {
  const learning::ObservationSpec& spec = m.observation_spec();
  if (m.action_space().kind() != learning::ActionSpace::GAUSSIAN ||
      m.action_space().size() != 2 ||
      spec.kind() != learning::ObservationSpec::LOCAL_PLANNER ||
      spec.scan_history_frames() < 1) {
    return absl::InvalidArgumentError(absl::StrCat(
        "rlca.model_path: ", path,
        ": not an RLCA policy (need a 2-D Gaussian action, observation kind "
        "LOCAL_PLANNER and scan_history_frames >= 1)"));
  }
  const absl::Status layout = CheckModelLayout(spec, m.layout());
  if (!layout.ok()) {
    return absl::InvalidArgumentError(
        absl::StrCat("rlca.model_path: ", path, ": ", layout.message()));
  }
  return absl::OkStatus();
}

}  // namespace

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
  const std::string path = ResolveInputPath(c.model_path());
  absl::StatusOr<PolicyModel> model = PolicyModel::Load(path);
  if (!model.ok()) {
    return absl::Status(
        model.status().code(),
        absl::StrCat("rlca.model_path: ", model.status().message()));
  }
  const absl::Status ok = CheckRlcaModel(*model, path);
  if (!ok.ok()) return ok;
  return std::unique_ptr<LocalPlanner>(
      new RlcaPlanner(LocalPlannerLabel(config), robot, c, *std::move(model)));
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
  LocalObservationInput in;
  in.scan = input.scan;
  in.pose = input.pose;
  in.subgoal = input.subgoal.position();
  in.goal = input.goal.position();
  in.last_command = last_command_;
  in.velocity = input.velocity;
  in.scan_history = &history_;
  in.agents = input.obstacles;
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
