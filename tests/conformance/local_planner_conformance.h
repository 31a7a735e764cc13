#pragma once
// The conformance suite every local planner must pass.
//
// ADDING A PLANNER (a 3-line change):
//   1. tests/conformance/BUILD: add your planner's alwayslink cc_library
//      to the deps of :local_planner_conformance_test.
//   2. tests/conformance/local_planner_conformance_test.cc: add, inside
//      its namespace aio,
//        AIO_LOCAL_PLANNER_CONFORMANCE(Teb, MakeConformanceCase("teb", "teb
//        {}"));
//      The text is a proto::LocalPlannerConfig in text format. To skip
//      checks your planner is not meant to pass, pass a ConformanceChecks
//      as the third argument, e.g. ConformanceChecks::Only(kReachGoal);
//      say why in a comment.
//
// Every check builds the planner with CreateLocalPlanner(config,
// RobotModel()) and drives it closed-loop without a simulator: the robot
// follows each command exactly for one control period (exact unicycle
// arcs, checked for collision at substeps against the true map's cells as
// boxes), the scan is ray-cast from the true map with StaticScanRenderer
// (360 beams, 3.5 m), the costmap is built from the known map with the
// default PerceptionConfig, and the subgoal is sampled 3.5 m ahead on the
// scenario's path (the goal when the path is empty). Checks:
//   kWallInFront      driving at full speed at a wall that blocks the way
//                     to the goal: never collides.
//   kReachGoal        empty room: reaches the goal within the time bound
//                     without collision.
//   kLimits           every command within the velocity limits and the
//                     acceleration limits over one control period, finite.
//   kUnreachableGoal  goal inside an obstacle and goal enclosed by walls
//                     (no global path): Plan() never errors, no collision.
//   kScanOnlyObstacle an obstacle missing from the map but visible in the
//                     scan lies on the path: no collision, goal reached.
//   kBadInput         single calls with NaN / infinite / negative scan
//                     ranges, an empty scan, empty and one-point global
//                     paths, the goal at the robot: a finite command
//                     within the limits; non-finite poses and velocities:
//                     an InvalidArgument error. Never a crash.

#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "absl/strings/string_view.h"
#include "core/geometry.h"
#include "core/occupancy_grid.h"
#include "gtest/gtest.h"
#include "planning/global/global_planner_config.pb.h"
#include "planning/local/local_planner.h"
#include "proto/local_planner_config.pb.h"

namespace aio {

enum ConformanceCheck : unsigned {
  kWallInFront = 1u << 0,
  kReachGoal = 1u << 1,
  kLimits = 1u << 2,
  kUnreachableGoal = 1u << 3,
  kScanOnlyObstacle = 1u << 4,
  kBadInput = 1u << 5,
};

struct ConformanceChecks {
  unsigned mask = kWallInFront | kReachGoal | kLimits | kUnreachableGoal |
                  kScanOnlyObstacle | kBadInput;

  static ConformanceChecks All() { return ConformanceChecks(); }
  static ConformanceChecks Only(unsigned mask) {
    ConformanceChecks c;
    c.mask = mask;
    return c;
  }
  ConformanceChecks Without(unsigned mask_out) const {
    return Only(mask & ~mask_out);
  }
  bool Has(ConformanceCheck check) const { return (mask & check) != 0; }
};

// Knobs of the closed loop; the defaults are the paper's settings.
struct ConformanceOptions {
  double control_period_s = 0.1;  // 10 Hz local planning
  int substeps = 5;               // collision checks per control period
  double goal_tolerance_m = 0.3;  // reached when closer
  double reach_time_limit_s = 60.0;
  double run_time_s = 20.0;  // scenarios without a reachable goal
  double subgoal_lookahead_m = 3.5;
};

struct ConformanceCase {
  std::string label;  // test name suffix: letters, digits, underscores
  proto::LocalPlannerConfig config;
  ConformanceChecks checks;
  ConformanceOptions options;
  std::string config_error;  // set when the config text did not parse
};

// Prints the label (gtest otherwise dumps the bytes).
inline void PrintTo(const ConformanceCase& c, std::ostream* os) {
  *os << c.label;
}

// Parses `config_text` (a proto::LocalPlannerConfig in text format). A
// parse error is reported as a failure of every test of the case.
ConformanceCase MakeConformanceCase(absl::string_view label,
                                    absl::string_view config_text,
                                    ConformanceChecks checks = {},
                                    ConformanceOptions options = {});

// gtest name generator: the case's label.
std::string ConformanceCaseName(
    const ::testing::TestParamInfo<ConformanceCase>& info);

// One closed-loop scenario.
struct ConformanceScenario {
  OccupancyGrid known;  // what the costmap is built from
  OccupancyGrid truth;  // what the scan sees and collisions are checked in
  Pose2 start;
  Twist start_velocity;
  Pose2 goal;
  Path2 path;  // global path; may be empty
  // When set, `path` is ignored: a GlobalPlanScheduler with this config
  // plans on the known costmap (replanning every replan_period_s) and
  // samples the subgoal.
  std::optional<planning::GlobalPlannerConfig> global_planner;
  double duration_s = 20.0;
  bool stop_at_goal = true;
};

struct ConformanceTrace {
  std::vector<Pose2> poses;     // pose before each call, then the last one
  std::vector<Twist> commands;  // one per call
  std::vector<PlanTermination> terminations;
  std::vector<double> solve_ms;
  std::string error;     // first Plan() error, if any
  int global_plans = 0;  // scheduler runs (with global_planner set)
  bool collided = false;
  Pose2 collision_pose;
  bool reached_goal = false;
  double reached_time_s = -1.0;
};

// Drives `planner` through `scenario`. Stops at the first error or
// collision, or at the goal when stop_at_goal.
ConformanceTrace RunConformanceScenario(LocalPlanner& planner,
                                        const ConformanceScenario& scenario,
                                        const ConformanceOptions& options);

// Whether the robot's disc at `p` overlaps an occupied cell of `grid`.
bool DiscCollides(const OccupancyGrid& grid, const Vec2& p, double radius_m);

class LocalPlannerConformanceTest
    : public ::testing::TestWithParam<ConformanceCase> {};

}  // namespace aio

// Registers `...` (one or more ConformanceCase values) under `prefix`. Use
// it inside namespace aio (gtest pastes the suite name into identifiers, so
// it cannot be qualified).
#define AIO_LOCAL_PLANNER_CONFORMANCE(prefix, ...)              \
  INSTANTIATE_TEST_SUITE_P(prefix, LocalPlannerConformanceTest, \
                           ::testing::Values(__VA_ARGS__),      \
                           ::aio::ConformanceCaseName)
