// PeoplePrediction: velocity held for hold_s, then standing; a person seen
// turning back is predicted to turn at the same place again, and only on
// their own line.

#include "planning/local/common/people_prediction.h"

#include <cmath>
#include <vector>

#include "gtest/gtest.h"

namespace aio {
namespace {

DynamicObstacle Walker(double x, double y, double vx) {
  DynamicObstacle p;
  p.position = Vec2(x, y);
  p.velocity = Vec2(vx, 0.0);
  return p;
}

TEST(PeoplePredictionTest, PacingPersonTurnsWhereTheyTurnedBefore) {
  constexpr double kHold = 6.0;
  PeoplePrediction prediction(kHold, /*remember_turns=*/true);
  // Unseen turning: walks on for hold_s, then stands.
  std::vector<DynamicObstacle> people = {Walker(7.0, 4.0, 0.5)};
  EXPECT_NEAR(prediction.Predict(people, 0, 2.0).x(), 8.0, 1e-9);
  EXPECT_NEAR(prediction.Predict(people, 0, 100.0).x(), 7.0 + 0.5 * kHold, 1e-9);
  // Seen walking to x = 9 and back.
  prediction.Remember({Walker(8.9, 4.0, 0.5)}, 0.1);
  prediction.Remember({Walker(9.0, 4.0, -0.5)}, 0.2);
  ASSERT_EQ(prediction.turns(0).size(), 1u);
  EXPECT_NEAR(prediction.turns(0)[0].x(), 9.0, 1e-9);
  people = {Walker(7.0, 4.0, 0.5)};
  // 2 m to the turn, 2 m back: where it started, 8 s on.
  EXPECT_NEAR(prediction.Predict(people, 0, 8.0).x(), 7.0, 1e-9);
  EXPECT_NEAR(prediction.Predict(people, 0, 6.0).x(), 8.0, 1e-9);
  // Walking the other way, away from the turn: on as before.
  people = {Walker(7.0, 4.0, -0.5)};
  EXPECT_NEAR(prediction.Predict(people, 0, 4.0).x(), 5.0, 1e-9);
  // Someone else's line does not pass the turn.
  people = {Walker(7.0, 6.0, 0.5)};
  EXPECT_NEAR(prediction.Predict(people, 0, 8.0).x(), 7.0 + 0.5 * kHold, 1e-9);
  // A new episode forgets.
  prediction.Reset();
  EXPECT_TRUE(prediction.turns(0).empty());
}

TEST(PeoplePredictionTest, SlowedDownAtATurnWalksBackTheWayTheyCame) {
  PeoplePrediction prediction(6.0, /*remember_turns=*/true);
  // Pacing between x = 5 and x = 9, now walking up to 9 again.
  double time = 0.0;
  for (const DynamicObstacle& seen : {Walker(8.9, 4.0, 0.5), Walker(9.0, 4.0, -0.5),
                                      Walker(5.0, 4.0, -0.5), Walker(5.0, 4.0, 0.5),
                                      Walker(8.8, 4.0, 0.5)}) {
    prediction.Remember({seen}, time += 0.1);
  }
  ASSERT_EQ(prediction.turns(0).size(), 2u);
  // Slowed down at 9 (0.1 m/s, below walking): back towards 5 at 0.5 m/s,
  // and at 5 back again.
  std::vector<DynamicObstacle> people = {Walker(9.0, 4.0, 0.1)};
  prediction.Remember(people, 1.0);
  EXPECT_NEAR(prediction.Predict(people, 0, 4.0).x(), 7.0, 1e-9);
  EXPECT_NEAR(prediction.Predict(people, 0, 10.0).x(), 6.0, 1e-9);
  // Slow anywhere else: velocity held.
  people = {Walker(7.0, 4.0, 0.1)};
  EXPECT_NEAR(prediction.Predict(people, 0, 4.0).x(), 7.4, 1e-9);
}

// Someone who stood when first seen and then walked off started from a
// turning point; with the map, a wall met within hold_s is one too.
TEST(PeoplePredictionTest, TurnsWhereTheyStartedAndAtWalls) {
  PeoplePrediction prediction(6.0, /*remember_turns=*/true);
  prediction.Remember({Walker(9.0, 4.0, 0.0)}, 0.5);
  prediction.Remember({Walker(8.9, 4.0, -0.5)}, 0.6);
  ASSERT_EQ(prediction.turns(0).size(), 1u);
  EXPECT_NEAR(prediction.turns(0)[0].x(), 9.0, 1e-9);
  // Back at x = 7 walking to 9: turns 0.5 m short of it (the waypoint
  // radius) 3 s on, then walks back.
  std::vector<DynamicObstacle> people = {Walker(7.0, 4.0, 0.5)};
  EXPECT_NEAR(prediction.Predict(people, 0, 3.0).x(), 8.5, 1e-9);
  bool foreseen = false;
  prediction.Predict(people, 0, &foreseen);
  EXPECT_TRUE(foreseen);  // a turn of theirs ahead
  EXPECT_NEAR(prediction.Predict(people, 0, 6.0).x(), 7.0, 1e-9);

  // A 10 m room (0.1 m cells, walls on the border): someone walking at
  // 0.5 m/s towards the wall at x = 10 from x = 8 turns short of it.
  OccupancyGrid grid;
  grid.width = 100;
  grid.height = 80;
  grid.resolution_m = 0.1;
  grid.occupied.assign(grid.width * grid.height, 0);
  for (int j = 0; j < grid.height; ++j) grid.occupied[grid.Index(grid.width - 1, j)] = 1;
  absl::StatusOr<Costmap> map = Costmap::Create(grid, perception::PerceptionConfig());
  ASSERT_TRUE(map.ok()) << map.status();
  PeoplePrediction walls(6.0, /*remember_turns=*/false);
  walls.SetMap(&*map);
  people = {Walker(8.0, 4.0, 0.5)};
  const PeoplePrediction::Track track = walls.Predict(people, 0);
  ASSERT_GE(track.size(), 3u);
  EXPECT_GT(track[1].second.x(), 9.0);  // near the wall (radius 0.3 + 0.1 off it)
  EXPECT_LT(track[1].second.x(), 9.6);
  EXPECT_LT(walls.Predict(people, 0, 8.0).x(), track[1].second.x() - 1.0);  // on the way back
  // Walking away from it: on for hold_s, then standing.
  people = {Walker(8.0, 4.0, -0.5)};
  EXPECT_NEAR(walls.Predict(people, 0, 10.0).x(), 5.0, 1e-9);
}

// Someone pacing between the waypoints x = 3 and 9 at 0.5 m/s as the
// simulated people do: standing 1 s at x = 9 first (their start delay),
// turning 0.5 m short of each waypoint without standing, so walking
// 9 -> 3.5, then 3.5 <-> 8.5 (10 s a leg); watched at 10 Hz: where they
// are at time t.
DynamicObstacle Pacer(double t) {
  constexpr double kStand = 1.0, kFirstLeg = 11.0, kLeg = 10.0;
  double u = t - kStand;
  if (u < 0.0) return Walker(9.0, 4.0, 0.0);
  if (u < kFirstLeg) return Walker(9.0 - 0.5 * u, 4.0, -0.5);
  u = std::fmod(u - kFirstLeg, 2.0 * kLeg);
  if (u < kLeg) return Walker(3.5 + 0.5 * u, 4.0, 0.5);
  return Walker(8.5 - 0.5 * (u - kLeg), 4.0, -0.5);
}

TEST(PeoplePredictionTest, ReplaysWhatTheyDidBefore) {
  PeoplePrediction prediction(6.0, /*remember_turns=*/true, /*replay_history=*/true);
  // On the way back, first time round (t = 16: from 3.5 towards 9, at
  // x = 5.5): their walk retraced backwards, so 6 s on they are at 8.5,
  // not standing 6 s on -- and there they turn (0.5 m short of where they
  // stood when first seen), without the stand, off again towards 3.
  double t = 0.0;
  for (; t < 16.0 - 1e-9; t += 0.1) prediction.Remember({Pacer(t)}, t);
  std::vector<DynamicObstacle> now = {Pacer(t)};
  prediction.Remember(now, t);
  ASSERT_NEAR(now[0].position.x(), 5.5, 1e-6);
  for (double ahead : {3.0, 6.0, 9.0, 12.0}) {
    EXPECT_NEAR(prediction.Predict(now, 0, ahead).x(), Pacer(t + ahead).position.x(), 0.1)
        << ahead << " s ahead";
  }
  bool foreseen = false;
  prediction.Predict(now, 0, &foreseen);
  EXPECT_TRUE(foreseen);  // replayed
  // Second time round (t = 40, at x = 7.5 walking to 9): as the first
  // time, the turn at 8.5 included.
  for (; t < 40.0 - 1e-9; t += 0.1) prediction.Remember({Pacer(t)}, t);
  now = {Pacer(t)};
  prediction.Remember(now, t);
  ASSERT_NEAR(now[0].position.x(), 7.5, 1e-6);
  for (double ahead : {2.0, 4.0, 5.0, 8.0}) {
    EXPECT_NEAR(prediction.Predict(now, 0, ahead).x(), Pacer(t + ahead).position.x(), 0.1)
        << ahead << " s ahead";
  }
  // Held up where they walked before (0.1 m/s, not at a turn): not replayed
  // at their old pace, their velocity held.
  now = {Walker(5.0, 4.0, -0.1)};
  EXPECT_NEAR(prediction.Predict(now, 0, 4.0).x(), 4.6, 1e-9);
}

TEST(PeoplePredictionTest, WithoutMemoryVelocityIsHeld) {
  PeoplePrediction prediction(3.0, /*remember_turns=*/false);
  prediction.Remember({Walker(8.9, 4.0, 0.5)}, 0.7);
  prediction.Remember({Walker(9.0, 4.0, -0.5)}, 0.8);
  EXPECT_TRUE(prediction.turns(0).empty());
  EXPECT_NEAR(prediction.Predict({Walker(7.0, 4.0, 0.5)}, 0, 8.0).x(), 8.5, 1e-9);
  bool foreseen = true;
  prediction.Predict({Walker(7.0, 4.0, 0.5)}, 0, &foreseen);
  EXPECT_FALSE(foreseen);  // their velocity alone
}

}  // namespace
}  // namespace aio
