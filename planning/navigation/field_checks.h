#pragma once
// Range checks of the navigation configs' numeric fields, with the messages
// the specs' users see: "<prefix><field> = <value>: must be > 0".

#include <cmath>
#include <initializer_list>
#include <utility>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/string_view.h"

namespace aio {

using NamedValue = std::pair<const char*, double>;

// Every value finite and > 0 (allow_zero: >= 0); else InvalidArgument
// naming the first field that is not.
inline absl::Status CheckFields(absl::string_view prefix,
                                std::initializer_list<NamedValue> fields,
                                bool allow_zero = false) {
  for (const auto& [field, v] : fields) {
    if (!(std::isfinite(v) && (allow_zero ? v >= 0.0 : v > 0.0))) {
      return absl::InvalidArgumentError(absl::StrCat(
          prefix, field, " = ", v, allow_zero ? ": must be >= 0" : ": must be > 0"));
    }
  }
  return absl::OkStatus();
}

}  // namespace aio
