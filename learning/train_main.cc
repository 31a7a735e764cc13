// bazel run //learning:train -- --spec=FILE --out=DIR [--resume]
// Trains a PPO agent from a TrainSpec text file; see learning/trainer.h.
#include <cstdio>
#include <string>

#include "absl/flags/flag.h"
#include "absl/flags/parse.h"
#include "absl/flags/usage.h"
#include "core/file_io.h"
#include "core/process_setup.h"
#include "learning/train_spec.pb.h"
#include "learning/trainer.h"
#include "proto/text_spec.h"

ABSL_FLAG(std::string, spec, "",
          "TrainSpec text file (learning/train_spec.proto)");
ABSL_FLAG(std::string, out, "",
          "output folder (checkpoints, metrics.csv, policy.pb)");
ABSL_FLAG(bool, resume, false, "continue from the newest checkpoint in --out");
ABSL_FLAG(int, max_updates, 0,
          "stop after this many updates (0: run to the spec's total)");
ABSL_FLAG(int64_t, total_env_steps, 0,
          "override the spec's total_env_steps (0: keep)");

int main(int argc, char** argv) {
  aio::ConfigureProcess(argc, argv);
  absl::SetProgramUsageMessage(
      "train a PPO agent: --spec=FILE --out=DIR [--resume]");
  absl::ParseCommandLine(argc, argv);
  if (absl::GetFlag(FLAGS_spec).empty() || absl::GetFlag(FLAGS_out).empty()) {
    std::fprintf(stderr, "usage: train --spec=FILE --out=DIR [--resume]\n");
    return 2;
  }
  aio::learning::TrainSpec spec;
  const absl::Status read = aio::ReadTextSpecFile(
      aio::ResolveInputPath(absl::GetFlag(FLAGS_spec)), &spec);
  if (!read.ok()) {
    std::fprintf(stderr, "%s\n", read.ToString().c_str());
    return 1;
  }
  if (absl::GetFlag(FLAGS_total_env_steps) > 0) {
    spec.set_total_env_steps(absl::GetFlag(FLAGS_total_env_steps));
  }
  aio::TrainOptions options;
  options.out_dir = aio::ResolveOutputPath(absl::GetFlag(FLAGS_out));
  options.resume = absl::GetFlag(FLAGS_resume);
  options.max_updates = absl::GetFlag(FLAGS_max_updates);
  const absl::Status s = aio::Train(spec, options);
  if (!s.ok()) {
    std::fprintf(stderr, "train: %s\n", s.ToString().c_str());
    return 1;
  }
  return 0;
}
