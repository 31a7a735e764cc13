// Behaviours the stress suite needs, each on its small scene of the suite
// (data/stress/), end to end through RunExperiment with the stress spec's
// rules (people at their own speed, collisions counted, path-scaled time
// limit):
//  - a 0.9 m door is passed by TEB with 0.1 m footprint clearance, and not
//    with the shipped 0.3 m (two footprint clearances plus the footprint
//    exceed the door);
//  - a dead end that a standing person closes is left, and the goal
//    reached the long way round, when the global planner learns
//    persistent blockages or the stuck recovery closes what holds the
//    robot up; without either the robot waits until time runs out;
//  - no zig-zag: down a 1.6 m corridor with two people coming head-on,
//    TEB's heading changes at most 1 rad per metre driven (the shipped
//    footprint clearance, which cannot pass, aside);
//  - niche used: two people who ignore the robot come head-on down a 1.6 m
//    corridor; with global_planner.give_way the robot waits for them in
//    the niche ahead and then goes on to the goal without touching anyone;
//    without it, it meets them in the corridor; the lattice planner, led
//    there the same way, waits in the niche too;
//  - nudged past: people who avoid the robot stop for it in the 1.6 m
//    corridor; the lattice held up comes closer (nudge_after_s) and they
//    step aside.

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "absl/strings/numbers.h"
#include "absl/strings/str_split.h"
#include "core/file_io.h"
#include "experiments/experiment_runner.h"
#include "experiments/results_table.h"
#include "gtest/gtest.h"
#include "proto/experiment_spec.pb.h"
#include "proto/text_spec.h"

namespace aio {
namespace {

// stress.textproto's rules on one scene with one planner.
proto::ExperimentSpec Scene(const std::string& world, const std::string& planner) {
  proto::ExperimentSpec spec;
  const absl::Status read = ReadTextSpecFile("experiments/specs/stress.textproto", &spec);
  EXPECT_TRUE(read.ok()) << read;
  spec.clear_worlds();
  spec.clear_planners();
  EXPECT_TRUE(ParseTextSpec(world, "world", spec.add_worlds()).ok());
  EXPECT_TRUE(ParseTextSpec(planner, "planner", spec.add_planners()).ok());
  spec.set_episodes(2);
  return spec;
}

// The run's episodes (and the first `trajectories` episodes' trajectories
// in <TEST_TMPDIR>/<name>/trajectories/).
std::vector<EpisodeRow> RunScene(const proto::ExperimentSpec& spec, const std::string& name,
                                 int trajectories = 0) {
  RunOptions options;
  options.out_dir = JoinPath(std::getenv("TEST_TMPDIR"), name);
  options.trajectories = trajectories;
  options.threads = 2;
  options.quiet = true;
  options.print_summary = false;
  const absl::Status run = RunExperiment(spec, options);
  EXPECT_TRUE(run.ok()) << run;
  auto text = ReadFileToString(JoinPath(options.out_dir, "episodes.csv"));
  EXPECT_TRUE(text.ok());
  auto rows = ParseEpisodesCsv(text.ok() ? *text : "", name);
  EXPECT_TRUE(rows.ok());
  return rows.ok() ? *rows : std::vector<EpisodeRow>{};
}

// Clean successes (goal, no collision) of the run's episodes.
int Successes(const proto::ExperimentSpec& spec, const std::string& name) {
  int successes = 0;
  for (const EpisodeRow& r : RunScene(spec, name)) {
    EXPECT_NE(r.outcome, "error") << r.note;
    successes += r.outcome == "success" && r.collisions == 0;
  }
  return successes;
}

constexpr char kDoor[] = R"pb(
  name: "door_090_avoid"
  arena_scenario { json_path: "data/stress/scenarios/door_090.json" force_factor_robot: 2.0 }
)pb";

TEST(StressBehaviourTest, NarrowDoorPassedWithTheNarrowFootprintClearance) {
  EXPECT_EQ(Successes(Scene(kDoor, "teb { min_obstacle_dist_m: 0.1 inflation_dist_m: 0.4 }"),
                      "door_narrow"),
            2);
  EXPECT_EQ(Successes(Scene(kDoor, "teb {}"), "door_shipped"), 0);
}

constexpr char kDeadEnd[] = R"pb(
  name: "dead_end"
  arena_scenario { json_path: "data/stress/scenarios/dead_end.json" }
)pb";

TEST(StressBehaviourTest, DeadEndLeftWhenBlockagesAreLearned) {
  proto::ExperimentSpec spec =
      Scene(kDeadEnd, "teb { min_obstacle_dist_m: 0.1 inflation_dist_m: 0.4 }");
  ASSERT_TRUE(spec.global_planner().has_blockage());
  ASSERT_TRUE(spec.global_planner().has_recovery());
  proto::ExperimentSpec learning = spec;  // blockage memory alone
  learning.mutable_global_planner()->clear_recovery();
  EXPECT_EQ(Successes(learning, "dead_end_learning"), 2);
  // The stuck recovery alone also gets out: after 10 s without progress it
  // closes the corridor ahead and the global planner leads round.
  proto::ExperimentSpec recovering = spec;
  recovering.mutable_global_planner()->clear_blockage();
  EXPECT_EQ(Successes(recovering, "dead_end_recovering"), 2);
  proto::ExperimentSpec blind = learning;  // neither
  blind.mutable_global_planner()->clear_blockage();
  EXPECT_EQ(Successes(blind, "dead_end_blind"), 0);
}

constexpr char kCorridor[] = R"pb(
  name: "corridor_160_avoid"
  arena_scenario { json_path: "data/stress/scenarios/corridor_160.json" force_factor_robot: 2.0 }
)pb";

