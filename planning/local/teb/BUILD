package(default_visibility = ["//visibility:private"])

proto_library(
    name = "teb_config_proto",
    srcs = ["teb_config.proto"],
    visibility = ["//visibility:public"],
    deps = ["//planning/local/common:evasion_config_proto"],
)

cc_proto_library(
    name = "teb_config_cc_proto",
    visibility = ["//visibility:public"],
    deps = [":teb_config_proto"],
)

cc_library(
    name = "timed_elastic_band",
    srcs = ["timed_elastic_band.cc"],
    hdrs = ["timed_elastic_band.h"],
    deps = ["//core:geometry"],
)

cc_library(
    name = "teb_costs",
    srcs = ["teb_costs.cc"],
    hdrs = ["teb_costs.h"],
    deps = [
        "//core:geometry",
        "//third_party:ceres",
    ],
)

cc_library(
    name = "teb_optimizer",
    srcs = ["teb_optimizer.cc"],
    hdrs = ["teb_optimizer.h"],
    deps = [
        "//planning/local/common:local_obstacles",
        ":teb_config_cc_proto",
        ":teb_costs",
        ":timed_elastic_band",
        "//core:geometry",
        "//core:robot_model",
        "//third_party:ceres",
    ],
)

cc_library(
    name = "teb_planner",
    srcs = [
        "teb_homotopy.cc",
        "teb_planner.cc",
    ],
    hdrs = ["teb_planner.h"],
    visibility = ["//visibility:public"],
    alwayslink = True,
    deps = [
        "//core:status_macros",
        "//planning/local:config_check",
        "//planning/local/common:evasion",
        "//planning/local/common:local_obstacles",
        "//planning/local/common:path_window",
        ":teb_config_cc_proto",
        ":teb_optimizer",
        ":timed_elastic_band",
        "//planning/local:local_planner",
        "//planning/local:local_planner_registry",
        "//proto:local_planner_config_cc_proto",
        "//third_party:absl",
    ],
)

# The package's user-facing library.
cc_library(
    name = "teb",
    visibility = ["//visibility:public"],
    deps = [":teb_planner"],
)

cc_test(
    name = "timed_elastic_band_test",
    srcs = ["test/timed_elastic_band_test.cc"],
    deps = [
        ":timed_elastic_band",
        "//third_party:gtest_main",
    ],
)

cc_test(
    name = "teb_costs_test",
    srcs = ["test/teb_costs_test.cc"],
    deps = [
        ":teb_costs",
        "//third_party:ceres",
        "//third_party:gtest_main",
    ],
)

cc_test(
    name = "teb_planner_test",
    srcs = ["test/teb_planner_test.cc"],
    deps = [
        ":teb_planner",
        "//planning/local:local_planner_registry",
        "//planning/local/test_support:planner_scene",
        "//third_party:gtest_main",
    ],
)

cc_binary(
    name = "teb_benchmark",
    testonly = True,
    srcs = ["teb_benchmark.cc"],
    data = ["//data:arena_eval"],
    deps = [
        ":teb_planner",
        "//planning/local:local_planner_registry",
        "//planning/local/test_support:planner_benchmark_loop",
        "//third_party:benchmark",
    ],
)

cc_test(
    name = "teb_optimizer_test",
    srcs = ["test/teb_optimizer_test.cc"],
    deps = [
        ":teb_optimizer",
        "//planning/local/test_support:planner_scene",
        "//third_party:gtest_main",
    ],
)
