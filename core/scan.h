#pragma once
// A planar range scan. Beam i points at angle_min + i * angle_increment in
// the robot frame; ranges beyond range_max read as range_max.

#include <vector>

namespace aio {

struct Scan {
  double angle_min_rad = 0.0;
  double angle_increment_rad = 0.0;
  double range_max_m = 3.5;
  std::vector<float> ranges;  // m

  int size() const { return static_cast<int>(ranges.size()); }
  double angle(int i) const { return angle_min_rad + i * angle_increment_rad; }
};

}  // namespace aio
