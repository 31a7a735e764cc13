package(default_visibility = ["//visibility:public"])

proto_library(
    name = "safety_filter_config_proto",
    srcs = ["safety_filter_config.proto"],
)

cc_proto_library(
    name = "safety_filter_config_cc_proto",
    deps = [":safety_filter_config_proto"],
)

cc_library(
    name = "safety_filter",
    srcs = ["safety_filter.cc"],
    hdrs = ["safety_filter.h"],
    deps = [
        ":safety_filter_config_cc_proto",
        "//core:geometry",
        "//core:robot_model",
        "//core:scan",
        "//planning/local:local_planner",
        "//third_party:absl",
    ],
)

cc_test(
    name = "safety_filter_test",
    srcs = ["test/safety_filter_test.cc"],
    deps = [
        ":safety_filter",
        "//planning/local:local_planner_registry",
        "//planning/local/straight_line:straight_line_planner",
        "//planning/local/test_support:planner_scene",
        "//proto:local_planner_config_cc_proto",
        "//third_party:gtest_main",
    ],
)
