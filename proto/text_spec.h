#pragma once
// Reading and writing protobuf text specs with errors a user can act on.
//
// ParseTextSpec: returns InvalidArgument "<source>:<line>:<col>: <problem>"
// (1-based line and column) for syntax errors, unknown fields and bad values.
// ReadTextSpecFile: as above, or NotFound naming the path. A message type
// with a string field `base` (the training spec) may name another file of
// its type there (workspace-relative, as model paths are): that file is
// read first (its own `base` too) and this file's fields laid over it —
// a value given here replaces the base's, a message given here is laid
// over the base's field by field, a list given here replaces the base's
// whole list. The result has `base` cleared (the resolved spec stands
// alone). Errors name the file and its base chain; a cycle is refused.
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

// The same for a message already parsed (a training spec inline in a
// sweep): resolves its `base`, if it has one; `source` names it in errors.
absl::Status ResolveTextSpecBase(const std::string& source,
                                 google::protobuf::Message* message);

// Lays every field set in `over` onto `under` as ReadTextSpecFile lays a
// file over its base (values and lists replace, messages merge by field).
void OverlayMessage(const google::protobuf::Message& over,
                    google::protobuf::Message* under);

// Text form of `message`, as written into result folders.
std::string ToTextSpec(const google::protobuf::Message& message);

absl::Status WriteTextSpecFileAtomic(const std::string& path,
                                     const google::protobuf::Message& message);

}  // namespace aio
