#pragma once
// Whole-file reads, atomic writes, and path resolution for `bazel run`.

#include <string>

#include "absl/status/status.h"
#include "absl/status/statusor.h"

namespace aio {

// NotFound naming the path when it cannot be opened; InvalidArgument when it
// is a folder.
absl::StatusOr<std::string> ReadFileToString(const std::string& path);

// Whether `path` exists and is a folder.
bool IsDirectory(const std::string& path);

// Writes `contents` to "<path>.tmp.<pid>", flushes, renames over `path`.
// A reader never sees a half-written file.
absl::Status WriteFileAtomic(const std::string& path,
                             const std::string& contents);

// Creates `dir` and its parents; OK if it exists.
absl::Status MakeDirs(const std::string& dir);

// Resolves a user-supplied relative path: first against the current
// directory (the runfiles tree under `bazel run`/`bazel test`, which mirrors
// the workspace for data dependencies), then against
// $BUILD_WORKING_DIRECTORY (where the user typed `bazel run`). Absolute
// paths and paths found nowhere are returned unchanged.
std::string ResolveInputPath(const std::string& path);

// Output paths: relative ones are taken against $BUILD_WORKING_DIRECTORY
// when set, so `--out=results/x` lands in the user's tree, not in runfiles.
std::string ResolveOutputPath(const std::string& path);

// Directory part of `path` ("" when it has none).
std::string DirName(const std::string& path);
std::string JoinPath(const std::string& a, const std::string& b);

}  // namespace aio
