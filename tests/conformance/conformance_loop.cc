// The closed loop of the conformance suite: scenario stepping, scan
// rendering and collision checks (see local_planner_conformance.h).
#include <algorithm>
#include <cmath>

#include "absl/strings/str_cat.h"
#include "core/status_macros.h"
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
  const absl::Status status = ParseTextSpec(
      config_text, absl::StrCat("conformance case ", label), &c.config);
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

namespace {

// What the loop builds once per scenario.
struct LoopWorld {
  std::optional<Costmap> costmap;
  std::optional<StaticScanRenderer> renderer;
  std::optional<SubgoalSampler> sampler;
  std::optional<GlobalPlanScheduler> scheduler;
};

absl::Status BuildLoopWorld(const ConformanceScenario& scenario,
                            const ConformanceOptions& options,
                            LoopWorld* world) {
  const perception::PerceptionConfig perception;
  ASSIGN_OR_RETURN(Costmap costmap,
                   Costmap::Create(scenario.known, perception));
  world->costmap.emplace(std::move(costmap));
  ASSIGN_OR_RETURN(
      StaticScanRenderer renderer,
      StaticScanRenderer::Create(scenario.truth,
                                 BeamLayout::FromSpan(360, 0.0, 2 * M_PI, 3.5),
                                 perception));
  world->renderer.emplace(std::move(renderer));
  planning::GlobalPlannerConfig global;
  global.set_subgoal_lookahead_m(options.subgoal_lookahead_m);
  ASSIGN_OR_RETURN(SubgoalSampler sampler, SubgoalSampler::Create(global));
  world->sampler.emplace(sampler);
  if (scenario.global_planner.has_value()) {
    ASSIGN_OR_RETURN(GlobalPlanScheduler scheduler,
                     GlobalPlanScheduler::Create(*scenario.global_planner));
    world->scheduler.emplace(std::move(scheduler));
  }
  return absl::OkStatus();
}

// Follows `command` for one control period; false on a collision (then
// recorded in `trace`).
bool Advance(const ConformanceScenario& scenario,
             const ConformanceOptions& options, double radius,
             const Twist& command, Pose2* pose, ConformanceTrace* trace) {
  const double dt = options.control_period_s / options.substeps;
  for (int s = 0; s < options.substeps; ++s) {
    *pose = Integrate(*pose, command, dt);
    if (DiscCollides(scenario.truth, pose->position(), radius)) {
      trace->collided = true;
      trace->collision_pose = *pose;
      return false;
    }
  }
  return true;
}

}  // namespace

ConformanceTrace RunConformanceScenario(LocalPlanner& planner,
                                        const ConformanceScenario& scenario,
                                        const ConformanceOptions& options) {
  ConformanceTrace trace;
  LoopWorld world;
  const absl::Status built = BuildLoopWorld(scenario, options, &world);
  if (!built.ok()) {
    trace.error = "bad scenario: " + std::string(built.message());
    return trace;
  }
  const std::vector<DynamicObstacle> no_obstacles;
  const int calls = static_cast<int>(
      std::ceil(scenario.duration_s / options.control_period_s));
  LocalPlanInput input;
  input.pose = scenario.start;
  input.velocity = scenario.start_velocity;
  input.goal = scenario.goal;
  input.costmap = &*world.costmap;
  input.obstacles = &no_obstacles;
  Scan scan;
  input.scan = &scan;
  planner.Reset();
  for (int k = 0; k < calls; ++k) {
    trace.poses.push_back(input.pose);
    if (!trace.reached_goal &&
        Distance(input.pose, scenario.goal) < options.goal_tolerance_m) {
      trace.reached_goal = true;
      trace.reached_time_s = k * options.control_period_s;
      if (scenario.stop_at_goal) return trace;
    }
    input.time_s = k * options.control_period_s;
    world.renderer->Render(input.pose, &scan);
    if (world.scheduler.has_value()) {
      trace.global_plans += world.scheduler->Update(
          input.time_s, *world.costmap, input.pose, scenario.goal);
      input.global_path = &world.scheduler->path();
      input.subgoal = world.scheduler->Subgoal(input.pose, scenario.goal);
    } else {
      input.global_path = &scenario.path;
      input.subgoal =
          world.sampler->Sample(scenario.path, input.pose, scenario.goal);
    }
    auto result = planner.Plan(input);
    if (!result.ok()) {
      trace.error = std::string(result.status().message());
      return trace;
    }
    trace.commands.push_back(result->command);
    trace.terminations.push_back(result->termination);
    trace.solve_ms.push_back(result->solve_ms);
    if (!Finite(result->command)) return trace;  // kLimits reports it
    input.velocity = result->command;
    if (!Advance(scenario, options, planner.robot().radius_m, input.velocity,
                 &input.pose, &trace)) {
      break;
    }
  }
  trace.poses.push_back(input.pose);
  return trace;
}

}  // namespace aio
