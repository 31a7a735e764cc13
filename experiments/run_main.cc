// bazel run //experiments:run -- --spec=FILE --out=DIR [--threads=N]
//     [--episodes=N] [--resume] [--shard=I/N] [--planners=NAME,...] [--worlds=NAME,...]
// Runs the episodes a spec names and writes DIR/{spec.textproto,
// revision.txt, episodes.csv, summary.csv}. See README.md.

#include <cstdio>
#include <cstdlib>
#include <string>

#include "absl/flags/flag.h"
#include "absl/flags/parse.h"
#include "absl/flags/usage.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_split.h"
#include "core/file_io.h"
#include "core/process_setup.h"
#include "experiments/experiment_runner.h"
#include "experiments/git_revision.h"
#include "proto/experiment_spec.pb.h"
#include "proto/text_spec.h"

ABSL_FLAG(std::string, spec, "experiments/specs/default.textproto",
          "experiment spec (protobuf text); relative to the workspace root");
ABSL_FLAG(std::string, out, "", "results folder (default results/<spec name>)");
ABSL_FLAG(int, threads, 0, "worker threads (0 = all cores)");
ABSL_FLAG(int, episodes, 0, "episodes per planner and world (0 = spec's)");
ABSL_FLAG(bool, resume, false,
          "continue an interrupted run: skip episodes in OUT/episodes.partial.csv");
ABSL_FLAG(int, trajectories, 0,
          "record per-step trajectories of the first N episodes of every "
          "planner and world to OUT/trajectories/ (CSV)");
ABSL_FLAG(std::string, shard, "0/1", "I/N: run only episodes with index % N == I");
ABSL_FLAG(std::string, replay, "",
          "PLANNER/WORLD/EPISODE: run that one episode (same seed as in the full "
          "run) and record its trajectory, e.g. --replay=aio_rule/5/122; --out "
          "defaults to results/<spec name>_replay/<planner>_w<world>_e<episode>");

ABSL_FLAG(std::string, planners, "",
          "NAME,NAME: run only these planner rows of the spec (default all); "
          "with --resume, rows of the others already in OUT are kept");

ABSL_FLAG(std::string, worlds, "",
          "NAME,NAME: run only these worlds of the spec (default all; episode "
          "seeds as in the whole spec); with --resume, rows of the others "
          "already in OUT are kept");

namespace {

int Fail(const std::string& message) {
  std::fprintf(stderr, "error: %s\n", message.c_str());
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  aio::ConfigureProcess(argc, argv);
  absl::SetProgramUsageMessage(
      "Runs an experiment spec: every planner on every world, N episodes each.\n"
      "  bazel run //experiments:run -- --spec=experiments/specs/arena_eval_dwa.textproto "
      "--out=results/dwa");
  absl::ParseCommandLine(argc, argv);

  const std::string spec_path = aio::ResolveInputPath(absl::GetFlag(FLAGS_spec));
  aio::proto::ExperimentSpec spec;
  if (absl::Status s = aio::ReadTextSpecFile(spec_path, &spec); !s.ok()) {
    return Fail(std::string(s.message()));
  }
  aio::RunOptions options;
  options.spec_source = absl::GetFlag(FLAGS_spec);
  options.threads = absl::GetFlag(FLAGS_threads);
  options.episodes = absl::GetFlag(FLAGS_episodes);
  options.resume = absl::GetFlag(FLAGS_resume);
  options.trajectories = absl::GetFlag(FLAGS_trajectories);
  const std::vector<std::string> shard =
      absl::StrSplit(absl::GetFlag(FLAGS_shard), '/');
  if (shard.size() != 2 || !absl::SimpleAtoi(shard[0], &options.shard_index) ||
      !absl::SimpleAtoi(shard[1], &options.shard_count)) {
    return Fail("--shard=" + absl::GetFlag(FLAGS_shard) + ": expected I/N, e.g. 0/4");
  }
  if (const std::string names = absl::GetFlag(FLAGS_planners); !names.empty()) {
    options.planners = absl::StrSplit(names, ',', absl::SkipEmpty());
  }
  if (const std::string names = absl::GetFlag(FLAGS_worlds); !names.empty()) {
    options.worlds = absl::StrSplit(names, ',', absl::SkipEmpty());
  }
  std::string out = absl::GetFlag(FLAGS_out);
  if (const std::string replay = absl::GetFlag(FLAGS_replay); !replay.empty()) {
    const std::vector<std::string> parts = absl::StrSplit(replay, '/');
    if (parts.size() != 3 || parts[0].empty() ||
        !absl::SimpleAtoi(parts[1], &options.replay_world) ||
        !absl::SimpleAtoi(parts[2], &options.replay_episode) ||
        options.replay_episode < 0) {
      return Fail("--replay=" + replay +
                  ": expected PLANNER/WORLD/EPISODE, e.g. aio_rule/5/122");
    }
    options.replay_planner = parts[0];
    if (out.empty()) {
      out = "results/" + spec.name() + "_replay/" + parts[0] + "_w" + parts[1] +
            "_e" + parts[2];
    }
  }
  if (out.empty()) out = "results/" + spec.name();
  options.out_dir = aio::ResolveOutputPath(out);
  options.revision = aio::GitRevision();
  if (absl::Status s = aio::RunExperiment(spec, options); !s.ok()) {
    return Fail(std::string(s.message()));
  }
  return 0;
}
