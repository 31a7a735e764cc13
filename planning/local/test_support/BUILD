# Test inputs for local planners, built without a simulator: maps loaded
# from ROS map_server files, synthetic grids, ray-cast scans, moving discs.
# testonly: shared by the planners' unit tests and benchmarks.
package(default_visibility = ["//visibility:public"])

cc_library(
    name = "map_server_grid",
    testonly = True,
    srcs = ["map_server_grid.cc"],
    hdrs = ["map_server_grid.h"],
    deps = [
        "//core:file_io",
        "//core:occupancy_grid",
        "//third_party:absl",
        "//third_party:png",
        "//third_party:yaml_cpp",
    ],
)

cc_library(
    name = "planner_scene",
    testonly = True,
    srcs = ["planner_scene.cc"],
    hdrs = ["planner_scene.h"],
    deps = [
        ":map_server_grid",
        "//core:geometry",
        "//core:occupancy_grid",
        "//core:scan",
        "//core:status_macros",
        "//perception:costmap",
        "//planning/local:local_planner",
        "//third_party:absl",
    ],
)

cc_test(
    name = "planner_scene_test",
    srcs = ["test/planner_scene_test.cc"],
    data = ["//data:arena_eval"],
    deps = [
        ":map_server_grid",
        ":planner_scene",
        "//third_party:gtest_main",
    ],
)

cc_library(
    name = "planner_benchmark_loop",
    testonly = True,
    srcs = ["planner_benchmark_loop.cc"],
    hdrs = ["planner_benchmark_loop.h"],
    deps = [
        "//core:process_setup",
        ":planner_scene",
        "//planning/local:local_planner",
        "//third_party:benchmark",
    ],
)
