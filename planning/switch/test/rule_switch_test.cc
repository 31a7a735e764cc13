// The rule switch on hand-built scans: the original "simple all in one"
// default, ordered general rules, and config errors that name the field.

#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "gtest/gtest.h"
#include "planning/switch/planner_switch.h"
#include "proto/text_spec.h"

namespace aio {
namespace {

Scan Uniform(float r) {
  Scan s;
  s.angle_increment_rad = 2 * M_PI / 360;
  s.range_max_m = 3.5;
  s.ranges.assign(360, r);
  return s;
}

std::unique_ptr<PlannerSwitch> Make(const std::string& text,
                                    const std::vector<std::string>& names) {
  planning::PlannerSwitchConfig config;
  EXPECT_TRUE(ParseTextSpec(text, "rule_switch_test", &config).ok()) << text;
  auto s = CreatePlannerSwitch(config, names);
  EXPECT_TRUE(s.ok()) << s.status();
  return s.ok() ? std::move(*s) : nullptr;
}

// The candidate `sw` picks for observation `obs` of `input` (-1 on error).
int ChooseOn(PlannerSwitch& sw, const SwitchObservation& obs, const LocalPlanInput& input) {
  SwitchContext ctx;
  ctx.observation = &obs;
  ctx.input = &input;
  absl::StatusOr<int> k = sw.Choose(ctx);
  EXPECT_TRUE(k.ok()) << k.status();
  return k.ok() ? *k : -1;
}

// Chooses with a static scan of walls at `static_m` everywhere, and a
// dynamic scan that sees one pedestrian at `dynamic_m` over `beams` beams.
int Choose(PlannerSwitch& sw, double static_m, double dynamic_m, int beams,
           Vec2 goal = Vec2(5, 0)) {
  const Scan st = Uniform(static_m);
  Scan dyn = Uniform(4.5f);  // range_max + 1: nothing dynamic
  for (int i = 0; i < beams; ++i) dyn.ranges[10 + i] = dynamic_m;
  LocalPlanInput input;
  input.goal = Pose2{goal.x(), goal.y(), 0};
  input.subgoal = input.goal;
  return ChooseOn(sw, MakeSwitchObservation(input, st, dyn), input);
}

TEST(RuleSwitchTest, DefaultIsTheOriginalSimpleAllInOne) {
  auto sw = Make("rule {}", {"teb", "drl"});
  ASSERT_NE(sw, nullptr);
  EXPECT_EQ(Choose(*sw, 3.0, 1.0, 5), 1);   // pedestrian within 1.1 m: DRL
  EXPECT_EQ(Choose(*sw, 3.0, 1.09, 5), 1);
  EXPECT_EQ(Choose(*sw, 3.0, 1.11, 5), 0);  // farther: TEB
  EXPECT_EQ(Choose(*sw, 0.5, 3.0, 0), 0);   // walls close, nobody: TEB
}

TEST(RuleSwitchTest, FirstMatchingRuleWins) {
  auto sw = Make(R"pb(rule {
    rules {
      all_of { feature: NEAREST_DYNAMIC_M op: LESS_EQUAL threshold: 0.6 }
      use: "rlca"
    }
    rules {
      all_of { feature: DYNAMIC_BEAMS op: GREATER_EQUAL threshold: 20 }
      all_of { feature: GOAL_DISTANCE_M op: GREATER threshold: 2 }
      use: "mpc"
    }
    rules {
      all_of { feature: NEAREST_STATIC_M op: LESS threshold: 0.8 }
      use: "dwa"
    }
    otherwise: "teb"
  })pb", {"teb", "mpc", "dwa", "rlca"});
  ASSERT_NE(sw, nullptr);
  EXPECT_EQ(Choose(*sw, 3.0, 0.5, 30), 3);  // very close beats crowded
  EXPECT_EQ(Choose(*sw, 3.0, 2.0, 30), 1);  // crowded, goal 5 m away
  EXPECT_EQ(Choose(*sw, 3.0, 2.0, 30, Vec2(1, 0)), 0);  // goal near
  EXPECT_EQ(Choose(*sw, 0.7, 2.0, 5), 2);   // narrow, few pedestrians
  EXPECT_EQ(Choose(*sw, 3.0, 2.0, 5), 0);
}

TEST(RuleSwitchTest, ObservationFeatures) {
  const Scan st = Uniform(2.0f);
  Scan dyn = Uniform(4.5f);
  dyn.ranges[7] = 1.3f;
  dyn.ranges[8] = 3.5f;  // at range_max: a dynamic beam
  LocalPlanInput input;
  input.pose = Pose2{1, 1, M_PI / 2};
  input.goal = Pose2{1, 4, 0};
  input.subgoal = Pose2{2, 1, 0};
  const SwitchObservation o = MakeSwitchObservation(input, st, dyn);
  EXPECT_DOUBLE_EQ(o.nearest_static_m, 2.0);
  EXPECT_FLOAT_EQ(o.nearest_dynamic_m, 1.3f);
  EXPECT_EQ(o.dynamic_beams, 2);
  // 1.3 m and 3.5 m side by side: two things.
  EXPECT_EQ(o.dynamic_groups, 2);
  EXPECT_DOUBLE_EQ(o.goal_rho_m, 3.0);
  EXPECT_NEAR(o.goal_theta_rad, 0.0, 1e-12);
  EXPECT_NEAR(o.subgoal_theta_rad, -M_PI / 2, 1e-12);
}

// Runs of neighbouring dynamic beams, one per person in view: a run split
// where the range jumps, and one wrapping round the scan's ends.
TEST(RuleSwitchTest, DynamicGroupsCountsPeopleInView) {
  const Scan st = Uniform(2.0f);
  Scan dyn = Uniform(4.5f);
  const int n = static_cast<int>(dyn.ranges.size());
  for (int i = 10; i < 15; ++i) dyn.ranges[i] = 1.0f;   // one person
  for (int i = 15; i < 18; ++i) dyn.ranges[i] = 2.0f;   // another behind
  for (int i = 30; i < 33; ++i) dyn.ranges[i] = 1.2f;   // a third
  dyn.ranges[n - 1] = dyn.ranges[0] = 0.8f;             // across the seam
  LocalPlanInput input;
  const SwitchObservation o = MakeSwitchObservation(input, st, dyn);
  EXPECT_EQ(o.dynamic_beams, 13);
  EXPECT_EQ(o.dynamic_groups, 4);
  auto sw = Make(R"pb(rule {
    rules {
      all_of { feature: DYNAMIC_GROUPS op: GREATER_EQUAL threshold: 4 }
      use: "mpc"
    }
    otherwise: "lattice"
  })pb", {"lattice", "mpc"});
  ASSERT_NE(sw, nullptr);
  EXPECT_EQ(ChooseOn(*sw, o, input), 1);
  dyn.ranges[30] = dyn.ranges[31] = dyn.ranges[32] = 4.5f;  // three in view
  EXPECT_EQ(ChooseOn(*sw, MakeSwitchObservation(input, st, dyn), input), 0);
}

