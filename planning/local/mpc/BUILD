package(default_visibility = ["//visibility:public"])

proto_library(
    name = "mpc_config_proto",
    srcs = ["mpc_config.proto"],
)

cc_proto_library(
    name = "mpc_config_cc_proto",
    deps = [":mpc_config_proto"],
)
