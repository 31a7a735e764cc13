#pragma once
// One error format for rejected planner config values, shared by the
// planner factories: "<planner>.<field> = <value>: must be <rule>".

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/string_view.h"

namespace aio {

inline absl::Status CheckConfigField(absl::string_view planner, bool ok,
                                     absl::string_view field, double value,
                                     absl::string_view rule) {
  if (ok) return absl::OkStatus();
  return absl::InvalidArgumentError(
      absl::StrCat(planner, ".", field, " = ", value, ": must be ", rule));
}

}  // namespace aio
