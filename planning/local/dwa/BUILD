# planning/local/dwa/: the dynamic window approach local planner.
package(default_visibility = ["//visibility:public"])

proto_library(
    name = "dwa_config_proto",
    srcs = ["dwa_config.proto"],
)

cc_proto_library(
    name = "dwa_config_cc_proto",
    deps = [":dwa_config_proto"],
)

cc_library(
    name = "rollout_clearance",
    srcs = ["rollout_clearance.cc"],
    hdrs = ["rollout_clearance.h"],
    # The nearest-point loop is the hot spot; -O3 vectorises it.
    copts = ["-O3"],
    deps = [
        "//core:geometry",
        "//core:scan",
        "//perception:costmap",
    ],
)

cc_library(
    name = "local_guide",
    srcs = ["local_guide.cc"],
    hdrs = ["local_guide.h"],
    deps = [
        ":dwa_config_cc_proto",
        "//core:geometry",
        "//core:scan",
        "//perception:costmap",
    ],
)

cc_library(
    name = "dwa_planner",
    srcs = ["dwa_planner.cc"],
    hdrs = ["dwa_planner.h"],
    alwayslink = True,
    deps = [
        ":local_guide",
        ":rollout_clearance",
        "//planning/local:local_planner",
        "//planning/local:local_planner_registry",
        "//proto:local_planner_config_cc_proto",
        "//third_party:absl",
    ],
)

# The library named after the folder, for users.
cc_library(
    name = "dwa",
    deps = [":dwa_planner"],
)

cc_test(
    name = "rollout_clearance_test",
    srcs = ["test/rollout_clearance_test.cc"],
    deps = [
        ":local_guide",
        ":rollout_clearance",
        "//third_party:gtest_main",
    ],
)

cc_test(
    name = "dwa_planner_test",
    srcs = ["test/dwa_planner_test.cc"],
    deps = [
        ":dwa_planner",
        "//perception:static_scan_renderer",
        "//third_party:gtest_main",
    ],
)

cc_test(
    name = "local_guide_test",
    srcs = ["test/local_guide_test.cc"],
    deps = [
        ":local_guide",
        "//third_party:gtest_main",
    ],
)
