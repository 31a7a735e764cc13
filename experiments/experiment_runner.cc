#include "experiments/experiment_runner.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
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
#include "absl/strings/str_join.h"
#include "core/file_io.h"
#include "core/progress_line.h"
#include "core/status_macros.h"
#include "experiments/episode_runner.h"
#include "experiments/results_table.h"
#include "perception/costmap.h"
#include "planning/local/local_planner_registry.h"
#include "proto/spec_conversions.h"
#include "proto/experiment_spec_validation.h"
#include "proto/planner_references.h"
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
                                           WorldMapSeed(spec.seed(), w)));
    ASSIGN_OR_RETURN(Costmap costmap,
                     Costmap::Create(pw.map.grid, spec.perception()));
    pw.costmap = std::make_unique<Costmap>(std::move(costmap));
    pw.agents = NominalAgents(pw.map, spec);
    worlds.push_back(std::move(pw));
  }
  return worlds;
}

// Reads the partial log of an interrupted run for --resume. A missing file
// means nothing was done; a torn last line (a kill mid-row) is cut off the
// file, so the rows appended next start on a line of their own; a log that
// does not parse is an error (resuming over it would silently redo or
// duplicate episodes).
absl::StatusOr<std::vector<EpisodeRow>> ReadPartial(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return std::vector<EpisodeRow>{};
  ASSIGN_OR_RETURN(const std::string text, ReadFileToString(path));
  const size_t keep = text.empty() || text.back() == '\n'
                          ? text.size()
                          : (text.find_last_of('\n') == std::string::npos
                                 ? 0
                                 : text.find_last_of('\n') + 1);
  if (keep < text.size()) {
    std::filesystem::resize_file(path, keep, ec);
    if (ec) {
      return absl::PermissionDeniedError(
          absl::StrCat(path, ": cannot cut the torn last line: ", ec.message()));
    }
  }
  absl::StatusOr<std::vector<EpisodeRow>> rows =
      ParseEpisodesCsv(text.substr(0, keep), path);
  if (!rows.ok()) {
    return absl::InvalidArgumentError(absl::StrCat(
        "cannot resume: ", rows.status().message(),
        " (move the file away to start the run over)"));
  }
  return rows;
}

}  // namespace

uint64_t WorldMapSeed(uint64_t spec_seed, int world_index) {
  return SplitMix64(spec_seed ^ (world_index + 1));
}

uint64_t EpisodeSeed(uint64_t spec_seed, int world_index, int episode) {
  return SplitMix64(SplitMix64(spec_seed) ^
                    SplitMix64((static_cast<uint64_t>(world_index) << 32) |
                               static_cast<uint32_t>(episode)));
}

