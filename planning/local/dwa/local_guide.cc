#include "planning/local/dwa/local_guide.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

namespace aio {
namespace {

constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};

}  // namespace

void LocalGuide::MarkBlocked(const Costmap& costmap, const Scan* scan_or_null,
                             const Pose2& robot, double inflation_m,
                             double no_hit_margin_m) {
  blocked_.assign(static_cast<size_t>(w_) * h_, 0);
  for (int cy = 0; cy < h_; ++cy) {
    for (int cx = 0; cx < w_; ++cx) {
      const double x = x0_ + (cx + 0.5) * res_, y = y0_ + (cy + 0.5) * res_;
      if (costmap.DistanceAt(x, y) < inflation_m) blocked_[cy * w_ + cx] = 1;
    }
  }
  if (scan_or_null == nullptr) return;
  const Scan& scan = *scan_or_null;
  const double no_hit = scan.range_max_m - no_hit_margin_m;
  const double r2 = inflation_m * inflation_m;
  const int span = static_cast<int>(std::ceil(inflation_m / res_));
  for (int i = 0; i < scan.size(); ++i) {
    const double r = scan.ranges[i];
    if (!std::isfinite(r) || r >= no_hit || r < 0.0) continue;
    const double a = robot.theta + scan.angle(i);
    const double px = robot.x + r * std::cos(a), py = robot.y + r * std::sin(a);
    const int pcx = static_cast<int>(std::floor((px - x0_) / res_));
    const int pcy = static_cast<int>(std::floor((py - y0_) / res_));
    for (int cy = std::max(0, pcy - span); cy <= std::min(h_ - 1, pcy + span);
         ++cy) {
      for (int cx = std::max(0, pcx - span); cx <= std::min(w_ - 1, pcx + span);
           ++cx) {
        const double dx = x0_ + (cx + 0.5) * res_ - px;
        const double dy = y0_ + (cy + 0.5) * res_ - py;
        if (dx * dx + dy * dy < r2) blocked_[cy * w_ + cx] = 1;
      }
    }
  }
}

bool LocalGuide::LineOfSight(const Vec2& a, const Vec2& b) const {
  const double len = (b - a).norm();
  const int n = std::max(1, static_cast<int>(std::ceil(len / (0.5 * res_))));
  for (int i = 1; i < n; ++i) {
    const Vec2 q = a + (b - a) * (static_cast<double>(i) / n);
    const int cx = static_cast<int>(std::floor((q.x() - x0_) / res_));
    const int cy = static_cast<int>(std::floor((q.y() - y0_) / res_));
    if (cx < 0 || cy < 0 || cx >= w_ || cy >= h_ || blocked_[cy * w_ + cx]) {
      return false;
    }
  }
  return true;
}

bool LocalGuide::Search(int from, int to) {
  const size_t n = static_cast<size_t>(w_) * h_;
  g_.assign(n, std::numeric_limits<float>::infinity());
  parent_.assign(n, -1);
  closed_.assign(n, 0);
  heap_.clear();
  const auto cmp = std::greater<std::pair<float, int>>();
  const int tx = to % w_, ty = to / w_;
  auto h = [&](int c) {
    const int dx = std::abs(c % w_ - tx), dy = std::abs(c / w_ - ty);
    return float(std::max(dx, dy) + (M_SQRT2 - 1.0) * std::min(dx, dy));
  };
  g_[from] = 0.0f;
  heap_.push_back({h(from), from});
  while (!heap_.empty()) {
    std::pop_heap(heap_.begin(), heap_.end(), cmp);
    const int c = heap_.back().second;
    heap_.pop_back();
    if (closed_[c]) continue;
    closed_[c] = 1;
    if (c == to) return true;
    const int cx = c % w_, cy = c / w_;
    for (int i = 0; i < 8; ++i) {
      const int nx = cx + kDx[i], ny = cy + kDy[i];
      if (nx < 0 || ny < 0 || nx >= w_ || ny >= h_) continue;
      const int nc = ny * w_ + nx;
      if (blocked_[nc] || closed_[nc]) continue;
      if (i >= 4 && (blocked_[cy * w_ + nx] || blocked_[ny * w_ + cx]))
        continue;
      const float ng = g_[c] + (i < 4 ? 1.0f : float(M_SQRT2));
      if (ng < g_[nc]) {
        g_[nc] = ng;
        parent_[nc] = c;
        heap_.push_back({ng + h(nc), nc});
        std::push_heap(heap_.begin(), heap_.end(), cmp);
      }
    }
  }
  return false;
}

std::optional<Vec2> LocalGuide::Carrot(const Costmap& costmap, const Scan* scan,
                                       const Pose2& robot, const Vec2& subgoal,
                                       double inflation_m,
                                       double no_hit_margin_m) {
  route_.clear();
  const Vec2 p = robot.position();
  Vec2 target = subgoal;
  const double dist = (subgoal - p).norm();
  if (dist > config_.guide_range_m()) {
    target = p + (subgoal - p) * (config_.guide_range_m() / dist);
  }
  res_ = config_.guide_resolution_m();
  const double m = config_.guide_margin_m();
  x0_ = std::min(p.x(), target.x()) - m;
  y0_ = std::min(p.y(), target.y()) - m;
  w_ = static_cast<int>(
      std::ceil((std::max(p.x(), target.x()) + m - x0_) / res_));
  h_ = static_cast<int>(
      std::ceil((std::max(p.y(), target.y()) + m - y0_) / res_));
  MarkBlocked(costmap, scan, robot, inflation_m, no_hit_margin_m);
  auto cell = [&](const Vec2& q) {
    const int cx = std::clamp(int(std::floor((q.x() - x0_) / res_)), 0, w_ - 1);
    const int cy = std::clamp(int(std::floor((q.y() - y0_) / res_)), 0, h_ - 1);
    return cy * w_ + cx;
  };
  const int from = cell(p), to = cell(target);
  blocked_[from] = 0;
  if (blocked_[to]) return std::nullopt;
  if (LineOfSight(p, target)) {
    route_ = {p, target};
    return target;
  }
  if (!Search(from, to)) return std::nullopt;
  std::vector<int> cells;
  for (int c = to; c != -1; c = parent_[c]) cells.push_back(c);
  std::reverse(cells.begin(), cells.end());
  for (int c : cells) {
    route_.emplace_back(x0_ + (c % w_ + 0.5) * res_,
                        y0_ + (c / w_ + 0.5) * res_);
  }
  double along = 0.0;
  for (size_t i = 1; i + 1 < route_.size(); ++i) {
    along += (route_[i] - route_[i - 1]).norm();
    if (along >= config_.guide_carrot_m()) return route_[i];
  }
  return target;
}

}  // namespace aio
