#include "learning/planners/common/learned_model.h"

#include "absl/strings/str_cat.h"
#include "core/file_io.h"

namespace aio {

absl::StatusOr<PolicyModel> LoadCheckedModel(
    absl::string_view field, const std::string& model_path,
    const std::function<std::string(const PolicyModel&)>& check_kind) {
  const std::string path = ResolveInputPath(model_path);
  absl::StatusOr<PolicyModel> model = PolicyModel::Load(path);
  if (!model.ok()) {
    return absl::Status(model.status().code(),
                        absl::StrCat(field, ": ", model.status().message()));
  }
  if (const std::string refused = check_kind(*model); !refused.empty()) {
    return absl::InvalidArgumentError(
        absl::StrCat(field, ": ", path, ": ", refused));
  }
  if (absl::Status s =
          CheckModelLayout(model->observation_spec(), model->layout());
      !s.ok()) {
    return absl::InvalidArgumentError(
        absl::StrCat(field, ": ", path, ": ", s.message()));
  }
  return model;
}

absl::StatusOr<PolicyModel> LoadLearnedPlannerModel(
    absl::string_view planner, const std::string& model_path,
    const std::function<bool(const learning::ObservationSpec&)>& accepts,
    absl::string_view requirement) {
  return LoadCheckedModel(
      absl::StrCat(planner, ".model_path"), model_path,
      [&](const PolicyModel& model) -> std::string {
        const learning::ObservationSpec& spec = model.observation_spec();
        if (model.action_space().kind() != learning::ActionSpace::GAUSSIAN ||
            model.action_space().size() != 2 ||
            spec.kind() != learning::ObservationSpec::LOCAL_PLANNER) {
          return "not a local-planner policy (need a 2-D Gaussian action and "
                 "observation kind LOCAL_PLANNER)";
        }
        if (!accepts(spec)) {
          return absl::StrCat(
              "not a policy for the ", planner, " planner (need ", requirement,
              "; this model: scan_history_frames = ",
              spec.scan_history_frames(),
              ", nearest_agents = ", spec.nearest_agents(), ")");
        }
        return "";
      });
}

absl::Status CheckPredictionHorizon(absl::string_view planner,
                                    double horizon_s) {
  if (horizon_s >= 0.0) return absl::OkStatus();
  return absl::InvalidArgumentError(absl::StrCat(
      planner, ".prediction_horizon_s = ", horizon_s, ": must be >= 0"));
}

LocalObservationInput ObservationInputFor(const LocalPlanInput& input) {
  LocalObservationInput in;
  in.scan = input.scan;
  in.pose = input.pose;
  in.subgoal = input.subgoal.position();
  in.goal = input.goal.position();
  in.velocity = input.velocity;
  in.agents = input.obstacles;
  return in;
}

}  // namespace aio