namespace {

// Resolve: the spec with its defaults, checked, and the label of every
// planner (each must be accepted by its factory before anything runs).
absl::StatusOr<std::vector<std::string>> ResolveAndCheck(
    const RunOptions& options, proto::ExperimentSpec* spec) {
  RETURN_IF_ERROR(ResolvePlannerReferences(spec, options.spec_source));
  ResolveSpecDefaults(spec);
  RETURN_IF_ERROR(ValidateExperimentSpec(*spec, options.spec_source));
  if (spec->worlds_size() == 0 || spec->planners_size() == 0) {
    return absl::InvalidArgumentError(absl::StrCat(
        options.spec_source, ": needs at least one `worlds` and one `planners`"));
  }
  if (options.shard_count < 1 || options.shard_index < 0 ||
      options.shard_index >= options.shard_count) {
    return absl::InvalidArgumentError(
        absl::StrCat("--shard=", options.shard_index, "/", options.shard_count,
                     ": need 0 <= I < N"));
  }
  if (options.replaying() &&
      (options.replay_world < 0 || options.replay_world >= spec->worlds_size())) {
    return absl::InvalidArgumentError(absl::StrCat(
        "--replay: world ", options.replay_world, " is not in ",
        options.spec_source, " (it has worlds 0..", spec->worlds_size() - 1, ")"));
  }
  std::vector<std::string> labels;
  for (const auto& pc : spec->planners()) {
    auto planner = CreateLocalPlanner(pc, RobotModelFromSpec(spec->robot()));
    if (!planner.ok()) {
      return absl::InvalidArgumentError(
          absl::StrCat(options.spec_source, ": planners '", LocalPlannerLabel(pc),
                       "': ", planner.status().message()));
    }
    labels.push_back(LocalPlannerLabel(pc));
  }
  for (const std::string& name : options.planners) {
    if (std::find(labels.begin(), labels.end(), name) == labels.end()) {
      return absl::InvalidArgumentError(absl::StrCat(
          "--planners: no planner labelled '", name, "' in ", options.spec_source,
          " (it has ", absl::StrJoin(labels, ", "), ")"));
    }
  }
  if (options.replaying() &&
      std::find(labels.begin(), labels.end(), options.replay_planner) == labels.end()) {
    return absl::InvalidArgumentError(absl::StrCat(
        "--replay: no planner labelled '", options.replay_planner, "' in ",
        options.spec_source, " (it has ", absl::StrJoin(labels, ", "), ")"));
  }
  return labels;
}

// Which worlds --worlds selects (by the name their rows carry); an unknown
// name is an error that lists the names there are.
absl::StatusOr<std::vector<bool>> SelectWorlds(const RunOptions& options,
                                               const std::vector<PreparedWorld>& worlds) {
  std::vector<bool> selected(worlds.size(), options.worlds.empty());
  for (const std::string& name : options.worlds) {
    bool found = false;
    for (size_t w = 0; w < worlds.size(); ++w) {
      if (worlds[w].map.name == name) selected[w] = found = true;
    }
    if (!found) {
      std::vector<std::string> names;
      for (const PreparedWorld& pw : worlds) names.push_back(pw.map.name);
      return absl::InvalidArgumentError(absl::StrCat(
          "--worlds: no world named '", name, "' in ", options.spec_source, " (it has ",
          absl::StrJoin(names, ", "), ")"));
    }
  }
  return selected;
}

// Plan: the episodes of this shard not done yet, episode-major so that a
// partial run covers all planners evenly. A planner runs --episodes, else
// its own `episodes`, else the spec's; none when --planners leaves it out.
std::vector<Job> PlanJobs(const proto::ExperimentSpec& spec,
                          const RunOptions& options,
                          const std::vector<std::string>& labels,
                          const std::vector<bool>& selected,
                          const std::set<std::tuple<std::string, int, int>>& done) {
  if (options.replaying()) {
    const int p = static_cast<int>(
        std::find(labels.begin(), labels.end(), options.replay_planner) - labels.begin());
    return {{p, options.replay_world, options.replay_episode}};
  }
  std::vector<int> episodes(spec.planners_size());
  for (int p = 0; p < spec.planners_size(); ++p) {
    if (!options.planners.empty() &&
        std::find(options.planners.begin(), options.planners.end(), labels[p]) ==
            options.planners.end()) {
      continue;  // not selected: 0 episodes
    }
    const int own = spec.planners(p).episodes();
    episodes[p] = options.episodes > 0 ? options.episodes
                                       : (own > 0 ? own : spec.episodes());
  }
  const int most = *std::max_element(episodes.begin(), episodes.end());
  std::vector<Job> jobs;
  for (int e = 0; e < most; ++e) {
    if (e % options.shard_count != options.shard_index) continue;
    for (int w = 0; w < spec.worlds_size(); ++w) {
      if (!selected[w]) continue;
      for (int p = 0; p < spec.planners_size(); ++p) {
        if (e < episodes[p] && !done.count({labels[p], w, e})) {
          jobs.push_back({p, w, e});
        }
      }
    }
  }
  return jobs;
}

// One episode, with its trajectory files when it is recorded.
EpisodeRow RunJob(const proto::ExperimentSpec& spec, const RunOptions& options,
                  const std::vector<PreparedWorld>& worlds, const Job& job) {
  const PreparedWorld& pw = worlds[job.world];
  EpisodeContext ctx{&spec, &pw.map, pw.costmap.get(), job.world, pw.agents};
  EpisodeRecording recording;
  const bool record =
      job.episode < options.trajectories || options.replaying();
  EpisodeRow row = RunEpisode(ctx, spec.planners(job.planner), job.episode,
                              EpisodeSeed(spec.seed(), job.world, job.episode),
                              record ? &recording : nullptr);
  if (!record) return row;
  const std::string stem = JoinPath(
      JoinPath(options.out_dir, "trajectories"),
      absl::StrFormat("%s_w%d_%s_%d_e%03d", row.planner, job.world, row.map,
                      row.agents, job.episode));
  for (const auto& [suffix, text] :
       {std::pair<const char*, const std::string*>{".csv", &recording.trajectory_csv},
        {"_agents.csv", &recording.agents_csv}}) {
    if (absl::Status s = WriteFileAtomic(absl::StrCat(stem, suffix), *text); !s.ok()) {
      row.note = std::string(s.message());
    }
  }
  return row;
}

// The live progress line.
class Progress {
 public:
  Progress(size_t total, bool quiet)
      : total_(total), quiet_(quiet), start_(std::chrono::steady_clock::now()) {}
  void Finished(const EpisodeRow& row) {
    ++finished_;
    if (row.outcome == "success") ++successes_;
    if (quiet_) return;
    const double elapsed = std::chrono::duration<double>(
                               std::chrono::steady_clock::now() - start_).count();
    const double rate = finished_ / std::max(elapsed, 1e-9);
    line_.Show(absl::StrFormat(
                   "[%zu/%zu] %5.1f%% | %.1f episodes/s | success %.2f | ETA %s | %s %s #%d: %s",
                   finished_, total_, 100.0 * finished_ / total_, rate,
                   double(successes_) / finished_,
                   FormatDuration((total_ - finished_) / rate), row.planner, row.map,
                   row.episode, row.outcome),
               finished_ == total_);
  }
  void Done() { line_.Done(); }

