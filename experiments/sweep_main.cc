// bazel run //experiments:sweep -- --sweep=FILE --out=DIR [--dry_run]
//     [--shard=I/N | --point=K] [--merge] [--episodes=N] [--threads=N]
// Runs every point of a SweepSpec (experiments/sweep_spec.proto) into
// DIR/<point>/ and merges their summaries into DIR/sweep.csv. A re-run skips
// what is finished and continues what is not. See README "Sweeps".

#include <cstdio>
#include <string>
#include <vector>

#include "absl/flags/flag.h"
#include "absl/flags/parse.h"
#include "absl/flags/usage.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "core/file_io.h"
#include "core/process_setup.h"
#include "experiments/git_revision.h"
#include "experiments/sweep_runner.h"
#include "experiments/sweep_spec.pb.h"
#include "proto/text_spec.h"

ABSL_FLAG(std::string, sweep, "experiments/sweeps/pedestrian_speed.textproto",
          "sweep spec (protobuf text, experiments/sweep_spec.proto)");
ABSL_FLAG(std::string, out, "", "sweep folder (default results/<sweep name>)");
ABSL_FLAG(bool, dry_run, false, "print the points and exit");
ABSL_FLAG(int, print_point, -1, "print point K's resolved spec and exit");
ABSL_FLAG(std::string, shard, "0/1", "I/N: run the points with index % N == I");
ABSL_FLAG(int, point, -1, "run only point K (0-based; a Slurm array task)");
ABSL_FLAG(bool, merge, false,
          "run nothing: write sweep.csv from the finished points; an error "
          "lists the points not finished");
ABSL_FLAG(int, threads, 0, "worker threads per experiment point (0 = all cores)");
ABSL_FLAG(int, episodes, 0, "episodes per planner and world (0 = the spec's)");
ABSL_FLAG(int, trajectories, 0, "record the first N episodes' trajectories");
ABSL_FLAG(bool, quiet, false, "no progress lines");

namespace {

int Fail(const std::string& message) {
  std::fprintf(stderr, "error: %s\n", message.c_str());
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  aio::ConfigureProcess(argc, argv);
  absl::SetProgramUsageMessage(
      "Runs a sweep: every point of a SweepSpec, each an experiment or a training.\n"
      "  bazel run //experiments:sweep -- --sweep=experiments/sweeps/pedestrian_speed.textproto "
      "--out=results/pedestrian_speed");
  absl::ParseCommandLine(argc, argv);

  const std::string source = absl::GetFlag(FLAGS_sweep);
  aio::experiments::SweepSpec spec;
  if (absl::Status s = aio::ReadTextSpecFile(aio::ResolveInputPath(source), &spec);
      !s.ok()) {
    return Fail(std::string(s.message()));
  }
  auto sweep = aio::ResolveSweep(spec, source);
  if (!sweep.ok()) return Fail(std::string(sweep.status().message()));

  if (absl::GetFlag(FLAGS_print_point) >= 0) {
    const int k = absl::GetFlag(FLAGS_print_point);
    if (k >= static_cast<int>(sweep->points.size())) {
      return Fail("--print_point=" + std::to_string(k) + ": the sweep has " +
                  std::to_string(sweep->points.size()) + " points");
    }
    const auto& p = sweep->points[k];
    std::printf("%s", sweep->training ? aio::ToTextSpec(p.train).c_str()
                                      : aio::ToTextSpec(p.experiment).c_str());
    return 0;
  }
  if (absl::GetFlag(FLAGS_dry_run)) {
    std::printf("%s: %zu points (%s%s)\n", sweep->name.c_str(), sweep->points.size(),
                sweep->training ? "trainings" : "experiments",
                sweep->columns.empty()
                    ? ""
                    : (", axes " + absl::StrJoin(sweep->columns, ", ")).c_str());
    for (const auto& p : sweep->points) {
      std::printf("  %s\n", p.folder.c_str());
    }
    std::printf("every point checked; --print_point=K shows one resolved spec\n");
    return 0;
  }

  aio::SweepRunOptions options;
  std::string out = absl::GetFlag(FLAGS_out);
  if (out.empty()) out = "results/" + sweep->name;
  options.out_dir = aio::ResolveOutputPath(out);
  if (absl::GetFlag(FLAGS_merge)) {
    if (absl::Status s = aio::WriteSweepCsv(*sweep, options.out_dir, true); !s.ok()) {
      return Fail(std::string(s.message()));
    }
  } else {
    const std::vector<std::string> shard = absl::StrSplit(absl::GetFlag(FLAGS_shard), '/');
    if (shard.size() != 2 || !absl::SimpleAtoi(shard[0], &options.shard_index) ||
        !absl::SimpleAtoi(shard[1], &options.shard_count)) {
      return Fail("--shard=" + absl::GetFlag(FLAGS_shard) + ": expected I/N, e.g. 0/4");
    }
    options.point = absl::GetFlag(FLAGS_point);
    options.threads = absl::GetFlag(FLAGS_threads);
    options.episodes = absl::GetFlag(FLAGS_episodes);
    options.trajectories = absl::GetFlag(FLAGS_trajectories);
    options.quiet = absl::GetFlag(FLAGS_quiet);
    options.revision = aio::GitRevision();
    if (absl::Status s = aio::RunSweep(*sweep, options); !s.ok()) {
      return Fail(std::string(s.message()));
    }
  }
  const std::string csv_path = aio::JoinPath(options.out_dir, "sweep.csv");
  auto csv = aio::ReadFileToString(csv_path);
  if (csv.ok()) std::printf("%s", aio::FormatSweepTable(*sweep, *csv).c_str());
  std::printf("results: %s (one folder per point)\n", csv_path.c_str());
  return 0;
}
