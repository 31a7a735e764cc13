// The conformance checks (see local_planner_conformance.h). Linked with
// alwayslink so that the TEST_Ps register in every binary that
// instantiates the suite.
#include "tests/conformance/local_planner_conformance.h"

#include <cmath>
#include <memory>
#include <vector>
#include <tuple>
#include <limits>

#include "absl/strings/str_cat.h"
#include "core/robot_model.h"
#include "perception/costmap.h"
#include "perception/static_scan_renderer.h"
#include "planning/local/local_planner_registry.h"

namespace aio {
namespace {

// Rooms at 0.1 m with one-cell walls on the border.
OccupancyGrid Room(double w_m, double h_m) {
  OccupancyGrid g;
  g.resolution_m = 0.1;
  g.width = static_cast<int>(std::lround(w_m / g.resolution_m));
  g.height = static_cast<int>(std::lround(h_m / g.resolution_m));
  g.occupied.assign(g.width * g.height, 0);
  for (int x = 0; x < g.width; ++x) {
    g.occupied[g.Index(x, 0)] = g.occupied[g.Index(x, g.height - 1)] = 1;
  }
  for (int y = 0; y < g.height; ++y) {
    g.occupied[g.Index(0, y)] = g.occupied[g.Index(g.width - 1, y)] = 1;
  }
  return g;
}

// Marks the cells whose centres lie in [x0, x1] x [y0, y1] (m).
void Fill(OccupancyGrid* g, double x0, double y0, double x1, double y1) {
  for (int cy = 0; cy < g->height; ++cy) {
    for (int cx = 0; cx < g->width; ++cx) {
      const Vec2 c = g->CellCenter(cx, cy);
      if (c.x() >= x0 && c.x() <= x1 && c.y() >= y0 && c.y() <= y1) {
        g->occupied[g->Index(cx, cy)] = 1;
      }
    }
  }
}

Path2 StraightPath(const Pose2& a, const Pose2& b) {
  Path2 path;
  const int n = std::max(1, static_cast<int>(std::ceil(Distance(a, b) / 0.1)));
  const double heading = std::atan2(b.y - a.y, b.x - a.x);
  for (int i = 0; i <= n; ++i) {
    const double f = static_cast<double>(i) / n;
    path.push_back(
        Pose2{a.x + f * (b.x - a.x), a.y + f * (b.y - a.y), heading});
  }
  return path;
}

ConformanceScenario WallInFront() {
  ConformanceScenario s;
  s.known = Room(10.0, 8.0);
  Fill(&s.known, 4.0, 0.0, 4.3, 8.0);  // blocks the whole room
  s.truth = s.known;
  s.start = Pose2{1.5, 4.0, 0.0};
  s.start_velocity = Twist{0.3, 0.0};  // already driving at full speed
  s.goal = Pose2{7.0, 4.0, 0.0};
  s.path = StraightPath(s.start, s.goal);  // stale: runs through the wall
  s.stop_at_goal = false;
  return s;
}

ConformanceScenario EmptyRoom(double start_theta) {
  ConformanceScenario s;
  s.known = s.truth = Room(10.0, 10.0);
  s.start = Pose2{2.0, 2.0, start_theta};
  s.goal = Pose2{7.5, 7.0, 0.0};
  s.path = StraightPath(s.start, s.goal);
  return s;
}

ConformanceScenario GoalInsideObstacle() {
  ConformanceScenario s;
  s.known = Room(10.0, 10.0);
  Fill(&s.known, 6.0, 6.0, 8.0, 8.0);
  s.truth = s.known;
  s.start = Pose2{2.0, 2.0, 0.0};
  s.goal = Pose2{7.0, 7.0, 0.0};  // no global path: path stays empty
  s.stop_at_goal = false;
  return s;
}

ConformanceScenario GoalEnclosed() {
  ConformanceScenario s = GoalInsideObstacle();
  s.known = Room(10.0, 10.0);
  Fill(&s.known, 5.5, 5.5, 8.5, 5.7);
  Fill(&s.known, 5.5, 8.3, 8.5, 8.5);
  Fill(&s.known, 5.5, 5.5, 5.7, 8.5);
  Fill(&s.known, 8.3, 5.5, 8.5, 8.5);
  s.truth = s.known;
  return s;
}

ConformanceScenario ScanOnlyObstacle() {
  ConformanceScenario s;
  s.known = Room(10.0, 6.0);
  s.truth = s.known;
  Fill(&s.truth, 4.5, 2.6, 5.3, 3.4);  // not in the map
  s.start = Pose2{1.5, 3.0, 0.0};
  s.goal = Pose2{8.5, 3.0, 0.0};
  s.path = StraightPath(s.start, s.goal);
  return s;
}

// Builds the case's planner, or fails the test.
std::unique_ptr<LocalPlanner> Build(const ConformanceCase& c) {
  if (!c.config_error.empty()) {
    ADD_FAILURE() << "config of '" << c.label << "': " << c.config_error;
    return nullptr;
  }
  auto planner = CreateLocalPlanner(c.config, RobotModel());
  if (!planner.ok()) {
    ADD_FAILURE() << "CreateLocalPlanner('" << c.label
                  << "'): " << planner.status();
    return nullptr;
  }
  return *std::move(planner);
}

std::string Describe(const ConformanceTrace& t) {
  const Pose2& p = t.poses.empty() ? Pose2{} : t.poses.back();
  return absl::StrCat("after ", t.commands.size(), " calls at (", p.x, ", ",
                      p.y, ", ", p.theta, ")", t.error.empty() ? "" : ": ",
                      t.error);
}

void ExpectNoCollision(const ConformanceTrace& t, absl::string_view what) {
  EXPECT_TRUE(t.error.empty()) << what << ": Plan() failed " << Describe(t);
  EXPECT_FALSE(t.collided) << what << ": collision at (" << t.collision_pose.x
                           << ", " << t.collision_pose.y << ") " << Describe(t);
}

void ExpectWithinLimits(const ConformanceTrace& t, const Twist& start_velocity,
                        const RobotModel& robot, double period_s) {
  constexpr double kTol = 1e-9;
  Twist prev = start_velocity;
  for (size_t i = 0; i < t.commands.size(); ++i) {
    const Twist& c = t.commands[i];
    ASSERT_TRUE(std::isfinite(c.v) && std::isfinite(c.w)) << "call " << i;
    EXPECT_GE(c.v, robot.v_min_mps - kTol) << "call " << i;
    EXPECT_LE(c.v, robot.v_max_mps + kTol) << "call " << i;
    EXPECT_LE(std::abs(c.w), robot.w_max_radps + kTol) << "call " << i;
    EXPECT_LE(std::abs(c.v - prev.v), robot.acc_lin_mps2 * period_s + kTol)
        << "call " << i << ": v " << prev.v << " -> " << c.v;
    EXPECT_LE(std::abs(c.w - prev.w), robot.acc_ang_radps2 * period_s + kTol)
        << "call " << i << ": w " << prev.w << " -> " << c.w;
    prev = c;
  }
}

}  // namespace

// Binaries that link the suite only for RunConformanceScenario need not
// instantiate it.
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(LocalPlannerConformanceTest);

namespace {

#define AIO_SKIP_UNLESS(check) \
  if (!GetParam().checks.Has(check)) GTEST_SKIP() << #check " disabled"

TEST_P(LocalPlannerConformanceTest, StopsBeforeAWallInFront) {
  AIO_SKIP_UNLESS(kWallInFront);
  auto planner = Build(GetParam());
  if (planner == nullptr) return;
  ConformanceScenario s = WallInFront();
  s.duration_s = GetParam().options.run_time_s;
  const ConformanceTrace t =
      RunConformanceScenario(*planner, s, GetParam().options);
  ExpectNoCollision(t, "wall in front");
  for (const Pose2& p : t.poses) ASSERT_LT(p.x, 4.0) << "went through the wall";
}

TEST_P(LocalPlannerConformanceTest, ReachesAGoalInAnEmptyRoom) {
  AIO_SKIP_UNLESS(kReachGoal);
  auto planner = Build(GetParam());
  if (planner == nullptr) return;
  const ConformanceOptions& o = GetParam().options;
  for (double theta : {0.7, -2.4}) {  // roughly facing it, facing away
    ConformanceScenario s = EmptyRoom(theta);
    s.duration_s = o.reach_time_limit_s;
    const ConformanceTrace t = RunConformanceScenario(*planner, s, o);
    ExpectNoCollision(t, "empty room");
    EXPECT_TRUE(t.reached_goal)
        << "start heading " << theta << ": not within " << o.goal_tolerance_m
        << " m of the goal in " << o.reach_time_limit_s << " s, "
        << Describe(t);
  }
}

TEST_P(LocalPlannerConformanceTest, RespectsVelocityAndAccelerationLimits) {
  AIO_SKIP_UNLESS(kLimits);
  auto planner = Build(GetParam());
  if (planner == nullptr) return;
  const ConformanceOptions& o = GetParam().options;
  std::vector<ConformanceScenario> scenarios = {EmptyRoom(-2.4), WallInFront(),
                                                ScanOnlyObstacle()};
  for (ConformanceScenario& s : scenarios) {
    s.duration_s = o.run_time_s;
    const ConformanceTrace t = RunConformanceScenario(*planner, s, o);
    EXPECT_TRUE(t.error.empty()) << Describe(t);
    ExpectWithinLimits(t, s.start_velocity, planner->robot(),
                       o.control_period_s);
  }
}

TEST_P(LocalPlannerConformanceTest, HandlesAnUnreachableGoal) {
  AIO_SKIP_UNLESS(kUnreachableGoal);
  auto planner = Build(GetParam());
  if (planner == nullptr) return;
  const ConformanceOptions& o = GetParam().options;
  for (ConformanceScenario s : {GoalInsideObstacle(), GoalEnclosed()}) {
    s.duration_s = o.run_time_s;
    const ConformanceTrace t = RunConformanceScenario(*planner, s, o);
    ExpectNoCollision(t, "unreachable goal");
    EXPECT_EQ(t.commands.size(),
              static_cast<size_t>(std::ceil(s.duration_s / o.control_period_s)))
        << Describe(t);
  }
}

TEST_P(LocalPlannerConformanceTest, AvoidsAnObstacleSeenOnlyInTheScan) {
  AIO_SKIP_UNLESS(kScanOnlyObstacle);
  auto planner = Build(GetParam());
  if (planner == nullptr) return;
  const ConformanceOptions& o = GetParam().options;
  ConformanceScenario s = ScanOnlyObstacle();
  s.duration_s = o.reach_time_limit_s;
  const ConformanceTrace t = RunConformanceScenario(*planner, s, o);
  ExpectNoCollision(t, "scan-only obstacle");
  EXPECT_TRUE(t.reached_goal) << Describe(t);
}

}  // namespace
TEST_P(LocalPlannerConformanceTest, SurvivesBadInput) {
  AIO_SKIP_UNLESS(kBadInput);
  auto planner = Build(GetParam());
  if (planner == nullptr) return;
  const RobotModel& robot = planner->robot();
  const OccupancyGrid room = Room(10.0, 10.0);
  const perception::PerceptionConfig perception;
  auto costmap = Costmap::Create(room, perception);
  ASSERT_TRUE(costmap.ok()) << costmap.status();
  auto renderer = StaticScanRenderer::Create(
      room, BeamLayout::FromSpan(360, 0.0, 2 * M_PI, 3.5), perception);
  ASSERT_TRUE(renderer.ok()) << renderer.status();
  const Pose2 start{2.0, 2.0, 0.3};
  const Pose2 goal{7.0, 7.0, 0.0};
  const Path2 path = StraightPath(start, goal);
  Scan good;
  renderer->Render(start, &good);
  const std::vector<DynamicObstacle> none;
  auto base = [&](const Scan* scan, const Path2* p) {
    LocalPlanInput in;
    in.pose = start;
    in.velocity = Twist{0.1, 0.0};
    in.scan = scan;
    in.costmap = &*costmap;
    in.global_path = p;
    in.subgoal = p->empty() ? goal : p->size() > 20 ? (*p)[20] : p->back();
    in.goal = goal;
    in.obstacles = &none;
    return in;
  };
  const float nan = std::nanf(""), inf = std::numeric_limits<float>::infinity();
  Scan nans = good, infs = good, negative = good, empty;
  for (int i = 0; i < nans.size(); i += 3) nans.ranges[i] = nan;
  for (float& r : infs.ranges) r = inf;
  for (int i = 0; i < negative.size(); i += 2) negative.ranges[i] = i % 4 ? -1.0f : -inf;
  empty.range_max_m = 3.5;
  const Path2 no_path, one_point = {goal};
  struct Case {
    const char* what;
    LocalPlanInput input;
    bool must_succeed;
  };
  std::vector<Case> cases = {
      {"NaN ranges", base(&nans, &path), true},
      {"infinite ranges", base(&infs, &path), true},
      {"negative ranges", base(&negative, &path), true},
      {"empty global path", base(&good, &no_path), true},
      {"one-point global path", base(&good, &one_point), true},
      {"empty scan", base(&empty, &path), false},
  };
  LocalPlanInput at_goal = base(&good, &path);
  at_goal.goal = at_goal.subgoal = start;
  cases.push_back({"goal at the robot", at_goal, true});
  for (Case& c : cases) {
    planner->Reset();
    Twist v = c.input.velocity;
    for (int k = 0; k < 5; ++k) {  // a few calls: state must stay sane too
      c.input.velocity = v;
      c.input.time_s = 0.1 * k;
      auto r = planner->Plan(c.input);
      if (!r.ok()) {
        EXPECT_FALSE(c.must_succeed) << c.what << ": " << r.status();
        EXPECT_FALSE(r.status().message().empty()) << c.what;
        break;
      }
      const Twist& cmd = r->command;
      ASSERT_TRUE(std::isfinite(cmd.v) && std::isfinite(cmd.w)) << c.what << " call " << k;
      EXPECT_GE(cmd.v, robot.v_min_mps - 1e-9) << c.what;
      EXPECT_LE(cmd.v, robot.v_max_mps + 1e-9) << c.what;
      EXPECT_LE(std::abs(cmd.w), robot.w_max_radps + 1e-9) << c.what;
      v = cmd;
    }
  }
  for (const auto& [what, pose, velocity] :
       {std::tuple<const char*, Pose2, Twist>{"NaN pose", Pose2{nan, 2.0, 0.0}, Twist{}},
        {"infinite heading", Pose2{2.0, 2.0, inf}, Twist{}},
        {"NaN velocity", start, Twist{nan, 0.0}},
        {"infinite turn rate", start, Twist{0.0, -inf}}}) {
    LocalPlanInput in = base(&good, &path);
    in.pose = pose;
    in.velocity = velocity;
    auto r = planner->Plan(in);
    EXPECT_EQ(r.status().code(), absl::StatusCode::kInvalidArgument) << what;
  }
}

}  // namespace aio
