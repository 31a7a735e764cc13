#include "sim/lidar.h"

#include <algorithm>
#include <cmath>

namespace aio {
namespace {

constexpr double kTwoPi = 2.0 * M_PI;
// Angular slack so that a beam exactly on an extent's edge is still tested.
constexpr double kAngleSlackRad = 1e-7;
const mjtNum kIdentity[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};

double WrapPositive(double a) {
  a = std::fmod(a, kTwoPi);
  return a < 0.0 ? a + kTwoPi : a;
}

}  // namespace

LidarCaster::LidarCaster(const proto::LidarSpec& spec,
                         const std::vector<WallBox>& walls)
    : spec_(spec), num_beams_(std::max(1, spec.num_beams())) {
  const double span = spec.angle_span_rad();
  full_circle_ = std::abs(span - kTwoPi) < 1e-9;
  increment_ = full_circle_ || num_beams_ == 1 ? span / num_beams_
                                               : span / (num_beams_ - 1);
  for (int i = 0; i < num_beams_; ++i) {
    const double a = spec.angle_min_rad() + i * increment_;
    beam_cos_.push_back(std::cos(a));
    beam_sin_.push_back(std::sin(a));
  }
  num_walls_ = static_cast<int>(walls.size());
  for (const WallBox& w : walls) {
    wall_pos_.insert(wall_pos_.end(), {w.center_x_m, w.center_y_m, 0.0});
    wall_size_.insert(wall_size_.end(), {w.half_x_m, w.half_y_m, 1.0});
    wall_box_.insert(wall_box_.end(),
                     {w.center_x_m - w.half_x_m, w.center_y_m - w.half_y_m,
                      w.center_x_m + w.half_x_m, w.center_y_m + w.half_y_m});
  }
  bin_start_.resize(num_beams_ + 1);
  bin_fill_.resize(num_beams_ + 1);
}

void LidarCaster::AddCandidate(double lower_bound, int geom, double lo_rad,
                               double width_rad) {
  Candidate c{lower_bound, geom, 0.0, 0.0, false};
  if (width_rad < 0.0) {
    c.all_beams = true;
  } else {
    const double t = WrapPositive(lo_rad - beam0_angle_);
    c.beam_lo = (t - kAngleSlackRad) / increment_;
    c.beam_hi = (t + width_rad + kAngleSlackRad) / increment_;
  }
  candidates_.push_back(c);
}

void LidarCaster::AddWallCandidate(int i, double sx, double sy) {
  const double* b = &wall_box_[4 * i];
  const double dx = std::max({b[0] - sx, 0.0, sx - b[2]});
  const double dy = std::max({b[1] - sy, 0.0, sy - b[3]});
  const double lb = std::hypot(dx, dy);
  if (lb > spec_.range_max_m()) return;
  if (dx == 0.0 && dy == 0.0) {  // inside the box
    AddCandidate(0.0, i, 0.0, -1.0);
    return;
  }
  // Silhouette corners: the box's extreme directions seen from outside.
  const bool left = sx < b[0], below = sy < b[1];
  const double near_x = left ? b[0] : b[2], far_x = left ? b[2] : b[0];
  const double near_y = below ? b[1] : b[3], far_y = below ? b[3] : b[1];
  double ax1 = far_x, ay1 = near_y, ax2 = near_x, ay2 = far_y;  // diagonal
  if (dx == 0.0) {  // straight above or below: both near-side corners
    ax1 = b[0];
    ax2 = b[2];
    ay1 = ay2 = near_y;
  } else if (dy == 0.0) {  // straight left or right
    ay1 = b[1];
    ay2 = b[3];
    ax1 = ax2 = near_x;
  }
  const double a1 = std::atan2(ay1 - sy, ax1 - sx);
  const double a2 = std::atan2(ay2 - sy, ax2 - sx);
  const double w = WrapAngle(a2 - a1);  // the extent is under half a turn
  if (w >= 0.0) {
    AddCandidate(lb, i, a1, w);
  } else {
    AddCandidate(lb, i, a2, -w);
  }
}

void LidarCaster::CollectCandidates(const Pose2& sensor,
                                    const std::vector<Vec2>& disc_centers,
                                    const std::vector<double>& disc_radii) {
  const double sx = sensor.x, sy = sensor.y;
  for (int i = 0; i < num_walls_; ++i) AddWallCandidate(i, sx, sy);
  for (size_t k = 0; k < disc_centers.size(); ++k) {
    const double ox = disc_centers[k].x() - sx, oy = disc_centers[k].y() - sy;
    const double d = std::hypot(ox, oy), r = disc_radii[k];
    if (d - r > spec_.range_max_m()) continue;
    const int geom = num_walls_ + static_cast<int>(k);
    if (d <= r) {
      AddCandidate(0.0, geom, 0.0, -1.0);
      continue;
    }
    const double half = std::asin(r / d);
    AddCandidate(d - r, geom, std::atan2(oy, ox) - half, 2.0 * half);
  }
}

template <typename F>
void LidarCaster::ForEachRange(const Candidate& c, F&& f) const {
  const int n = num_beams_;
  if (c.all_beams) {
    f(0, n - 1);
    return;
  }
  const int first = static_cast<int>(std::ceil(c.beam_lo));
  const int last = static_cast<int>(std::floor(c.beam_hi));
  if (last < first) return;
  if (full_circle_) {  // first in [0, n]; the extent is under half a turn
    const int a = first % n, b = a + (last - first);
    if (b < n) {
      f(a, b);
    } else {
      f(a, n - 1);
      f(0, b - n);
    }
    return;
  }
  if (first <= n - 1) f(first, std::min(last, n - 1));
  // The part of the extent past 2 pi wraps to the low beam indices.
  const double shift = kTwoPi / increment_;
  const int lo = std::max(0, static_cast<int>(std::ceil(c.beam_lo - shift)));
  const int hi =
      std::min(n - 1, static_cast<int>(std::floor(c.beam_hi - shift)));
  if (lo <= hi) f(lo, hi);
}

void LidarCaster::FillBins() {
  std::sort(candidates_.begin(), candidates_.end(),
            [](const Candidate& a, const Candidate& b) {
              return a.lower_bound < b.lower_bound;
            });
  // Bin sizes by a difference array, then entries in lower-bound order.
  std::fill(bin_fill_.begin(), bin_fill_.end(), 0);
  for (const Candidate& c : candidates_) {
    ForEachRange(c, [&](int a, int b) {
      ++bin_fill_[a];
      --bin_fill_[b + 1];
    });
  }
  bin_start_[0] = 0;
  int running = 0;
  for (int i = 0; i < num_beams_; ++i) {
    running += bin_fill_[i];
    bin_start_[i + 1] = bin_start_[i] + running;
    bin_fill_[i] = bin_start_[i];
  }
  bins_.resize(bin_start_[num_beams_]);
  for (const Candidate& c : candidates_) {
    const BinEntry e{c.lower_bound, c.geom};
    ForEachRange(c, [&](int a, int b) {
      for (int i = a; i <= b; ++i) bins_[bin_fill_[i]++] = e;
    });
  }
}

void LidarCaster::Cast(const Pose2& sensor,
                       const std::vector<Vec2>& disc_centers,
                       const std::vector<double>& disc_radii, Scan* scan) {
  sensor_x_ = sensor.x;
  sensor_y_ = sensor.y;
  beam0_angle_ = sensor.theta + spec_.angle_min_rad();
  candidates_.clear();
  CollectCandidates(sensor, disc_centers, disc_radii);
  FillBins();
  disc_pos_.resize(3 * disc_centers.size());
  disc_size_.assign(3 * disc_centers.size(), 0.0);
  for (size_t k = 0; k < disc_centers.size(); ++k) {
    disc_pos_[3 * k] = disc_centers[k].x();
    disc_pos_[3 * k + 1] = disc_centers[k].y();
    disc_pos_[3 * k + 2] = 0.0;
    disc_size_[3 * k] = disc_radii[k];
  }
  scan->angle_min_rad = spec_.angle_min_rad();
  scan->angle_increment_rad = increment_;
  scan->range_max_m = spec_.range_max_m();
  scan->ranges.resize(num_beams_);
  const double c = std::cos(sensor.theta), s = std::sin(sensor.theta);
  const mjtNum pnt[3] = {sensor.x, sensor.y, 0.0};
  for (int i = 0; i < num_beams_; ++i) {
    const mjtNum vec[3] = {c * beam_cos_[i] - s * beam_sin_[i],
                           s * beam_cos_[i] + c * beam_sin_[i], 0.0};
    double best = spec_.range_max_m();
    for (int e = bin_start_[i]; e < bin_start_[i + 1]; ++e) {
      if (bins_[e].lower_bound >= best) break;
      const int g = bins_[e].geom;
      const mjtNum t =
          g < num_walls_
              ? mju_rayGeom(&wall_pos_[3 * g], kIdentity, &wall_size_[3 * g],
                            pnt, vec, mjGEOM_BOX)
              : mju_rayGeom(&disc_pos_[3 * (g - num_walls_)], kIdentity,
                            &disc_size_[3 * (g - num_walls_)], pnt, vec,
                            mjGEOM_SPHERE);
      if (t >= 0.0 && t < best) best = t;
    }
    scan->ranges[i] = static_cast<float>(best);
  }
}

void LidarCaster::Corrupt(std::mt19937_64* rng, Scan* scan) const {
  const double sigma = spec_.noise_stddev_m(), drop = spec_.dropout_prob();
  const float range = static_cast<float>(spec_.range_max_m());
  if (sigma > 0.0) {  // on hits only: a beam without a return stays at max
    std::normal_distribution<double> noise(0.0, sigma);
    for (float& r : scan->ranges) {
      if (r >= range) continue;
      r = std::clamp(static_cast<float>(r + noise(*rng)), 0.0f, range);
    }
  }
  if (drop > 0.0) {
    std::bernoulli_distribution dropped(drop);
    for (float& r : scan->ranges) {
      if (dropped(*rng)) r = range;
    }
  }
}

}  // namespace aio
