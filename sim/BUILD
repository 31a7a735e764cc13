# sim/: static maps (ROS map_server, generated indoor/outdoor, arena
# scenarios), episode layouts, and the MuJoCo world (robot, obstacles, lidar).
# Depends on core, proto and MuJoCo only.
package(default_visibility = ["//visibility:public"])

cc_library(
    name = "mujoco_errors",
    srcs = ["mujoco_errors.cc"],
    hdrs = ["mujoco_errors.h"],
    deps = [
        "//third_party:absl",
        "//third_party:mujoco",
    ],
)

cc_library(
    name = "distance_field",
    srcs = ["distance_field.cc"],
    hdrs = ["distance_field.h"],
    deps = [
        "//core:distance_transform",
        "//core:geometry",
        "//core:occupancy_grid",
    ],
)

cc_library(
    name = "map_generator",
    srcs = ["map_generator.cc"],
    hdrs = ["map_generator.h"],
    deps = [
        "//core:occupancy_grid",
        "//proto:experiment_spec_cc_proto",
        "//third_party:absl",
    ],
)

cc_library(
    name = "start_goal_sampler",
    srcs = ["start_goal_sampler.cc"],
    hdrs = ["start_goal_sampler.h"],
    deps = [
        ":distance_field",
        "//core:geometry",
        "//core:occupancy_grid",
        "//proto:experiment_spec_cc_proto",
        "//third_party:absl",
    ],
)

cc_library(
    name = "world_map",
    srcs = ["world_map.cc"],
    hdrs = ["world_map.h"],
    deps = [
        "//formats:arena_scenario",
        ":map_generator",
        "//formats:ros_map",
        ":start_goal_sampler",
        "//core:file_io",
        "//core:occupancy_grid",
        "//core:status_macros",
        "//proto:experiment_spec_cc_proto",
        "//third_party:absl",
    ],
)

cc_library(
    name = "episode_layout",
    srcs = ["episode_layout.cc"],
    hdrs = ["episode_layout.h"],
    deps = [
        ":start_goal_sampler",
        ":world_map",
        "//core:geometry",
        "//core:status_macros",
        "//proto:experiment_spec_cc_proto",
        "//third_party:absl",
    ],
)

cc_library(
    name = "wall_boxes",
    srcs = ["wall_boxes.cc"],
    hdrs = ["wall_boxes.h"],
    deps = ["//core:occupancy_grid"],
)

cc_library(
    name = "lidar",
    srcs = ["lidar.cc"],
    hdrs = ["lidar.h"],
    deps = [
        ":wall_boxes",
        "//core:geometry",
        "//core:scan",
        "//proto:experiment_spec_cc_proto",
        "//third_party:mujoco",
    ],
)

cc_library(
    name = "obstacle_motion",
    srcs = ["obstacle_motion.cc"],
    hdrs = ["obstacle_motion.h"],
    deps = [
        ":distance_field",
        ":episode_layout",
        "//core:geometry",
        "//proto:experiment_spec_cc_proto",
    ],
)

cc_library(
    name = "mjcf_builder",
    srcs = ["mjcf_builder.cc"],
    hdrs = ["mjcf_builder.h"],
    deps = [
        ":mujoco_errors",
        ":wall_boxes",
        "//proto:experiment_spec_cc_proto",
        "//third_party:absl",
        "//third_party:mujoco",
    ],
)

cc_library(
    name = "world",
    srcs = ["world.cc"],
    hdrs = ["world.h"],
    deps = [
        ":distance_field",
        ":episode_layout",
        ":lidar",
        ":mjcf_builder",
        ":mujoco_errors",
        ":obstacle_motion",
        ":wall_boxes",
        "//core:geometry",
        "//core:occupancy_grid",
        "//core:scan",
        "//core:status_macros",
        "//proto:experiment_spec_cc_proto",
        "//third_party:absl",
        "//third_party:mujoco",
    ],
)

cc_library(
    name = "episode",
    srcs = ["episode.cc"],
    hdrs = ["episode.h"],
    deps = [
        ":world",
        "//core:geometry",
        "//proto:experiment_spec_cc_proto",
    ],
)

# Everything a user of the simulator needs.
cc_library(
    name = "sim",
    deps = [
        "//formats:arena_scenario",
        ":episode",
        ":episode_layout",
        ":map_generator",
        "//formats:ros_map",
        ":start_goal_sampler",
        ":world",
        ":world_map",
    ],
)

# ---------------------------------------------------------------- tests

cc_library(
    name = "sim_test_util",
    testonly = True,
    hdrs = ["test/sim_test_util.h"],
    deps = [
        ":mujoco_errors",
        "//core:occupancy_grid",
        "//third_party:gtest_main",
    ],
)

cc_test(
    name = "world_test",
    srcs = ["test/world_test.cc"],
    deps = [
        ":sim_test_util",
        ":world",
        "//third_party:gtest_main",
    ],
)

cc_binary(
    name = "sim_benchmark",
    srcs = ["sim_benchmark.cc"],
    data = ["//data:arena_eval"],
    deps = [
        ":episode_layout",
        ":world",
        ":world_map",
        "//third_party:benchmark",
    ],
)

cc_test(
    name = "map_generator_test",
    srcs = ["test/map_generator_test.cc"],
    deps = [
        ":map_generator",
        ":start_goal_sampler",
        ":wall_boxes",
        "//third_party:gtest_main",
    ],
)

cc_test(
    name = "arena_scenario_test",
    srcs = ["test/arena_scenario_test.cc"],
    data = ["//data:arena_eval"],
    deps = [
        "//formats:arena_scenario",
        ":episode",
        ":episode_layout",
        ":sim_test_util",
        ":world",
        ":world_map",
        "//third_party:gtest_main",
    ],
)

cc_test(
    name = "obstacle_motion_test",
    srcs = ["test/obstacle_motion_test.cc"],
    deps = [
        ":distance_field",
        ":obstacle_motion",
        ":sim_test_util",
        "//third_party:gtest_main",
    ],
)

cc_test(
    name = "episode_layout_test",
    srcs = ["test/episode_layout_test.cc"],
    data = ["//data:arena_eval"],
    deps = [
        ":episode_layout",
        ":sim_test_util",
        ":start_goal_sampler",
        ":world",
        "//third_party:gtest_main",
    ],
)

cc_test(
    name = "episode_test",
    srcs = ["test/episode_test.cc"],
    deps = [
        ":episode",
        "//third_party:gtest_main",
    ],
)

cc_test(
    name = "lidar_test",
    srcs = ["test/lidar_test.cc"],
    deps = [
        ":lidar",
        ":map_generator",
        "//third_party:gtest_main",
    ],
)

cc_test(
    name = "distance_field_test",
    srcs = ["test/distance_field_test.cc"],
    deps = [
        ":distance_field",
        "//third_party:gtest_main",
    ],
)
