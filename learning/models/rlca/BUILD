# The shipped RLCA planner model (an ExportedPolicy, learning/ppo/ppo_state.proto)
# and the exact spec that trained it (see README.md).
package(default_visibility = ["//visibility:public"])

filegroup(
    name = "rlca_policy",
    srcs = ["rlca_policy.pb"],
)

exports_files(["train_spec.textproto"])
