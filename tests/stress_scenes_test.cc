// The stress suite (data/stress/, experiments/specs/stress.textproto):
// every scene loads in the formats users have, its start and goal are free
// and joined by a global plan, the maps are drawn as documented (door and
// corridor widths), and the "_avoid" worlds make the people avoid the robot.

#include <string>

#include "gtest/gtest.h"
#include "perception/costmap.h"
#include "planning/global/global_planner.h"
#include "proto/experiment_spec.pb.h"
#include "proto/spec_conversions.h"
#include "proto/text_spec.h"
#include "sim/episode_layout.h"
#include "sim/world_map.h"

namespace aio {
namespace {

proto::ExperimentSpec StressSpec() {
  proto::ExperimentSpec spec;
  const absl::Status read =
      ReadTextSpecFile("experiments/specs/stress.textproto", &spec);
  EXPECT_TRUE(read.ok()) << read;
  ResolveSpecDefaults(&spec);
  return spec;
}

// Free cells in the map column at x (m), between y0 and y1, in metres.
double FreeRunAcross(const OccupancyGrid& g, double x, double y0, double y1) {
  const int c = static_cast<int>(x / g.resolution_m);
  int free_cells = 0;
  for (int r = static_cast<int>(y0 / g.resolution_m);
       r < static_cast<int>(y1 / g.resolution_m); ++r) {
    free_cells += g.occupied[g.Index(c, r)] == 0;
  }
  return free_cells * g.resolution_m;
}

TEST(StressScenesTest, EveryWorldLoadsAndHasAPlanFromStartToGoal) {
  const proto::ExperimentSpec spec = StressSpec();
  ASSERT_EQ(spec.worlds_size(), 22);  // 11 scenes x {ignoring, avoiding}
  planning::GlobalPlannerConfig astar;
  astar.mutable_astar();
  auto planner = GlobalPlanner::Create(astar);
  ASSERT_TRUE(planner.ok());
  for (const proto::WorldSpec& w : spec.worlds()) {
    SCOPED_TRACE(w.name());
    auto map = BuildWorldMap(w, spec, spec.seed());
    ASSERT_TRUE(map.ok()) << map.status();
    ASSERT_TRUE(map->scenario.has_value());
    EXPECT_FALSE(map->scenario->agents.empty());
    const bool avoid = w.name().find("_avoid") != std::string::npos;
    for (const ArenaAgent& a : map->scenario->agents) {
      EXPECT_DOUBLE_EQ(a.force_factor_robot, avoid ? 2.0 : 0.0);
    }
    auto costmap = Costmap::Create(map->grid, spec.perception());
    ASSERT_TRUE(costmap.ok());
    for (uint64_t seed = 0; seed < 3; ++seed) {
      auto layout = SampleEpisodeLayout(*map, spec, seed);
      ASSERT_TRUE(layout.ok()) << layout.status();
      const Vec2 g = layout->goal;
      const GlobalPlanResult plan =
          (*planner)->Plan(*costmap, layout->robot_start, Pose2{g.x(), g.y(), 0.0});
      EXPECT_TRUE(plan.ok()) << plan.detail;
      EXPECT_GT(PathLength(plan.path), 5.0);
    }
  }
}

TEST(StressScenesTest, DoorsAndCorridorsHaveTheirStatedWidths) {
  const proto::ExperimentSpec spec = StressSpec();
  auto width_of = [&](const std::string& scene, double x, double y0, double y1) {
    proto::WorldSpec w;
    w.mutable_arena_scenario()->set_json_path("data/stress/scenarios/" + scene + ".json");
    auto map = BuildWorldMap(w, spec, 1);
    EXPECT_TRUE(map.ok()) << map.status();
    return map.ok() ? FreeRunAcross(map->grid, x, y0, y1) : 0.0;
  };
  // The dividing wall at x = 6 m, border cells excluded.
  EXPECT_NEAR(width_of("door_090", 6.0, 0.2, 7.8), 0.9, 0.051);
  EXPECT_NEAR(width_of("door_100", 6.0, 0.2, 7.8), 1.0, 0.051);
  EXPECT_NEAR(width_of("door_120", 6.0, 0.2, 7.8), 1.2, 0.051);
  // Across the corridor away from the niche, and across it at the niche.
  EXPECT_NEAR(width_of("corridor_160", 4.0, 0.2, 3.8), 1.6, 0.051);
  EXPECT_NEAR(width_of("corridor_200", 4.0, 0.2, 4.2), 2.0, 0.051);
  EXPECT_NEAR(width_of("corridor_160", 8.5, 0.2, 3.8), 1.6 + 1.0, 0.11);
  // niche_160: the corridor from x 4, its niche at x 7.4-8.6, the lobby
  // behind the start as high as the map.
  EXPECT_NEAR(width_of("niche_160", 6.0, 0.2, 4.2), 1.6, 0.051);
  EXPECT_NEAR(width_of("niche_160", 8.0, 0.2, 4.2), 1.6 + 1.0, 0.11);
  EXPECT_NEAR(width_of("niche_160", 2.0, 0.2, 4.2), 4.0, 0.051);
  // The office hallway, between two doors.
  EXPECT_NEAR(width_of("office", 6.0 - 0.5, 4.25, 6.75), 2.4, 0.051);
}

}  // namespace
}  // namespace aio
