# experiments/: runs specs end to end and writes results. Nothing includes it.
package(default_visibility = ["//visibility:private"])

# Every local planner that experiments can name in a spec.
PLANNERS = ["//learning:planners"]

cc_library(
    name = "results_table",
    visibility = ["//tests:__subpackages__"],
    srcs = ["results_table.cc"],
    hdrs = ["results_table.h"],
    deps = [
        ":statistics",
        "//core:file_io",
        "//third_party:absl",
    ],
)

cc_test(
    name = "results_table_test",
    srcs = ["test/results_table_test.cc"],
    data = ["//data:arena_eval/reference_results.csv"],
    deps = [
        ":results_table",
        "//core:file_io",
        "//third_party:absl",
        "//third_party:gtest_main",
    ],
)

cc_library(
    name = "statistics",
    srcs = ["statistics.cc"],
    hdrs = ["statistics.h"],
)

cc_test(
    name = "statistics_test",
    srcs = ["test/statistics_test.cc"],
    deps = [
        ":statistics",
        "//third_party:gtest_main",
    ],
)

cc_library(
    name = "episode_runner",
    visibility = ["//tests:__subpackages__"],
    srcs = ["episode_runner.cc"],
    hdrs = ["episode_runner.h"],
    deps = [
        ":results_table",
        "//episode:episode_loop",
        "//perception:costmap",
        "//planning/local:local_planner_registry",
        "//proto:experiment_spec_cc_proto",
        "//proto:spec_conversions",
        "//sim",
        "//third_party:absl",
    ],
)

cc_library(
    name = "experiment_runner",
    visibility = ["//tests:__subpackages__"],
    srcs = ["experiment_runner.cc"],
    hdrs = ["experiment_runner.h"],
    deps = [
        ":episode_runner",
        ":results_table",
        "//core:file_io",
        "//core:progress_line",
        "//core:status_macros",
        "//perception:costmap",
        "//planning/local:local_planner_registry",
        "//proto:experiment_spec_cc_proto",
        "//proto:experiment_spec_validation",
        "//proto:planner_references",
        "//proto:spec_conversions",
        "//proto:text_spec",
        "//sim",
        "//third_party:absl",
        "//third_party:tbb",
    ],
)

proto_library(
    name = "sweep_spec_proto",
    srcs = ["sweep_spec.proto"],
    deps = [
        "//learning:train_spec_proto",
        "//proto:experiment_spec_proto",
    ],
)

cc_proto_library(
    name = "sweep_spec_cc_proto",
    visibility = ["//tests:__subpackages__"],
    deps = [":sweep_spec_proto"],
)

# The revision the binaries are built from (tools/workspace_status.sh).
genrule(
    name = "build_revision",
    outs = ["build_revision.inc"],
    cmd = "awk '/^STABLE_GIT_COMMIT / {c = $$2} /^STABLE_GIT_DIRTY / {d = $$2} " +
          "END {printf \"constexpr char kBuildCommit[] = \\\"%s\\\";\\nconstexpr bool kBuildDirty = %s;\\n\", " +
          "c ? c : \"unknown\", d == 1 ? \"true\" : \"false\"}' bazel-out/stable-status.txt > $@",
    stamp = 1,
)

cc_library(
    name = "git_revision",
    srcs = [
        "git_revision.cc",
        ":build_revision",
    ],
    hdrs = ["git_revision.h"],
)

cc_library(
    name = "sweep_runner",
    visibility = ["//tests:__subpackages__"],
    srcs = ["sweep_runner.cc"],
    hdrs = ["sweep_runner.h"],
    deps = [
        ":experiment_runner",
        ":results_table",
        ":sweep_spec_cc_proto",
        "//core:file_io",
        "//core:status_macros",
        "//learning:train_spec_cc_proto",
        "//learning:trainer",
        "//proto:experiment_spec_cc_proto",
        "//proto:field_path",
        "//proto:text_spec",
        "//third_party:absl",
    ],
)

cc_test(
    name = "sweep_test",
    srcs = ["test/sweep_test.cc"],
    deps = [
        ":sweep_runner",
        "//core:file_io",
        "//proto:planner_references",
        "//proto:text_spec",
        "//third_party:absl",
        "//third_party:gtest_main",
    ] + PLANNERS,
)


# The shipped sweeps, for the test that resolves them.
filegroup(
    name = "sweeps",
    srcs = glob(["sweeps/*.textproto"]),
    visibility = ["//tests:__subpackages__"],
)

# The shipped specs, for tests that check they load.
filegroup(
    name = "specs",
    srcs = glob(["specs/*.textproto"]),
    visibility = [
        "//planning/benchmark:__pkg__",
        "//tests:__subpackages__",
    ],
)

# Sweeps: bazel run //experiments:sweep -- --sweep=FILE --out=DIR
cc_binary(
    name = "sweep",
    visibility = ["//tests:__subpackages__"],
    srcs = ["sweep_main.cc"],
    data = [
        "//data:arena_eval",
    ] + glob(["specs/*.textproto", "sweeps/*.textproto"]),
    deps = [
        ":git_revision",
        ":sweep_runner",
        ":sweep_spec_cc_proto",
        "//core:file_io",
        "//core:process_setup",
        "//proto:text_spec",
        "//third_party:absl",
        "//third_party:absl_flags",
    ] + PLANNERS,
)

