# experiments/: runs specs end to end and writes results. Nothing includes it.
package(default_visibility = ["//visibility:private"])

cc_library(
    name = "results_table",
    srcs = ["results_table.cc"],
    hdrs = ["results_table.h"],
    deps = ["//third_party:absl"],
)

cc_test(
    name = "results_table_test",
    srcs = ["test/results_table_test.cc"],
    deps = [
        ":results_table",
        "//third_party:gtest_main",
    ],
)
