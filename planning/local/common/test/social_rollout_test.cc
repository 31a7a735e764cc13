#include "planning/local/common/social_rollout.h"

#include <cmath>
#include <vector>

#include "gtest/gtest.h"

namespace aio {
namespace {

DynamicObstacle Person(double x, double y, double vx, double vy) {
  DynamicObstacle p;
  p.position = Vec2(x, y);
  p.velocity = Vec2(vx, vy);
  p.radius = 0.3;
  return p;
}

TEST(SocialRolloutTest, SomeoneAloneWalksOnAsTheyWalk) {
  const std::vector<DynamicObstacle> people = {Person(0, 0, 0.8, 0.0)};
  planning::SocialPrediction model;
  model.set_infer_wish(true);
  const auto at = SocialRollout(people, nullptr, model, 0.1, 30);
  ASSERT_EQ(at.size(), 30u);
  EXPECT_NEAR(at[9][0].x(), 0.8, 1e-9);   // 1 s on
  EXPECT_NEAR(at[29][0].x(), 2.4, 1e-9);  // 3 s on
  EXPECT_NEAR(at[29][0].y(), 0.0, 1e-9);
}

TEST(SocialRolloutTest, PeopleWhoWouldMeetHeadOnStepRoundEachOther) {
  // Two people 6 m apart on nearly one line, walking at each other at 1 m/s:
  // held velocities put them into each other after 3 s; pushed apart, they
  // pass with room between them.
  const std::vector<DynamicObstacle> people = {Person(0, 0, 1.0, 0.0),
                                               Person(6, 0.3, -1.0, 0.0)};
  planning::SocialPrediction held;  // the wish = the velocity now
  held.set_infer_wish(false);
  const auto at = SocialRollout(people, nullptr, held, 0.1, 60);
  double closest = 1e9;
  for (const auto& step : at) closest = std::min(closest, (step[0] - step[1]).norm());
  EXPECT_GT(closest, 0.6);  // never touching (radii 0.3 + 0.3)
  // They pass: 6 s on each is beyond where the other started from.
  EXPECT_GT(at[59][0].x(), at[59][1].x() + 2.0);
}

TEST(SocialRolloutTest, SomeoneStandingStaysAndIsWalkedRound) {
  const std::vector<DynamicObstacle> people = {Person(0, 0, 0.8, 0.0),
                                               Person(2.5, 0.0, 0.0, 0.0)};
  planning::SocialPrediction held;  // the wish = the velocity now
  held.set_infer_wish(false);
  const auto at = SocialRollout(people, nullptr, held, 0.1, 60);
  for (const auto& step : at) {
    EXPECT_EQ(step[1], Vec2(2.5, 0.0));
    EXPECT_GT((step[0] - step[1]).norm(), 0.6);
  }
}

// The wish told from how someone moves: a person walking towards (1, 0) at
// 0.8 m/s, deflected by someone they pass, is seen with a velocity off
// that direction; taking the push out, the rollout's wish is the true one.
TEST(SocialRolloutTest, TheWishIsToldFromVelocityAccelerationAndPushes) {
  planning::SocialPrediction params;
  const double step_s = 0.1;
  const Vec2 wish(0.8, 0.0);
  // Simulate the model itself (the standing person at (2, 0.35) pushes).
  Vec2 x(0, 0), v = wish, previous_v = wish;
  const Vec2 other(2.0, 0.35);
  for (int k = 0; k < 20; ++k) {
    const Vec2 d = x - other;
    const double dist = d.norm();
    const Vec2 push = params.social_factor() * params.social_strength() *
                      std::exp((0.6 - dist) / params.social_range_m()) / dist * d;
    previous_v = v;
    v += step_s * ((wish - v) / params.relaxation_s() + push);
    if (v.norm() > 0.8) v *= 0.8 / v.norm();
    x += step_s * v;
  }
  DynamicObstacle seen = Person(x.x(), x.y(), v.x(), v.y());
  seen.acceleration = (v - previous_v) / step_s;
  const DynamicObstacle standing = Person(other.x(), other.y(), 0, 0);
  // Deflected: the velocity is off the wish.
  ASSERT_GT(std::abs(std::atan2(v.y(), v.x())), 0.05);

  params.set_infer_wish(false);
  EXPECT_EQ(TellWishes({seen, standing}, nullptr, params)[0], v);
  params.set_infer_wish(true);
  const std::vector<Vec2> wishes = TellWishes({seen, standing}, nullptr, params);
  EXPECT_NEAR(wishes[0].x(), wish.x(), 1e-6);
  EXPECT_NEAR(wishes[0].y(), wish.y(), 1e-6);
  EXPECT_EQ(wishes[1], Vec2::Zero());  // standing
  // Rolled on, the person heads back to the wish's line of walk, not on
  // along the deflected velocity.
  const auto told = SocialRollout({seen, standing}, nullptr, params, step_s, 40);
  params.set_infer_wish(false);
  const auto held = SocialRollout({seen, standing}, nullptr, params, step_s, 40);
  EXPECT_GT(told[39][0].x() - x.x(), 2.0);
  EXPECT_LT(held[39][0].x() - x.x(), 1.0);
}

}  // namespace
}  // namespace aio
