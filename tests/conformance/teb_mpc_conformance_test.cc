// The conformance suite (local_planner_conformance.h) for the Ceres-based
// planners: TEB (planning/local/teb) and MPC (planning/local/mpc).
#include "tests/conformance/local_planner_conformance.h"

#include "gtest/gtest.h"
#include "planning/local/local_planner_registry.h"
#include "planning/local/test_support/planner_scene.h"

namespace aio {
namespace {

AIO_LOCAL_PLANNER_CONFORMANCE(Teb, MakeConformanceCase("teb", "teb {}"));

AIO_LOCAL_PLANNER_CONFORMANCE(
    Mpc,
    MakeConformanceCase("mpc_minimum_time", "mpc { objective: MINIMUM_TIME }"),
    MakeConformanceCase("mpc_quadratic", "mpc { objective: QUADRATIC }"));

// The pedestrian guard (evasion.guard_plan, planning/local/common/evasion.h)
// of both planners: a 1 m/s pedestrian walks the robot's path from behind.
// Guarded (the default), the robot steps aside, lets it pass and reaches
// the goal; unguarded, the plan drives on and the pedestrian walks into it.
struct GuardCase {
  std::string label;
  std::string guarded;    // LocalPlannerConfig text
  std::string unguarded;
};

class PedestrianGuardTest : public ::testing::TestWithParam<GuardCase> {};

TEST_P(PedestrianGuardTest, StepsAsideFromAPedestrianFromBehind) {
  for (const bool guard : {true, false}) {
    const ConformanceCase c = MakeConformanceCase(
        GetParam().label, guard ? GetParam().guarded : GetParam().unguarded);
    ASSERT_TRUE(c.config_error.empty()) << c.config_error;
    auto planner = CreateLocalPlanner(c.config, RobotModel());
    ASSERT_TRUE(planner.ok()) << planner.status();
    auto run = test_support::OvertakenByPedestrian(planner->get());
    ASSERT_TRUE(run.ok()) << run.status();
    if (guard) {
      EXPECT_GT(run->min_clearance_m, 0.0);
      EXPECT_GT(run->evasive_calls, 0);
      EXPECT_LE(run->goal_distance_m, 0.3);
    } else {
      EXPECT_LT(run->min_clearance_m, 0.0);
      EXPECT_EQ(run->evasive_calls, 0);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    TebMpc, PedestrianGuardTest,
    ::testing::Values(
        GuardCase{"teb", "teb {}", "teb { evasion { guard_plan: false } }"},
        GuardCase{"mpc", "mpc {}", "mpc { evasion { guard_plan: false } }"}),
    [](const ::testing::TestParamInfo<GuardCase>& info) {
      return info.param.label;
    });

}  // namespace
}  // namespace aio
