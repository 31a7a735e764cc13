package(default_visibility = ["//visibility:private"])

proto_library(
    name = "mpc_config_proto",
    srcs = ["mpc_config.proto"],
    visibility = ["//visibility:public"],
    deps = ["//planning/local/common:evasion_config_proto"],
)

cc_proto_library(
    name = "mpc_config_cc_proto",
    visibility = ["//visibility:public"],
    deps = [":mpc_config_proto"],
)

cc_library(
    name = "mpc_costs",
    srcs = ["mpc_costs.cc"],
    hdrs = ["mpc_costs.h"],
    deps = [
        ":mpc_config_cc_proto",
        "//core:geometry",
        "//planning/local/common:local_obstacles",
        "//planning/local/common:path_window",
        "//third_party:ceres",
    ],
)

cc_library(
    name = "mpc_planner",
    srcs = ["mpc_planner.cc"],
    hdrs = ["mpc_planner.h"],
    visibility = ["//visibility:public"],
    alwayslink = True,
    deps = [
        "//core:status_macros",
        "//planning/local:config_check",
        ":mpc_config_cc_proto",
        ":mpc_costs",
        "//planning/local:local_planner",
        "//planning/local:local_planner_registry",
        "//planning/local/common:evasion",
        "//planning/local/common:local_obstacles",
        "//planning/local/common:path_window",
        "//proto:local_planner_config_cc_proto",
        "//third_party:absl",
        "//third_party:ceres",
    ],
)

# The package's user-facing library.
cc_library(
    name = "mpc",
    visibility = ["//visibility:public"],
    deps = [":mpc_planner"],
)

cc_test(
    name = "mpc_costs_test",
    srcs = ["test/mpc_costs_test.cc"],
    deps = [
        ":mpc_costs",
        "//planning/local/test_support:planner_scene",
        "//third_party:gtest_main",
    ],
)

cc_test(
    name = "mpc_planner_test",
    srcs = ["test/mpc_planner_test.cc"],
    deps = [
        ":mpc_planner",
        "//planning/local:local_planner_registry",
        "//planning/local/test_support:planner_scene",
        "//third_party:gtest_main",
    ],
)

cc_binary(
    name = "mpc_benchmark",
    testonly = True,
    srcs = ["mpc_benchmark.cc"],
    data = ["//data:arena_eval"],
    deps = [
        ":mpc_planner",
        "//planning/local:local_planner_registry",
        "//planning/local/test_support:planner_benchmark_loop",
        "//third_party:benchmark",
    ],
)
