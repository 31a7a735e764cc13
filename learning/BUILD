# learning/: PPO on libtorch, training environments, the trainer binary and
# the learned planners. Torch is confined to learning/ppo/{policy_network,
# ppo_agent}.cc (each torch TU costs ~28 s and ~1.2 GB to compile).
package(default_visibility = ["//visibility:public"])

proto_library(
    name = "train_spec_proto",
    srcs = ["train_spec.proto"],
    deps = [
        "//learning/planners/rlca:rlca_config_proto",
        "//planning/switch:planner_switch_config_proto",
        "//proto:experiment_spec_proto",
    ],
)

cc_proto_library(
    name = "train_spec_cc_proto",
    deps = [":train_spec_proto"],
)

# Every local planner and planner switch a spec can name (each registers
# itself): what the runner, the trainer and the evaluator link.
cc_library(
    name = "planners",
    deps = [
        "//episode:oracle_switch",
        "//learning/planners/cadrl:cadrl_planner",
        "//learning/planners/drl:drl_planner",
        "//learning/planners/rlca:rlca_planner",
        "//learning/switch:learned_switch",
        "//planning/local/dwa:dwa_planner",
        "//planning/local/lattice:lattice_planner",
        "//planning/local/mpc:mpc_planner",
        "//planning/local/straight_line:straight_line_planner",
        "//planning/local/teb:teb_planner",
        "//planning/switch",
    ],
)

cc_library(
    name = "trainer",
    srcs = ["trainer.cc"],
    hdrs = ["trainer.h"],
    deps = [
        ":train_spec_cc_proto",
        "//core:file_io",
        "//core:progress_line",
        "//core:status_macros",
        "//learning/env:curriculum",
        "//learning/env:vec_env",
        "//learning/ppo:policy_model",
        "//learning/ppo:ppo_agent",
        "//proto:experiment_spec_validation",
        "//proto:planner_references",
        "//proto:text_spec",
        "//third_party:absl",
    ],
)

# bazel run //learning:train -- --spec=FILE --out=DIR [--resume]
cc_binary(
    name = "train",
    srcs = ["train_main.cc"],
    data = ["//data:arena_eval"],
    deps = [
        ":train_spec_cc_proto",
        ":trainer",
        "//core:file_io",
        "//core:process_setup",
        "//proto:text_spec",
        "//third_party:absl_flags",
        # Candidates a DISCRETE_PLANNER (switch) spec may select.
        ":planners",
    ],
)

# bazel run //learning:ppo_benchmark: env steps/s of the whole PPO loop and
# policy inference time per call.
cc_binary(
    name = "ppo_benchmark",
    srcs = ["ppo_benchmark.cc"],
    data = ["//data:arena_eval"],
    deps = [
        ":train_spec_cc_proto",
        ":trainer",
        "//core:file_io",
        "//learning/env:vec_env",
        "//learning/ppo:policy_model",
        "//learning/ppo:ppo_agent",
        "//core:process_setup",
        "//proto:text_spec",
        "//third_party:absl_flags",
        ":planners",
    ],
)

cc_test(
    name = "trainer_test",
    srcs = ["test/trainer_test.cc"],
    deps = [
        ":trainer",
        "//core:file_io",
        "//learning/ppo:policy_model",
        "//learning/ppo:ppo_agent",
        "//proto:text_spec",
        "//third_party:absl",
        "//third_party:gtest_main",
    ],
)

cc_test(
    name = "train_spec_base_test",
    srcs = ["test/train_spec_base_test.cc"],
    deps = [
        ":train_spec_cc_proto",
        "//core:file_io",
        "//proto:text_spec",
        "//third_party:gtest_main",
    ],
)

# bazel run //learning:evaluate_planner -- --spec=FILE: local planners on the
# worlds of a spec through the LocalPlanner interface (torch-free).
cc_binary(
    name = "evaluate_planner",
    srcs = ["evaluate_main.cc"],
    data = [
        "//data:arena_eval",
        "//learning/models/drl:drl_policy",
        "//learning/models/drl:arena_eval.textproto",
    ],
    deps = [
        "//core:process_setup",
        ":train_spec_cc_proto",
        "//core:file_io",
        "//learning/env:vec_env",
        "//learning/planners/drl:drl_planner",
        "//planning/local:local_planner_registry",
        "//planning/local/straight_line:straight_line_planner",
        "//proto:planner_references",
        "//proto:text_spec",
        "//third_party:absl_flags",
    ],
)
