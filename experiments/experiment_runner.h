#pragma once
// Runs every (planner, world, episode) of an ExperimentSpec on a thread pool
// and writes the results folder (see README "Running experiments").
//
// Episode k of world w has seed EpisodeSeed(spec.seed, w, k) for every
// planner, so planners face identical trials, and a row depends only on its
// seed, never on the thread count or the order of execution.

#include <cstdint>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "proto/experiment_spec.pb.h"

namespace aio {

struct RunOptions {
  std::string out_dir;     // created if missing
  int threads = 0;         // 0: all cores
  int episodes = 0;        // > 0 overrides spec.episodes
  bool resume = false;     // skip episodes in <out_dir>/episodes.partial.csv
  int shard_index = 0;     // run episodes with index % shard_count == index
  int shard_count = 1;
  bool quiet = false;      // no progress line
  bool print_summary = true;  // the summary table on stdout at the end
  // Record per-step trajectories of the first N episodes of every
  // (planner, world) to <out_dir>/trajectories/ (0: none).
  int trajectories = 0;
  // Replay: run only episode `replay_episode` of world `replay_world` for the
  // planner labelled `replay_planner` (its seed as in the full run), and
  // record its trajectory. Off while replay_episode < 0.
  std::string replay_planner;
  int replay_world = -1;
  int replay_episode = -1;
  bool replaying() const { return replay_episode >= 0; }
  // Run only the planners with these labels (empty: all). Rows of other
  // planners already in the partial log are kept on --resume, so the rows
  // of one spec can be run in turn into one results folder.
  std::vector<std::string> planners;
  // Run only the worlds with these names (the `map` of their rows; empty:
  // all); episode seeds stay those of the whole spec (they follow the
  // world's index in it).
  std::vector<std::string> worlds;
  std::string revision;    // recorded in revision.txt
  std::string spec_source = "spec";  // file name used in error messages
};

uint64_t EpisodeSeed(uint64_t spec_seed, int world_index, int episode);
// The seed world w's map is built with (BuildWorldMap; generated maps).
uint64_t WorldMapSeed(uint64_t spec_seed, int world_index);

// The checks RunExperiment makes before it runs anything (ranges, at least
// one world and planner, every planner accepted by its factory), for callers
// that plan many runs (sweeps) and want every error before the first runs.
absl::Status CheckExperimentSpec(const proto::ExperimentSpec& spec,
                                 const std::string& source);

// Returns the first error that prevents the run (bad spec, unreadable map,
// planner config rejected by its factory). Failures inside an episode are
// recorded in its row (outcome "error"), and the run goes on.
absl::Status RunExperiment(const proto::ExperimentSpec& spec,
                           const RunOptions& options);

}  // namespace aio
