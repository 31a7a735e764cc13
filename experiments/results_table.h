#pragma once
// Episode results, their per-cell summary, and the CSV files a run writes.
//
// episodes.csv has one row per episode; summary.csv one row per
// (planner, map, agents). A summary depends only on episode rows, so shards
// run on different machines merge by concatenating their episodes.csv and
// summarizing again (SummarizeEpisodes).

#include <cmath>
#include <string>
#include <vector>

#include "absl/status/statusor.h"

namespace aio {

struct EpisodeRow {
  std::string planner;
  std::string map;
  int agents = 0;
  int world_index = 0;
  int episode = 0;
  unsigned long long seed = 0;
  std::string outcome;  // success / collision / timeout / error
  int collisions = 0;
  int static_collisions = 0;  // of `collisions`: with walls (the static map)
  double path_length_m = 0.0;
  double travel_time_s = 0.0;
  int planner_calls = 0;
  double planner_ms_mean = 0.0;
  double planner_ms_p50 = 0.0;
  double planner_ms_p95 = 0.0;
  double iteration_ms_mean = 0.0;  // whole navigation iteration (perception +
                                   // global plan + local plan), no physics
  double iteration_ms_p50 = 0.0;
  // Share of local-planner calls per planner name, "teb:0.8;drl:0.2"
  // (a fixed planner is 1.0 of itself; switches record their choices).
  std::string planner_usage;
  std::string note;  // error text, when outcome == error
  // The episode's robot start and goal (map frame, m); NaN (an empty CSV
  // field) when the layout could not be sampled.
  double start_x_m = std::nan("");
  double start_y_m = std::nan("");
  double goal_x_m = std::nan("");
  double goal_y_m = std::nan("");
  // How often the planner that produced the command changed during the
  // episode (a switching planner's choices; a fixed planner has 0).
  int switches = 0;
  // The field's path-quality and social metrics (defined in
  // episode/episode_metrics.h); NaN (an empty CSV field) when unknown: rows
  // of older logs, or no pedestrians for the pedestrian distance.
  double curvature = std::nan("");
  double roughness = std::nan("");
  double angle_over_length_radpm = std::nan("");
  double mean_speed_mps = std::nan("");
  double jerk_mps3 = std::nan("");
  double standstill_time_s = std::nan("");
  double min_pedestrian_distance_m = std::nan("");
  double personal_space_time_s = std::nan("");
  // Times the navigation stack's stuck recovery closed a passage
  // (global_planner.recovery; 0 without it and in older logs).
  int recoveries = 0;
  // Times the navigation stack gave way to people coming head-on through a
  // narrow passage (global_planner.give_way; 0 without it and in older logs).
  int give_ways = 0;
  // Times it waited beside a door for people about to use it
  // (global_planner.door_wait; 0 without it and in older logs).
  int door_waits = 0;
};

// The metric columns of episodes.csv and summary.csv, in order. A summary
// averages the path-quality ones (curvature ... standstill_time_s) over the
// cell's successful episodes and the pedestrian ones over all its episodes,
// skipping unknown values.
struct EpisodeMetricColumn {
  const char* name;
  double EpisodeRow::*field;
  bool successful_only;
};
const std::vector<EpisodeMetricColumn>& EpisodeMetricColumns();

struct SummaryRow {
  std::string planner;
  std::string map;
  int agents = 0;
  int episodes = 0;
  // Every rate comes with its 95% Wilson interval [lo, hi]: with ~100
  // episodes a cell's rate is uncertain by several points.
  double success_rate = 0.0;
  double success_lo = 0.0;
  double success_hi = 1.0;
  // Clean success: the goal reached with no collision on the way (differs
  // from success when collisions do not end episodes).
  double clean_success_rate = 0.0;
  double clean_success_lo = 0.0;
  double clean_success_hi = 1.0;
  double collision_free_rate = 0.0;
  double collision_free_lo = 0.0;
  double collision_free_hi = 1.0;
  double collisions_per_episode = 0.0;
  double static_collisions_per_episode = 0.0;  // with walls only
  // All collisions over all driving time (every episode, failed ones to
  // their end) x 60: comparable between runs whose episodes differ in
  // length.
  double collisions_per_minute = 0.0;
  double timeout_rate = 0.0;
  double timeout_lo = 0.0;
  double timeout_hi = 1.0;
  double path_length_m = 0.0;   // mean over successful episodes
  double travel_time_s = 0.0;   // mean over successful episodes
  double planner_ms_p50 = 0.0;  // median over episodes of per-episode p50
  double planner_ms_p95 = 0.0;  // median over episodes of per-episode p95
  double iteration_ms_p50 = 0.0;
  double switches_per_episode = 0.0;  // mean over episodes
  // Share of local-planner calls per planner over all episodes of the cell:
  // each episode's planner_usage weighted by its planner_calls, in the same
  // format with two decimals ("teb:0.81;drl:0.19"), names in order of first
  // appearance, shares summing to exactly 1. Malformed entries (no colon, a
  // share that is not a non-negative number) are skipped; "" when nothing
  // valid with calls remains.
  std::string planner_usage;
  // Means of EpisodeMetricColumns(), in that order (NaN when no episode
  // has a value).
  std::vector<double> metrics;
};

// One CSV line split into fields, honouring double quotes ("" is a quote).
std::vector<std::string> SplitCsvLine(const std::string& line);

// Percentile (0..100) by linear interpolation; 0 for an empty input.
double Percentile(std::vector<double> values, double pct);

// Groups rows by (planner, map, agents) in first-seen order.
std::vector<SummaryRow> SummarizeEpisodes(const std::vector<EpisodeRow>& rows);

std::string EpisodesCsvHeader();
std::string EpisodeCsvLine(const EpisodeRow& row);
std::string EpisodesToCsv(const std::vector<EpisodeRow>& rows);
std::string SummaryToCsv(const std::vector<SummaryRow>& rows);

// Parses an episodes.csv written by EpisodesToCsv (or the partial log).
// Rows of the 25 columns before `switches`, the 26 before the metrics, the
// 34 before `recoveries`, the 35 before `give_ways` and the 36 before
// `door_waits` are accepted (missing values 0 / unknown) unless the
// header has more columns, so that old partial logs resume.
// InvalidArgument naming `source`, the line and the column on bad input.
absl::StatusOr<std::vector<EpisodeRow>> ParseEpisodesCsv(
    const std::string& text, const std::string& source);

// The rows of an episodes CSV file (episodes.csv, a shard's, or the
// episodes.partial.csv of a run still going). A torn last line — a run
// killed while writing it — is dropped. The file's errors (NotFound) or
// ParseEpisodesCsv's.
absl::StatusOr<std::vector<EpisodeRow>> ReadEpisodesFile(const std::string& path);

// ReadEpisodesFile of a run: `path` is an episodes CSV file, or a run's
// folder (its episodes.csv, or the episodes.partial.csv of a run still
// going or interrupted).
absl::StatusOr<std::vector<EpisodeRow>> ReadRunEpisodes(const std::string& path);

// A fixed-width table for the terminal. When `reference_csv` text is given
// (data/arena_eval/reference_results.csv), each row is followed by the
// original system's numbers for the same (map, agents, planner), if any; a
// reference row with an empty agents field holds for every agent count of
// its map. Under a switching planner (label "aio...") the original's learned
// switch ("aio_learned") and rule switch ("aio_rule") follow as well.
std::string FormatSummaryTable(const std::vector<SummaryRow>& rows,
                               const std::string& reference_csv);

}  // namespace aio
