#pragma once
// StaticScanRenderer: the scan the robot would see if only the known static
// map existed, cast from the localized pose with the lidar's beam layout.
//
// Contract:
//  - Rays start at the pose's position (the lidar sits at the robot centre)
//    and stop at the first occupied cell, treated as an exact axis-aligned
//    box, so ranges match a ray cast against the map's cells as boxes (what
//    the MuJoCo world is built from) up to floating-point rounding.
//  - Beam i points at pose.theta + angle_min_rad + i * angle_increment_rad;
//    beams that hit nothing within range_max_m read range_max_m.
//  - A pose inside an occupied cell reads 0 on every beam.
//  - Outside the map rectangle is free unless the config's
//    static_scan_outside_map_occupied is set (then the border is a wall).
//  - Thread-compatible: Render() is const and may run concurrently.
//
// Speed: a grid traversal (Amanatides-Woo) that jumps through open space
// using a precomputed chessboard distance to the nearest occupied cell, so
// a beam costs a few cell visits instead of range/resolution.

#include <cstdint>
#include <vector>

#include "absl/status/statusor.h"
#include "core/geometry.h"
#include "core/occupancy_grid.h"
#include "core/scan.h"
#include "perception/perception_config.pb.h"

namespace aio {

// The angular layout of a planar lidar.
struct BeamLayout {
  double angle_min_rad = 0.0;
  double angle_increment_rad = 2.0 * M_PI / 360.0;
  int num_beams = 360;
  double range_max_m = 3.5;

  // The layout of an existing scan (its size is the beam count).
  static BeamLayout FromScan(const Scan& scan);
  // num_beams beams over angle_span_rad from angle_min_rad, as the
  // simulator's lidar lays them out: a full circle (span = 2 pi) uses
  // increment = span / num_beams, a partial span span / (num_beams - 1).
  static BeamLayout FromSpan(int num_beams, double angle_min_rad,
                             double angle_span_rad, double range_max_m);
};

class StaticScanRenderer {
 public:
  // InvalidArgument when the grid is empty or inconsistent, or the layout
  // has no beams, a non-finite angle or a non-positive range.
  static absl::StatusOr<StaticScanRenderer> Create(
      const OccupancyGrid& grid, const BeamLayout& layout,
      const perception::PerceptionConfig& config);

  const BeamLayout& layout() const { return layout_; }

  // Renders into `scan`, reusing its storage (no allocation once sized).
  void Render(const Pose2& pose, Scan* scan) const;
  Scan Render(const Pose2& pose) const;

  // Range (m) of a single ray from `origin` along world angle `angle_rad`,
  // clipped to range_max_m.
  double CastRay(const Vec2& origin, double angle_rad) const;

 private:
  StaticScanRenderer() = default;

  double Cast(double gx, double gy, double dx, double dy) const;

  BeamLayout layout_;
  bool outside_occupied_ = false;
  int width_ = 0;   // map cells along x
  int height_ = 0;  // map cells along y
  int stride_ = 0;  // padded row length (width_ + 2)
  double resolution_m_ = 0.0;
  double origin_x_m_ = 0.0;
  double origin_y_m_ = 0.0;
  double range_cells_ = 0.0;  // range_max in cell units
  // Padded by one cell on every side. kind_: 0 free, 1 occupied, 2 border.
  // jump_: chessboard distance (cells, capped at 255) to the nearest
  // occupied or border cell; 0 on those cells.
  std::vector<uint8_t> kind_;
  std::vector<uint8_t> jump_;
  // Beam directions in the robot frame.
  std::vector<double> beam_cos_;
  std::vector<double> beam_sin_;
};

}  // namespace aio
