#pragma once
// Sweeps (experiments/sweep_spec.proto): resolve every point of a SweepSpec
// before anything runs, run the points (all, one shard of them, or one), and
// merge their summaries into sweep.csv.
//
// Folder layout of a sweep DIR:
//   DIR/sweep.textproto        the sweep as given (base resolved from its file)
//   DIR/points.csv             point, folder and axis values of every point
//   DIR/<point>/               an experiment's results folder (spec, revision,
//                              episodes, summary) or a training run's folder
//   DIR/<point>/point_done.txt written when the point finished
//   DIR/sweep.csv              axis columns + the point's summary.csv rows
//                              (experiments) or last eval.csv row (training)
// A finished point is skipped on a re-run; a half-run one continues
// (--resume of its experiment, or the newest checkpoint of its training).

#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "experiments/sweep_spec.pb.h"
#include "learning/train_spec.pb.h"
#include "proto/experiment_spec.pb.h"

namespace aio {

struct SweepPoint {
  int index = 0;
  std::string folder;               // e.g. "003_time_scale=0.5"
  std::vector<std::string> values;  // one per ResolvedSweep::columns
  proto::ExperimentSpec experiment;  // when !ResolvedSweep::training
  learning::TrainSpec train;         // when ResolvedSweep::training
};

struct ResolvedSweep {
  std::string name;
  bool training = false;
  std::vector<std::string> columns;  // axis names (+ "replicate")
  std::vector<SweepPoint> points;
  experiments::SweepSpec spec;       // with the base read from its file
};

// Reads the base (if it is a file), applies every axis value and checks each
// point's spec (experiment: ranges, planners buildable; training:
// ValidateTrainSpec). Errors name the sweep file, the axis and the value.
absl::StatusOr<ResolvedSweep> ResolveSweep(const experiments::SweepSpec& spec,
                                           const std::string& source);

struct SweepRunOptions {
  std::string out_dir;
  int threads = 0;         // experiments: worker threads (0: all cores)
  int episodes = 0;        // experiments: > 0 overrides episodes per cell
  int trajectories = 0;    // experiments: record the first N episodes
  int shard_index = 0;     // run the points with index % shard_count == index
  int shard_count = 1;
  int point = -1;          // >= 0: run only this point (a Slurm array task)
  bool quiet = false;
  std::string revision;    // recorded in each point's revision.txt
};

// Runs the selected points not finished yet, then writes sweep.csv from every
// finished point.
absl::Status RunSweep(const ResolvedSweep& sweep, const SweepRunOptions& options);

// Writes DIR/sweep.csv from the finished points; with require_all, an error
// lists the points not finished (the merge step of a sharded sweep).
absl::Status WriteSweepCsv(const ResolvedSweep& sweep, const std::string& out_dir,
                           bool require_all);

// The printed overview: success rate per planner and cell (rows) and point
// (columns) for experiment sweeps; the last evaluation per point for training.
std::string FormatSweepTable(const ResolvedSweep& sweep, const std::string& sweep_csv);

}  // namespace aio
