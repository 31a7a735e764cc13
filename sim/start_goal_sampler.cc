#include "sim/start_goal_sampler.h"

#include <algorithm>
#include <cmath>
#include <deque>

#include "absl/strings/str_cat.h"

namespace aio {

FreeSpace::FreeSpace(const OccupancyGrid& grid, double robot_radius_m)
    : field_(grid), robot_radius_m_(robot_radius_m) {
  const int w = grid.width, h = grid.height;
  clearance_.resize(static_cast<size_t>(w) * h);
  component_.assign(static_cast<size_t>(w) * h, -1);
  for (int cy = 0; cy < h; ++cy) {
    for (int cx = 0; cx < w; ++cx) {
      clearance_[grid.Index(cx, cy)] = field_.CellClearance(cx, cy);
    }
  }
  int label = 0;
  std::deque<int> queue;
  for (int start = 0; start < w * h; ++start) {
    if (component_[start] >= 0 || clearance_[start] < robot_radius_m_) continue;
    component_[start] = label;
    queue.push_back(start);
    while (!queue.empty()) {
      const int c = queue.front();
      queue.pop_front();
      const int cx = c % w, cy = c / w;
      const int nbr[4][2] = {
          {cx + 1, cy}, {cx - 1, cy}, {cx, cy + 1}, {cx, cy - 1}};
      for (const auto& n : nbr) {
        if (!grid.InBounds(n[0], n[1])) continue;
        const int ni = grid.Index(n[0], n[1]);
        if (component_[ni] >= 0 || clearance_[ni] < robot_radius_m_) continue;
        component_[ni] = label;
        queue.push_back(ni);
      }
    }
    ++label;
  }
}

int FreeSpace::Component(int cx, int cy) const {
  if (!grid().InBounds(cx, cy)) return -1;
  return component_[grid().Index(cx, cy)];
}

int FreeSpace::ComponentAt(const Vec2& p) const {
  int cx, cy;
  grid().WorldToCell(p.x(), p.y(), &cx, &cy);
  return Component(cx, cy);
}

bool FreeSpace::Connected(const Vec2& a, const Vec2& b) const {
  const int ca = ComponentAt(a);
  return ca >= 0 && ca == ComponentAt(b);
}

std::vector<int> FreeSpace::CellsWithClearance(double min_clearance_m) const {
  std::vector<int> cells;
  for (int i = 0; i < static_cast<int>(clearance_.size()); ++i) {
    if (component_[i] >= 0 && clearance_[i] >= min_clearance_m) {
      cells.push_back(i);
    }
  }
  return cells;
}

absl::StatusOr<StartGoal> SampleStartGoal(const FreeSpace& space,
                                          const proto::EpisodeSpec& episode,
                                          double robot_radius_m,
                                          std::mt19937_64* rng) {
  const double clearance =
      std::max(episode.start_clearance_m(), robot_radius_m);
  const std::vector<int> cells = space.CellsWithClearance(clearance);
  if (cells.empty()) {
    return absl::FailedPreconditionError(
        absl::StrCat("no map cell has episode.start_clearance_m = ", clearance,
                     " m for a robot of radius ", robot_radius_m, " m"));
  }
  const OccupancyGrid& g = space.grid();
  std::uniform_int_distribution<size_t> pick(0, cells.size() - 1);
  std::uniform_real_distribution<double> heading(-M_PI, M_PI);
  int far_enough = 0;
  for (int attempt = 0; attempt < episode.max_sampling_attempts(); ++attempt) {
    const int s = cells[pick(*rng)];
    const int e = cells[pick(*rng)];
    const Vec2 ps = g.CellCenter(s % g.width, s / g.width);
    const Vec2 pe = g.CellCenter(e % g.width, e / g.width);
    if ((ps - pe).norm() < episode.min_start_goal_distance_m()) continue;
    ++far_enough;
    if (!space.Connected(ps, pe)) continue;
    StartGoal sg;
    sg.start = Pose2{ps.x(), ps.y(), heading(*rng)};
    sg.goal = pe;
    return sg;
  }
  return absl::FailedPreconditionError(absl::StrCat(
      "no connected start/goal pair at least episode.min_start_goal_distance_m"
      " = ",
      episode.min_start_goal_distance_m(), " m apart with clearance ",
      clearance, " m after episode.max_sampling_attempts = ",
      episode.max_sampling_attempts(), " draws (", far_enough,
      " were far enough apart)"));
}

}  // namespace aio
