# planning/: global planners (global/), local planners behind one interface
# (local/), and their benchmark (benchmark/).
package(default_visibility = ["//visibility:public"])

# The name used in the issue: bazel run //planning:planner_benchmark
alias(
    name = "planner_benchmark",
    actual = "//planning/benchmark:planner_benchmark",
    testonly = True,
)
