workspace(name = "aio_nav")

# Every repository below is local: the build never touches the network.
# Debian 12 provides all libraries; see third_party/ for the wrappers.

# Bazel 4.2.3 loads @rules_cc during C++ toolchain resolution; Debian's
# bazel-rules-cc is too new for it, so third_party/rules_cc holds a complete
# defs.bzl that forwards each rule to Bazel's native C++ rules.
local_repository(
    name = "rules_cc",
    path = "third_party/rules_cc",
)

# @bazel_tools//tools/jdk is always registered and loads @rules_java.
local_repository(
    name = "rules_java",
    path = "/usr/share/bazel/rules/java",
)

# Every test rule depends on @remote_coverage_tools, even without coverage.
# Offline there are no coverage tools: this repository only satisfies the
# dependency, and `bazel coverage` is not available (use gcov by hand).
local_repository(
    name = "remote_coverage_tools",
    path = "third_party/remote_coverage_tools",
)

local_repository(
    name = "rules_proto",
    path = "/usr/share/bazel/rules/proto",
)

local_repository(
    name = "bazel_skylib",
    path = "/usr/share/bazel/tools/skylib",
)

new_local_repository(
    name = "system_gtest",
    path = "/usr",
    build_file = "//third_party:gtest.BUILD",
)

new_local_repository(
    name = "system_benchmark",
    path = "/usr",
    build_file = "//third_party:benchmark.BUILD",
)

new_local_repository(
    name = "eigen",
    path = "/usr/include/eigen3",
    build_file = "//third_party:eigen.BUILD",
)

new_local_repository(
    name = "ompl",
    path = "/usr/include/ompl-1.5",
    build_file = "//third_party:ompl.BUILD",
)

# Named com_google_protobuf so native proto_library/cc_proto_library resolve
# their default compiler and toolchain here without flags.
new_local_repository(
    name = "com_google_protobuf",
    path = "/usr",
    build_file = "//third_party:protobuf.BUILD",
)

new_local_repository(
    name = "libtorch",
    path = "/usr/include/torch/csrc/api/include",
    build_file = "//third_party:torch_api.BUILD",
)
