# PPO: pure-C++ math (GAE, normalizer, torch-free policy inference) and the
# libtorch agent (network, losses, Adam updates, checkpoints).
package(default_visibility = ["//visibility:public"])

proto_library(
    name = "ppo_state_proto",
    srcs = ["ppo_state.proto"],
    deps = ["//learning:train_spec_proto"],
)

cc_proto_library(
    name = "ppo_state_cc_proto",
    deps = [":ppo_state_proto"],
)

cc_library(
    name = "gae",
    srcs = ["gae.cc"],
    hdrs = ["gae.h"],
)

cc_library(
    name = "running_normalizer",
    srcs = ["running_normalizer.cc"],
    hdrs = ["running_normalizer.h"],
    deps = [
        ":ppo_state_cc_proto",
        "//third_party:absl",
    ],
)

cc_library(
    name = "policy_network",
    srcs = ["policy_network.cc"],
    hdrs = ["policy_network.h"],
    deps = [
        ":ppo_state_cc_proto",
        "//learning:train_spec_cc_proto",
        "//third_party:absl",
        "//third_party:torch",
    ],
)

cc_library(
    name = "ppo_agent",
    srcs = ["ppo_agent.cc"],
    hdrs = ["ppo_agent.h"],
    deps = [
        ":gae",
        ":policy_network",
        ":ppo_state_cc_proto",
        ":running_normalizer",
        "//core:file_io",
        "//core:status_macros",
        "//learning:train_spec_cc_proto",
        "//third_party:absl",
        "//third_party:torch",
        "@com_google_protobuf//:protobuf",
    ],
)

cc_library(
    name = "policy_model",
    srcs = ["policy_model.cc"],
    hdrs = ["policy_model.h"],
    # -O3: lets GCC vectorize the runtime-dispatched MatVec kernel.
    copts = ["-O3"],
    deps = [
        ":ppo_state_cc_proto",
        ":running_normalizer",
        "//core:file_io",
        "//core:status_macros",
        "//third_party:absl",
    ],
)

cc_test(
    name = "gae_test",
    srcs = ["test/gae_test.cc"],
    deps = [
        ":gae",
        "//third_party:gtest_main",
    ],
)

cc_test(
    name = "running_normalizer_test",
    srcs = ["test/running_normalizer_test.cc"],
    deps = [
        ":running_normalizer",
        "//third_party:gtest_main",
    ],
)

cc_test(
    name = "ppo_math_test",
    srcs = ["test/ppo_math_test.cc"],
    deps = [
        ":policy_network",
        "//third_party:gtest_main",
        "//third_party:torch",
    ],
)

cc_test(
    name = "ppo_agent_test",
    srcs = ["test/ppo_agent_test.cc"],
    deps = [
        ":policy_model",
        ":ppo_agent",
        "//core:file_io",
        "//third_party:gtest_main",
    ],
)

