#pragma once
// The git revision a binary was built from (stamped at build time by
// tools/workspace_status.sh), with " (with uncommitted changes)" when its
// tree was dirty; when the workspace it runs from (under `bazel run`,
// BUILD_WORKSPACE_DIRECTORY; else the current directory) is at another
// revision -- a copy of the binary run after later commits -- that one
// follows: "<built> (run from a checkout at <revision>)". Written into
// every results folder so a result names the code that made it.

#include <string>

namespace aio {

std::string GitRevision();

}  // namespace aio
