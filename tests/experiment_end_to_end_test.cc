// End to end: spec -> world -> navigation stack -> local planner -> results
// folder, through the same RunExperiment the `run` binary calls.

#include <cstdlib>
#include <filesystem>
#include <string>

#include "absl/strings/numbers.h"
#include "absl/strings/str_split.h"
#include "core/file_io.h"
#include "experiments/episode_runner.h"
#include "experiments/experiment_runner.h"
#include "experiments/results_table.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "proto/experiment_spec.pb.h"
#include "proto/text_spec.h"

namespace aio {
namespace {

proto::ExperimentSpec SmallSpec() {
  proto::ExperimentSpec spec;
  const absl::Status s = ParseTextSpec(R"pb(
    name: "e2e"
    seed: 5
    episodes: 3
    worlds {
      arena_scenario {
        json_path: "data/arena_eval/scenarios/eval_outdoor_obs05.json"
      }
    }
    worlds {
      outdoor {}
      difficulty: 0.2
    }
    obstacles { count: 3 }
    timing { episode_time_limit_s: 40 }
    planners { straight_line {} }
    planners {
      name: "straight_fast_turn"
      straight_line { heading_gain: 4.0 }
    }
  )pb", "e2e", &spec);
  EXPECT_TRUE(s.ok()) << s;
  return spec;
}

std::vector<EpisodeRow> ReadRows(const std::string& dir) {
  auto text = ReadFileToString(JoinPath(dir, "episodes.csv"));
  EXPECT_TRUE(text.ok()) << text.status();
  auto rows = ParseEpisodesCsv(text.ok() ? *text : "", dir);
  EXPECT_TRUE(rows.ok()) << rows.status();
  return rows.ok() ? *rows : std::vector<EpisodeRow>{};
}

std::string OutDir(const std::string& name) {
  return JoinPath(std::getenv("TEST_TMPDIR"), name);
}

// The whole small spec run quietly into OutDir(name): the reference the
// replay and --planners tests compare with.
RunOptions RunWholeSpec(const std::string& name) {
  RunOptions full;
  full.out_dir = OutDir(name);
  full.quiet = true;
  EXPECT_TRUE(RunExperiment(SmallSpec(), full).ok());
  return full;
}

TEST(ExperimentEndToEndTest, WritesResultsIndependentOfThreadCount) {
  RunOptions one;
  one.out_dir = OutDir("one");
  one.threads = 1;
  one.quiet = true;
  RunOptions two = one;
  two.out_dir = OutDir("two");
  two.threads = 2;
  ASSERT_TRUE(RunExperiment(SmallSpec(), one).ok());
  ASSERT_TRUE(RunExperiment(SmallSpec(), two).ok());
  const auto a = ReadRows(one.out_dir), b = ReadRows(two.out_dir);
  ASSERT_EQ(a.size(), 12u);  // 2 planners x 2 worlds x 3 episodes
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].planner, b[i].planner);
    EXPECT_EQ(a[i].seed, b[i].seed);
    EXPECT_EQ(a[i].outcome, b[i].outcome) << i;
    EXPECT_EQ(a[i].collisions, b[i].collisions) << i;
    EXPECT_DOUBLE_EQ(a[i].path_length_m, b[i].path_length_m) << i;
    EXPECT_NE(a[i].outcome, "error") << a[i].note;
  }
  // Episode k of a world has the same seed for every planner.
  EXPECT_EQ(a[0].seed, a[6].seed);
  EXPECT_NE(a[0].seed, a[1].seed);
  EXPECT_EQ(a[0].agents, 5);
  auto summary = ReadFileToString(JoinPath(one.out_dir, "summary.csv"));
  ASSERT_TRUE(summary.ok());
  EXPECT_THAT(*summary, ::testing::HasSubstr("straight_fast_turn,eval_outdoor,5,3,"));
  proto::ExperimentSpec resolved;
  ASSERT_TRUE(
      ReadTextSpecFile(JoinPath(one.out_dir, "spec.textproto"), &resolved).ok());
  EXPECT_TRUE(resolved.global_planner().has_astar());  // default made explicit
}

