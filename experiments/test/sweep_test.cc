// Sweeps: every point resolved and checked before anything runs, points run
// into their own folders, re-runs skip finished work, shards merge into the
// same sweep.csv as one run, training sweeps use the same machinery.

#include "experiments/sweep_runner.h"

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "core/file_io.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "proto/planner_references.h"
#include "proto/text_spec.h"

namespace aio {
namespace {

using ::testing::HasSubstr;

experiments::SweepSpec Parse(const std::string& text) {
  experiments::SweepSpec spec;
  const absl::Status s = ParseTextSpec(text, "sweep_test", &spec);
  EXPECT_TRUE(s.ok()) << s;
  return spec;
}

constexpr char kBase[] = R"pb(
  name: "tiny"
  experiment {
    seed: 3
    episodes: 2
    worlds { name: "small" outdoor { width_m: 10 height_m: 10 } }
    obstacles { count: 2 }
    timing { episode_time_limit_s: 20 }
    planners { straight_line {} }
  }
)pb";

std::string Tmp(const std::string& name) {
  return JoinPath(std::getenv("TEST_TMPDIR"), name);
}

// sweep.csv without the timing columns (wall-clock, differ between runs).
std::string WithoutTiming(const std::string& csv) {
  std::vector<std::string> lines = absl::StrSplit(csv, '\n', absl::SkipEmpty());
  std::vector<int> keep;
  const std::vector<std::string> head = absl::StrSplit(lines[0], ',');
  for (int i = 0; i < static_cast<int>(head.size()); ++i) {
    if (head[i].find("_ms_") == std::string::npos) keep.push_back(i);
  }
  std::string out;
  for (const std::string& line : lines) {
    const std::vector<std::string> f = absl::StrSplit(line, ',');
    std::vector<std::string> kept;
    for (int i : keep) kept.push_back(i < static_cast<int>(f.size()) ? f[i] : "");
    out += absl::StrJoin(kept, ",") + "\n";
  }
  return out;
}

TEST(SweepTest, GridIsEveryCombinationFirstAxisSlowest) {
  auto sweep = ResolveSweep(Parse(std::string(kBase) + R"pb(
    axes { path: "obstacles.social_force.time_scale" values: [ "0.2", "1" ] }
    axes { name: "gain" path: "planners[0].straight_line.heading_gain"
           values: [ "1", "2", "4" ] }
  )pb"), "grid");
  ASSERT_TRUE(sweep.ok()) << sweep.status();
  ASSERT_EQ(sweep->points.size(), 6u);
  EXPECT_THAT(sweep->columns, ::testing::ElementsAre("time_scale", "gain"));
  EXPECT_EQ(sweep->points[0].folder, "000_time_scale=0.2,gain=1");
  EXPECT_EQ(sweep->points[5].folder, "005_time_scale=1,gain=4");
  EXPECT_DOUBLE_EQ(sweep->points[4].experiment.obstacles().social_force().time_scale(), 1.0);
  EXPECT_DOUBLE_EQ(sweep->points[4].experiment.planners(0).straight_line().heading_gain(), 2.0);
  EXPECT_EQ(sweep->points[4].values, (std::vector<std::string>{"1", "2"}));
}

// A switch candidate `same_as` a row follows the row a sweep changes: the
// points keep the reference, resolved when the runner takes the point.
TEST(SweepTest, AnAxisOverARowReachesTheCandidatesThatNameIt) {
  auto sweep = ResolveSweep(Parse(R"pb(
    name: "refs"
    experiment {
      worlds { name: "small" outdoor { width_m: 10 height_m: 10 } }
      planners { name: "line" straight_line {} }
      planners {
        name: "sw"
        aio { switch { fixed { use: "straight_line" } } candidates { same_as: "line" } }
      }
    }
    axes { name: "gain" path: "planners[0].straight_line.heading_gain" values: [ "1", "3" ] }
  )pb"), "refs");
  ASSERT_TRUE(sweep.ok()) << sweep.status();
  ASSERT_EQ(sweep->points.size(), 2u);
  proto::ExperimentSpec point = sweep->points[1].experiment;
  ASSERT_TRUE(ResolvePlannerReferences(&point, "refs").ok());
  EXPECT_DOUBLE_EQ(point.planners(1).aio().candidates(0).straight_line().heading_gain(), 3.0);
}

// A training spec inline in a sweep may name a `base` as a file does:
// its fields are laid over that file's before the axes apply.
TEST(SweepTest, AnInlineTrainingSpecResolvesItsBase) {
  const std::string base = Tmp("base_train.textproto");
  ASSERT_TRUE(WriteFileAtomic(base, "seed: 5 num_envs: 2 ppo { epochs: 2 learning_rate: 1e-4 }").ok());
  auto sweep = ResolveSweep(Parse(absl::StrCat(R"pb(
    name: "based"
    train { base: ")pb", base, R"pb(" num_envs: 3 ppo { epochs: 4 } }
    axes { path: "ppo.learning_rate" values: [ "1e-3" ] }
  )pb")), "based");
  ASSERT_TRUE(sweep.ok()) << sweep.status();
  ASSERT_EQ(sweep->points.size(), 1u);
  const learning::TrainSpec& t = sweep->points[0].train;
  EXPECT_FALSE(t.has_base());
  EXPECT_EQ(t.seed(), 5u);
  EXPECT_EQ(t.num_envs(), 3);
  EXPECT_EQ(t.ppo().epochs(), 4);
  EXPECT_DOUBLE_EQ(t.ppo().learning_rate(), 1e-3);

  auto missing = ResolveSweep(Parse(R"pb(
    name: "nobase" train { base: "/no/such/train.textproto" }
    axes { path: "seed" values: [ "1" ] }
  )pb"), "nobase.textproto");
  ASSERT_FALSE(missing.ok());
  EXPECT_THAT(std::string(missing.status().message()),
              HasSubstr("nobase.textproto: train: base: \"/no/such/train.textproto\""));
}

TEST(SweepTest, ZipPairsValuesAndReplicatesChangeTheSeed) {
  auto sweep = ResolveSweep(Parse(std::string(kBase) + R"pb(
    combine: ZIP
    replicates: 2
    axes { path: "obstacles.count" values: [ "1", "3" ] }
    axes { path: "timing.episode_time_limit_s" values: [ "10", "30" ] }
  )pb"), "zip");
  ASSERT_TRUE(sweep.ok()) << sweep.status();
  ASSERT_EQ(sweep->points.size(), 4u);  // 2 zipped x 2 replicates
  EXPECT_EQ(sweep->points[3].folder, "003_count=3,episode_time_limit_s=30,r=1");
  EXPECT_EQ(sweep->points[2].experiment.seed(), 3u);
  EXPECT_EQ(sweep->points[3].experiment.seed(), 4u);
  EXPECT_EQ(sweep->points[3].experiment.obstacles().count(), 3);

  auto bad = ResolveSweep(Parse(std::string(kBase) + R"pb(
    combine: ZIP
    axes { path: "obstacles.count" values: [ "1", "3" ] }
    axes { path: "seed" values: [ "1" ] }
  )pb"), "zip.textproto");
  EXPECT_THAT(std::string(bad.status().message()),
              HasSubstr("zip.textproto: combine: ZIP needs axes of equal length"));
}

TEST(SweepTest, ErrorsNameTheAxisThePathAndTheValueBeforeAnythingRuns) {
  auto s = ResolveSweep(Parse(std::string(kBase) + R"pb(
    axes { path: "planners[1].straight_line.heading_gain" values: "2" }
  )pb"), "s.textproto");
  EXPECT_THAT(std::string(s.status().message()),
              HasSubstr("s.textproto: axes[0] (heading_gain): path "
                        "\"planners[1].straight_line.heading_gain\""));
  EXPECT_THAT(std::string(s.status().message()), HasSubstr("past the end of planners"));
  s = ResolveSweep(Parse(std::string(kBase) + R"pb(
    axes { path: "obstacles.count" values: [ "2", "many" ] }
  )pb"), "s.textproto");
  EXPECT_THAT(std::string(s.status().message()), HasSubstr("\"many\""));
  EXPECT_THAT(std::string(s.status().message()), HasSubstr("ObstacleSpec.count"));
  // A value of the right type that the spec's checks refuse, at point 1.
  s = ResolveSweep(Parse(std::string(kBase) + R"pb(
    axes { path: "robot.v_max_mps" values: [ "0.5", "-1" ] }
  )pb"), "s.textproto");
  EXPECT_THAT(std::string(s.status().message()), HasSubstr("point 001_v_max_mps=-1"));
  EXPECT_THAT(std::string(s.status().message()), HasSubstr("v_max_mps"));
  s = ResolveSweep(Parse(R"pb(axes { path: "seed" values: "1" })pb"), "s.textproto");
  EXPECT_THAT(std::string(s.status().message()), HasSubstr("needs a base"));
}

TEST(SweepTest, RunsPointsResumesAndShardsMergeToTheSameTable) {
  auto sweep = ResolveSweep(Parse(std::string(kBase) + R"pb(
    axes { path: "obstacles.count" values: [ "0", "2", "4" ] }
  )pb"), "run");
  ASSERT_TRUE(sweep.ok()) << sweep.status();
  SweepRunOptions whole;
  whole.out_dir = Tmp("whole");
  whole.quiet = true;
  whole.threads = 1;
  ASSERT_TRUE(RunSweep(*sweep, whole).ok());
  auto csv = ReadFileToString(JoinPath(whole.out_dir, "sweep.csv"));
  ASSERT_TRUE(csv.ok());
  const std::vector<std::string> lines = absl::StrSplit(*csv, '\n', absl::SkipEmpty());
  ASSERT_EQ(lines.size(), 4u);  // header + 3 points x 1 cell
  EXPECT_THAT(lines[0], HasSubstr("point,count,planner,map,agents,episodes,success_rate"));
  EXPECT_THAT(lines[3], HasSubstr("002_count=4,4,straight_line,small,4,2,"));
  EXPECT_TRUE(std::filesystem::exists(JoinPath(whole.out_dir, "001_count=2/episodes.csv")));
  EXPECT_TRUE(std::filesystem::exists(JoinPath(whole.out_dir, "points.csv")));
  EXPECT_THAT(FormatSweepTable(*sweep, *csv), HasSubstr("count=4"));

  // A re-run with more episodes continues every point (2 -> 3 each).
  SweepRunOptions more = whole;
  more.episodes = 3;
  ASSERT_TRUE(RunSweep(*sweep, more).ok());
  auto episodes = ReadFileToString(JoinPath(whole.out_dir, "000_count=0/episodes.csv"));
  ASSERT_TRUE(episodes.ok());
  EXPECT_EQ(std::vector<std::string>(absl::StrSplit(*episodes, '\n', absl::SkipEmpty())).size(),
            4u);

  // Two shards, then the merge: the same table as the single run.
  SweepRunOptions shard = whole;
  shard.out_dir = Tmp("sharded");
  shard.shard_count = 2;
  ASSERT_TRUE(RunSweep(*sweep, shard).ok());  // points 0 and 2
  const absl::Status incomplete = WriteSweepCsv(*sweep, shard.out_dir, true);
  EXPECT_THAT(std::string(incomplete.message()), HasSubstr("1 of 3 points not finished (001_count=2)"));
  shard.shard_index = 1;
  ASSERT_TRUE(RunSweep(*sweep, shard).ok());
  ASSERT_TRUE(WriteSweepCsv(*sweep, shard.out_dir, true).ok());
  auto merged = ReadFileToString(JoinPath(shard.out_dir, "sweep.csv"));
  ASSERT_TRUE(merged.ok());
  EXPECT_EQ(WithoutTiming(*merged), WithoutTiming(*csv));

  // One point, as a Slurm array task runs it.
  SweepRunOptions one = whole;
  one.out_dir = Tmp("one");
  one.point = 1;
  ASSERT_TRUE(RunSweep(*sweep, one).ok());
  EXPECT_TRUE(std::filesystem::exists(JoinPath(one.out_dir, "001_count=2/point_done.txt")));
  EXPECT_FALSE(std::filesystem::exists(JoinPath(one.out_dir, "000_count=0")));
}

TEST(SweepTest, TrainingSweepsRunEachPointAndTakeTheLastEvaluation) {
  auto sweep = ResolveSweep(Parse(R"pb(
    name: "lr"
    train {
      seed: 5
      num_envs: 2
      threads: 1
      total_env_steps: 64
      checkpoint_every_updates: 1
      eval_every_updates: 1
      eval_episodes: 1
      ppo { rollout_steps_per_env: 32 minibatch_size: 32 epochs: 1 }
      network {
        scan_branches { conv { channels: 4 kernel: 8 stride: 4 } output_size: 8 }
        policy_hidden: [ 8 ]
        value_hidden: [ 8 ]
      }
      observation { scan_beams: 90 }
      world {
        worlds { outdoor { width_m: 8 height_m: 8 } }
        episode { min_start_goal_distance_m: 2 collision_ends_episode: true }
        timing { episode_time_limit_s: 3 }
        global_planner { astar {} subgoal_lookahead_m: 2.0 }
      }
    }
    axes { path: "ppo.learning_rate" values: [ "1e-4", "1e-3" ] }
  )pb"), "lr");
  ASSERT_TRUE(sweep.ok()) << sweep.status();
  EXPECT_TRUE(sweep->training);
  SweepRunOptions o;
  o.out_dir = Tmp("train_sweep");
  o.quiet = true;
  ASSERT_TRUE(RunSweep(*sweep, o).ok());
  auto csv = ReadFileToString(JoinPath(o.out_dir, "sweep.csv"));
  ASSERT_TRUE(csv.ok());
  const std::vector<std::string> lines = absl::StrSplit(*csv, '\n', absl::SkipEmpty());
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_THAT(lines[0], HasSubstr("point,learning_rate,update,env_steps"));
  EXPECT_THAT(lines[2], HasSubstr("001_learning_rate=1e-3,1e-3,"));
  EXPECT_TRUE(std::filesystem::exists(JoinPath(o.out_dir, "000_learning_rate=1e-4/policy.pb")));
  // Finished trainings are skipped on a re-run: policy untouched.
  auto before = ReadFileToString(JoinPath(o.out_dir, "000_learning_rate=1e-4/metrics.csv"));
  ASSERT_TRUE(RunSweep(*sweep, o).ok());
  auto after = ReadFileToString(JoinPath(o.out_dir, "000_learning_rate=1e-4/metrics.csv"));
  EXPECT_EQ(*before, *after);
}

}  // namespace
}  // namespace aio
