# The DRL local planner: an exported PPO policy behind aio::LocalPlanner.
# Torch-free at run time (learning/ppo:policy_model).
package(default_visibility = ["//visibility:public"])

proto_library(
    name = "drl_config_proto",
    srcs = ["drl_config.proto"],
)

cc_proto_library(
    name = "drl_config_cc_proto",
    deps = [":drl_config_proto"],
)

cc_library(
    name = "drl_planner",
    srcs = ["drl_planner.cc"],
    hdrs = ["drl_planner.h"],
    # The shipped models: `drl {}` (the default model_path) and the crowd
    # fine-tune that specs name by its path.
    data = [
        "//learning/models/drl:drl_crowd_policy",
        "//learning/models/drl:drl_policy",
    ],
    alwayslink = True,
    deps = [
        ":drl_config_cc_proto",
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
    name = "drl_planner_test",
    srcs = ["test/drl_planner_test.cc"],
    data = [
        "//learning/models/cadrl:cadrl_policy",
        "//learning/models/drl:drl_policy",
    ],
    deps = [
        "//learning/planners/common:test_support",
        ":drl_planner",
        "//core:file_io",
        "//learning/ppo:ppo_state_cc_proto",
        "//planning/local:local_planner_registry",
        "//third_party:gtest_main",
    ],
)
