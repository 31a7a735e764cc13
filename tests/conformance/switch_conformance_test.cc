// The conformance suite every planner switch passes, driven through the
// episode loop (so the oracle has its world): a switching planner over two
// candidates ("a": straight line, "b": DWA) on an original arena scenario.
// Checks, for every switch kind:
//  - every control step is driven by one of the candidates, and only that
//    candidate is called (Plan call counts; the oracle's rollouts run on
//    copies);
//  - the driver changes only at decisions (every 0.5 s);
//  - every command is finite and within the velocity limits, also on the
//    step right after a switch (a candidate switched back in after a pause);
//  - the same seed gives the same choices and trajectory;
//  - the usage shares sum to 1.
// ADDING A SWITCH: add its config text to kSwitches below.

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"
#include "episode/episode_loop.h"
#include "gtest/gtest.h"
#include "perception/costmap.h"
#include "planning/local/local_planner_registry.h"
#include "planning/switch/switching_planner.h"
#include "proto/spec_conversions.h"
#include "proto/text_spec.h"
#include "sim/world_map.h"

namespace aio {
namespace {

constexpr char kWorld[] = R"pb(
  seed: 3
  worlds {
    arena_scenario {
      json_path: "data/arena_eval/scenarios/eval_outdoor_obs10.json"
      sample_start_goal: true
    }
  }
  episode { min_start_goal_distance_m: 6 }
  timing { episode_time_limit_s: 30 }
  global_planner { astar {} replan_period_s: 1.0 subgoal_lookahead_m: 3.5 }
)pb";

const char* const kSwitches[] = {
    "fixed { use: \"b\" }",
    "random {}",
    "rule { rules { all_of { feature: NEAREST_DYNAMIC_M op: LESS_EQUAL "
    "threshold: 2.5 } use: \"b\" } otherwise: \"a\" }",
    "oracle { horizon_s: 1.5 }",
};

struct Trace {
  std::vector<std::string> drivers;
  std::vector<std::string> poses;
  std::string usage;
  int switches = 0;
};

class SwitchConformance : public ::testing::TestWithParam<const char*> {
 protected:
  void SetUp() override {
    ASSERT_TRUE(ParseTextSpec(kWorld, "switch_conformance", &spec_).ok());
    ResolveSpecDefaults(&spec_);
    auto map = BuildWorldMap(spec_.worlds(0), spec_, 1);
    ASSERT_TRUE(map.ok()) << map.status();
    map_ = std::make_unique<WorldMap>(std::move(*map));
    auto costmap = Costmap::Create(map_->grid, spec_.perception());
    ASSERT_TRUE(costmap.ok());
    costmap_ = std::make_unique<Costmap>(std::move(*costmap));
  }

  std::unique_ptr<LocalPlanner> MakeSwitchingPlanner() {
    proto::LocalPlannerConfig config;
    const std::string text = absl::StrCat(
        "aio { switch { ", GetParam(),
        " } candidates { name: \"a\" straight_line {} } candidates { name: "
        "\"b\" dwa {} } }");
    EXPECT_TRUE(ParseTextSpec(text, "switch", &config).ok()) << text;
    auto planner = CreateLocalPlanner(config, RobotModelFromSpec(spec_.robot()));
    EXPECT_TRUE(planner.ok()) << planner.status();
    return planner.ok() ? std::move(*planner) : nullptr;
  }

