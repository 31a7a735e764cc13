package(default_visibility = ["//visibility:public"])

proto_library(
    name = "straight_line_config_proto",
    srcs = ["straight_line_config.proto"],
)

cc_proto_library(
    name = "straight_line_config_cc_proto",
    deps = [":straight_line_config_proto"],
)

cc_library(
    name = "straight_line_planner",
    srcs = ["straight_line_planner.cc"],
    hdrs = ["straight_line_planner.h"],
    alwayslink = True,
    deps = [
        "//planning/local:local_planner",
        "//planning/local:local_planner_registry",
        "//proto:local_planner_config_cc_proto",
        "//third_party:absl",
    ],
)
