#include "experiments/experiment_runner.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <thread>
#include <tuple>
#include <vector>

#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "core/file_io.h"
#include "core/status_macros.h"
#include "experiments/episode_runner.h"
#include "experiments/results_table.h"
#include "perception/costmap.h"
#include "planning/local/local_planner_registry.h"
#include "proto/spec_conversions.h"
#include "proto/experiment_spec_validation.h"
#include "proto/text_spec.h"
#include "sim/world_map.h"

namespace aio {
namespace {

struct Job {
  int planner = 0;
  int world = 0;
  int episode = 0;
};

struct PreparedWorld {
  WorldMap map;
  std::unique_ptr<Costmap> costmap;
  int agents = 0;
};

uint64_t SplitMix64(uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

std::string FormatDuration(double seconds) {
  const int s = static_cast<int>(seconds + 0.5);
  if (s >= 3600) return absl::StrFormat("%dh%02dm", s / 3600, (s / 60) % 60);
  if (s >= 60) return absl::StrFormat("%dm%02ds", s / 60, s % 60);
  return absl::StrFormat("%ds", s);
}

absl::StatusOr<std::vector<PreparedWorld>> PrepareWorlds(
    const proto::ExperimentSpec& spec) {
  std::vector<PreparedWorld> worlds;
  for (int w = 0; w < spec.worlds_size(); ++w) {
    PreparedWorld pw;
    ASSIGN_OR_RETURN(pw.map, BuildWorldMap(spec.worlds(w), spec,
                                           SplitMix64(spec.seed() ^ (w + 1))));
    ASSIGN_OR_RETURN(Costmap costmap,
                     Costmap::Create(pw.map.grid, spec.perception()));
    pw.costmap = std::make_unique<Costmap>(std::move(costmap));
    pw.agents = NominalAgents(pw.map, spec);
    worlds.push_back(std::move(pw));
  }
  return worlds;
}

// Reads the partial log of an interrupted run; missing file = nothing done.
std::vector<EpisodeRow> ReadPartial(const std::string& path) {
  auto text = ReadFileToString(path);
  if (!text.ok()) return {};
  auto rows = ParseEpisodesCsv(*text, path);
  if (rows.ok()) return *rows;
  // A run killed mid-line leaves a torn last line: keep the complete ones.
  std::string trimmed = *text;
  const size_t last = trimmed.find_last_of('\n', trimmed.size() - 2);
  if (last != std::string::npos) trimmed.resize(last + 1);
  rows = ParseEpisodesCsv(trimmed, path);
  return rows.ok() ? *rows : std::vector<EpisodeRow>{};
}

}  // namespace

uint64_t EpisodeSeed(uint64_t spec_seed, int world_index, int episode) {
  return SplitMix64(SplitMix64(spec_seed) ^
                    SplitMix64((static_cast<uint64_t>(world_index) << 32) |
                               static_cast<uint32_t>(episode)));
}

absl::Status RunExperiment(const proto::ExperimentSpec& input_spec,
                           const RunOptions& options) {
  proto::ExperimentSpec spec = input_spec;
  ResolveSpecDefaults(&spec);
  RETURN_IF_ERROR(ValidateExperimentSpec(spec, options.spec_source));
  if (spec.worlds_size() == 0 || spec.planners_size() == 0) {
    return absl::InvalidArgumentError(absl::StrCat(
        options.spec_source, ": needs at least one `worlds` and one `planners`"));
  }
  if (options.shard_count < 1 || options.shard_index < 0 ||
      options.shard_index >= options.shard_count) {
    return absl::InvalidArgumentError(absl::StrCat(
        "--shard=", options.shard_index, "/", options.shard_count,
        ": need 0 <= I < N"));
  }
  // Every planner config must be accepted by its factory before anything runs.
  std::vector<std::string> labels;
  for (const auto& pc : spec.planners()) {
    auto planner = CreateLocalPlanner(pc, RobotModelFromSpec(spec.robot()));
    if (!planner.ok()) {
      return absl::InvalidArgumentError(absl::StrCat(
          options.spec_source, ": planners '", LocalPlannerLabel(pc),
          "': ", planner.status().message()));
    }
    labels.push_back(LocalPlannerLabel(pc));
  }
  ASSIGN_OR_RETURN(std::vector<PreparedWorld> worlds, PrepareWorlds(spec));

  RETURN_IF_ERROR(MakeDirs(options.out_dir));
  RETURN_IF_ERROR(WriteTextSpecFileAtomic(
      JoinPath(options.out_dir, "spec.textproto"), spec));
  RETURN_IF_ERROR(WriteFileAtomic(JoinPath(options.out_dir, "revision.txt"),
                                  options.revision + "\n"));

  const std::string partial_path =
      JoinPath(options.out_dir, "episodes.partial.csv");
  std::vector<EpisodeRow> rows;
  std::set<std::tuple<std::string, int, int>> done;
  if (options.resume) {
    rows = ReadPartial(partial_path);
    for (const EpisodeRow& r : rows) done.insert({r.planner, r.world_index, r.episode});
  }
  // Episodes per world of each planner: --episodes, else the planner's
  // own `episodes`, else the spec's.
  std::vector<int> episodes(spec.planners_size());
  for (int p = 0; p < spec.planners_size(); ++p) {
    const int own = spec.planners(p).episodes();
    episodes[p] = options.episodes > 0 ? options.episodes
                                       : (own > 0 ? own : spec.episodes());
  }
  const int most = *std::max_element(episodes.begin(), episodes.end());
  std::vector<Job> jobs;
  // Episode-major order so that a partial run covers all planners evenly.
  for (int e = 0; e < most; ++e) {
    if (e % options.shard_count != options.shard_index) continue;
    for (int w = 0; w < spec.worlds_size(); ++w) {
      for (int p = 0; p < spec.planners_size(); ++p) {
        if (e < episodes[p] && !done.count({labels[p], w, e})) {
          jobs.push_back({p, w, e});
        }
      }
    }
  }

  const std::string trajectory_dir = JoinPath(options.out_dir, "trajectories");
  if (options.trajectories > 0) RETURN_IF_ERROR(MakeDirs(trajectory_dir));
  std::FILE* partial = std::fopen(partial_path.c_str(), options.resume ? "a" : "w");
  if (partial == nullptr) {
    return absl::PermissionDeniedError(absl::StrCat(partial_path, ": cannot open"));
  }
  if (!options.resume || rows.empty()) {
    std::fputs(EpisodesCsvHeader().c_str(), partial);
  }
  const int threads = options.threads > 0
                          ? options.threads
                          : std::max(1u, std::thread::hardware_concurrency());
  if (!options.quiet) {
    std::fprintf(stderr, "%s: %zu episodes to run (%zu already done) on %d threads -> %s\n",
                 spec.name().c_str(), jobs.size(), rows.size(), threads,
                 options.out_dir.c_str());
  }
  std::mutex mu;
  size_t finished = 0, successes = 0;
  const auto start = std::chrono::steady_clock::now();
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
  tbb::task_arena arena(threads);
  arena.execute([&] {
    tbb::parallel_for(size_t{0}, jobs.size(), [&](size_t i) {
      const Job& job = jobs[i];
      const PreparedWorld& pw = worlds[job.world];
      EpisodeContext ctx{&spec, &pw.map, pw.costmap.get(), job.world, pw.agents};
      EpisodeRecording recording;
      const bool record = job.episode < options.trajectories;
      EpisodeRow row = RunEpisode(ctx, spec.planners(job.planner), job.episode,
                                  EpisodeSeed(spec.seed(), job.world, job.episode),
                                  record ? &recording : nullptr);
      if (record) {
        const std::string stem = JoinPath(
            trajectory_dir, absl::StrFormat("%s_w%d_%s_%d_e%03d", row.planner,
                                            job.world, row.map, row.agents, job.episode));
        for (const auto& [suffix, text] :
             {std::pair<const char*, const std::string*>{".csv", &recording.trajectory_csv},
              {"_agents.csv", &recording.agents_csv}}) {
          if (absl::Status s = WriteFileAtomic(absl::StrCat(stem, suffix), *text);
              !s.ok()) {
            row.note = std::string(s.message());
          }
        }
      }
      std::lock_guard<std::mutex> lock(mu);
      std::fputs(EpisodeCsvLine(row).c_str(), partial);
      std::fflush(partial);
      ++finished;
      if (row.outcome == "success") ++successes;
      if (!options.quiet) {
        const double elapsed = std::chrono::duration<double>(
                                   std::chrono::steady_clock::now() - start).count();
        const double rate = finished / std::max(elapsed, 1e-9);
        std::fprintf(stderr,
                     "\r[%zu/%zu] %5.1f%% | %.1f episodes/s | success %.2f | ETA %s | %s %s #%d: %s     ",
                     finished, jobs.size(), 100.0 * finished / jobs.size(), rate,
                     double(successes) / finished,
                     FormatDuration((jobs.size() - finished) / rate).c_str(),
                     row.planner.c_str(), row.map.c_str(), row.episode,
                     row.outcome.c_str());
      }
      rows.push_back(std::move(row));
    });
  });
  std::fclose(partial);
  if (!options.quiet && !jobs.empty()) std::fprintf(stderr, "\n");

  std::map<std::string, int> planner_order;
  for (int p = 0; p < static_cast<int>(labels.size()); ++p) planner_order[labels[p]] = p;
  std::sort(rows.begin(), rows.end(), [&](const EpisodeRow& a, const EpisodeRow& b) {
    return std::make_tuple(planner_order[a.planner], a.world_index, a.episode) <
           std::make_tuple(planner_order[b.planner], b.world_index, b.episode);
  });
  const std::vector<SummaryRow> summary = SummarizeEpisodes(rows);
  RETURN_IF_ERROR(WriteFileAtomic(JoinPath(options.out_dir, "episodes.csv"),
                                  EpisodesToCsv(rows)));
  RETURN_IF_ERROR(WriteFileAtomic(JoinPath(options.out_dir, "summary.csv"),
                                  SummaryToCsv(summary)));
  auto reference = ReadFileToString(
      ResolveInputPath("data/arena_eval/reference_results.csv"));
  std::printf("%s", FormatSummaryTable(summary, reference.ok() ? *reference : "").c_str());
  for (const EpisodeRow& r : rows) {
    if (r.outcome == "error") {
      std::fprintf(stderr, "episode error: %s %s #%d: %s\n", r.planner.c_str(),
                   r.map.c_str(), r.episode, r.note.c_str());
    }
  }
  std::printf("results: %s/{episodes,summary}.csv\n", options.out_dir.c_str());
  return absl::OkStatus();
}

}  // namespace aio
