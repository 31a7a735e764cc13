#pragma once
// The static costmap: the known map, its exact Euclidean distance field and
// an inflated cost layer (after the ROS costmap_2d convention).
//
// A cell is lethal when its centre is closer than min_distance_m to an
// occupied cell's centre (or occupied itself); its cost decays linearly from
// 1 at min_distance_m to 0 at min_distance_m + inflation_m.

#include <algorithm>
#include <cstdint>
#include <vector>

#include "absl/status/statusor.h"
#include "core/geometry.h"
#include "core/occupancy_grid.h"
#include "perception/perception_config.pb.h"

namespace aio {

class Costmap {
 public:
  // InvalidArgument when the grid is empty or inconsistent, or the config
  // has negative distances.
  static absl::StatusOr<Costmap> Create(
      const OccupancyGrid& grid, const perception::PerceptionConfig& config);

  const OccupancyGrid& grid() const { return grid_; }
  int width() const { return grid_.width; }
  int height() const { return grid_.height; }
  double resolution_m() const { return grid_.resolution_m; }
  double min_distance_m() const { return min_distance_m_; }
  double inflation_m() const { return inflation_m_; }

  // Distance (m) from the centre of cell (cx, cy) to the nearest occupied
  // cell centre; 0 for occupied and out-of-bounds cells.
  double CellDistance(int cx, int cy) const {
    return grid_.InBounds(cx, cy) ? distance_m_[grid_.Index(cx, cy)] : 0.0;
  }
  // Bilinearly interpolated obstacle distance at a world point (m), minus
  // half a cell so that it approximates the distance to the obstacle's edge.
  double DistanceAt(double x, double y) const;
  // DistanceAt's 2 x 2 block beyond the padded field (out of line, so that
  // DistanceAt is small enough to inline).
  void OffFieldCorners(int x0, int y0, double* d00, double* d10, double* d01, double* d11) const;
  bool LethalCell(int cx, int cy) const {
    return CellDistance(cx, cy) < min_distance_m_ || grid_.Occupied(cx, cy);
  }
  bool LethalAt(double x, double y) const {
    int cx, cy;
    grid_.WorldToCell(x, y, &cx, &cy);
    return LethalCell(cx, cy);
  }
  // Cost in [0, 1]; 1 = lethal.
  double CellCost(int cx, int cy) const;

  // World coordinates of occupied cells that border free space (the
  // obstacle outline): the point set that TEB and MPC keep distance from.
  const std::vector<Vec2>& boundary_points() const { return boundary_points_; }

 private:
  Costmap() = default;

  OccupancyGrid grid_;
  double min_distance_m_ = 0.3;
  double inflation_m_ = 0.2;
  std::vector<float> distance_m_;
  // distance_m_ with a one-cell border of zeros (the out-of-bounds value),
  // so that DistanceAt needs no bounds checks near the map.
  std::vector<float> padded_distance_m_;
  double inv_resolution_ = 0.0;
  std::vector<Vec2> boundary_points_;
};

// Here, to be inlined into the local planners' loops.
__attribute__((always_inline)) inline double Costmap::DistanceAt(double x, double y) const {
  const double gx = (x - grid_.origin_x_m) * inv_resolution_ - 0.5;
  const double gy = (y - grid_.origin_y_m) * inv_resolution_ - 0.5;
  // Floor without a libm call (DistanceAt is the local planners' hot spot).
  int x0 = static_cast<int>(gx), y0 = static_cast<int>(gy);
  x0 -= gx < x0;
  y0 -= gy < y0;
  const double fx = gx - x0, fy = gy - y0;
  double d00, d10, d01, d11;
  if (x0 >= -1 && y0 >= -1 && x0 < grid_.width && y0 < grid_.height) {
    // Fast path: the 2 x 2 block lies in the padded field.
    const int stride = grid_.width + 2;
    const float* p = &padded_distance_m_[(y0 + 1) * stride + (x0 + 1)];
    d00 = p[0], d10 = p[1], d01 = p[stride], d11 = p[stride + 1];
  } else {
    OffFieldCorners(x0, y0, &d00, &d10, &d01, &d11);
  }
  const double d =
      (1 - fy) * ((1 - fx) * d00 + fx * d10) + fy * ((1 - fx) * d01 + fx * d11);
  return std::max(0.0, d - 0.5 * grid_.resolution_m);
}

}  // namespace aio
