package(default_visibility = ["//visibility:public"])

proto_library(
    name = "dwa_config_proto",
    srcs = ["dwa_config.proto"],
)

cc_proto_library(
    name = "dwa_config_cc_proto",
    deps = [":dwa_config_proto"],
)