 private:
  size_t total_, finished_ = 0, successes_ = 0;
  bool quiet_;
  ProgressLine line_;
  std::chrono::steady_clock::time_point start_;
};

// Run: every job on the thread pool, each row appended (and flushed) to the
// partial log as it finishes, so that --resume loses nothing.
absl::Status RunJobs(const proto::ExperimentSpec& spec, const RunOptions& options,
                     const std::vector<PreparedWorld>& worlds,
                     const std::vector<Job>& jobs, std::vector<EpisodeRow>* rows) {
  const std::string partial_path = JoinPath(options.out_dir, "episodes.partial.csv");
  std::FILE* partial = std::fopen(partial_path.c_str(), options.resume ? "a" : "w");
  if (partial == nullptr) {
    return absl::PermissionDeniedError(absl::StrCat(partial_path, ": cannot open"));
  }
  std::fseek(partial, 0, SEEK_END);
  if (std::ftell(partial) == 0) std::fputs(EpisodesCsvHeader().c_str(), partial);
  const int threads = options.threads > 0
                          ? options.threads
                          : std::max(1u, std::thread::hardware_concurrency());
  if (!options.quiet) {
    std::fprintf(stderr, "%s: %zu episodes to run (%zu already done) on %d threads -> %s\n",
                 spec.name().c_str(), jobs.size(), rows->size(), threads,
                 options.out_dir.c_str());
  }
  std::mutex mu;
  Progress progress(jobs.size(), options.quiet);
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
  tbb::task_arena arena(threads);
  arena.execute([&] {
    tbb::parallel_for(size_t{0}, jobs.size(), [&](size_t i) {
      EpisodeRow row = RunJob(spec, options, worlds, jobs[i]);
      std::lock_guard<std::mutex> lock(mu);
      std::fputs(EpisodeCsvLine(row).c_str(), partial);
      std::fflush(partial);
      progress.Finished(row);
      rows->push_back(std::move(row));
    });
  });
  std::fclose(partial);
  progress.Done();
  return absl::OkStatus();
}

// Write: rows in spec order, episodes.csv, summary.csv, the table.
absl::Status WriteResults(const RunOptions& options,
                          const std::vector<std::string>& labels,
                          std::vector<EpisodeRow> rows) {
  std::map<std::string, int> planner_order;
  for (int p = 0; p < static_cast<int>(labels.size()); ++p) planner_order[labels[p]] = p;
  std::sort(rows.begin(), rows.end(), [&](const EpisodeRow& a, const EpisodeRow& b) {
    return std::make_tuple(planner_order[a.planner], a.world_index, a.episode) <
           std::make_tuple(planner_order[b.planner], b.world_index, b.episode);
  });
  // The summary is made from episodes.csv as written (values at its
  // precision), so summarizing the file again -- or shards of the run merged
  // by `summarize` -- gives the identical summary.csv.
  const std::string episodes_csv = EpisodesToCsv(rows);
  ASSIGN_OR_RETURN(const std::vector<EpisodeRow> written,
                   ParseEpisodesCsv(episodes_csv, "episodes.csv"));
  const std::vector<SummaryRow> summary = SummarizeEpisodes(written);
  RETURN_IF_ERROR(WriteFileAtomic(JoinPath(options.out_dir, "episodes.csv"), episodes_csv));
  RETURN_IF_ERROR(WriteFileAtomic(JoinPath(options.out_dir, "summary.csv"),
                                  SummaryToCsv(summary)));
  auto reference = ReadFileToString(
      ResolveInputPath("data/arena_eval/reference_results.csv"));
  if (options.print_summary) {
    std::printf("%s", FormatSummaryTable(summary, reference.ok() ? *reference : "").c_str());
  }
  for (const EpisodeRow& r : rows) {
    if (r.outcome == "error") {
      std::fprintf(stderr, "episode error: %s %s #%d: %s\n", r.planner.c_str(),
                   r.map.c_str(), r.episode, r.note.c_str());
    }
  }
  if (options.print_summary) {
    std::printf("results: %s/{episodes,summary}.csv\n", options.out_dir.c_str());
  }
  return absl::OkStatus();
}

}  // namespace