TEST(ExperimentEndToEndTest, ResumeSkipsFinishedEpisodes) {
  RunOptions first;
  first.out_dir = OutDir("resume");
  first.threads = 2;
  first.quiet = true;
  first.episodes = 1;
  ASSERT_TRUE(RunExperiment(SmallSpec(), first).ok());
  RunOptions rest = first;
  rest.episodes = 3;
  rest.resume = true;
  ASSERT_TRUE(RunExperiment(SmallSpec(), rest).ok());
  const auto resumed = ReadRows(first.out_dir);
  RunOptions full = first;
  full.out_dir = OutDir("full");
  full.episodes = 3;
  ASSERT_TRUE(RunExperiment(SmallSpec(), full).ok());
  const auto fresh = ReadRows(full.out_dir);
  ASSERT_EQ(resumed.size(), fresh.size());
  for (size_t i = 0; i < fresh.size(); ++i) {
    EXPECT_EQ(resumed[i].episode, fresh[i].episode);
    EXPECT_EQ(resumed[i].outcome, fresh[i].outcome);
    EXPECT_DOUBLE_EQ(resumed[i].path_length_m, fresh[i].path_length_m);
  }
}

TEST(ExperimentEndToEndTest, ResumeCutsATornLastLineAndRefusesAnUnreadableLog) {
  RunOptions first;
  first.out_dir = OutDir("torn");
  first.quiet = true;
  first.episodes = 1;
  ASSERT_TRUE(RunExperiment(SmallSpec(), first).ok());
  const std::string partial = JoinPath(first.out_dir, "episodes.partial.csv");
  auto text = ReadFileToString(partial);
  ASSERT_TRUE(text.ok());
  // Killed mid-row: half a line, no newline.
  ASSERT_TRUE(WriteFileAtomic(partial, *text + "straight_line,eval_out").ok());
  RunOptions rest = first;
  rest.episodes = 3;
  rest.resume = true;
  ASSERT_TRUE(RunExperiment(SmallSpec(), rest).ok());
  EXPECT_EQ(ReadRows(first.out_dir).size(), 12u);
  auto log = ReadEpisodesFile(partial);  // every appended row on its own line
  ASSERT_TRUE(log.ok()) << log.status();
  EXPECT_EQ(log->size(), 12u);

  ASSERT_TRUE(WriteFileAtomic(partial, *text + "this,is,not,a,row\n").ok());
  const absl::Status s = RunExperiment(SmallSpec(), rest);
  EXPECT_THAT(std::string(s.message()), ::testing::HasSubstr("cannot resume"));
  EXPECT_THAT(std::string(s.message()), ::testing::HasSubstr("episodes.partial.csv"));
}

TEST(ExperimentEndToEndTest, ShardsPartitionTheEpisodes) {
  std::vector<EpisodeRow> merged;
  for (int shard = 0; shard < 2; ++shard) {
    RunOptions o;
    o.out_dir = OutDir("shard" + std::to_string(shard));
    o.quiet = true;
    o.shard_index = shard;
    o.shard_count = 2;
    ASSERT_TRUE(RunExperiment(SmallSpec(), o).ok());
    for (auto& r : ReadRows(o.out_dir)) merged.push_back(r);
  }
  EXPECT_EQ(merged.size(), 12u);
}

