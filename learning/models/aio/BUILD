# The shipped learned switches (ExportedPolicy files with their candidate
# lists) and the specs that trained them; see README.md.
package(default_visibility = ["//visibility:public"])

# TEB + DRL (the paper's pair): `planners { aio { switch { learned {} }
# candidates { teb { evasion { horizon_s: 5 } } } candidates { drl {} } } }`.
filegroup(
    name = "teb_drl",
    srcs = ["teb_drl/switch_policy.pb"],
)

# TEB + DRL trained behind the safety filter and the stuck recovery
# (experiments/specs/train_aio_safe.textproto): `planners { safety {} aio {
# switch { learned { model_path: "learning/models/aio/teb_drl_safe/switch_policy.pb" } } ... } }`.
filegroup(
    name = "teb_drl_safe",
    srcs = ["teb_drl_safe/switch_policy.pb"],
)

# TEB, MPC, DWA, DRL, RLCA trained behind the safety filter and the stuck
# recovery (experiments/specs/train_aio_wide_safe.textproto): `planners {
# safety {} aio { switch { learned { model_path:
# "learning/models/aio/wide_safe/switch_policy.pb" } } candidates { teb {
# evasion { horizon_s: 5 } } } candidates { mpc { evasion { horizon_s: 5 } } }
# candidates { dwa {} } candidates { drl {} } candidates { rlca {} } } }`.
filegroup(
    name = "wide_safe",
    srcs = ["wide_safe/switch_policy.pb"],
)

# TEB + the DRL fine-tuned in crowds (learning/models/drl/drl_crowd_policy.pb),
# trained without any filter (experiments/specs/train_aio_drl_crowd.textproto):
# `planners { aio { switch { learned { model_path:
# "learning/models/aio/teb_drl_crowd/switch_policy.pb" } } candidates { teb {
# evasion { horizon_s: 5 } } } candidates { drl { model_path:
# "learning/models/drl/drl_crowd_policy.pb" } } } }`.
filegroup(
    name = "teb_drl_crowd",
    srcs = ["teb_drl_crowd/switch_policy.pb"],
)

# The 4x space-time lattice + MPC for the stress scenes, cloned from the rule
# switch aio_rule_nudge_x24k_goal4 (experiments/specs/train_aio_stress_goal4.textproto):
# row `aio_learned_stress` of experiments/specs/stress.textproto.
filegroup(
    name = "stress_goal4",
    srcs = ["stress_goal4/switch_policy.pb"],
)

# The social lattice + the social MPC for the stress scenes (halls and
# office among them), cloned from aio_rule_social_goal4
# (experiments/specs/train_aio_stress_social.textproto): row
# `aio_learned_stress_social` of experiments/specs/stress.textproto.
filegroup(
    name = "stress_social",
    srcs = ["stress_social/switch_policy.pb"],
)

exports_files(glob([
    "*/train_spec.textproto",
    "*/metrics.csv",
    "*/eval.csv",
]))
