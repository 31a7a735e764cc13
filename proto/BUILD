# proto/: messages shared across components (the experiment spec, the local
# planner selector) and the one loader that reads them from text files.
package(default_visibility = ["//visibility:public"])

proto_library(
    name = "local_planner_config_proto",
    srcs = ["local_planner_config.proto"],
    deps = [
        "//learning/planners/cadrl:cadrl_config_proto",
        "//learning/planners/drl:drl_config_proto",
        "//learning/planners/rlca:rlca_config_proto",
        "//planning/local/dwa:dwa_config_proto",
        "//planning/local/lattice:lattice_config_proto",
        "//planning/local/mpc:mpc_config_proto",
        "//planning/local/safety:safety_filter_config_proto",
        "//planning/local/straight_line:straight_line_config_proto",
        "//planning/local/teb:teb_config_proto",
        "//planning/switch:planner_switch_config_proto",
    ],
)

cc_proto_library(
    name = "local_planner_config_cc_proto",
    deps = [":local_planner_config_proto"],
)

proto_library(
    name = "experiment_spec_proto",
    srcs = ["experiment_spec.proto"],
    deps = [
        ":local_planner_config_proto",
        "//perception:perception_config_proto",
        "//planning/global:global_planner_config_proto",
    ],
)

cc_proto_library(
    name = "experiment_spec_cc_proto",
    deps = [":experiment_spec_proto"],
)

cc_library(
    name = "text_spec",
    srcs = ["text_spec.cc"],
    hdrs = ["text_spec.h"],
    deps = [
        "//core:file_io",
        "//core:status_macros",
        "//third_party:absl",
        "@com_google_protobuf//:protobuf",
    ],
)

cc_library(
    name = "experiment_spec_validation",
    srcs = ["experiment_spec_validation.cc"],
    hdrs = ["experiment_spec_validation.h"],
    deps = [
        ":experiment_spec_cc_proto",
        "//third_party:absl",
    ],
)

cc_library(
    name = "planner_references",
    srcs = ["planner_references.cc"],
    hdrs = ["planner_references.h"],
    deps = [
        ":experiment_spec_cc_proto",
        "//third_party:absl",
    ],
)

cc_test(
    name = "planner_references_test",
    srcs = ["test/planner_references_test.cc"],
    deps = [
        ":experiment_spec_cc_proto",
        ":planner_references",
        ":text_spec",
        "//third_party:gtest_main",
    ],
)

cc_test(
    name = "text_spec_test",
    srcs = ["test/text_spec_test.cc"],
    deps = [
        ":experiment_spec_cc_proto",
        ":experiment_spec_validation",
        ":text_spec",
        "//third_party:gtest_main",
    ],
)

cc_library(
    name = "spec_conversions",
    hdrs = ["spec_conversions.h"],
    deps = [
        ":experiment_spec_cc_proto",
        "//core:robot_model",
    ],
)

cc_library(
    name = "field_path",
    srcs = ["field_path.cc"],
    hdrs = ["field_path.h"],
    deps = [
        "//third_party:absl",
        "@com_google_protobuf//:protobuf",
    ],
)

cc_test(
    name = "field_path_test",
    srcs = ["test/field_path_test.cc"],
    deps = [
        ":experiment_spec_cc_proto",
        ":field_path",
        ":text_spec",
        "//third_party:gtest_main",
    ],
)
