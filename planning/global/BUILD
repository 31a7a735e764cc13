# planning/global/: global planners (grid A*/Dijkstra, OMPL), the subgoal
# sampler and the replanning scheduler. Depend on :global_planner for
# GlobalPlanner::Create.
package(default_visibility = ["//visibility:public"])

proto_library(
    name = "global_planner_config_proto",
    srcs = ["global_planner_config.proto"],
)

cc_proto_library(
    name = "global_planner_config_cc_proto",
    deps = [":global_planner_config_proto"],
)

# The interface alone (GlobalPlanner::Create is in :global_planner).
cc_library(
    name = "global_planner_interface",
    srcs = ["global_planner.cc"],
    hdrs = ["global_planner.h"],
    deps = [
        ":global_planner_config_cc_proto",
        "//core:geometry",
        "//perception:costmap",
        "//third_party:absl",
    ],
)

cc_library(
    name = "grid_reachability",
    srcs = ["grid_reachability.cc"],
    hdrs = ["grid_reachability.h"],
    deps = ["//perception:costmap"],
)

cc_library(
    name = "grid_search_planner",
    srcs = ["grid_search_planner.cc"],
    hdrs = ["grid_search_planner.h"],
    deps = [
        ":global_planner_config_cc_proto",
        ":global_planner_interface",
        ":grid_reachability",
        "//third_party:absl",
    ],
)

cc_library(
    name = "ompl_planner",
    srcs = ["ompl_planner.cc"],
    hdrs = ["ompl_planner.h"],
    deps = [
        ":global_planner_config_cc_proto",
        ":global_planner_interface",
        ":grid_reachability",
        "//third_party:absl",
        "//third_party:ompl",
    ],
)

cc_library(
    name = "global_planner",
    srcs = ["global_planner_factory.cc"],
    deps = [
        ":global_planner_interface",
        ":grid_search_planner",
        ":ompl_planner",
        "//third_party:absl",
    ],
)

cc_library(
    name = "subgoal_sampler",
    srcs = ["subgoal_sampler.cc"],
    hdrs = ["subgoal_sampler.h"],
    deps = [
        ":global_planner_config_cc_proto",
        "//core:geometry",
        "//third_party:absl",
    ],
)

cc_library(
    name = "global_plan_scheduler",
    srcs = ["global_plan_scheduler.cc"],
    hdrs = ["global_plan_scheduler.h"],
    deps = [
        ":global_planner",
        ":subgoal_sampler",
        "//core:status_macros",
        "//perception:costmap",
        "//third_party:absl",
    ],
)

cc_library(
    name = "test_maps",
    testonly = True,
    hdrs = ["test/test_maps.h"],
    deps = [
        "//perception:costmap",
    ],
)

cc_test(
    name = "grid_search_planner_test",
    srcs = ["test/grid_search_planner_test.cc"],
    deps = [
        ":global_planner",
        ":grid_search_planner",
        ":test_maps",
        "//third_party:gtest_main",
    ],
)

cc_test(
    name = "ompl_planner_test",
    srcs = ["test/ompl_planner_test.cc"],
    deps = [
        ":global_planner",
        ":test_maps",
        "//third_party:gtest_main",
    ],
)

cc_test(
    name = "subgoal_sampler_test",
    srcs = ["test/subgoal_sampler_test.cc"],
    deps = [
        ":subgoal_sampler",
        "//third_party:gtest_main",
    ],
)

cc_test(
    name = "global_plan_scheduler_test",
    srcs = ["test/global_plan_scheduler_test.cc"],
    deps = [
        ":global_plan_scheduler",
        ":test_maps",
        "//third_party:gtest_main",
    ],
)
