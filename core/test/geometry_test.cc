#include "core/geometry.h"

#include <cmath>
#include <cstdint>

#include "absl/status/statusor.h"
#include "core/occupancy_grid.h"
#include "core/status_macros.h"
#include "gtest/gtest.h"

namespace aio {
namespace {

TEST(WrapAngleTest, MapsIntoHalfOpenInterval) {
  EXPECT_NEAR(WrapAngle(3.0 * M_PI), M_PI, 1e-12);
  EXPECT_NEAR(WrapAngle(-M_PI), M_PI, 1e-12);
  EXPECT_NEAR(WrapAngle(0.5), 0.5, 1e-12);
  EXPECT_NEAR(WrapAngle(-0.5 - 4.0 * M_PI), -0.5, 1e-12);
}

// The in-range shortcut gives what the fmod form gives, bit for bit (the
// lattice's rows were run with the fmod form).
TEST(WrapAngleTest, ShortcutEqualsFmodFormBitForBit) {
  auto by_fmod = [](double a) {
    a = std::fmod(a + M_PI, 2.0 * M_PI);
    if (a <= 0.0) a += 2.0 * M_PI;
    return a - M_PI;
  };
  const double edges[] = {0.0,  -0.0,           M_PI,         -M_PI,
                          1e-300, std::nextafter(M_PI, 0.0), std::nextafter(-M_PI, 0.0),
                          std::nextafter(M_PI, 4.0), std::nextafter(-M_PI, -4.0)};
  for (double a : edges) EXPECT_EQ(WrapAngle(a), by_fmod(a)) << a;
  uint64_t state = 12345;
  for (int k = 0; k < 200000; ++k) {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    const double a = (static_cast<double>(state >> 11) / 9007199254740992.0 - 0.5) * 8.0 * M_PI;
    ASSERT_EQ(WrapAngle(a), by_fmod(a)) << a;
  }
}

TEST(OccupancyGridTest, WorldToCellHonoursOriginAndResolution) {
  OccupancyGrid g;
  g.width = 4;
  g.height = 3;
  g.resolution_m = 0.5;
  g.origin_x_m = -1.0;
  g.origin_y_m = 2.0;
  g.occupied.assign(12, 0);
  g.occupied[g.Index(3, 2)] = 1;
  int cx, cy;
  g.WorldToCell(0.76, 3.1, &cx, &cy);
  EXPECT_EQ(cx, 3);
  EXPECT_EQ(cy, 2);
  EXPECT_TRUE(g.OccupiedAt(0.76, 3.1));
  EXPECT_FALSE(g.OccupiedAt(-0.9, 2.1));
  EXPECT_TRUE(g.OccupiedAt(-1.1, 2.1));  // outside counts as occupied
  EXPECT_DOUBLE_EQ(g.CellCenter(0, 0).x(), -0.75);
}

absl::StatusOr<int> Half(int x) {
  if (x % 2) return absl::InvalidArgumentError("odd");
  return x / 2;
}

absl::Status Quarter(int x, int* out) {
  ASSIGN_OR_RETURN(int h, Half(x));
  ASSIGN_OR_RETURN(*out, Half(h));
  return absl::OkStatus();
}

TEST(StatusMacrosTest, PropagateErrors) {
  int out = 0;
  EXPECT_TRUE(Quarter(8, &out).ok());
  EXPECT_EQ(out, 2);
  EXPECT_EQ(Quarter(6, &out).code(), absl::StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace aio