// People who avoid the robot stop for it in the 1.6 m corridor, and a
// lattice that keeps its margin from them waits with them until time runs
// out (episodes 0 and 1 of lattice_turn_doubt, docs/results/
// stress_lattice/); held up, it comes closer and they step aside.
TEST(StressBehaviourTest, NudgedPastPeopleWhoStopForIt) {
  const char kNudging[] = "lattice { unforeseen_turn_weight: 1.0 nudge_after_s: 5.0 }";
  EXPECT_EQ(Successes(Scene(kCorridor, kNudging), "corridor_nudge"), 2);
}

TEST(StressBehaviourTest, NoZigZagDownACorridorWithOncomingPeople) {
  const std::vector<EpisodeRow> rows = RunScene(
      Scene(kCorridor, "teb { min_obstacle_dist_m: 0.1 inflation_dist_m: 0.4 }"), "corridor");
  ASSERT_EQ(rows.size(), 2u);
  for (const EpisodeRow& r : rows) {
    EXPECT_EQ(r.outcome, "success") << r.episode;
    EXPECT_EQ(r.collisions, 0) << r.episode;
    // Measured 0.68 and 0.77 rad/m (episodes 0 and 1, 6b2a239); a planner
    // weaving down the corridor makes 2 and more.
    EXPECT_LT(r.angle_over_length_radpm, 1.0) << r.episode;
  }
}

constexpr char kNiche[] = R"pb(
  name: "niche_160"
  arena_scenario { json_path: "data/stress/scenarios/niche_160.json" }
)pb";

// How far up and back the robot got in each recorded trajectory of a run
// (by episode).
struct Extent {
  double highest_y = -1e9;
  double lowest_x = 1e9;
};
std::vector<Extent> Extents(const std::string& name) {
  std::vector<std::string> paths;
  const std::string dir = JoinPath(std::getenv("TEST_TMPDIR"), name + "/trajectories");
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string path = entry.path().string();
    if (path.find("_agents.csv") == std::string::npos) paths.push_back(path);
  }
  std::sort(paths.begin(), paths.end());  // ..._e000.csv, _e001.csv
  std::vector<Extent> out;
  for (const std::string& path : paths) {
    auto text = ReadFileToString(path);
    EXPECT_TRUE(text.ok()) << path;
    Extent e;
    bool header = true;
    for (absl::string_view line : absl::StrSplit(text.ok() ? *text : "", '\n')) {
      if (header || line.empty()) {  // time_s,x_m,y_m,...
        header = false;
        continue;
      }
      const std::vector<std::string> f = absl::StrSplit(line, ',');
      double x = 0.0, y = 0.0;
      if (f.size() > 2 && absl::SimpleAtod(f[1], &x) && absl::SimpleAtod(f[2], &y)) {
        e.highest_y = std::max(e.highest_y, y);
        e.lowest_x = std::min(e.lowest_x, x);
      }
    }
    out.push_back(e);
  }
  return out;
}

TEST(StressBehaviourTest, NicheUsedWhenPeopleComeHeadOn) {
  proto::ExperimentSpec spec =
      Scene(kNiche, "teb { min_obstacle_dist_m: 0.1 inflation_dist_m: 0.4 }");
  ASSERT_FALSE(spec.global_planner().has_give_way());
  proto::ExperimentSpec giving = spec;
  giving.mutable_global_planner()->mutable_give_way();
  for (const EpisodeRow& r : RunScene(giving, "niche_give_way", /*trajectories=*/2)) {
    EXPECT_EQ(r.outcome, "success") << r.episode;
    EXPECT_EQ(r.collisions, 0) << r.episode;
    EXPECT_GE(r.give_ways, 1) << r.episode;
  }
  // The corridor's wall is at y 2.6, the niche 1 m deep above it at x 7.4-8.6
  // (data/stress/make_scenes.py): the robot's centre went into the niche
  // in episode 0; otherwise it may wait in the lobby behind instead, when
  // the people come too soon to make the niche (the corridor runs y 1.0-2.6
  // from x 4).
  const std::vector<Extent> extents = Extents("niche_give_way");
  ASSERT_EQ(extents.size(), 2u);
  EXPECT_GT(extents[0].highest_y, 2.6);
  for (const Extent& e : extents) {
    EXPECT_TRUE(e.highest_y > 2.6 || e.lowest_x < 4.0) << e.highest_y << " " << e.lowest_x;
  }
  // Without giving way the robot meets the people in the corridor.
  EXPECT_EQ(Successes(spec, "niche_meet"), 0);
}

// The lattice led to the refuge: it aims at the end of the way it is
// given, so it stops in the niche (before 4c0f915 it aimed on past it to
// the goal and met the people in the corridor in every episode).
TEST(StressBehaviourTest, LatticeWaitsInTheNicheItIsLedTo) {
  proto::ExperimentSpec giving =
      Scene(kNiche, "lattice { unforeseen_turn_weight: 1.0 nudge_after_s: 5.0 }");
  giving.mutable_global_planner()->mutable_give_way();
  for (const EpisodeRow& r : RunScene(giving, "niche_lattice", /*trajectories=*/2)) {
    EXPECT_EQ(r.outcome, "success") << r.episode;
    EXPECT_EQ(r.collisions, 0) << r.episode;
    EXPECT_GE(r.give_ways, 1) << r.episode;
  }
  for (const Extent& e : Extents("niche_lattice")) EXPECT_GT(e.highest_y, 2.6);
}

}  // namespace
}  // namespace aio
