# tests/fuzz/: a fuzz target per parser a user feeds files to (spec text,
# ROS maps, arena scenarios, exported policies, checkpoints, the episodes
# CSV that --resume reads), each linked to the seeded mutation harness
# (fuzz_driver.cc).   bazel run //tests/fuzz:spec_text_fuzz -- --seconds=600 experiments/specs
package(default_visibility = ["//visibility:private"])

# bazel build --config=fuzz: clang's libFuzzer brings main (fuzz_driver.cc
# is left out) and links with -fsanitize=fuzzer.
config_setting(
    name = "libfuzzer",
    define_values = {"fuzzing_engine": "libfuzzer"},
)

cc_library(
    name = "fuzz_driver",
    testonly = True,
    srcs = select({
        ":libfuzzer": ["fuzz_scratch.cc"],
        "//conditions:default": [
            "fuzz_driver.cc",
            "fuzz_scratch.cc",
        ],
    }),
    hdrs = ["fuzz_driver.h"],
    linkopts = select({
        ":libfuzzer": ["-fsanitize=fuzzer"],
        "//conditions:default": [],
    }),
)

cc_binary(
    name = "spec_text_fuzz",
    testonly = True,
    srcs = ["spec_text_fuzz.cc"],
    deps = [
        ":fuzz_driver",
        "//experiments:sweep_spec_cc_proto",
        "//learning:train_spec_cc_proto",
        "//learning:trainer",
        "//proto:experiment_spec_cc_proto",
        "//proto:experiment_spec_validation",
        "//proto:field_path",
        "//proto:text_spec",
    ],
)

cc_binary(
    name = "ros_map_fuzz",
    testonly = True,
    srcs = ["ros_map_fuzz.cc"],
    deps = [
        ":fuzz_driver",
        "//formats:ros_map",
    ],
)

cc_binary(
    name = "arena_scenario_fuzz",
    testonly = True,
    srcs = ["arena_scenario_fuzz.cc"],
    deps = [
        ":fuzz_driver",
        "//formats:arena_scenario",
    ],
)

cc_binary(
    name = "policy_fuzz",
    testonly = True,
    srcs = ["policy_fuzz.cc"],
    deps = [
        ":fuzz_driver",
        "//learning/ppo:policy_model",
    ],
)

cc_binary(
    name = "checkpoint_fuzz",
    testonly = True,
    srcs = ["checkpoint_fuzz.cc"],
    deps = [
        ":fuzz_driver",
        "//learning/ppo:ppo_agent",
    ],
)

cc_binary(
    name = "episodes_csv_fuzz",
    testonly = True,
    srcs = ["episodes_csv_fuzz.cc"],
    deps = [
        ":fuzz_driver",
        "//experiments:results_table",
    ],
)

# Every target for a few seconds (FUZZ_SECONDS), as CI runs them.
sh_test(
    name = "fuzz_test",
    size = "medium",
    srcs = ["fuzz_test.sh"],
    data = [
        ":arena_scenario_fuzz",
        ":checkpoint_fuzz",
        ":episodes_csv_fuzz",
        ":policy_fuzz",
        ":ros_map_fuzz",
        ":spec_text_fuzz",
        "testdata/tiny_train.textproto",
        "//data:arena_eval",
        "//experiments:run",
        "//experiments:specs",
        "//experiments:sweeps",
        "//learning:train",
        "//learning/models/aio:teb_drl",
        "//learning/models/cadrl:cadrl_policy",
        "//learning/models/drl:drl_policy",
        "//learning/models/rlca:rlca_policy",
        "//tests:testdata/kill_resume.textproto",
    ],
)
