#include "sim/episode_layout.h"

#include <gtest/gtest.h>

#include "sim/start_goal_sampler.h"
#include "sim/test/sim_test_util.h"
#include "sim/world.h"

namespace aio {
namespace {

WorldMap ScenarioMap(const proto::ExperimentSpec& spec) {
  proto::WorldSpec ws;
  ws.mutable_arena_scenario()->set_json_path(
      "data/arena_eval/scenarios/eval_indoor_obs10.json");
  auto map = BuildWorldMap(ws, spec, 1);
  EXPECT_TRUE(map.ok()) << map.status();
  return *map;
}

bool SameLayout(const EpisodeLayout& a, const EpisodeLayout& b) {
  if (a.robot_start.x != b.robot_start.x ||
      a.robot_start.y != b.robot_start.y ||
      a.robot_start.theta != b.robot_start.theta || a.goal != b.goal ||
      a.obstacles.size() != b.obstacles.size()) {
    return false;
  }
  for (size_t i = 0; i < a.obstacles.size(); ++i) {
    const ObstacleLayout &x = a.obstacles[i], &y = b.obstacles[i];
    if (x.position != y.position || x.speed_mps != y.speed_mps ||
        x.radius_m != y.radius_m || x.waypoints != y.waypoints ||
        x.start_delay_s != y.start_delay_s) {
      return false;
    }
  }
  return true;
}

TEST(EpisodeLayoutTest, ScenarioVariesWithinBoundsPerSeed) {
  proto::ExperimentSpec spec;
  spec.mutable_variation()->set_robot_start_jitter_m(0.2);
  spec.mutable_variation()->set_pedestrian_start_delay_max_s(2.0);
  const WorldMap map = ScenarioMap(spec);
  const ArenaScenario& s = *map.scenario;
  auto a = SampleEpisodeLayout(map, spec, 5);
  auto b = SampleEpisodeLayout(map, spec, 5);
  auto c = SampleEpisodeLayout(map, spec, 6);
  ASSERT_TRUE(a.ok() && b.ok() && c.ok());
  EXPECT_TRUE(SameLayout(*a, *b));
  EXPECT_FALSE(SameLayout(*a, *c));
  EXPECT_EQ(a->goal, s.robot_goal);
  EXPECT_LE((a->robot_start.position() - s.robot_position).norm(), 0.2 + 1e-12);
  ASSERT_EQ(a->obstacles.size(), s.agents.size());
  const proto::VariationSpec& v = spec.variation();
  for (size_t i = 0; i < s.agents.size(); ++i) {
    const ObstacleLayout& o = a->obstacles[i];
    EXPECT_LE((o.position - s.agents[i].position).norm(),
              v.pedestrian_start_jitter_m() + 1e-12);
    EXPECT_GE(o.speed_mps,
              s.agents[i].vmax_mps * (1 - v.pedestrian_speed_jitter_frac()));
    EXPECT_LE(o.speed_mps,
              s.agents[i].vmax_mps * (1 + v.pedestrian_speed_jitter_frac()));
    EXPECT_GE(o.start_delay_s, 0.0);
    EXPECT_LE(o.start_delay_s, 2.0);
    EXPECT_EQ(o.motion_model, proto::SOCIAL_FORCE);
    EXPECT_EQ(o.waypoints, s.agents[i].waypoints);
  }
}

TEST(EpisodeLayoutTest, SampledStartGoalReplacesTheFilesPair) {
  proto::ExperimentSpec spec;
  spec.mutable_episode()->set_min_start_goal_distance_m(1.0);
  proto::WorldSpec ws;
  ws.mutable_arena_scenario()->set_json_path(
      "data/arena_eval/scenarios/eval_indoor_obs10.json");
  ws.mutable_arena_scenario()->set_sample_start_goal(true);
  auto built = BuildWorldMap(ws, spec, 1);
  ASSERT_TRUE(built.ok()) << built.status();
  const WorldMap& map = *built;
  const ArenaScenario& s = *map.scenario;
  const FreeSpace space(map.grid, spec.robot().radius_m());
  const double keep_out = spec.episode().start_clearance_m() +
                          spec.robot().radius_m() + s.pedestrian_radius_m;
  double total_distance = 0.0;
  const int kEpisodes = 40;
  for (int seed = 0; seed < kEpisodes; ++seed) {
    auto l = SampleEpisodeLayout(map, spec, seed);
    ASSERT_TRUE(l.ok()) << l.status();
    const Vec2 start = l->robot_start.position();
    EXPECT_NE(start, s.robot_position);
    EXPECT_NE(l->goal, s.robot_goal);
    EXPECT_GE((l->goal - start).norm(), 1.0);
    EXPECT_GE(space.field().Clearance(start), 0.6 - 1e-9);
    EXPECT_GE(space.field().Clearance(l->goal), 0.6 - 1e-9);
    EXPECT_TRUE(space.Connected(start, l->goal));
    ASSERT_EQ(l->obstacles.size(), s.agents.size());
    for (const ObstacleLayout& o : l->obstacles) {
      EXPECT_GE((o.position - start).norm(), keep_out);
      EXPECT_GE((o.position - l->goal).norm(), keep_out);
      EXPECT_EQ(o.motion_model, proto::SOCIAL_FORCE);
    }
    total_distance += (l->goal - start).norm();
    auto again = SampleEpisodeLayout(map, spec, seed);
    ASSERT_TRUE(again.ok());
    EXPECT_TRUE(SameLayout(*l, *again));
  }
  // Uniform pairs on the ~30 m map: much shorter on average than the
  // file's 30.5 m pair.
  EXPECT_GT(total_distance / kEpisodes, 6.0);
  EXPECT_LT(total_distance / kEpisodes, 20.0);
}

TEST(EpisodeLayoutTest, GeneratedMapsGetStartGoalAndObstacles) {
  proto::ExperimentSpec spec;
  spec.mutable_obstacles()->set_count(8);
  spec.mutable_obstacles()->set_motion_model(proto::WAYPOINTS);
  proto::WorldSpec ws;
  ws.mutable_outdoor();
  ws.set_difficulty(0.5);
  auto map = BuildWorldMap(ws, spec, 4);
  ASSERT_TRUE(map.ok()) << map.status();
  EXPECT_EQ(map->name, "outdoor_d0.5");
  const FreeSpace space(map->grid, spec.robot().radius_m());
  for (uint64_t seed = 0; seed < 20; ++seed) {
    auto l = SampleEpisodeLayout(*map, spec, seed);
    ASSERT_TRUE(l.ok()) << l.status();
    ASSERT_EQ(l->obstacles.size(), 8u);
    EXPECT_TRUE(space.Connected(l->robot_start.position(), l->goal));
    for (const ObstacleLayout& o : l->obstacles) {
      EXPECT_GE(o.radius_m, spec.obstacles().radius_min_m());
      EXPECT_LE(o.radius_m, spec.obstacles().radius_max_m());
      EXPECT_GE(space.field().Clearance(o.position), o.radius_m);
      EXPECT_GE((o.position - l->robot_start.position()).norm(),
                spec.episode().start_clearance_m() + 0.3 + o.radius_m);
      EXPECT_EQ(o.waypoints.size(), 3u);
    }
  }
}

class ReplayTest : public testing::NoMujocoWarnings {};

std::vector<float> RunTrace(World* w, int steps) {
  std::vector<float> trace;
  for (int k = 0; k < steps; ++k) {
    w->Step({0.3, 0.8 * std::sin(0.05 * k)});
    trace.push_back(static_cast<float>(w->robot_pose().x));
    trace.push_back(static_cast<float>(w->robot_pose().y));
    for (const DynamicObstacle& o : w->obstacles()) {
      trace.push_back(static_cast<float>(o.position.x()));
    }
    trace.insert(trace.end(), w->scan().ranges.begin(), w->scan().ranges.end());
  }
  return trace;
}

TEST_F(ReplayTest, SameSeedReplaysExactlyDifferentSeedsDiffer) {
  proto::ExperimentSpec spec;
  spec.mutable_lidar()->set_noise_stddev_m(0.01);
  spec.mutable_lidar()->set_dropout_prob(0.01);
  const WorldMap map = ScenarioMap(spec);
  auto l1 = SampleEpisodeLayout(map, spec, 21);
  auto l2 = SampleEpisodeLayout(map, spec, 22);
  ASSERT_TRUE(l1.ok() && l2.ok());
  auto w = World::Create(spec, map.grid, *l1, 21);
  ASSERT_TRUE(w.ok()) << w.status();
  const std::vector<float> first = RunTrace(w->get(), 150);
  ASSERT_TRUE((*w)->Reset(*l1, 21).ok());
  const std::vector<float> again = RunTrace(w->get(), 150);
  EXPECT_EQ(first, again);  // bit-exact, through Reset
  auto fresh = World::Create(spec, map.grid, *l1, 21);
  ASSERT_TRUE(fresh.ok());
  EXPECT_EQ(RunTrace(fresh->get(), 150), first);  // and through Create
  ASSERT_TRUE((*w)->Reset(*l2, 22).ok());
  EXPECT_NE(RunTrace(w->get(), 150), first);
}

}  // namespace
}  // namespace aio
