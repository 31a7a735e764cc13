#pragma once
// One error format for rejected planner config values, shared by the
// planner factories: "<planner>.<field> = <value>: must be <rule>".

#include <cstddef>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/string_view.h"

namespace aio {

// The first non-OK status of a planner's field checks, else OK.
template <size_t N>
absl::Status FirstError(const absl::Status (&checks)[N]) {
  for (const absl::Status& s : checks) {
    if (!s.ok()) return s;
  }
  return absl::OkStatus();
}

inline absl::Status CheckConfigField(absl::string_view planner, bool ok,
                                     absl::string_view field, double value,
                                     absl::string_view rule) {
  if (ok) return absl::OkStatus();
  return absl::InvalidArgumentError(
      absl::StrCat(planner, ".", field, " = ", value, ": must be ", rule));
}

}  // namespace aio
