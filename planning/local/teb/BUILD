package(default_visibility = ["//visibility:private"])

proto_library(
    name = "teb_config_proto",
    srcs = ["teb_config.proto"],
    visibility = ["//visibility:public"],
)

cc_proto_library(
    name = "teb_config_cc_proto",
    visibility = ["//visibility:public"],
    deps = [":teb_config_proto"],
)

# Obstacle points near the robot (costmap outline + scan) in a bucket index,
# plus the dynamic obstacles. Shared with the MPC planner.
cc_library(
    name = "local_obstacles",
    srcs = ["local_obstacles.cc"],
    hdrs = ["local_obstacles.h"],
    visibility = ["//planning/local:__subpackages__"],
    deps = [
        "//core:geometry",
        "//planning/local:local_planner",
    ],
)

# The global path near the robot as a polyline. Shared with the MPC planner.
cc_library(
    name = "path_window",
    srcs = ["path_window.cc"],
    hdrs = ["path_window.h"],
    visibility = ["//planning/local:__subpackages__"],
    deps = ["//core:geometry"],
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
        ":local_obstacles",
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
        "//planning/local:config_check",
        ":local_obstacles",
        ":path_window",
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
    name = "local_obstacles_test",
    srcs = ["test/local_obstacles_test.cc"],
    deps = [
        ":local_obstacles",
        "//planning/local/test_support:planner_scene",
        "//third_party:gtest_main",
    ],
)

cc_test(
    name = "path_window_test",
    srcs = ["test/path_window_test.cc"],
    deps = [
        ":path_window",
        "//third_party:gtest_main",
    ],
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
