package(default_visibility = ["//visibility:public"])

proto_library(
    name = "lattice_config_proto",
    srcs = ["lattice_config.proto"],
    deps = ["//planning/local/common:social_prediction_proto"],
)

cc_proto_library(
    name = "lattice_config_cc_proto",
    deps = [":lattice_config_proto"],
)

cc_library(
    name = "lattice_planner",
    srcs = ["lattice_planner.cc"],
    hdrs = ["lattice_planner.h"],
    alwayslink = True,
    deps = [
        ":lattice_config_cc_proto",
        "//planning/local:config_check",
        "//planning/local:local_planner",
        "//planning/local:local_planner_registry",
        "//planning/local/common:path_window",
        "//planning/local/common:people_prediction",
        "//planning/local/common:social_rollout",
        "//planning/local/common:traffic_map",
        "//planning/switch:world_lookahead",
        "//proto:local_planner_config_cc_proto",
        "//third_party:absl",
    ],
)

cc_test(
    name = "lattice_planner_test",
    srcs = ["test/lattice_planner_test.cc"],
    deps = [
        ":lattice_planner",
        "//planning/local/straight_line:straight_line_planner",
        "//planning/local/test_support:planner_scene",
        "//planning/switch:world_lookahead",
        "//third_party:gtest_main",
    ],
)
