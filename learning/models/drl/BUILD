# The shipped DRL planner model (an ExportedPolicy, learning/ppo/ppo_state.proto)
# and the exact spec that trained it (see README.md).
package(default_visibility = ["//visibility:public"])

filegroup(
    name = "drl_policy",
    srcs = ["drl_policy.pb"],
)

# The fine-tune in the arena cells' crowds (experiments/specs/train_drl_crowd.textproto).
filegroup(
    name = "drl_crowd_policy",
    srcs = ["drl_crowd_policy.pb"],
)

exports_files([
    "arena_eval.textproto",
    "train_spec.textproto",
    "train_spec_finetune.textproto",
])
