package(default_visibility = ["//visibility:public"])

proto_library(
    name = "global_planner_config_proto",
    srcs = ["global_planner_config.proto"],
)

cc_proto_library(
    name = "global_planner_config_cc_proto",
    deps = [":global_planner_config_proto"],
)
