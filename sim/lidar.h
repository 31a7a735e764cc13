#pragma once
// A planar 2-D lidar cast with MuJoCo's analytic ray-geom tests
// (mju_rayGeom) against the static wall boxes and the dynamic discs (MuJoCo
// spheres centred in the scan plane), never against the robot itself.
//
// Speed: once per scan, every geom within range is binned into the beams its
// angular extent covers (boxes: the two silhouette corners; discs:
// asin(r/d)), candidates sorted by their lower-bound distance; each beam then
// tests its bin nearest-first and stops when the next lower bound exceeds its
// best hit. This gives exactly the ranges of testing every geom.
//
// Beam i is at angle_min + i * increment (robot frame); a full circle
// (angle_span = 2 pi) uses increment = span / num_beams, a partial span
// span / (num_beams - 1). Beams without a hit within range_max read
// range_max. Noise (Gaussian on beams with a return, clamped to
// [0, range_max]) and dropout (beam reads range_max) are drawn from the
// caller's RNG only when non-zero.

#include <mujoco/mujoco.h>

#include <random>
#include <vector>

#include "core/geometry.h"
#include "core/scan.h"
#include "proto/experiment_spec.pb.h"
#include "sim/wall_boxes.h"

namespace aio {

class LidarCaster {
 public:
  LidarCaster(const proto::LidarSpec& spec, const std::vector<WallBox>& walls);

  // Casts from sensor pose (the scan plane is z = 0) into scan->ranges; the
  // scan's angle fields are set too.
  void Cast(const Pose2& sensor, const std::vector<Vec2>& disc_centers,
            const std::vector<double>& disc_radii, Scan* scan);

  // Noise and dropout per LidarSpec.
  void Corrupt(std::mt19937_64* rng, Scan* scan) const;

  int num_beams() const { return num_beams_; }
  double angle_increment_rad() const { return increment_; }

 private:
  struct Candidate {
    double lower_bound;  // distance from the sensor to the geom, m
    int geom;            // < walls: wall index; else disc index + walls
    double beam_lo;      // angular extent in beam units from beam 0,
    double beam_hi;      // unwrapped: beam_lo in [0, num_beams)
    bool all_beams;
  };

  void AddCandidate(double lower_bound, int geom, double lo_rad,
                    double width_rad);
  void AddWallCandidate(int wall, double sensor_x, double sensor_y);
  void CollectCandidates(const Pose2& sensor,
                         const std::vector<Vec2>& disc_centers,
                         const std::vector<double>& disc_radii);
  void FillBins();
  // Calls f(first, last) for the inclusive beam index ranges of c.
  template <typename F>
  void ForEachRange(const Candidate& c, F&& f) const;

  proto::LidarSpec spec_;
  int num_beams_;
  double increment_;
  bool full_circle_;
  std::vector<double> beam_cos_, beam_sin_;  // robot frame
  int num_walls_;
  std::vector<mjtNum> wall_pos_, wall_size_;  // 3 per wall
  std::vector<double> wall_box_;              // x0, y0, x1, y1 per wall
  // Per-scan scratch.
  double sensor_x_ = 0, sensor_y_ = 0, beam0_angle_ = 0;
  std::vector<Candidate> candidates_;
  struct BinEntry {
    double lower_bound;
    int geom;
  };
  std::vector<int> bin_start_, bin_fill_;
  std::vector<BinEntry> bins_;
  std::vector<mjtNum> disc_pos_, disc_size_;
};

}  // namespace aio