  // Runs episode `seed` for at most `steps` control steps, checking every
  // step; returns what it saw.
  Trace Run(uint64_t seed, int steps) {
    Trace t;
    std::unique_ptr<LocalPlanner> planner = MakeSwitchingPlanner();
    if (planner == nullptr) return t;
    auto& sw = static_cast<SwitchingPlanner&>(*planner);
    auto loop = EpisodeLoop::Create(spec_, map_.get(), costmap_.get());
    EXPECT_TRUE(loop.ok());
    auto layout = (*loop)->SampleLayout(seed);
    EXPECT_TRUE(layout.ok()) << layout.status();
    EXPECT_TRUE((*loop)->Reset(*layout, seed, {planner.get()}).ok());
    const RobotModel robot = RobotModelFromSpec(spec_.robot());
    std::string previous;
    for (int k = 0; k < steps && !(*loop)->done(); ++k) {
      std::vector<int64_t> calls_before;
      for (const auto& c : sw.candidates()) calls_before.push_back(c->calls());
      auto step = (*loop)->Step(*planner);
      EXPECT_TRUE(step.ok()) << step.status();
      if (!step.ok()) break;
      const std::string driver(step->result.driven_by);
      EXPECT_TRUE(driver == "a" || driver == "b") << driver;
      const int active = sw.active();
      EXPECT_EQ(sw.candidates()[active]->name(), driver);
      for (int i = 0; i < 2; ++i) {
        EXPECT_EQ(sw.candidates()[i]->calls() - calls_before[i], i == active)
            << "step " << k << ": candidate " << i << " called wrongly";
      }
      if (!previous.empty() && driver != previous) {
        EXPECT_EQ(k % 5, 0) << "switched between decisions at step " << k;
      }
      const Twist& cmd = step->result.command;
      EXPECT_TRUE(std::isfinite(cmd.v) && std::isfinite(cmd.w));
      EXPECT_LE(cmd.v, robot.v_max_mps + 1e-9);
      EXPECT_GE(cmd.v, robot.v_min_mps - 1e-9);
      EXPECT_LE(std::abs(cmd.w), robot.w_max_radps + 1e-9);
      previous = driver;
      t.drivers.push_back(driver);
      const Pose2 p = (*loop)->world().robot_pose();
      t.poses.push_back(absl::StrCat(p.x, ",", p.y, ",", p.theta));
    }
    t.usage = (*loop)->UsageString();
    t.switches = (*loop)->switches();
    EXPECT_EQ(t.switches, sw.switches());
    return t;
  }

  proto::ExperimentSpec spec_;
  std::unique_ptr<WorldMap> map_;
  std::unique_ptr<Costmap> costmap_;
};

TEST_P(SwitchConformance, DrivesOnlyTheChosenCandidateWithinLimits) {
  const Trace t = Run(11, 150);
  EXPECT_GE(t.drivers.size(), 50u);
}

TEST_P(SwitchConformance, SameSeedSameChoices) {
  const Trace first = Run(12, 100);
  const Trace second = Run(12, 100);
  EXPECT_EQ(first.drivers, second.drivers);
  EXPECT_EQ(first.poses, second.poses);
}

TEST_P(SwitchConformance, UsageSharesSumToOne) {
  const Trace t = Run(13, 100);
  double sum = 0.0;
  for (absl::string_view entry : absl::StrSplit(t.usage, ';')) {
    const std::vector<std::string> kv = absl::StrSplit(entry, ':');
    ASSERT_EQ(kv.size(), 2u) << t.usage;
    double share = 0.0;
    ASSERT_TRUE(absl::SimpleAtod(kv[1], &share)) << t.usage;
    sum += share;
  }
  EXPECT_NEAR(sum, 1.0, 1e-3) << t.usage;
}

INSTANTIATE_TEST_SUITE_P(AllSwitches, SwitchConformance,
                         ::testing::ValuesIn(kSwitches));

// The random switch really switches (so the checks above see candidates
// switched back in after a pause), and other seeds give other choices.
class RandomSwitchConformance : public SwitchConformance {};
TEST_P(RandomSwitchConformance, SwitchesAndDependsOnTheSeed) {
  const Trace a = Run(21, 100);
  const Trace b = Run(22, 100);
  EXPECT_GE(a.switches, 3);
  EXPECT_NE(a.drivers, b.drivers);
}
INSTANTIATE_TEST_SUITE_P(Random, RandomSwitchConformance,
                         ::testing::Values("random {}"));

}  // namespace
}  // namespace aio
