#pragma once
// Reading and writing protobuf text specs with errors a user can act on.
//
// ParseTextSpec: returns InvalidArgument "<source>:<line>:<col>: <problem>"
// (1-based line and column) for syntax errors, unknown fields and bad values.
// ReadTextSpecFile: as above, or NotFound naming the path.
// WriteTextSpecFileAtomic: writes <path>.tmp and renames it over <path>.

#include <string>
#include "absl/strings/string_view.h"

#include "absl/status/status.h"
#include "google/protobuf/message.h"

namespace aio {

absl::Status ParseTextSpec(absl::string_view text, absl::string_view source_name,
                           google::protobuf::Message* out);

absl::Status ReadTextSpecFile(const std::string& path,
                              google::protobuf::Message* out);

// Text form of `message`, as written into result folders.
std::string ToTextSpec(const google::protobuf::Message& message);

absl::Status WriteTextSpecFileAtomic(const std::string& path,
                                     const google::protobuf::Message& message);

}  // namespace aio
