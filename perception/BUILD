package(default_visibility = ["//visibility:public"])

proto_library(
    name = "perception_config_proto",
    srcs = ["perception_config.proto"],
)

cc_proto_library(
    name = "perception_config_cc_proto",
    deps = [":perception_config_proto"],
)

cc_library(
    name = "costmap",
    srcs = ["costmap.cc"],
    hdrs = ["costmap.h"],
    deps = [
        ":perception_config_cc_proto",
        "//core:geometry",
        "//core:occupancy_grid",
        "//third_party:absl",
    ],
)
