// Every experiment spec shipped in experiments/specs loads as the `run`
// binary would use it: it parses, validates, every world builds, episode
// layouts sample, and every planner it names can be created; every
// training spec (train_*) parses, validates, and its first environment
// builds (maps, candidates) and starts an episode.

#include <algorithm>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "google/protobuf/util/message_differencer.h"
#include "gtest/gtest.h"
#include "learning/env/nav_env.h"
#include "experiments/sweep_runner.h"
#include "experiments/sweep_spec.pb.h"
#include "learning/trainer.h"
#include "planning/local/local_planner_registry.h"
#include "proto/experiment_spec.pb.h"
#include "proto/experiment_spec_validation.h"
#include "proto/planner_references.h"
#include "proto/spec_conversions.h"
#include "proto/text_spec.h"
#include "sim/episode_layout.h"
#include "sim/world_map.h"

namespace aio {
namespace {

class ShippedSpecTest : public testing::TestWithParam<std::string> {};

TEST_P(ShippedSpecTest, LoadsBuildsWorldsAndPlanners) {
  const std::string path = "experiments/specs/" + GetParam() + ".textproto";
  proto::ExperimentSpec spec;
  const absl::Status read = ReadTextSpecFile(path, &spec);
  ASSERT_TRUE(read.ok()) << read;
  const absl::Status refs = ResolvePlannerReferences(&spec, path);
  ASSERT_TRUE(refs.ok()) << refs;
  const absl::Status valid = ValidateExperimentSpec(spec, path);
  ASSERT_TRUE(valid.ok()) << valid;
  ASSERT_GT(spec.worlds_size(), 0);
  ASSERT_GT(spec.planners_size(), 0);
  for (int i = 0; i < spec.worlds_size(); ++i) {
    auto map = BuildWorldMap(spec.worlds(i), spec, spec.seed());
    ASSERT_TRUE(map.ok()) << path << " worlds[" << i << "]: " << map.status();
    for (uint64_t seed = 0; seed < 3; ++seed) {
      auto layout = SampleEpisodeLayout(*map, spec, seed);
      EXPECT_TRUE(layout.ok()) << path << " worlds[" << i << "]: "
                               << layout.status();
    }
  }
  for (const proto::LocalPlannerConfig& config : spec.planners()) {
    auto planner =
        CreateLocalPlanner(config, RobotModelFromSpec(spec.robot()));
    EXPECT_TRUE(planner.ok()) << path << ": " << planner.status();
  }
}

const std::vector<std::string>& ExperimentSpecs() {
  static const auto* names = new std::vector<std::string>{
      "default", "arena_eval_teb", "arena_eval_mpc", "arena_eval_dwa", "arena_eval_drl",
      "arena_eval_rlca", "arena_eval_cadrl", "arena_aio_protocol", "arena_eval_aio",
      "arena_eval_aio_fast", "arena_eval_aio_learned", "arena_eval_aio_unfiltered",
      "arena_eval_aio_recovery", "soak", "stress", "stress_give_way"};
  return *names;
}

const std::vector<std::string>& TrainSpecs() {
  static const auto* names = new std::vector<std::string>{
      "train_drl", "train_drl_finetune", "train_drl_protocol", "train_drl_protocol_finetune",
      "train_rlca", "train_cadrl", "train_aio", "train_aio_safe", "train_aio_wide_safe",
      "train_aio_paper", "train_drl_crowd", "train_rlca_crowd", "train_aio_drl_crowd",
      "train_aio_stress", "train_aio_stress_rule", "train_aio_stress_goal4",
      "train_aio_stress_social"};
  return *names;
}

// Every file in experiments/specs is one of the lists, so a new spec is
// checked once it ships.
TEST(ShippedSpecsTest, EverySpecFileIsChecked) {
  std::vector<std::string> listed = ExperimentSpecs();
  listed.insert(listed.end(), TrainSpecs().begin(), TrainSpecs().end());
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator("experiments/specs")) {
    if (e.path().extension() != ".textproto") continue;
    ++files;
    const std::string name = e.path().stem().string();
    EXPECT_NE(std::find(listed.begin(), listed.end(), name), listed.end())
        << "experiments/specs/" << name << ".textproto is not in shipped_specs_test's lists";
  }
  EXPECT_GT(files, 20);
}

INSTANTIATE_TEST_SUITE_P(Specs, ShippedSpecTest, testing::ValuesIn(ExperimentSpecs()));

// The README's switch table is run by arena_eval_aio_learned; its rows were
// measured from arena_eval_aio_recovery. Both specs must give the same
// episodes: the same world, rules and seeds, and every row they share
// configured alike (random and oracle are arena_eval_aio_learned's own).
TEST(ShippedSpecs, SwitchTableSpecMatchesTheRecoverySpecItsRowsRanFrom) {
  proto::ExperimentSpec table, recovery;
  ASSERT_TRUE(ReadTextSpecFile(
      "experiments/specs/arena_eval_aio_learned.textproto", &table).ok());
  ASSERT_TRUE(ReadTextSpecFile(
      "experiments/specs/arena_eval_aio_recovery.textproto", &recovery).ok());
  std::map<std::string, const proto::LocalPlannerConfig*> recovery_rows;
  for (const proto::LocalPlannerConfig& row : recovery.planners()) {
    recovery_rows[row.name()] = &row;
  }
  int shared = 0;
  for (const proto::LocalPlannerConfig& row : table.planners()) {
    auto it = recovery_rows.find(row.name());
    if (it == recovery_rows.end()) {
      EXPECT_TRUE(row.has_aio() && (row.aio().switch_().has_random() ||
                                    row.aio().switch_().has_oracle()))
          << row.name() << " is in neither spec's shared rows";
      continue;
    }
    ++shared;
    EXPECT_TRUE(google::protobuf::util::MessageDifferencer::Equals(
        row, *it->second)) << row.name() << " differs between the specs";
  }
  EXPECT_EQ(shared, 8);
  proto::ExperimentSpec table_world = table, recovery_world = recovery;
  table_world.clear_planners();
  table_world.clear_name();
  recovery_world.clear_planners();
  recovery_world.clear_name();
  EXPECT_TRUE(google::protobuf::util::MessageDifferencer::Equals(
      table_world, recovery_world))
      << "arena_eval_aio_learned's world, rules or seeds differ from "
         "arena_eval_aio_recovery's";
}

class ShippedTrainSpecTest : public testing::TestWithParam<std::string> {};

TEST_P(ShippedTrainSpecTest, LoadsAndStartsAnEpisode) {
  const std::string path = "experiments/specs/" + GetParam() + ".textproto";
  learning::TrainSpec spec;
  const absl::Status read = ReadTextSpecFile(path, &spec);
  ASSERT_TRUE(read.ok()) << read;
  const absl::Status valid = ValidateTrainSpec(spec);
  ASSERT_TRUE(valid.ok()) << path << ": " << valid;
  auto env = NavEnv::Create(spec, 0);
  ASSERT_TRUE(env.ok()) << path << ": " << env.status();
  const absl::Status reset = (*env)->Reset(0, 0);
  EXPECT_TRUE(reset.ok()) << path << ": " << reset;
}

INSTANTIATE_TEST_SUITE_P(TrainSpecs, ShippedTrainSpecTest, testing::ValuesIn(TrainSpecs()));

// Every shipped sweep resolves: its base loads, every axis path and value
// applies, and every point's spec passes the runner's checks.
class ShippedSweepTest : public testing::TestWithParam<std::string> {};

TEST_P(ShippedSweepTest, ResolvesEveryPoint) {
  const std::string path = "experiments/sweeps/" + GetParam() + ".textproto";
  experiments::SweepSpec spec;
  const absl::Status read = ReadTextSpecFile(path, &spec);
  ASSERT_TRUE(read.ok()) << read;
  auto sweep = ResolveSweep(spec, path);
  ASSERT_TRUE(sweep.ok()) << sweep.status();
  EXPECT_GT(sweep->points.size(), 1u);
}

INSTANTIATE_TEST_SUITE_P(Sweeps, ShippedSweepTest, testing::Values("pedestrian_speed"));

}  // namespace
}  // namespace aio
