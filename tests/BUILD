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
