#include "planning/global/global_planner.h"

#include <chrono>
#include <cmath>

#include "absl/strings/str_cat.h"

namespace aio {
namespace {

// kOk when `p` is a usable endpoint, else `bad` with a reason.
GlobalPlanStatus CheckEndpoint(const Costmap& costmap, const Pose2& p,
                               GlobalPlanStatus bad, const char* what,
                               std::string* detail) {
  if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
    *detail = absl::StrCat(what, " (", p.x, ", ", p.y, ") is not finite");
    return bad;
  }
  int cx, cy;
  costmap.grid().WorldToCell(p.x, p.y, &cx, &cy);
  if (!costmap.grid().InBounds(cx, cy)) {
    *detail = absl::StrCat(what, " (", p.x, ", ", p.y, ") is outside the map");
    return bad;
  }
  if (costmap.grid().Occupied(cx, cy)) {
    *detail = absl::StrCat(what, " (", p.x, ", ", p.y, ") is in an obstacle");
    return bad;
  }
  return GlobalPlanStatus::kOk;
}

}  // namespace

absl::string_view GlobalPlanStatusName(GlobalPlanStatus status) {
  switch (status) {
    case GlobalPlanStatus::kOk:
      return "ok";
    case GlobalPlanStatus::kNoPath:
      return "no_path";
    case GlobalPlanStatus::kInvalidStart:
      return "invalid_start";
    case GlobalPlanStatus::kInvalidGoal:
      return "invalid_goal";
    case GlobalPlanStatus::kTimeout:
      return "timeout";
  }
  return "unknown";
}

GlobalPlanResult GlobalPlanner::Plan(const Costmap& costmap, const Pose2& start,
                                     const Pose2& goal) {
  const auto t0 = std::chrono::steady_clock::now();
  GlobalPlanResult result;
  result.status = CheckEndpoint(costmap, start, GlobalPlanStatus::kInvalidStart,
                                "start", &result.detail);
  if (result.ok()) {
    result.status = CheckEndpoint(costmap, goal, GlobalPlanStatus::kInvalidGoal,
                                  "goal", &result.detail);
  }
  if (result.ok()) {
    result = DoPlan(costmap, start.position(), goal.position());
    if (result.ok()) {
      AssignPathHeadings(&result.path);
    } else {
      result.path.clear();
    }
  }
  const auto t1 = std::chrono::steady_clock::now();
  result.plan_ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
  return result;
}

void AssignPathHeadings(Path2* path) {
  const size_t n = path->size();
  for (size_t i = 0; i + 1 < n; ++i) {
    Pose2& a = (*path)[i];
    const Pose2& b = (*path)[i + 1];
    a.theta = (a.x == b.x && a.y == b.y) ? (i > 0 ? (*path)[i - 1].theta : 0.0)
                                         : std::atan2(b.y - a.y, b.x - a.x);
  }
  if (n >= 2) (*path)[n - 1].theta = (*path)[n - 2].theta;
}

double PathLength(const Path2& path) {
  double length = 0.0;
  for (size_t i = 1; i < path.size(); ++i)
    length += Distance(path[i - 1], path[i]);
  return length;
}

}  // namespace aio
