#pragma once
// The git revision of the workspace a binary runs from (under `bazel run`,
// BUILD_WORKSPACE_DIRECTORY; else the current directory), with
// " (with uncommitted changes)" when the tree is dirty, or "unknown". Written
// into every results folder so a result names the code that made it.

#include <string>

namespace aio {

std::string GitRevision();

}  // namespace aio
