# tests/: cross-package checks only (conformance suites, end-to-end runs).
cc_test(
    name = "experiment_end_to_end_test",
    srcs = ["experiment_end_to_end_test.cc"],
    data = ["//data:arena_eval"],
    deps = [
        "//core:file_io",
        "//experiments:episode_runner",
        "//experiments:experiment_runner",
        "//experiments:results_table",
        "//planning/local/straight_line:straight_line_planner",
        "//proto:experiment_spec_cc_proto",
        "//proto:text_spec",
        "//third_party:absl",
        "//third_party:gtest_main",
    ],
)

cc_test(
    name = "shipped_specs_test",
    srcs = ["shipped_specs_test.cc"],
    data = [
        "//data:arena_eval",
        "//data:stress",
        "//experiments:specs",
        "//experiments:sweeps",
    ],
    deps = [
        "//experiments:sweep_runner",
        "//experiments:sweep_spec_cc_proto",
        "//learning:planners",
        "//learning:trainer",
        "//learning/env:nav_env",
        "//proto:experiment_spec_cc_proto",
        "//proto:experiment_spec_validation",
        "//proto:planner_references",
        "//proto:spec_conversions",
        "//proto:text_spec",
        "//sim:episode_layout",
        "//sim:world_map",
        "//third_party:absl",
        "//third_party:gtest_main",
        "@com_google_protobuf//:protobuf",
    ],
)

# The training environment and the runner drive the identical episode.
cc_test(
    name = "training_matches_evaluation_test",
    srcs = ["training_matches_evaluation_test.cc"],
    data = [
        "//data:arena_eval",
        "//learning/models/aio:teb_drl",
        "//learning/models/aio:teb_drl_safe",
        "//learning/models/aio:teb_drl_crowd",
        "//learning/models/aio:wide_safe",
        "//learning/models/aio:stress_goal4",
        "//learning/models/aio:stress_social",
        "//learning/models/drl:drl_policy",
        "//learning/models/rlca:rlca_policy",
    ],
    deps = [
        "//core:file_io",
        "//experiments:episode_runner",
        "//learning:planners",
        "//learning/env:nav_env",
        "//learning/ppo:policy_model",
        "//perception:costmap",
        "//proto:text_spec",
        "//third_party:absl",
        "//third_party:gtest_main",
    ],
)

# An evaluation and a sweep SIGKILLed at random points (and once mid-row)
# and resumed give the identical results as an uninterrupted run.
sh_test(
    name = "kill_and_resume_test",
    size = "medium",
    srcs = ["kill_and_resume_test.sh"],
    args = [
        "$(location //experiments:run)",
        "$(location //experiments:sweep)",
        "tests/testdata/kill_resume.textproto",
        "tests/testdata/kill_resume_sweep.textproto",
        "$(location //learning:train)",
        "tests/testdata/kill_resume_train.textproto",
    ],
    data = [
        "testdata/kill_resume.textproto",
        "testdata/kill_resume_sweep.textproto",
        "testdata/kill_resume_train.textproto",
        "//experiments:run",
        "//experiments:sweep",
        "//learning:train",
    ],
    tags = ["exclusive"],
)

exports_files(["testdata/kill_resume.textproto"])

cc_test(
    name = "stress_scenes_test",
    srcs = ["stress_scenes_test.cc"],
    data = [
        "//data:stress",
        "//experiments:specs",
    ],
    deps = [
        "//perception:costmap",
        "//planning/global:global_planner",
        "//proto:experiment_spec_cc_proto",
        "//proto:spec_conversions",
        "//proto:text_spec",
        "//sim:episode_layout",
        "//sim:world_map",
        "//third_party:gtest_main",
    ],
)

cc_test(
    name = "stress_behaviour_test",
    size = "medium",
    srcs = ["stress_behaviour_test.cc"],
    data = [
        "//data:stress",
        "//experiments:specs",
    ],
    deps = [
        "//core:file_io",
        "//third_party:absl",
        "//experiments:experiment_runner",
        "//experiments:results_table",
        "//planning/local/lattice:lattice_planner",
        "//planning/local/teb:teb_planner",
        "//proto:experiment_spec_cc_proto",
        "//proto:text_spec",
        "//third_party:gtest_main",
    ],
)
