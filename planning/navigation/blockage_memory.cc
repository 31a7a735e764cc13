#include "planning/navigation/blockage_memory.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "planning/navigation/field_checks.h"

namespace aio {

absl::Status CheckBlockageConfig(const planning::BlockageConfig& c) {
  constexpr absl::string_view kPrefix = "global_planner.blockage.";
  if (absl::Status s = CheckFields(kPrefix, {{"cell_m", c.cell_m()},
                                             {"persist_s", c.persist_s()},
                                             {"gap_s", c.gap_s()},
                                             {"forget_s", c.forget_s()}});
      !s.ok()) {
    return s;
  }
  return CheckFields(kPrefix,
                     {{"inflate_m", c.inflate_m()},
                      {"min_wall_distance_m", c.min_wall_distance_m()},
                      {"goal_keep_clear_m", c.goal_keep_clear_m()}},
                     /*allow_zero=*/true);
}

BlockageMemory::BlockageMemory(const planning::BlockageConfig& config,
                               const Costmap* base,
                               const perception::PerceptionConfig& perception,
                               bool learn)
    : config_(config), base_(base), perception_(perception), learn_(learn) {}

void BlockageMemory::Reset(const Vec2& goal) {
  goal_ = goal;
  cells_.clear();
  discs_.clear();
  num_blocked_ = 0;
  blocked_.reset();
}

bool BlockageMemory::Update(double time_s, const Pose2& pose,
                            const Scan& dynamic_scan) {
  bool changed = false;
  const auto expired = std::remove_if(discs_.begin(), discs_.end(), [&](const Disc& d) {
    return time_s >= d.until_s;
  });
  if (expired != discs_.end()) {
    discs_.erase(expired, discs_.end());
    changed = true;
  }
  if (!learn_) {
    if (changed) Rebuild();
    return changed;
  }
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  const double cell = config_.cell_m();
  for (int i = 0; i < dynamic_scan.size(); ++i) {
    const double r = dynamic_scan.ranges[i];
    if (!(r < dynamic_scan.range_max_m)) continue;
    const double a = dynamic_scan.angle(i);
    const double lx = r * std::cos(a), ly = r * std::sin(a);
    const Vec2 p(pose.x + c * lx - s * ly, pose.y + s * lx + c * ly);
    // Right at a wall: a return the known map nearly explains (localization
    // error), not something standing there.
    if (base_->DistanceAt(p.x(), p.y()) < config_.min_wall_distance_m()) continue;
    const int cx = static_cast<int>(std::floor(p.x() / cell));
    const int cy = static_cast<int>(std::floor(p.y() / cell));
    Cell& k = cells_[Key(cx, cy)];
    if (k.last_seen_s <= 0.0 || time_s - k.last_seen_s > config_.gap_s()) {
      if (!k.blocked) k.first_seen_s = time_s;  // a new presence
    }
    k.last_seen_s = time_s;
  }
  for (auto it = cells_.begin(); it != cells_.end();) {
    Cell& k = it->second;
    int cx, cy;
    Unpack(it->first, &cx, &cy);
    const Vec2 centre((cx + 0.5) * cell, (cy + 0.5) * cell);
    if (k.blocked && time_s - k.last_seen_s > config_.forget_s()) {
      it = cells_.erase(it);
      changed = true;
      continue;
    }
    if (!k.blocked && time_s - k.last_seen_s > config_.gap_s()) {
      it = cells_.erase(it);  // the presence broke off
      continue;
    }
    if (!k.blocked && time_s - k.first_seen_s >= config_.persist_s() &&
        (centre - goal_).norm() > config_.goal_keep_clear_m()) {
      k.blocked = true;
      changed = true;
    }
    ++it;
  }
  if (changed) Rebuild();
  return changed;
}

void BlockageMemory::AddDisc(const Vec2& centre, double radius_m, double until_s) {
  discs_.push_back({centre, radius_m, until_s});
  Rebuild();
}

void BlockageMemory::DropNewestDisc() {
  if (discs_.empty()) return;
  discs_.pop_back();
  Rebuild();
}

void BlockageMemory::Rebuild() {
  OccupancyGrid grid = base_->grid();
  for (const Disc& d : discs_) {
    int cx, cy;  // the centre's own cell is closed whatever the resolution
    grid.WorldToCell(d.centre.x(), d.centre.y(), &cx, &cy);
    int x0, y0, x1, y1;
    grid.WorldToCell(d.centre.x() - d.radius_m, d.centre.y() - d.radius_m, &x0, &y0);
    grid.WorldToCell(d.centre.x() + d.radius_m, d.centre.y() + d.radius_m, &x1, &y1);
    for (int y = std::max(0, y0); y <= std::min(grid.height - 1, y1); ++y) {
      for (int x = std::max(0, x0); x <= std::min(grid.width - 1, x1); ++x) {
        if ((grid.CellCenter(x, y) - d.centre).norm() <= d.radius_m ||
            (x == cx && y == cy)) {
          grid.occupied[grid.Index(x, y)] = 1;
        }
      }
    }
  }
  const double cell = config_.cell_m();
  num_blocked_ = 0;
  for (const auto& [key, k] : cells_) {
    if (!k.blocked) continue;
    ++num_blocked_;
    int cx, cy;
    Unpack(key, &cx, &cy);
    // The cell grown by inflate_m: the returns lie on the near side of
    // whoever stands there.
    const double grow = config_.inflate_m();
    const double wx0 = cx * cell - grow, wy0 = cy * cell - grow;
    const double wx1 = (cx + 1) * cell + grow, wy1 = (cy + 1) * cell + grow;
    int x0, y0, x1, y1;
    grid.WorldToCell(wx0, wy0, &x0, &y0);
    grid.WorldToCell(wx1, wy1, &x1, &y1);
    for (int y = std::max(0, y0); y <= std::min(grid.height - 1, y1); ++y) {
      for (int x = std::max(0, x0); x <= std::min(grid.width - 1, x1); ++x) {
        const Vec2 c = grid.CellCenter(x, y);
        const double dx = std::max({wx0 + grow - c.x(), 0.0, c.x() - (wx1 - grow)});
        const double dy = std::max({wy0 + grow - c.y(), 0.0, c.y() - (wy1 - grow)});
        if (dx * dx + dy * dy <= grow * grow) grid.occupied[grid.Index(x, y)] = 1;
      }
    }
  }
  if (num_blocked_ == 0 && discs_.empty()) {
    blocked_.reset();
    return;
  }
  absl::StatusOr<Costmap> made = Costmap::Create(grid, perception_);
  // The base grid and config made a costmap already; marking cells cannot
  // make them invalid. Keep planning on the base if it ever does.
  blocked_ = made.ok() ? std::make_shared<const Costmap>(*std::move(made)) : nullptr;
}

}  // namespace aio