// Someone about to cross the robot's way is near in prediction while still
// far in the scan: a person 2 m to the side walking at 1 m/s towards the
// line the robot drives along at 0.3 m/s.
TEST(RuleSwitchTest, PredictedClearanceSeesWhoIsAboutToComeClose) {
  LocalPlanInput input;
  input.pose = Pose2{0, 0, 0};
  input.velocity = Twist{0.3, 0.0};
  EXPECT_EQ(PredictedClearance(input, 3.0, 0.1),
            std::numeric_limits<double>::infinity());  // no list
  std::vector<DynamicObstacle> people(1);
  people[0].position = Vec2(0.6, -2.0);
  people[0].velocity = Vec2(0.0, 1.0);
  people[0].radius = 0.3;
  input.obstacles = &people;
  // At t = 2 s the person is at (0.6, 0) and so is the robot.
  EXPECT_NEAR(PredictedClearance(input, 3.0, 0.1), -0.3, 1e-9);
  // Over the next second only: the person is still 1 m off the line,
  // the robot 0.3 m along it.
  EXPECT_NEAR(PredictedClearance(input, 1.0, 0.1), std::hypot(0.3, 1.0) - 0.3, 1e-9);
  // Walking away: the clearance now is the smallest.
  people[0].velocity = Vec2(0.0, -1.0);
  EXPECT_NEAR(PredictedClearance(input, 3.0, 0.1), std::hypot(0.6, 2.0) - 0.3, 1e-9);
  // Only people crossing the robot's way: the one walking away crosses
  // at 90 degrees and counts; walking head-on (along -x) it does not,
  // nor standing.
  EXPECT_NEAR(PredictedClearance(input, 3.0, 0.1, M_PI / 4), std::hypot(0.6, 2.0) - 0.3, 1e-9);
  people.push_back(DynamicObstacle{Vec2(2.0, 0.0), Vec2(-1.0, 0.1), 0.3, Vec2::Zero()});
  people.push_back(DynamicObstacle{Vec2(0.9, 0.0), Vec2(0.0, 0.0), 0.3, Vec2::Zero()});
  EXPECT_NEAR(PredictedClearance(input, 3.0, 0.1, M_PI / 4), std::hypot(0.6, 2.0) - 0.3, 1e-9);
  EXPECT_NEAR(PredictedClearance(input, 3.0, 0.1), -0.3, 1e-9);  // everyone
  people.resize(1);
  // Turning on the spot at w: the robot does not move.
  input.velocity = Twist{0.0, 1.0};
  people[0].velocity = Vec2(0.0, 0.0);
  EXPECT_NEAR(PredictedClearance(input, 3.0, 0.1), std::hypot(0.6, 2.0) - 0.3, 1e-9);

  // In a rule: MPC in the open unless someone is about to come within
  // 0.5 m; the scan sees nobody within 1.9 m either way.
  auto sw = Make(R"pb(rule {
    rules {
      all_of { feature: PREDICTED_CLEARANCE_M op: GREATER threshold: 0.5 horizon_s: 3 }
      use: "mpc"
    }
    otherwise: "lattice"
  })pb", {"lattice", "mpc"});
  ASSERT_NE(sw, nullptr);
  const Scan st = Uniform(3.0f);
  Scan dyn = Uniform(4.5f);
  for (int i = 280; i < 290; ++i) dyn.ranges[i] = 1.9f;
  input.velocity = Twist{0.3, 0.0};
  people[0].velocity = Vec2(0.0, 1.0);
  EXPECT_EQ(ChooseOn(*sw, MakeSwitchObservation(input, st, dyn), input), 0);
  people[0].velocity = Vec2(0.0, -1.0);
  EXPECT_EQ(ChooseOn(*sw, MakeSwitchObservation(input, st, dyn), input), 1);
}

TEST(RuleSwitchTest, ErrorsNameTheFieldAndValue) {
  planning::PlannerSwitchConfig config;
  ASSERT_TRUE(ParseTextSpec("rule {}", "t", &config).ok());
  auto s = CreatePlannerSwitch(config, {"teb", "mpc"});
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.status().message().find("rule.rules[0].use = \"drl\""),
            std::string::npos) << s.status();
  ASSERT_TRUE(ParseTextSpec("rule { rules { all_of { feature: DYNAMIC_BEAMS } "
                            "use: \"teb\" } }", "t", &config).ok());
  s = CreatePlannerSwitch(config, {"teb"});
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.status().message().find("rule.rules[0].all_of[0].threshold"),
            std::string::npos) << s.status();
  config.Clear();
  s = CreatePlannerSwitch(config, {"teb"});
  EXPECT_FALSE(s.ok());
}

}  // namespace
}  // namespace aio
