#pragma once
// TrafficMap: where people have been lately -- for each place, the share of
// the recent past someone was within reach of it.
//
// Every Observe() marks, for the time since the last one (at most
// kMaxGapS), the cells within each person's radius + reach_m of where they
// are; what was marked fades with time constant memory_s. Share() is the
// faded time over memory_s: 1 where someone has stood all along, about a
// fifth on the line of a person who paces through it every 8 s, 0 where
// nobody has been. A planner that costs it waits and walks off the lines
// people walk, beyond what it can predict of them.
//
// The map covers the costmap's grid at cell_m; people off it are not
// marked, and a new map (another extent) starts it afresh.

#include <vector>

#include "core/geometry.h"
#include "core/occupancy_grid.h"

namespace aio {

class TrafficMap {
 public:
  // Longest time one observation counts for (s): a gap in the watching is
  // not taken for people standing where they were last seen.
  static constexpr double kMaxGapS = 0.5;

  TrafficMap(double cell_m, double memory_s, double reach_m)
      : cell_m_(cell_m), memory_s_(memory_s), reach_m_(reach_m) {}

  // New episode: forgets everyone.
  void Reset();
  // Marks where `people` are at `time_s` (increasing) on `extent`'s area.
  void Observe(const std::vector<DynamicObstacle>& people, double time_s,
               const OccupancyGrid& extent);
  // The share (0 to 1) of the last memory_s someone was within reach of
  // (x, y), as of the last Observe(); 0 off the map.
  double Share(double x, double y) const {
    if (!(x >= x0_ && y >= y0_ && x < x1_ && y < y1_)) return 0.0;  // also NaN
    const int i = static_cast<int>((x - x0_) / cell_m_);
    const int j = static_cast<int>((y - y0_) / cell_m_);
    if (i >= width_ || j >= height_) return 0.0;
    return marks_[j * width_ + i] * scale_;
  }

 private:
  double cell_m_, memory_s_, reach_m_;
  double x0_ = 0.0, y0_ = 0.0, x1_ = 0.0, y1_ = 0.0;
  int width_ = 0, height_ = 0;
  // Marked time, each mark weighted by exp((t - ref_s_) / memory_s) at its
  // time t: the fading is one factor for all cells (scale_).
  std::vector<float> marks_;
  double ref_s_ = 0.0;
  double last_s_ = 0.0;
  bool observed_ = false;
  double scale_ = 0.0;  // exp(-(last_s_ - ref_s_) / memory_s) / memory_s
};

}  // namespace aio
