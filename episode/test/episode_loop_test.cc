// EpisodeLoop's time limit: fixed, or scaled per episode by the shortest
// path so that scenes of any size are judged alike; the people's future it
// foresees for a planner (ForeseePeople) is where they then walk.

#include <memory>
#include <optional>
#include <vector>

#include "episode/episode_loop.h"
#include "planning/switch/world_lookahead.h"
#include "gtest/gtest.h"
#include "perception/costmap.h"
#include "planning/local/test_support/planner_scene.h"
#include "proto/spec_conversions.h"
#include "proto/text_spec.h"

namespace aio {
namespace {

// A 20 m x 6 m room with walls round it.
WorldMap Room() {
  WorldMap map;
  map.name = "room";
  map.grid = test_support::MakeEmptyGrid(200, 60, 0.1, /*walls_on_border=*/true);
  return map;
}

EpisodeLayout Route(double length_m) {
  EpisodeLayout layout;
  layout.robot_start = Pose2{1.5, 3.0, 0.0};
  layout.goal = Vec2(1.5 + length_m, 3.0);
  return layout;
}

// An episode loop in Room() under the spec `text` (its defaults resolved);
// the loop points into it, so it stays where it is made.
struct RoomLoop {
  proto::ExperimentSpec spec;
  WorldMap map = Room();
  std::optional<Costmap> costmap;
  std::unique_ptr<EpisodeLoop> loop;
};
std::unique_ptr<RoomLoop> MakeRoomLoop(const std::string& text) {
  auto r = std::make_unique<RoomLoop>();
  EXPECT_TRUE(ParseTextSpec(text, "episode_loop_test", &r->spec).ok()) << text;
  ResolveSpecDefaults(&r->spec);
  absl::StatusOr<Costmap> costmap = Costmap::Create(r->map.grid, r->spec.perception());
  EXPECT_TRUE(costmap.ok()) << costmap.status();
  if (!costmap.ok()) return r;
  r->costmap = *std::move(costmap);
  absl::StatusOr<std::unique_ptr<EpisodeLoop>> loop =
      EpisodeLoop::Create(r->spec, &r->map, &*r->costmap);
  EXPECT_TRUE(loop.ok()) << loop.status();
  if (loop.ok()) r->loop = *std::move(loop);
  return r;
}

double LimitFor(const std::string& timing, double route_m) {
  const std::unique_ptr<RoomLoop> r =
      MakeRoomLoop("timing { " + timing + " } robot { v_max_mps: 0.5 }");
  if (r->loop == nullptr) return -1.0;
  EXPECT_TRUE(r->loop->Reset(Route(route_m), 1).ok());
  return r->loop->time_limit_s();
}

TEST(EpisodeLoopTest, FixedTimeLimitByDefault) {
  EXPECT_DOUBLE_EQ(LimitFor("episode_time_limit_s: 77", 5.0), 77.0);
  EXPECT_DOUBLE_EQ(LimitFor("episode_time_limit_s: 77", 15.0), 77.0);
}

TEST(EpisodeLoopTest, PathScaledTimeLimitGrowsWithTheRoute) {
  const std::string timing =
      "episode_time_limit_s: 77 time_limit_path_factor: 2 time_limit_floor_s: 10";
  // A straight free route: the A* path is the straight line (grid
  // discretisation adds at most a few centimetres).
  EXPECT_NEAR(LimitFor(timing, 5.0), 10.0 + 2.0 * 5.0 / 0.5, 0.5);
  EXPECT_NEAR(LimitFor(timing, 15.0), 10.0 + 2.0 * 15.0 / 0.5, 0.5);
}

TEST(EpisodeLoopTest, TimeoutComesAtThePathScaledLimit) {
  const std::unique_ptr<RoomLoop> r =
      MakeRoomLoop("timing { time_limit_path_factor: 0.1 time_limit_floor_s: 1 }");
  ASSERT_NE(r->loop, nullptr);
  EpisodeLoop* loop = r->loop.get();
  ASSERT_TRUE(loop->Reset(Route(6.0), 1).ok());
  const double limit = loop->time_limit_s();  // 1 + 0.1 * 6 / 0.3 = 3 s
  EXPECT_NEAR(limit, 3.0, 0.1);
  int steps = 0;
  while (!loop->done() && steps < 1000) {
    loop->Act(Twist{0.0, 0.0});  // standing still
    ++steps;
  }
  EXPECT_EQ(loop->tracker().outcome(), EpisodeOutcome::kTimeout);
  EXPECT_NEAR(loop->tracker().time_s(), limit, 0.11);
}

// Stands, and at its first call asks the world where the people will be.
class ForeseeingProbe : public LocalPlanner {
 public:
  ForeseeingProbe() : LocalPlanner("probe", RobotModel()) {}
  std::unique_ptr<LocalPlanner> Clone() const override {
    return std::make_unique<ForeseeingProbe>(*this);
  }
  std::optional<absl::StatusOr<ForeseenPeople>> foreseen;

 private:
  LocalPlanResult DoPlan(const LocalPlanInput& input) override {
    if (!foreseen) foreseen = input.lookahead->ForeseePeople(3.0);
    return LocalPlanResult();
  }
};

TEST(EpisodeLoopTest, ForeseenPeopleWalkAsForeseen) {
  const std::unique_ptr<RoomLoop> r = MakeRoomLoop("");
  ASSERT_NE(r->loop, nullptr);
  EpisodeLoop* loop = r->loop.get();
  EpisodeLayout layout = Route(6.0);
  // Two people walking at each other across the room (social forces
  // between them), both in the robot's way.
  for (int i = 0; i < 2; ++i) {
    ObstacleLayout person;
    person.motion_model = proto::SOCIAL_FORCE;
    person.speed_mps = 1.0;
    person.position = Vec2(i == 0 ? 4.0 : 9.0, 2.9 + 0.2 * i);
    person.waypoints = {Vec2(i == 0 ? 9.0 : 4.0, 3.0), person.position};
    layout.obstacles.push_back(person);
  }
  ASSERT_TRUE(loop->Reset(layout, 1).ok());
  ForeseeingProbe probe;
  std::vector<std::vector<DynamicObstacle>> walked = {loop->world().obstacles()};
  for (int k = 0; k < 30; ++k) {
    ASSERT_TRUE(loop->Step(probe).ok());
    walked.push_back(loop->world().obstacles());
  }
  ASSERT_TRUE(probe.foreseen.has_value());
  ASSERT_TRUE(probe.foreseen->ok()) << probe.foreseen->status();
  const ForeseenPeople& f = **probe.foreseen;
  EXPECT_DOUBLE_EQ(f.period_s, r->spec.timing().control_period_s());
  ASSERT_EQ(f.at.size(), 31u);  // now and 3 s at 10 Hz
  for (size_t k = 0; k < f.at.size(); ++k) {
    ASSERT_EQ(f.at[k].size(), 2u);
    for (int i = 0; i < 2; ++i) {
      EXPECT_NEAR((f.at[k][i] - walked[k][i].position).norm(), 0.0, 1e-9)
          << "period " << k << " person " << i;
    }
  }
  EXPECT_GT((f.at.back()[0] - f.at.front()[0]).norm(), 1.0);  // they walked
}

}  // namespace
}  // namespace aio
