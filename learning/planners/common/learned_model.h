#pragma once
// What the learned local planners (drl/, rlca/, cadrl/) share (and, for
// LoadCheckedModel, the learned switch): loading and
// checking their exported policy, and turning a planning call into the
// observation input the training environment built (learning/env/agent_io).
//
// LoadLearnedPlannerModel: resolves `model_path` (workspace / runfiles or
// absolute), loads it, and accepts it only when it is a 2-D Gaussian
// LOCAL_PLANNER policy, `accepts(observation spec)` holds (the planner's own
// requirement, described by `requirement` in the error) and its stored
// layout matches its spec. Every error starts "<planner>.model_path: " and
// names the file: NotFound / DataLoss from the loader, InvalidArgument for
// a model of the wrong kind.

#include <functional>
#include <string>

#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"
#include "learning/env/agent_io.h"
#include "learning/ppo/policy_model.h"
#include "planning/local/local_planner.h"

namespace aio {

// Resolves `model_path`, loads it, runs `check_kind` (the caller's
// requirement on the model's kind; a non-empty return is the reason it is
// refused) and then checks its stored layout against its observation spec.
// Errors start "<field>: " and name the file: NotFound / DataLoss from the
// loader, InvalidArgument for the wrong kind or a bad layout. What the
// learned planners and the learned switch share.
absl::StatusOr<PolicyModel> LoadCheckedModel(
    absl::string_view field, const std::string& model_path,
    const std::function<std::string(const PolicyModel&)>& check_kind);

absl::StatusOr<PolicyModel> LoadLearnedPlannerModel(
    absl::string_view planner, const std::string& model_path,
    const std::function<bool(const learning::ObservationSpec&)>& accepts,
    absl::string_view requirement);

// InvalidArgument "<planner>.prediction_horizon_s = v: must be >= 0".
absl::Status CheckPredictionHorizon(absl::string_view planner, double horizon_s);

// Scan, pose, subgoal, goal, velocity and the known agents of `input`;
// the caller adds last_command and scan_history where its model uses them.
LocalObservationInput ObservationInputFor(const LocalPlanInput& input);

}  // namespace aio
