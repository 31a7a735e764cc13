#pragma once
// `same_as` planner configs (proto/local_planner_config.proto): a planner
// config, typically a switch's candidate, that names another planner row
// of the same experiment spec instead of repeating its parameters.
//
// ResolvePlannerReferences replaces every `same_as` in `spec->planners`
// (top-level rows and, at any depth, switch candidates) by the named row's
// config, resolved in turn, keeping the referring config's own `name`
// (unset: the kind's default label) and `episodes`. Errors name the source,
// the field path and the value: a name no row has, a referring config that
// also sets `safety` (the row's filter is the one taken), a cycle.
//
// The runner, the trainer and the training environment resolve the spec
// they are given, after a sweep has set its point's fields: a sweep axis
// over a row's field reaches every config that is `same_as` that row.

#include <string>

#include "absl/status/status.h"
#include "absl/strings/string_view.h"
#include "proto/experiment_spec.pb.h"

namespace aio {

// `field_prefix` is put before the field paths in errors ("world.": the
// spec is a train spec's `world`).
absl::Status ResolvePlannerReferences(proto::ExperimentSpec* spec,
                                      absl::string_view source_name,
                                      absl::string_view field_prefix = "");


}  // namespace aio