TEST(ExperimentEndToEndTest, RecordsTrajectoriesOfTheFirstEpisodes) {
  RunOptions o;
  o.out_dir = OutDir("traj");
  o.quiet = true;
  o.episodes = 2;
  o.trajectories = 1;
  ASSERT_TRUE(RunExperiment(SmallSpec(), o).ok());
  const std::vector<EpisodeRow> rows = ReadRows(o.out_dir);
  ASSERT_EQ(rows.size(), 8u);  // 2 planners x 2 worlds x 2 episodes
  // Episode 0 of every (planner, world) is recorded, episode 1 is not.
  const std::string dir = JoinPath(o.out_dir, "trajectories");
  EXPECT_FALSE(
      ReadFileToString(JoinPath(dir, "straight_line_w0_eval_outdoor_5_e001.csv"))
          .ok());
  auto text =
      ReadFileToString(JoinPath(dir, "straight_line_w0_eval_outdoor_5_e000.csv"));
  ASSERT_TRUE(text.ok()) << text.status();
  const std::vector<std::string> lines =
      absl::StrSplit(*text, '\n', absl::SkipEmpty());
  EXPECT_EQ(lines[0] + "\n", TrajectoryCsvHeader());
  // One line per control step (0.1 s) of the episode, time increasing.
  const EpisodeRow& row = rows[0];
  ASSERT_EQ(row.episode, 0);
  EXPECT_NEAR(static_cast<double>(lines.size() - 1), row.travel_time_s / 0.1, 1.5);
  const std::vector<std::string> first = absl::StrSplit(lines[1], ',');
  const std::vector<std::string> last = absl::StrSplit(lines.back(), ',');
  ASSERT_EQ(first.size(), 14u);
  EXPECT_EQ(first[13], "");  // navigation: along the global path
  EXPECT_EQ(first[8], "straight_line");
  double t0 = 0, t1 = 0;
  ASSERT_TRUE(absl::SimpleAtod(first[0], &t0));
  ASSERT_TRUE(absl::SimpleAtod(last[0], &t1));
  EXPECT_NEAR(t0, 0.1, 1e-9);
  EXPECT_NEAR(t1, row.travel_time_s, 0.051);
  EXPECT_EQ(last[11], std::to_string(row.collisions));

  // The agents file: one line per step and scenario pedestrian, same times.
  auto agents =
      ReadFileToString(JoinPath(dir, "straight_line_w0_eval_outdoor_5_e000_agents.csv"));
  ASSERT_TRUE(agents.ok()) << agents.status();
  const std::vector<std::string> agent_lines =
      absl::StrSplit(*agents, '\n', absl::SkipEmpty());
  EXPECT_EQ(agent_lines[0] + "\n", AgentsCsvHeader());
  ASSERT_EQ(agent_lines.size() - 1, 5 * (lines.size() - 1));
  const std::vector<std::string> a0 = absl::StrSplit(agent_lines[1], ',');
  const std::vector<std::string> a4 = absl::StrSplit(agent_lines[5], ',');
  const std::vector<std::string> a_last = absl::StrSplit(agent_lines.back(), ',');
  ASSERT_EQ(a0.size(), 7u);
  EXPECT_EQ(a0[0], first[0]);
  EXPECT_EQ(a0[1], "0");
  EXPECT_EQ(a4[1], "4");
  EXPECT_EQ(a_last[0], last[0]);
  double radius = 0;
  ASSERT_TRUE(absl::SimpleAtod(a0[6], &radius));
  EXPECT_GT(radius, 0.0);
}

TEST(ExperimentEndToEndTest, ReplayRunsOneEpisodeAsInTheFullRun) {
  const RunOptions full = RunWholeSpec("replay_full");
  RunOptions replay = full;
  replay.out_dir = OutDir("replay_one");
  replay.replay_planner = "straight_fast_turn";
  replay.replay_world = 1;
  replay.replay_episode = 2;
  ASSERT_TRUE(RunExperiment(SmallSpec(), replay).ok());
  const std::vector<EpisodeRow> one = ReadRows(replay.out_dir);
  ASSERT_EQ(one.size(), 1u);
  bool found = false;
  for (const EpisodeRow& r : ReadRows(full.out_dir)) {
    if (r.planner != "straight_fast_turn" || r.world_index != 1 || r.episode != 2) continue;
    found = true;
    EXPECT_EQ(r.seed, one[0].seed);
    EXPECT_EQ(r.outcome, one[0].outcome);
    EXPECT_DOUBLE_EQ(r.path_length_m, one[0].path_length_m);
  }
  EXPECT_TRUE(found);
  std::vector<std::string> recorded;
  for (const auto& f : std::filesystem::directory_iterator(
           JoinPath(replay.out_dir, "trajectories"))) {
    recorded.push_back(f.path().filename().string());
  }
  EXPECT_EQ(recorded.size(), 2u);  // the episode's steps and its agents
  for (const std::string& f : recorded) {
    EXPECT_THAT(f, ::testing::StartsWith("straight_fast_turn_w1_")) << f;
    EXPECT_THAT(f, ::testing::HasSubstr("_e002")) << f;
  }
  // A replay never overwrites a run's results; bad targets name what exists.
  RunOptions over = replay;
  over.out_dir = full.out_dir;
  EXPECT_THAT(std::string(RunExperiment(SmallSpec(), over).message()),
              ::testing::HasSubstr("would overwrite"));
  RunOptions bad_planner = replay;
  bad_planner.out_dir = OutDir("replay_bad");
  bad_planner.replay_planner = "teb";
  EXPECT_THAT(std::string(RunExperiment(SmallSpec(), bad_planner).message()),
              ::testing::HasSubstr("straight_line, straight_fast_turn"));
  RunOptions bad_world = bad_planner;
  bad_world.replay_planner = "straight_line";
  bad_world.replay_world = 2;
  EXPECT_THAT(std::string(RunExperiment(SmallSpec(), bad_world).message()),
              ::testing::HasSubstr("worlds 0..1"));
}

