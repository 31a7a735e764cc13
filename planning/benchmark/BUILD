# planning/benchmark/: per-call timings of the navigation stack on the arena
# eval map.   bazel run //planning:planner_benchmark
package(default_visibility = ["//visibility:public"])

cc_binary(
    name = "planner_benchmark",
    # The TEB/MPC closed-loop driver lives in the testonly test_support.
    testonly = True,
    srcs = ["planner_benchmark.cc"],
    data = [
        "//data:arena_eval",
        "//experiments:specs",
    ],
    deps = [
        "//core:status_macros",
        "//proto:experiment_spec_cc_proto",
        "//proto:text_spec",
        "//third_party:absl",
        "//formats:arena_scenario",
        "//formats:ros_map",
        "//core:file_io",
        "//perception:costmap",
        "//perception:dynamic_scan",
        "//perception:static_scan_renderer",
        "//planning/global:global_planner",
        "//planning/global:grid_search_planner",
        "//planning/global:subgoal_sampler",
        "//planning/local:local_planner_registry",
        "//planning/local/dwa:dwa_planner",
        "//planning/local/lattice:lattice_planner",
        "//planning/local/mpc:mpc_planner",
        "//planning/local/teb:teb_planner",
        "//planning/local/test_support:planner_benchmark_loop",
        "//third_party:benchmark",
    ],
)
