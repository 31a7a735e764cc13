# What the learned local planners (drl, rlca, cadrl) share: model loading
# and checks, and the observation input of a planning call.
package(default_visibility = ["//learning/planners:__subpackages__"])

cc_library(
    name = "learned_model",
    srcs = ["learned_model.cc"],
    hdrs = ["learned_model.h"],
    deps = [
        "//core:file_io",
        "//learning/env:agent_io",
        "//learning/ppo:policy_model",
        "//planning/local:local_planner",
        "//third_party:absl",
    ],
)
