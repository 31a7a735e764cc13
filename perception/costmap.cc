#include "perception/costmap.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "absl/strings/str_cat.h"
#include "core/distance_transform.h"

namespace aio {
namespace {

// Distance (in cells) reported when the map has no obstacle at all.
constexpr double kNoObstacleCells = 1e10;

}  // namespace

absl::StatusOr<Costmap> Costmap::Create(
    const OccupancyGrid& grid, const perception::PerceptionConfig& config) {
  if (grid.width <= 0 || grid.height <= 0 || !(grid.resolution_m > 0.0) ||
      grid.occupied.size() != static_cast<size_t>(grid.width) * grid.height) {
    return absl::InvalidArgumentError(absl::StrCat(
        "costmap: inconsistent grid ", grid.width, "x", grid.height, " at ",
        grid.resolution_m, " m with ", grid.occupied.size(), " cells"));
  }
  if (config.min_distance_m() < 0.0 || config.inflation_m() < 0.0) {
    return absl::InvalidArgumentError(absl::StrCat(
        "perception.min_distance_m = ", config.min_distance_m(),
        ", inflation_m = ", config.inflation_m(), ": must be >= 0"));
  }
  Costmap map;
  map.grid_ = grid;
  map.min_distance_m_ = config.min_distance_m();
  map.inflation_m_ = config.inflation_m();
  const int w = grid.width, h = grid.height;
  const std::vector<int32_t> nearest = NearestOccupiedCells(grid);
  map.distance_m_.resize(nearest.size());
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const int32_t o = nearest[grid.Index(x, y)];
      map.distance_m_[grid.Index(x, y)] =
          o < 0 ? static_cast<float>(kNoObstacleCells * grid.resolution_m)
                : static_cast<float>(std::hypot(x - o % w, y - o / w) *
                                     grid.resolution_m);
    }
  }
  map.inv_resolution_ = 1.0 / grid.resolution_m;
  map.padded_distance_m_.assign(static_cast<size_t>(w + 2) * (h + 2), 0.0f);
  for (int y = 0; y < h; ++y) {
    std::copy(map.distance_m_.begin() + static_cast<size_t>(y) * w,
              map.distance_m_.begin() + static_cast<size_t>(y + 1) * w,
              map.padded_distance_m_.begin() + (y + 1) * (w + 2) + 1);
  }
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if (!grid.occupied[y * w + x]) continue;
      const bool border = (x > 0 && !grid.occupied[y * w + x - 1]) ||
                          (x + 1 < w && !grid.occupied[y * w + x + 1]) ||
                          (y > 0 && !grid.occupied[(y - 1) * w + x]) ||
                          (y + 1 < h && !grid.occupied[(y + 1) * w + x]);
      if (border) map.boundary_points_.push_back(grid.CellCenter(x, y));
    }
  }
  return map;
}

void Costmap::OffFieldCorners(int x0, int y0, double* d00, double* d10, double* d01,
                              double* d11) const {
  *d00 = CellDistance(x0, y0), *d10 = CellDistance(x0 + 1, y0);
  *d01 = CellDistance(x0, y0 + 1), *d11 = CellDistance(x0 + 1, y0 + 1);
}

double Costmap::CellCost(int cx, int cy) const {
  if (LethalCell(cx, cy)) return 1.0;
  if (inflation_m_ <= 0.0) return 0.0;
  const double over = CellDistance(cx, cy) - min_distance_m_;
  return std::max(0.0, 1.0 - over / inflation_m_);
}

}  // namespace aio
