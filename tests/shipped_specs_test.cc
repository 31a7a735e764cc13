// Every experiment spec shipped in experiments/specs loads as the `run`
// binary would use it: it parses, validates, every world builds, episode
// layouts sample, and every planner it names can be created. (The train_*
// specs are TrainSpecs, checked by learning's own tests.)

#include <string>
#include <vector>

#include "gtest/gtest.h"
#include "planning/local/local_planner_registry.h"
#include "proto/experiment_spec.pb.h"
#include "proto/experiment_spec_validation.h"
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

INSTANTIATE_TEST_SUITE_P(
    Specs, ShippedSpecTest,
    testing::Values("default", "arena_eval_teb", "arena_eval_mpc",
                    "arena_eval_dwa", "arena_eval_drl", "arena_eval_rlca",
                    "arena_eval_cadrl", "arena_aio_protocol"));

}  // namespace
}  // namespace aio
