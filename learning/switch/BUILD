# The learned All-in-One switch: an exported PPO policy behind
# aio::PlannerSwitch (`planners { aio { switch { learned {} } ... } }`).
# Torch-free at run time (learning/ppo:policy_model).
package(default_visibility = ["//visibility:public"])

proto_library(
    name = "learned_switch_config_proto",
    srcs = ["learned_switch_config.proto"],
)

cc_proto_library(
    name = "learned_switch_config_cc_proto",
    deps = [":learned_switch_config_proto"],
)

cc_library(
    name = "learned_switch",
    srcs = ["learned_switch.cc"],
    hdrs = ["learned_switch.h"],
    # The shipped models, so that `learned {}` works with the default path
    # and the specs that name the other one load it.
    data = [
        "//learning/models/aio:teb_drl",
        "//learning/models/aio:teb_drl_safe",
        "//learning/models/aio:teb_drl_crowd",
        "//learning/models/aio:wide_safe",
        "//learning/models/aio:stress_goal4",
        "//learning/models/aio:stress_social",
    ],
    alwayslink = True,
    deps = [
        "//learning/env:agent_io",
        "//learning/planners/common:learned_model",
        "//learning/ppo:policy_model",
        "//planning/switch:planner_switch",
        "//third_party:absl",
    ],
)

cc_test(
    name = "learned_switch_test",
    size = "medium",
    srcs = ["test/learned_switch_test.cc"],
    data = ["//learning/models/drl:drl_policy"],
    deps = [
        ":learned_switch",
        "//core:file_io",
        "//learning:planners",
        "//learning:trainer",
        "//learning/env:nav_env",
        "//learning/ppo:policy_model",
        "//learning/ppo:ppo_agent",
        "//planning/local:local_planner_registry",
        "//planning/switch:switching_planner",
        "//proto:text_spec",
        "//third_party:gtest_main",
    ],
)
