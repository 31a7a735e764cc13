// The RLCA safety policy: slows down linearly, stops and turns away near
// obstacles in the direction of travel, ignores the rest.
#include "learning/planners/rlca/safety_policy.h"

#include <cmath>

#include "gtest/gtest.h"

namespace aio {
namespace {

// 360 beams, beam i at i degrees; free except `beam` at `range`.
Scan ScanWith(int beam, float range) {
  Scan s;
  s.angle_increment_rad = 2 * M_PI / 360;
  s.range_max_m = 3.5;
  s.ranges.assign(360, 3.5f);
  if (beam >= 0) s.ranges[beam] = range;
  return s;
}

// Defaults: slow down below 0.35 m clearance, stop at 0.08 m, +-60 deg,
// rotate at 1 rad/s; robot radius 0.3 m.
const learning::RlcaSafetyConfig kDefaults;

TEST(SafetyPolicyTest, FreeSpaceLeavesCommandUnchanged) {
  const SafetyResult r =
      ApplyRlcaSafety(kDefaults, ScanWith(-1, 0), RobotModel(), {0.3, 0.5});
  EXPECT_DOUBLE_EQ(r.command.v, 0.3);
  EXPECT_DOUBLE_EQ(r.command.w, 0.5);
  EXPECT_FALSE(r.slowed);
  EXPECT_NEAR(r.clearance_m, 3.2, 1e-6);
}

TEST(SafetyPolicyTest, SlowsDownLinearlyBetweenSlowAndStop) {
  // Clearance 0.215 m: halfway between 0.08 and 0.35.
  SafetyResult r =
      ApplyRlcaSafety(kDefaults, ScanWith(0, 0.515f), RobotModel(), {0.3, 0.5});
  EXPECT_TRUE(r.slowed);
  EXPECT_FALSE(r.blocked);
  EXPECT_NEAR(r.command.v, 0.15, 1e-6);
  EXPECT_DOUBLE_EQ(r.command.w, 0.5);
  // Closer, slower: clearance 0.1 -> (0.1 - 0.08) / 0.27.
  r = ApplyRlcaSafety(kDefaults, ScanWith(30, 0.4f), RobotModel(), {0.3, 0.0});
  EXPECT_NEAR(r.command.v, 0.3 * 0.02 / 0.27, 1e-6);
}

TEST(SafetyPolicyTest, StopsAndTurnsAwayWhenBlocked) {
  // Obstacle 10 deg to the left, clearance 0.05 m: stop, turn right.
  SafetyResult r =
      ApplyRlcaSafety(kDefaults, ScanWith(10, 0.35f), RobotModel(), {0.3, 0.5});
  EXPECT_TRUE(r.blocked);
  EXPECT_EQ(r.command.v, 0.0);
  EXPECT_DOUBLE_EQ(r.command.w, -1.0);
  // Already turning away faster: kept.
  r = ApplyRlcaSafety(kDefaults, ScanWith(10, 0.35f), RobotModel(),
                      {0.3, -2.0});
  EXPECT_DOUBLE_EQ(r.command.w, -2.0);
  // Obstacle on the right (350 deg): turn left.
  r = ApplyRlcaSafety(kDefaults, ScanWith(350, 0.35f), RobotModel(), {0.2, 0});
  EXPECT_EQ(r.command.v, 0.0);
  EXPECT_DOUBLE_EQ(r.command.w, 1.0);
}

TEST(SafetyPolicyTest, OnlyTheDirectionOfTravelCounts) {
  // Obstacle behind (180 deg) while driving forward: ignored.
  SafetyResult r = ApplyRlcaSafety(kDefaults, ScanWith(180, 0.32f),
                                   RobotModel(), {0.3, 0.0});
  EXPECT_DOUBLE_EQ(r.command.v, 0.3);
  // Outside the +-60 deg sector (90 deg): ignored.
  r = ApplyRlcaSafety(kDefaults, ScanWith(90, 0.32f), RobotModel(), {0.3, 0});
  EXPECT_DOUBLE_EQ(r.command.v, 0.3);
  // Reversing into it: stopped, no turn.
  r = ApplyRlcaSafety(kDefaults, ScanWith(180, 0.32f), RobotModel(),
                      {-0.15, 0.4});
  EXPECT_TRUE(r.blocked);
  EXPECT_EQ(r.command.v, 0.0);
  EXPECT_DOUBLE_EQ(r.command.w, 0.4);
}

TEST(SafetyPolicyTest, DisabledAndInvalidConfigs) {
  learning::RlcaSafetyConfig off;
  off.set_enabled(false);
  const SafetyResult r =
      ApplyRlcaSafety(off, ScanWith(0, 0.31f), RobotModel(), {0.3, 0.0});
  EXPECT_DOUBLE_EQ(r.command.v, 0.3);
  EXPECT_TRUE(ValidateRlcaSafety(kDefaults, "rlca.safety").ok());
  learning::RlcaSafetyConfig bad;
  bad.set_stop_clearance_m(0.5);
  const absl::Status s = ValidateRlcaSafety(bad, "rlca.safety");
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("rlca.safety: stop_clearance_m = 0.5"),
            std::string::npos)
      << s;
  bad = kDefaults;
  bad.set_sector_half_angle_rad(4.0);
  EXPECT_FALSE(ValidateRlcaSafety(bad, "rlca.safety").ok());
}

}  // namespace
}  // namespace aio
