#pragma once
// Setting one field of a spec by its path, for sweeps and ablations.
//
// A path is dot-separated field names from the root message; a repeated
// field is indexed, `planners[0]`, or fanned out to every element,
// `worlds[*]`:
//   obstacles.social_force.time_scale
//   planners[0].teb.evasion.horizon_s
//   worlds[*].arena_scenario.json_path
// The value is protobuf text for the addressed field: a number, `true`, an
// enum name, a string (quotes optional), or for a message field a text
// message (`{ horizon_s: 3 }`, braces optional) that is merged onto the
// message already there, as partial specs merge onto a base.
//
// Errors are InvalidArgument naming the path, the message type and the value:
// a name that is no field (with the fields it could have been), an index past
// the end of a repeated field, a segment that enters a different member of a
// oneof than the one the spec has set (`planners[0].teb` on an mpc planner),
// or a value of the wrong type.

#include "absl/status/status.h"
#include "absl/strings/string_view.h"
#include "google/protobuf/message.h"

namespace aio {

absl::Status SetFieldPath(google::protobuf::Message* root, absl::string_view path,
                          absl::string_view value);

}  // namespace aio