absl::Status CheckExperimentSpec(const proto::ExperimentSpec& spec,
                                 const std::string& source) {
  proto::ExperimentSpec resolved = spec;
  RunOptions options;
  options.spec_source = source;
  return ResolveAndCheck(options, &resolved).status();
}

absl::Status RunExperiment(const proto::ExperimentSpec& input_spec,
                           const RunOptions& options) {
  proto::ExperimentSpec spec = input_spec;
  ASSIGN_OR_RETURN(const std::vector<std::string> labels,
                   ResolveAndCheck(options, &spec));
  if (options.replaying()) {
    for (const char* name : {"episodes.csv", "episodes.partial.csv"}) {
      if (std::filesystem::exists(JoinPath(options.out_dir, name))) {
        return absl::FailedPreconditionError(absl::StrCat(
            "--replay would overwrite ", JoinPath(options.out_dir, name),
            "; give the replay its own --out"));
      }
    }
  }
  ASSIGN_OR_RETURN(const std::vector<PreparedWorld> worlds, PrepareWorlds(spec));
  RETURN_IF_ERROR(MakeDirs(options.out_dir));
  RETURN_IF_ERROR(WriteTextSpecFileAtomic(
      JoinPath(options.out_dir, "spec.textproto"), spec));
  RETURN_IF_ERROR(WriteFileAtomic(JoinPath(options.out_dir, "revision.txt"),
                                  options.revision + "\n"));
  if (options.trajectories > 0 || options.replaying()) {
    RETURN_IF_ERROR(MakeDirs(JoinPath(options.out_dir, "trajectories")));
  }
  std::vector<EpisodeRow> rows;
  std::set<std::tuple<std::string, int, int>> done;
  if (options.resume) {
    ASSIGN_OR_RETURN(rows, ReadPartial(JoinPath(options.out_dir, "episodes.partial.csv")));
    for (const EpisodeRow& r : rows) done.insert({r.planner, r.world_index, r.episode});
  }
  ASSIGN_OR_RETURN(const std::vector<bool> selected, SelectWorlds(options, worlds));
  const std::vector<Job> jobs = PlanJobs(spec, options, labels, selected, done);
  RETURN_IF_ERROR(RunJobs(spec, options, worlds, jobs, &rows));
  return WriteResults(options, labels, std::move(rows));
}

}  // namespace aio
