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

#include <string>

#include "absl/status/status.h"
#include "absl/strings/string_view.h"
#include "google/protobuf/message.h"
#include "proto/experiment_spec.pb.h"

namespace aio {

// `field_prefix` is put before the field paths in errors ("world.": the
// spec is a train spec's `world`).
absl::Status ResolvePlannerReferences(proto::ExperimentSpec* spec,
                                      absl::string_view source_name,
                                      absl::string_view field_prefix = "");

// The same for every ExperimentSpec inside `message` (itself, a train
// spec's `world`, a sweep's base): what ParseTextSpec does to every spec
// it reads, so that no reader sees a `same_as`.
absl::Status ResolvePlannerReferencesIn(google::protobuf::Message* message,
                                        absl::string_view source_name);

}  // namespace aio
