// The closed loop of the conformance suite: scenario stepping, scan
// rendering and collision checks (see local_planner_conformance.h).
#include <algorithm>
#include <cmath>

#include "absl/strings/str_cat.h"
#include "perception/costmap.h"
#include "perception/static_scan_renderer.h"
#include "planning/global/global_plan_scheduler.h"
#include "planning/global/global_planner_config.pb.h"
#include "planning/global/subgoal_sampler.h"
#include "proto/text_spec.h"
#include "tests/conformance/local_planner_conformance.h"

namespace aio {
namespace {

// Exact unicycle motion for `dt` at constant (v, w).
Pose2 Integrate(const Pose2& p, const Twist& u, double dt) {
  Pose2 q = p;
  if (std::abs(u.w) > 1e-9) {
    const double th = p.theta + u.w * dt;
    q.x += u.v / u.w * (std::sin(th) - std::sin(p.theta));
    q.y -= u.v / u.w * (std::cos(th) - std::cos(p.theta));
    q.theta = WrapAngle(th);
  } else {
    q.x += u.v * dt * std::cos(p.theta);
    q.y += u.v * dt * std::sin(p.theta);
  }
  return q;
}

bool Finite(const Twist& t) { return std::isfinite(t.v) && std::isfinite(t.w); }

}  // namespace

ConformanceCase MakeConformanceCase(absl::string_view label,
                                    absl::string_view config_text,
                                    ConformanceChecks checks,
                                    ConformanceOptions options) {
  ConformanceCase c;
  c.label = std::string(label);
  c.checks = checks;
  c.options = options;
  const absl::Status status =
      ParseTextSpec(config_text, absl::StrCat("conformance case ", label),
                    &c.config);
  if (!status.ok()) c.config_error = std::string(status.message());
  return c;
}

std::string ConformanceCaseName(
    const ::testing::TestParamInfo<ConformanceCase>& info) {
  return info.param.label;
}

bool DiscCollides(const OccupancyGrid& grid, const Vec2& p, double radius_m) {
  int x0, y0, x1, y1;
  grid.WorldToCell(p.x() - radius_m, p.y() - radius_m, &x0, &y0);
  grid.WorldToCell(p.x() + radius_m, p.y() + radius_m, &x1, &y1);
  const double r = grid.resolution_m;
  for (int cy = std::max(0, y0); cy <= std::min(grid.height - 1, y1); ++cy) {
    for (int cx = std::max(0, x0); cx <= std::min(grid.width - 1, x1); ++cx) {
      if (!grid.occupied[grid.Index(cx, cy)]) continue;
      const double bx = grid.origin_x_m + cx * r, by = grid.origin_y_m + cy * r;
      const double dx = std::clamp(p.x(), bx, bx + r) - p.x();
      const double dy = std::clamp(p.y(), by, by + r) - p.y();
      if (dx * dx + dy * dy < radius_m * radius_m - 1e-12) return true;
    }
  }
  return false;
}

ConformanceTrace RunConformanceScenario(LocalPlanner& planner,
                                        const ConformanceScenario& scenario,
                                        const ConformanceOptions& options) {
  ConformanceTrace trace;
  const perception::PerceptionConfig perception;
  auto costmap = Costmap::Create(scenario.known, perception);
  auto renderer = StaticScanRenderer::Create(
      scenario.truth, BeamLayout::FromSpan(360, 0.0, 2 * M_PI, 3.5),
      perception);
  planning::GlobalPlannerConfig global;
  global.set_subgoal_lookahead_m(options.subgoal_lookahead_m);
  auto sampler = SubgoalSampler::Create(global);
  if (!costmap.ok() || !renderer.ok() || !sampler.ok()) {
    trace.error = "bad scenario: " + std::string(costmap.status().message()) +
                  std::string(renderer.status().message());
    return trace;
  }
  std::optional<GlobalPlanScheduler> scheduler;
  if (scenario.global_planner.has_value()) {
    auto created = GlobalPlanScheduler::Create(*scenario.global_planner);
    if (!created.ok()) {
      trace.error = std::string(created.status().message());
      return trace;
    }
    scheduler.emplace(*std::move(created));
  }
  const std::vector<DynamicObstacle> no_obstacles;
  const double radius = planner.robot().radius_m;
  const double dt = options.control_period_s / options.substeps;
  const int calls =
      static_cast<int>(std::ceil(scenario.duration_s / options.control_period_s));
  Pose2 pose = scenario.start;
  Twist velocity = scenario.start_velocity;
  Scan scan;
  planner.Reset();
  for (int k = 0; k < calls; ++k) {
    trace.poses.push_back(pose);
    if (Distance(pose, scenario.goal) < options.goal_tolerance_m &&
        !trace.reached_goal) {
      trace.reached_goal = true;
      trace.reached_time_s = k * options.control_period_s;
      if (scenario.stop_at_goal) return trace;
    }
    renderer->Render(pose, &scan);
    const Path2* path = &scenario.path;
    Pose2 subgoal;
    if (scheduler.has_value()) {
      trace.global_plans += scheduler->Update(k * options.control_period_s,
                                              *costmap, pose, scenario.goal);
      path = &scheduler->path();
      subgoal = scheduler->Subgoal(pose, scenario.goal);
    } else {
      subgoal = sampler->Sample(scenario.path, pose, scenario.goal);
    }
    LocalPlanInput input;
    input.time_s = k * options.control_period_s;
    input.pose = pose;
    input.velocity = velocity;
    input.scan = &scan;
    input.costmap = &*costmap;
    input.global_path = path;
    input.subgoal = subgoal;
    input.goal = scenario.goal;
    input.obstacles = &no_obstacles;
    auto result = planner.Plan(input);
    if (!result.ok()) {
      trace.error = std::string(result.status().message());
      return trace;
    }
    trace.commands.push_back(result->command);
    trace.terminations.push_back(result->termination);
    trace.solve_ms.push_back(result->solve_ms);
    if (!Finite(result->command)) return trace;  // kLimits reports it
    velocity = result->command;
    for (int s = 0; s < options.substeps; ++s) {
      pose = Integrate(pose, velocity, dt);
      if (DiscCollides(scenario.truth, pose.position(), radius)) {
        trace.collided = true;
        trace.collision_pose = pose;
        trace.poses.push_back(pose);
        return trace;
      }
    }
  }
  trace.poses.push_back(pose);
  return trace;
}

}  // namespace aio
