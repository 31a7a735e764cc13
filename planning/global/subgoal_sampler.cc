#include "planning/global/subgoal_sampler.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "absl/strings/str_cat.h"

namespace aio {

absl::StatusOr<SubgoalSampler> SubgoalSampler::Create(
    const planning::GlobalPlannerConfig& config) {
  const double l = config.subgoal_lookahead_m();
  if (!(l >= 0.0) || !std::isfinite(l)) {
    return absl::InvalidArgumentError(absl::StrCat(
        "global_planner.subgoal_lookahead_m = ", l, ": must be >= 0"));
  }
  return SubgoalSampler(l);
}

double ArclengthOfNearestPoint(const Path2& path, const Vec2& p) {
  double best_d2 = std::numeric_limits<double>::infinity();
  double best_s = 0.0, s = 0.0;
  for (size_t i = 0; i + 1 < path.size(); ++i) {
    const Vec2 a = path[i].position(), b = path[i + 1].position();
    const Vec2 ab = b - a;
    const double len2 = ab.squaredNorm();
    const double u =
        len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    const double d2 = (a + u * ab - p).squaredNorm();
    const double len = std::sqrt(len2);
    if (d2 < best_d2) {
      best_d2 = d2;
      best_s = s + u * len;
    }
    s += len;
  }
  return best_s;
}

Pose2 SubgoalSampler::Sample(const Path2& path, const Pose2& robot,
                             const Pose2& goal) const {
  if (path.size() < 2) return goal;
  const double target =
      ArclengthOfNearestPoint(path, robot.position()) + lookahead_m_;
  double s = 0.0;
  for (size_t i = 1; i < path.size(); ++i) {
    s += Distance(path[i - 1], path[i]);
    // A tiny tolerance so that a point exactly lookahead_m ahead counts.
    if (s >= target - 1e-9) return path[i];
  }
  return goal;
}

}  // namespace aio
