# episode/: the one episode loop (world + navigation stack + the driving
# planner or switch + outcome) that the evaluation runner and the training
# environments both step, and the oracle switch, which needs the world.
# May use core, proto, sim, perception and planning; learning and
# experiments use it.
package(default_visibility = ["//visibility:public"])

cc_library(
    name = "episode_loop",
    srcs = ["episode_loop.cc"],
    hdrs = ["episode_loop.h"],
    deps = [
        ":episode_metrics",
        "//core:status_macros",
        "//perception:costmap",
        "//perception:static_scan_renderer",
        "//planning/global:global_planner",
        "//planning/local:local_planner",
        "//planning/navigation:navigation_stack",
        "//planning/switch:world_lookahead",
        "//proto:experiment_spec_cc_proto",
        "//sim",
        "//third_party:absl",
    ],
)

cc_library(
    name = "oracle_switch",
    srcs = ["oracle_switch.cc"],
    hdrs = ["oracle_switch.h"],
    alwayslink = True,
    deps = [
        "//planning/local:local_planner",
        "//planning/switch:planner_switch",
        "//planning/switch:world_lookahead",
        "//third_party:absl",
    ],
)

cc_test(
    name = "oracle_switch_test",
    srcs = ["test/oracle_switch_test.cc"],
    deps = [
        ":episode_loop",
        ":oracle_switch",
        "//perception:costmap",
        "//planning/local/test_support:planner_scene",
        "//planning/local:local_planner_registry",
        "//planning/local/dwa:dwa_planner",
        "//planning/local/straight_line:straight_line_planner",
        "//planning/switch",
        "//proto:spec_conversions",
        "//proto:text_spec",
        "//third_party:gtest_main",
    ],
)

cc_library(
    name = "episode_metrics",
    srcs = ["episode_metrics.cc"],
    hdrs = ["episode_metrics.h"],
    deps = ["//core:geometry"],
)

cc_test(
    name = "episode_metrics_test",
    srcs = ["test/episode_metrics_test.cc"],
    deps = [
        ":episode_metrics",
        "//third_party:gtest_main",
    ],
)

cc_test(
    name = "episode_loop_test",
    srcs = ["test/episode_loop_test.cc"],
    deps = [
        ":episode_loop",
        "//perception:costmap",
        "//planning/local/test_support:planner_scene",
        "//planning/switch:world_lookahead",
        "//proto:spec_conversions",
        "//proto:text_spec",
        "//third_party:gtest_main",
    ],
)
