package(default_visibility = ["//visibility:public"])

proto_library(
    name = "teb_config_proto",
    srcs = ["teb_config.proto"],
)

cc_proto_library(
    name = "teb_config_cc_proto",
    deps = [":teb_config_proto"],
)
