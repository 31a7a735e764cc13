#pragma once
// Helpers shared by the sim tests: inline ASCII maps and a check that no
// MuJoCo warning was raised anywhere in the test.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/occupancy_grid.h"
#include "sim/mujoco_errors.h"

namespace aio {
namespace testing {

// Rows top (largest y) first; '#' = occupied, anything else free.
inline OccupancyGrid GridFromAscii(const std::vector<std::string>& rows,
                                   double resolution_m, double origin_x_m = 0.0,
                                   double origin_y_m = 0.0) {
  OccupancyGrid g;
  g.height = static_cast<int>(rows.size());
  g.width = static_cast<int>(rows[0].size());
  g.resolution_m = resolution_m;
  g.origin_x_m = origin_x_m;
  g.origin_y_m = origin_y_m;
  g.occupied.assign(g.width * g.height, 0);
  for (int r = 0; r < g.height; ++r) {
    for (int c = 0; c < g.width; ++c) {
      g.occupied[g.Index(c, g.height - 1 - r)] = rows[r][c] == '#' ? 1 : 0;
    }
  }
  return g;
}

// An empty w x h grid (cells) with a one-cell wall around it.
inline OccupancyGrid BoxedGrid(int w, int h, double resolution_m) {
  OccupancyGrid g;
  g.width = w;
  g.height = h;
  g.resolution_m = resolution_m;
  g.occupied.assign(w * h, 0);
  for (int x = 0; x < w; ++x)
    g.occupied[g.Index(x, 0)] = g.occupied[g.Index(x, h - 1)] = 1;
  for (int y = 0; y < h; ++y)
    g.occupied[g.Index(0, y)] = g.occupied[g.Index(w - 1, y)] = 1;
  return g;
}

// Fails the test if MuJoCo warned during it.
class NoMujocoWarnings : public ::testing::Test {
 protected:
  void SetUp() override {
    InstallMujocoHandlers();
    warnings_before_ = TotalMujocoWarnings();
  }
  // For tests that provoke a warning on purpose.
  void AcceptWarningsSoFar() { warnings_before_ = TotalMujocoWarnings(); }
  void TearDown() override {
    EXPECT_EQ(TotalMujocoWarnings(), warnings_before_)
        << "MuJoCo raised warnings during this test";
  }

 private:
  int64_t warnings_before_ = 0;
};

}  // namespace testing
}  // namespace aio
