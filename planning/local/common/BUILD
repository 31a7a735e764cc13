# Pieces shared by the model-based local planners (TEB, MPC): the obstacle
# set they keep their distance from, the global path near the robot, and
# the evasive fallback.
package(default_visibility = ["//planning/local:__subpackages__"])

cc_library(
    name = "local_obstacles",
    srcs = ["local_obstacles.cc"],
    hdrs = ["local_obstacles.h"],
    deps = [
        ":social_prediction_cc_proto",
        ":social_rollout",
        "//core:geometry",
        "//planning/local:local_planner",
    ],
)

proto_library(
    name = "social_prediction_proto",
    srcs = ["social_prediction.proto"],
    visibility = ["//visibility:public"],
)

cc_proto_library(
    name = "social_prediction_cc_proto",
    visibility = ["//visibility:public"],
    deps = [":social_prediction_proto"],
)

cc_library(
    name = "social_rollout",
    srcs = ["social_rollout.cc"],
    hdrs = ["social_rollout.h"],
    visibility = [
        "//planning/local:__subpackages__",
        "//experiments:__pkg__",  # prediction_error
    ],
    deps = [
        ":people_prediction",
        ":social_prediction_cc_proto",
        "//core:geometry",
        "//perception:costmap",
        "//planning/local:config_check",
        "//third_party:absl",
    ],
)

cc_library(
    name = "path_window",
    srcs = ["path_window.cc"],
    hdrs = ["path_window.h"],
    deps = ["//core:geometry"],
)

proto_library(
    name = "evasion_config_proto",
    srcs = ["evasion_config.proto"],
    visibility = ["//visibility:public"],
    deps = [":social_prediction_proto"],
)

cc_proto_library(
    name = "evasion_config_cc_proto",
    visibility = ["//visibility:public"],
    deps = [":evasion_config_proto"],
)

cc_library(
    name = "evasion",
    srcs = ["evasion.cc"],
    hdrs = ["evasion.h"],
    deps = [
        ":evasion_config_cc_proto",
        ":local_obstacles",
        ":social_rollout",
        "//core:geometry",
        "//core:robot_model",
        "//planning/local:config_check",
        "//third_party:absl",
    ],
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
    name = "evasion_test",
    srcs = ["test/evasion_test.cc"],
    deps = [
        ":evasion",
        ":local_obstacles",
        "//planning/local/test_support:planner_scene",
        "//third_party:gtest_main",
    ],
)

# Where people have been lately (the share of the recent past someone was
# near each place): for the lattice planner's traffic cost.
cc_library(
    name = "traffic_map",
    srcs = ["traffic_map.cc"],
    hdrs = ["traffic_map.h"],
    deps = [
        "//core:geometry",
        "//core:occupancy_grid",
    ],
)

cc_test(
    name = "traffic_map_test",
    srcs = ["test/traffic_map_test.cc"],
    deps = [
        ":traffic_map",
        "//third_party:gtest_main",
    ],
)

# Where tracked people will be (velocity, remembered turning points): for
# the lattice planner and the navigation stack's space-time ways.
cc_library(
    name = "people_prediction",
    srcs = ["people_prediction.cc"],
    hdrs = ["people_prediction.h"],
    visibility = [
        "//planning/local:__subpackages__",
        "//planning/navigation:__subpackages__",
        "//experiments:__pkg__",  # prediction_error
    ],
    deps = [
        "//core:geometry",
        "//perception:costmap",
    ],
)

cc_test(
    name = "people_prediction_test",
    srcs = ["test/people_prediction_test.cc"],
    deps = [
        ":people_prediction",
        "//perception:costmap",
        "//third_party:gtest_main",
    ],
)

cc_test(
    name = "social_rollout_test",
    srcs = ["test/social_rollout_test.cc"],
    deps = [
        ":social_prediction_cc_proto",
        ":social_rollout",
        "//third_party:gtest_main",
    ],
)
