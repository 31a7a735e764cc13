# tests/conformance/: the suite every local planner must pass. Add a planner
# as described at the top of local_planner_conformance.h.
package(default_visibility = ["//visibility:public"])

cc_library(
    name = "local_planner_conformance",
    testonly = True,
    srcs = [
        "conformance_loop.cc",
        "local_planner_conformance.cc",
    ],
    hdrs = ["local_planner_conformance.h"],
    alwayslink = True,
    deps = [
        "//core:geometry",
        "//core:occupancy_grid",
        "//core:robot_model",
        "//core:status_macros",
        "//perception:costmap",
        "//perception:static_scan_renderer",
        "//planning/global:global_plan_scheduler",
        "//planning/global:global_planner_config_cc_proto",
        "//planning/global:subgoal_sampler",
        "//planning/local:local_planner",
        "//planning/local:local_planner_registry",
        "//proto:local_planner_config_cc_proto",
        "//proto:text_spec",
        "//third_party:absl",
        "//third_party:gtest_main",
    ],
)

cc_test(
    name = "local_planner_conformance_test",
    srcs = ["local_planner_conformance_test.cc"],
    deps = [
        ":local_planner_conformance",
        "//planning/local/dwa:dwa_planner",
        "//planning/local/lattice:lattice_planner",
        "//planning/local/straight_line:straight_line_planner",
        "//third_party:gtest_main",
    ],
)

# DWA with the A* scheduler on the arena evaluation maps (static map only,
# no simulator): start to goal without collision.
cc_test(
    name = "dwa_arena_test",
    srcs = ["dwa_arena_test.cc"],
    data = ["//data:arena_eval"],
    deps = [
        ":local_planner_conformance",
        "//core:file_io",
        "//formats:arena_scenario",
        "//formats:ros_map",
        "//planning/local:local_planner_registry",
        "//planning/local/dwa:dwa_planner",
        "//third_party:gtest_main",
    ],
)

# Perception's static scan against the simulator's lidar on static worlds.
cc_test(
    name = "static_scan_vs_sim_lidar_test",
    srcs = ["static_scan_vs_sim_lidar_test.cc"],
    data = ["//data:arena_eval"],
    deps = [
        "//core:file_io",
        "//perception:static_scan_renderer",
        "//formats:ros_map",
        "//sim:lidar",
        "//sim:wall_boxes",
        "//third_party:gtest_main",
    ],
)

# TEB and MPC (Ceres) through the suite; kept apart from
# :local_planner_conformance_test so that each planner's session can add
# its cases without touching the others'.
cc_test(
    name = "teb_mpc_conformance_test",
    srcs = ["teb_mpc_conformance_test.cc"],
    deps = [
        ":local_planner_conformance",
        "//planning/local:local_planner_registry",
        "//planning/local/mpc:mpc_planner",
        "//planning/local/teb:teb_planner",
        "//planning/local/test_support:planner_scene",
        "//third_party:gtest_main",
    ],
)

cc_test(
    name = "learned_conformance_test",
    srcs = ["learned_conformance_test.cc"],
    deps = [
        ":local_planner_conformance",
        "//learning/planners/cadrl:cadrl_planner",
        "//learning/planners/drl:drl_planner",
        "//learning/planners/rlca:rlca_planner",
        "//third_party:gtest_main",
    ],
)

# The suite every planner switch passes (switch_conformance_test.cc).
cc_test(
    name = "switch_conformance_test",
    srcs = ["switch_conformance_test.cc"],
    data = ["//data:arena_eval"],
    deps = [
        "//episode:episode_loop",
        "//episode:oracle_switch",
        "//perception:costmap",
        "//planning/local:local_planner_registry",
        "//planning/local/dwa:dwa_planner",
        "//planning/local/straight_line:straight_line_planner",
        "//planning/switch",
        "//proto:spec_conversions",
        "//proto:text_spec",
        "//sim:world_map",
        "//third_party:absl",
        "//third_party:gtest_main",
    ],
)

cc_test(
    name = "switching_planner_conformance_test",
    srcs = ["switching_planner_conformance_test.cc"],
    deps = [
        ":local_planner_conformance",
        "//learning/planners/drl:drl_planner",
        "//planning/local/mpc:mpc_planner",
        "//planning/local/teb:teb_planner",
        "//planning/switch",
        "//third_party:gtest_main",
    ],
)
