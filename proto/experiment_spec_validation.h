#pragma once
// Range checks for an ExperimentSpec. Returns InvalidArgument naming the
// source, the field path and the offending value, e.g.
//   "spec.textproto: robot.v_max_mps = -1: must be > 0".
// Component configs (planners, perception) are validated by their factories.

#include "absl/strings/string_view.h"

#include "absl/status/status.h"
#include "proto/experiment_spec.pb.h"

namespace aio {

absl::Status ValidateExperimentSpec(const proto::ExperimentSpec& spec,
                                    absl::string_view source_name);

}  // namespace aio
