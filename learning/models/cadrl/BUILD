# The shipped CADRL planner model (an ExportedPolicy, learning/ppo/ppo_state.proto)
# and the exact spec that trained it (see README.md).
package(default_visibility = ["//visibility:public"])

filegroup(
    name = "cadrl_policy",
    srcs = ["cadrl_policy.pb"],
)

exports_files(["train_spec.textproto"])
