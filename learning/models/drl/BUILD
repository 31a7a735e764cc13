# The shipped DRL planner model (an ExportedPolicy, learning/ppo/ppo_state.proto)
# and the exact spec that trained it (see README.md).
package(default_visibility = ["//visibility:public"])

filegroup(
    name = "drl_policy",
    srcs = ["drl_policy.pb"],
)

exports_files([
    "arena_eval.textproto",
    "train_spec.textproto",
    "train_spec_finetune.textproto",
])
