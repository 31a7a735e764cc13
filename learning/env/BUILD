# Training environments over the world and navigation stack, the vectorized
# runner and the curriculum. Torch-free.
package(default_visibility = ["//visibility:public"])

cc_library(
    name = "curriculum",
    srcs = ["curriculum.cc"],
    hdrs = ["curriculum.h"],
    deps = [
        "//learning:train_spec_cc_proto",
        "//proto:experiment_spec_cc_proto",
        "//third_party:absl",
    ],
)

cc_test(
    name = "curriculum_test",
    srcs = ["test/curriculum_test.cc"],
    deps = [
        ":curriculum",
        "//third_party:gtest_main",
    ],
)

cc_library(
    name = "agent_io",
    srcs = ["agent_io.cc"],
    hdrs = ["agent_io.h"],
    deps = [
        "//core:geometry",
        "//core:robot_model",
        "//core:scan",
        "//learning:train_spec_cc_proto",
        "//learning/ppo:ppo_state_cc_proto",
        "//planning/switch:switch_observation",
        "//third_party:absl",
    ],
)

cc_library(
    name = "nav_env",
    srcs = ["nav_env.cc"],
    hdrs = ["nav_env.h"],
    deps = [
        ":agent_io",
        ":curriculum",
        "//core:robot_model",
        "//core:status_macros",
        "//episode:episode_loop",
        "//learning/planners/rlca:safety_policy",
        "//proto:planner_references",
        "//proto:spec_conversions",
        "//learning:train_spec_cc_proto",
        "//learning/ppo:ppo_state_cc_proto",
        "//perception:costmap",
        "//planning/global:global_plan_scheduler",
        "//planning/local:local_planner",
        "//planning/local:local_planner_registry",
        "//planning/switch:commanded_switch",
        "//planning/switch:switch_observation",
        "//planning/local/safety:safety_filter",
        "//planning/switch:switching_planner",
        "//sim:episode",
        "//sim:episode_layout",
        "//sim:world",
        "//sim:world_map",
        "//third_party:absl",
    ],
)

cc_library(
    name = "vec_env",
    srcs = ["vec_env.cc"],
    hdrs = ["vec_env.h"],
    deps = [
        ":nav_env",
        "//core:status_macros",
        "//third_party:absl",
        "//third_party:tbb",
    ],
)

cc_test(
    name = "agent_io_test",
    srcs = ["test/agent_io_test.cc"],
    deps = [
        ":agent_io",
        "//third_party:gtest_main",
    ],
)

cc_test(
    name = "vec_env_test",
    srcs = ["test/vec_env_test.cc"],
    deps = [
        ":vec_env",
        "//proto:text_spec",
        "//third_party:gtest_main",
    ],
)

cc_test(
    name = "drl_model_compat_test",
    srcs = ["test/drl_model_compat_test.cc"],
    data = [
        "//learning/models/drl:drl_crowd_policy",
        "//learning/models/drl:drl_policy",
    ],
    deps = [
        ":agent_io",
        "//learning/ppo:policy_model",
        "//third_party:gtest_main",
    ],
)