TEST(ExperimentEndToEndTest, PlannersOptionRunsTheNamedRowsInTurn) {
  const RunOptions full = RunWholeSpec("planners_full");
  RunOptions second = full;
  second.out_dir = OutDir("planners_turn");
  second.planners = {"straight_fast_turn"};
  ASSERT_TRUE(RunExperiment(SmallSpec(), second).ok());
  const std::vector<EpisodeRow> only = ReadRows(second.out_dir);
  ASSERT_EQ(only.size(), 6u);  // 2 worlds x 3 episodes of the one planner
  for (const EpisodeRow& r : only) EXPECT_EQ(r.planner, "straight_fast_turn");
  // The other row into the same folder: the whole spec's results, as one run.
  RunOptions first = second;
  first.planners = {"straight_line"};
  first.resume = true;
  ASSERT_TRUE(RunExperiment(SmallSpec(), first).ok());
  const std::vector<EpisodeRow> both = ReadRows(second.out_dir);
  const std::vector<EpisodeRow> fresh = ReadRows(full.out_dir);
  ASSERT_EQ(both.size(), fresh.size());
  for (size_t i = 0; i < fresh.size(); ++i) {
    EXPECT_EQ(both[i].planner, fresh[i].planner) << i;
    EXPECT_EQ(both[i].seed, fresh[i].seed) << i;
    EXPECT_EQ(both[i].outcome, fresh[i].outcome) << i;
    EXPECT_DOUBLE_EQ(both[i].path_length_m, fresh[i].path_length_m) << i;
  }
  RunOptions bad = full;
  bad.out_dir = OutDir("planners_bad");
  bad.planners = {"straight_line", "dwa"};
  EXPECT_THAT(std::string(RunExperiment(SmallSpec(), bad).message()),
              ::testing::HasSubstr("no planner labelled 'dwa' in spec (it has "
                                   "straight_line, straight_fast_turn)"));
}

TEST(ExperimentEndToEndTest, WorldsOptionRunsTheNamedWorldsWithTheWholeSpecsSeeds) {
  const RunOptions full = RunWholeSpec("worlds_full");
  const std::vector<EpisodeRow> fresh = ReadRows(full.out_dir);
  ASSERT_FALSE(fresh.empty());
  const std::string second_world = fresh.back().map;  // world 1
  ASSERT_EQ(fresh.back().world_index, 1);
  RunOptions one = full;
  one.out_dir = OutDir("worlds_one");
  one.worlds = {second_world};
  ASSERT_TRUE(RunExperiment(SmallSpec(), one).ok());
  const std::vector<EpisodeRow> only = ReadRows(one.out_dir);
  ASSERT_EQ(only.size(), 6u);  // 2 planners x 3 episodes of the one world
  for (const EpisodeRow& r : only) {
    EXPECT_EQ(r.world_index, 1);
    bool matched = false;  // the same trial as in the whole run
    for (const EpisodeRow& f : fresh) {
      if (f.planner == r.planner && f.world_index == 1 && f.episode == r.episode) {
        matched = true;
        EXPECT_EQ(f.seed, r.seed);
        EXPECT_DOUBLE_EQ(f.path_length_m, r.path_length_m);
      }
    }
    EXPECT_TRUE(matched) << r.planner << " " << r.episode;
  }
  RunOptions bad = full;
  bad.out_dir = OutDir("worlds_bad");
  bad.worlds = {"nowhere"};
  EXPECT_THAT(std::string(RunExperiment(SmallSpec(), bad).message()),
              ::testing::HasSubstr("--worlds: no world named 'nowhere'"));
}

TEST(ExperimentEndToEndTest, BadPlannerConfigIsAnErrorBeforeRunning) {
  proto::ExperimentSpec spec = SmallSpec();
  spec.mutable_planners(0)->mutable_straight_line()->set_heading_gain(-1);
  RunOptions o;
  o.out_dir = OutDir("bad");
  o.quiet = true;
  const absl::Status s = RunExperiment(spec, o);
  EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(s.message()), ::testing::HasSubstr("heading_gain"));
}

}  // namespace
}  // namespace aio
