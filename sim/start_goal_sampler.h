#pragma once
// Where a disc robot of a given radius can be and go on a static map, and a
// start/goal sampler built on it.
//
// FreeSpace marks the cells whose centre has clearance >= robot radius (from
// DistanceField, which also keeps off the grid edge) and labels their
// 4-connected components: two cells in one component are joined by a chain
// of robot-free cells.
//
// SampleStartGoal draws cell centres uniformly among cells with clearance
// >= max(start_clearance_m, robot radius), until start and goal are at least
// min_start_goal_distance_m apart and in one component. After
// max_sampling_attempts draws it returns FailedPrecondition saying which
// requirement could not be met. The start heading is uniform in (-pi, pi].

#include <random>
#include <vector>

#include "absl/status/statusor.h"
#include "core/geometry.h"
#include "core/occupancy_grid.h"
#include "proto/experiment_spec.pb.h"
#include "sim/distance_field.h"

namespace aio {

class FreeSpace {
 public:
  FreeSpace(const OccupancyGrid& grid, double robot_radius_m);

  double robot_radius_m() const { return robot_radius_m_; }
  const DistanceField& field() const { return field_; }
  const OccupancyGrid& grid() const { return field_.grid(); }
  // -1 when the robot does not fit at the cell's centre.
  int Component(int cx, int cy) const;
  int ComponentAt(const Vec2& p) const;
  bool Connected(const Vec2& a, const Vec2& b) const;
  // Cell indices (row-major) with clearance >= min_clearance_m, in a
  // component. Ascending order.
  std::vector<int> CellsWithClearance(double min_clearance_m) const;

 private:
  DistanceField field_;
  double robot_radius_m_;
  std::vector<double> clearance_;  // per cell
  std::vector<int> component_;     // per cell, -1 = robot does not fit
};

struct StartGoal {
  Pose2 start;
  Vec2 goal = Vec2::Zero();
};

absl::StatusOr<StartGoal> SampleStartGoal(const FreeSpace& space,
                                          const proto::EpisodeSpec& episode,
                                          double robot_radius_m,
                                          std::mt19937_64* rng);

}  // namespace aio
