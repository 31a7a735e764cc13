package(default_visibility = ["//visibility:public"])

cc_library(
    name = "local_planner",
    srcs = ["local_planner.cc"],
    hdrs = ["local_planner.h"],
    deps = [
        "//core:geometry",
        "//core:robot_model",
        "//core:scan",
        "//perception:costmap",
        "//third_party:absl",
    ],
)

cc_library(
    name = "local_planner_registry",
    srcs = ["local_planner_registry.cc"],
    hdrs = ["local_planner_registry.h"],
    deps = [
        ":local_planner",
        "//core:robot_model",
        "//proto:local_planner_config_cc_proto",
        "//core:kind_registry",
        "//planning/local/safety:safety_filter",
        "//third_party:absl",
    ],
)

cc_library(
    name = "config_check",
    hdrs = ["config_check.h"],
    deps = ["//third_party:absl"],
)
