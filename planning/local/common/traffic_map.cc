#include "planning/local/common/traffic_map.h"

#include <algorithm>
#include <cmath>

namespace aio {
namespace {

// Marks are rebased (multiplied down) before their weight exceeds e^40, far
// inside a float's range.
constexpr double kRebaseExponent = 40.0;

}  // namespace

void TrafficMap::Reset() {
  std::fill(marks_.begin(), marks_.end(), 0.0f);
  observed_ = false;
  scale_ = 0.0;
}

void TrafficMap::Observe(const std::vector<DynamicObstacle>& people, double time_s,
                         const OccupancyGrid& extent) {
  const double x0 = extent.origin_x_m, y0 = extent.origin_y_m;
  const double x1 = x0 + extent.width * extent.resolution_m;
  const double y1 = y0 + extent.height * extent.resolution_m;
  if (marks_.empty() || x0 != x0_ || y0 != y0_ || x1 != x1_ || y1 != y1_) {
    x0_ = x0;
    y0_ = y0;
    x1_ = x1;
    y1_ = y1;
    width_ = std::max(0, static_cast<int>(std::ceil((x1 - x0) / cell_m_)));
    height_ = std::max(0, static_cast<int>(std::ceil((y1 - y0) / cell_m_)));
    marks_.assign(static_cast<size_t>(width_) * height_, 0.0f);
    observed_ = false;
  }
  if (!observed_) {
    ref_s_ = time_s;
    last_s_ = time_s;
    observed_ = true;
  }
  const double dt = std::clamp(time_s - last_s_, 0.0, kMaxGapS);
  last_s_ = std::max(last_s_, time_s);
  // Each mark weighted at the middle of the time it counts for.
  if ((last_s_ - ref_s_) / memory_s_ > kRebaseExponent) {
    const float down = static_cast<float>(std::exp(-(last_s_ - ref_s_) / memory_s_));
    for (float& m : marks_) m *= down;
    ref_s_ = last_s_;
  }
  const double weight = std::exp((last_s_ - ref_s_) / memory_s_);
  scale_ = 1.0 / (weight * memory_s_);
  if (dt <= 0.0) return;
  const float mark = static_cast<float>(dt * weight * std::exp(-0.5 * dt / memory_s_));
  for (const DynamicObstacle& p : people) {
    const double r = p.radius + reach_m_;
    const double px = p.position.x(), py = p.position.y();
    if (!(px + r >= x0_ && px - r < x1_ && py + r >= y0_ && py - r < y1_)) continue;  // off (or NaN)
    const int i0 = std::max(0, static_cast<int>(std::floor((p.position.x() - r - x0_) / cell_m_)));
    const int i1 = std::min(width_ - 1, static_cast<int>((p.position.x() + r - x0_) / cell_m_));
    const int j0 = std::max(0, static_cast<int>(std::floor((p.position.y() - r - y0_) / cell_m_)));
    const int j1 = std::min(height_ - 1, static_cast<int>((p.position.y() + r - y0_) / cell_m_));
    for (int j = j0; j <= j1; ++j) {
      const double cy = y0_ + (j + 0.5) * cell_m_ - p.position.y();
      for (int i = i0; i <= i1; ++i) {
        const double cx = x0_ + (i + 0.5) * cell_m_ - p.position.x();
        if (cx * cx + cy * cy <= r * r) marks_[j * width_ + i] += mark;
      }
    }
  }
}

}  // namespace aio
