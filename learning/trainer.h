#pragma once
// Trainer: the PPO training loop behind `bazel run //learning:train`.
//
// Each update: collect ppo.rollout_steps_per_env decisions from every env
// of a VecEnv (stochastic policy, normalizer updated), then PpoAgent::Update.
// After each update a metrics.csv row and a progress line (steps, steps/s,
// mean return, success rate, curriculum stage, ETA); every
// checkpoint_every_updates an atomic checkpoint in <out>/checkpoints/ (the
// newest keep_checkpoints are kept) and <out>/policy.pb (torch-free export);
// every eval_every_updates a deterministic evaluation (mean action, its own
// seeds) into eval.csv, with <out>/best_policy.pb tracking the best one.
//
// Resume: loads the newest readable checkpoint of <out>/checkpoints (a
// corrupt newest one is reported and the previous one used), restores the
// model, optimizer, normalizer, RNG, counters, per-env episode counters,
// the curriculum and the window of recent episodes behind the metrics.
// With restart_episodes_at_checkpoint (the default) every env starts a new
// episode after each checkpoint, in the uninterrupted run as on resume, so
// a killed and resumed run writes the same metrics.csv (timing columns
// aside) on one thread; without it the episodes in flight at the kill are
// restarted. A due evaluation runs before the checkpoint. Errors: spec validation (InvalidArgument naming the field),
// checkpoint mismatches (FailedPrecondition naming what differs), I/O.

#include <string>

#include "absl/status/status.h"
#include "learning/train_spec.pb.h"

namespace aio {

struct TrainOptions {
  std::string out_dir;
  bool resume = false;
  // Stop after this many updates in this invocation (0: run to
  // total_env_steps). For tests and benchmarks.
  int max_updates = 0;
  bool quiet = false;  // no progress lines
};

absl::Status ValidateTrainSpec(const learning::TrainSpec& spec);

absl::Status Train(const learning::TrainSpec& spec,
                   const TrainOptions& options);

}  // namespace aio
