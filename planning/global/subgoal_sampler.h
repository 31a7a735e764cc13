#pragma once
// SubgoalSampler: the look-ahead point on the global path that the local
// planners steer towards (4.5 m ahead in the paper's training, 3.5 m in its
// evaluation).
//
// Sample() projects the robot onto the nearest path segment, measures path
// arclength from that projection, and returns the first path pose at least
// lookahead_m further along; the goal when the path ends sooner or is
// empty. Headings are the path's (see global_planner.h).

#include "absl/status/statusor.h"
#include "core/geometry.h"
#include "planning/global/global_planner_config.pb.h"

namespace aio {

class SubgoalSampler {
 public:
  // InvalidArgument when subgoal_lookahead_m is negative or not finite.
  static absl::StatusOr<SubgoalSampler> Create(
      const planning::GlobalPlannerConfig& config);

  Pose2 Sample(const Path2& path, const Pose2& robot, const Pose2& goal) const;

  double lookahead_m() const { return lookahead_m_; }

 private:
  explicit SubgoalSampler(double lookahead_m) : lookahead_m_(lookahead_m) {}

  double lookahead_m_;
};

// Arclength (m) along `path` of the point of `path` nearest to `p`.
double ArclengthOfNearestPoint(const Path2& path, const Vec2& p);

}  // namespace aio
