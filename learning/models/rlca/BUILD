# The shipped RLCA planner model (an ExportedPolicy, learning/ppo/ppo_state.proto)
# and the exact spec that trained it (see README.md).
package(default_visibility = ["//visibility:public"])

filegroup(
    name = "rlca_policy",
    srcs = ["rlca_policy.pb"],
)

# The fine-tune in the arena cells' crowds (experiments/specs/train_rlca_crowd.textproto).
filegroup(
    name = "rlca_crowd_policy",
    srcs = ["rlca_crowd_policy.pb"],
)

exports_files(["train_spec.textproto"])
