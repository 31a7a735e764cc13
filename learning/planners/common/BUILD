# What the learned local planners (drl, rlca, cadrl) share: model loading
# and checks (also the learned switch's), and the observation input of a
# planning call.
package(default_visibility = ["//learning/planners:__subpackages__"])

cc_library(
    name = "learned_model",
    srcs = ["learned_model.cc"],
    hdrs = ["learned_model.h"],
    visibility = [
        "//learning/planners:__subpackages__",
        "//learning/switch:__pkg__",
    ],
    deps = [
        "//core:file_io",
        "//learning/env:agent_io",
        "//learning/ppo:policy_model",
        "//planning/local:local_planner",
        "//third_party:absl",
    ],
)

cc_library(
    name = "test_support",
    testonly = True,
    srcs = ["test_support.cc"],
    hdrs = ["test_support.h"],
    deps = [
        "//core:file_io",
        "//core:geometry",
        "//core:scan",
        "//learning/ppo:ppo_state_cc_proto",
        "//perception:costmap",
        "//perception:perception_config_cc_proto",
        "//planning/local:local_planner",
        "//third_party:gtest_main",
    ],
)
