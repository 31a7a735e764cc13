# The CADRL-style local planner (Everett et al. 2018): an exported PPO
# policy (MLP) over the robot state and the N nearest known agents behind
# aio::LocalPlanner. Torch-free at run time.
package(default_visibility = ["//visibility:public"])

proto_library(
    name = "cadrl_config_proto",
    srcs = ["cadrl_config.proto"],
)

cc_proto_library(
    name = "cadrl_config_cc_proto",
    deps = [":cadrl_config_proto"],
)

cc_library(
    name = "cadrl_planner",
    srcs = ["cadrl_planner.cc"],
    hdrs = ["cadrl_planner.h"],
    # The shipped model, so that `cadrl {}` works with the default model_path.
    data = ["//learning/models/cadrl:cadrl_policy"],
    alwayslink = True,
    deps = [
        ":cadrl_config_cc_proto",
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
    name = "cadrl_planner_test",
    srcs = ["test/cadrl_planner_test.cc"],
    deps = [
        "//learning/planners/common:test_support",
        ":cadrl_planner",
        "//core:file_io",
        "//learning/ppo:ppo_state_cc_proto",
        "//planning/local:local_planner_registry",
        "//third_party:gtest_main",
    ],
)