cc_binary(
    name = "run",
    visibility = ["//tests:__subpackages__"],
    srcs = ["run_main.cc"],
    data = [
        "//data:arena_eval",
    ] + glob(["specs/*.textproto"]),
    deps = [
        "//core:process_setup",
        ":experiment_runner",
        ":git_revision",
        "//core:file_io",
        "//proto:experiment_spec_cc_proto",
        "//proto:text_spec",
        "//third_party:absl",
        "//third_party:absl_flags",
    ] + PLANNERS,
)

# What the switch costs per decision and per control iteration.
cc_binary(
    name = "switch_benchmark",
    srcs = ["switch_benchmark.cc"],
    data = [
        "//data:arena_eval",
        "//learning/models/aio:teb_drl",
        "//learning/models/drl:drl_policy",
    ],
    deps = [
        ":results_table",
        "//core:process_setup",
        "//episode:episode_loop",
        "//learning/env:agent_io",
        "//learning/ppo:policy_model",
        "//learning/ppo:ppo_agent",
        "//perception:costmap",
        "//planning/local:local_planner_registry",
        "//proto:spec_conversions",
        "//proto:text_spec",
        "//sim:world_map",
        "//third_party:benchmark",
    ] + PLANNERS,
)

# Merges episodes.csv files (shards, partial logs) and prints the summary.
cc_binary(
    name = "summarize",
    srcs = ["summarize_main.cc"],
    data = ["//data:arena_eval"],
    deps = [
        ":results_table",
        "//core:file_io",
        "//third_party:absl",
        "//third_party:absl_flags",
    ],
)

# Plots of a run: bazel run //experiments:plot -- --run=results/aio
sh_binary(
    name = "plot",
    srcs = ["plot.sh"],
    data = ["plot.py"],
)

cc_library(
    name = "paired_comparison",
    srcs = ["paired_comparison.cc"],
    hdrs = ["paired_comparison.h"],
    deps = [
        ":results_table",
        ":statistics",
        "//third_party:absl",
    ],
)

cc_test(
    name = "paired_comparison_test",
    srcs = ["test/paired_comparison_test.cc"],
    deps = [
        ":paired_comparison",
        "//third_party:gtest_main",
    ],
)

# Paired comparison of planners (within a run or across runs).
cc_binary(
    name = "compare",
    srcs = ["compare_main.cc"],
    deps = [
        ":paired_comparison",
        ":results_table",
        "//core:file_io",
        "//third_party:absl",
        "//third_party:absl_flags",
    ],
)

sh_test(
    name = "plot_test",
    srcs = ["test/plot_test.sh"],
    args = [
        "$(location :run)",
        "$(location :plot)",
        "experiments/test/testdata/plot_run.textproto",
        "$(location :sweep)",
        "experiments/test/testdata/slurm_tiny_sweep.textproto",
        "learning/models/aio/teb_drl",
    ],
    data = [
        ":plot",
        ":plot.py",
        ":run",
        ":sweep",
        "test/testdata/plot_run.textproto",
        "test/testdata/slurm_tiny.textproto",
        "test/testdata/slurm_tiny_sweep.textproto",
        "//data:arena_eval",
        "//learning/models/aio:teb_drl/eval.csv",
        "//learning/models/aio:teb_drl/metrics.csv",
    ],
)

# Sends an experiment (sharded) or a sweep to a Slurm cluster:
# bazel run //experiments:slurm -- --sweep=FILE --out=DIR
cc_binary(
    name = "slurm",
    srcs = ["slurm_main.cc"],
    data = [
        ":run",
        ":summarize",
        ":sweep",
    ],
    deps = [
        ":experiment_runner",
        ":git_revision",
        ":sweep_runner",
        ":sweep_spec_cc_proto",
        "//core:file_io",
        "//core:process_setup",
        "//core:status_macros",
        "//proto:experiment_spec_cc_proto",
        "//proto:text_spec",
        "//third_party:absl",
        "//third_party:absl_flags",
    ] + PLANNERS,
)

# A real single-node Slurm cluster (tools/slurm/local_cluster.sh): a 4-shard
# experiment and a sweep through the launcher, merged, equal to the
# single-machine runs. Needs root, slurm-wlm and munge (tools/setup.sh).
sh_test(
    name = "slurm_test",
    srcs = ["test/slurm_test.sh"],
    data = [
        ":run",
        ":slurm",
        ":sweep",
        "test/testdata/slurm_tiny.textproto",
        "test/testdata/slurm_tiny_sweep.textproto",
        "//tools/slurm:local_cluster.sh",
    ],
    tags = ["exclusive"],
)

# How far the people's predicted walks are from where they then walk.
cc_binary(
    name = "prediction_error",
    srcs = ["prediction_error_main.cc"],
    data = ["//data:arena_eval"],
    deps = [
        ":experiment_runner",
        "//core:file_io",
        "//core:process_setup",
        "//core:progress_line",
        "//core:status_macros",
        "//episode:episode_loop",
        "//perception:costmap",
        "//planning/local/common:people_prediction",
        "//planning/local/common:social_rollout",
        "//planning/local/common:social_prediction_cc_proto",
        "//proto:experiment_spec_cc_proto",
        "//proto:spec_conversions",
        "//proto:text_spec",
        "//sim:world_map",
        "//third_party:absl",
        "//third_party:absl_flags",
    ],
)

sh_test(
    name = "prediction_error_test",
    srcs = ["test/prediction_error_test.sh"],
    args = ["$(location :prediction_error)"],
    data = [
        ":prediction_error",
        "specs/arena_eval_aio_fast.textproto",
        "specs/stress.textproto",
        "//data:arena_eval",
        "//data:stress",
    ],
)
