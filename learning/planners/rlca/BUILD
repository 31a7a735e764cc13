# The RLCA-style local planner (Long et al. 2018): an exported PPO policy
# over stacked scans behind aio::LocalPlanner, plus its hand-coded safety
# policy (also used in training, learning/env). Torch-free at run time.
package(default_visibility = ["//visibility:public"])

proto_library(
    name = "rlca_config_proto",
    srcs = ["rlca_config.proto"],
)

cc_proto_library(
    name = "rlca_config_cc_proto",
    deps = [":rlca_config_proto"],
)

cc_library(
    name = "safety_policy",
    srcs = ["safety_policy.cc"],
    hdrs = ["safety_policy.h"],
    deps = [
        ":rlca_config_cc_proto",
        "//core:geometry",
        "//core:robot_model",
        "//core:scan",
        "//third_party:absl",
    ],
)

cc_library(
    name = "rlca_planner",
    srcs = ["rlca_planner.cc"],
    hdrs = ["rlca_planner.h"],
    # The shipped models: `rlca {}` (the default model_path) and the crowd
    # fine-tune that specs name by its path.
    data = [
        "//learning/models/rlca:rlca_crowd_policy",
        "//learning/models/rlca:rlca_policy",
    ],
    alwayslink = True,
    deps = [
        ":rlca_config_cc_proto",
        ":safety_policy",
        "//core:status_macros",
        "//learning/env:agent_io",
        "//learning/planners/common:learned_model",
        "//learning/ppo:policy_model",
        "//planning/local:local_planner",
        "//planning/local:local_planner_registry",
        "//proto:local_planner_config_cc_proto",
        "//third_party:absl",
    ],
)

cc_test(
    name = "safety_policy_test",
    srcs = ["test/safety_policy_test.cc"],
    deps = [
        ":safety_policy",
        "//third_party:gtest_main",
    ],
)

cc_test(
    name = "rlca_planner_test",
    srcs = ["test/rlca_planner_test.cc"],
    deps = [
        "//learning/planners/common:test_support",
        ":rlca_planner",
        "//core:file_io",
        "//learning/ppo:ppo_state_cc_proto",
        "//planning/local:local_planner_registry",
        "//third_party:gtest_main",
    ],
)
