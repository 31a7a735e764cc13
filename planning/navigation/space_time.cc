#include "planning/navigation/space_time.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "planning/navigation/field_checks.h"
#include "planning/navigation/passage.h"

namespace aio {
namespace {

// Largest grid side (cells): the search is skipped beyond it.
constexpr int kMaxSide = 600;
}  // namespace

absl::Status CheckSpaceTimeConfig(const planning::SpaceTimeConfig& c) {
  constexpr absl::string_view kPrefix = "global_planner.space_time.";
  if (absl::Status s = CheckFields(kPrefix, {{"engage_m", c.engage_m()},
                                             {"target_ahead_m", c.target_ahead_m()},
                                             {"cell_m", c.cell_m()},
                                             {"speed_mps", c.speed_mps()},
                                             {"horizon_s", c.horizon_s()},
                                             {"lead_s", c.lead_s()},
                                             {"target_radius_m", c.target_radius_m()}});
      !s.ok()) {
    return s;
  }
  return CheckFields(kPrefix,
                     {{"wall_clearance_m", c.wall_clearance_m()},
                      {"person_clearance_m", c.person_clearance_m()},
                      {"prediction_s", c.prediction_s()},
                      {"margin_m", c.margin_m()},
                      {"goal_keep_m", c.goal_keep_m()}},
                     /*allow_zero=*/true);
}

absl::StatusOr<SpaceTime> SpaceTime::Create(const planning::SpaceTimeConfig& config,
                                            const Costmap* costmap) {
  if (costmap == nullptr) return absl::InvalidArgumentError("SpaceTime: null costmap");
  if (absl::Status s = CheckSpaceTimeConfig(config); !s.ok()) return s;
  return SpaceTime(config, costmap);
}

void SpaceTime::Reset() {
  prediction_.Reset();
  way_.clear();
  leading_ = false;
  num_led_ = 0;
}

std::vector<Vec2> SpaceTime::Search(const Vec2& from, const Vec2& target,
                                    const std::vector<DynamicObstacle>& people) const {
  const OccupancyGrid& g = costmap_->grid();
  const double res = config_.cell_m();
  const double margin = config_.margin_m();
  // The grid: round robot and target, on the map, aligned to its origin.
  const double map_x1 = g.origin_x_m + g.width * g.resolution_m;
  const double map_y1 = g.origin_y_m + g.height * g.resolution_m;
  const double x0 = std::max(g.origin_x_m, std::min(from.x(), target.x()) - margin);
  const double y0 = std::max(g.origin_y_m, std::min(from.y(), target.y()) - margin);
  const double x1 = std::min(map_x1, std::max(from.x(), target.x()) + margin);
  const double y1 = std::min(map_y1, std::max(from.y(), target.y()) + margin);
  const int w = static_cast<int>(std::ceil((x1 - x0) / res));
  const int h = static_cast<int>(std::ceil((y1 - y0) / res));
  if (w <= 0 || h <= 0 || w > kMaxSide || h > kMaxSide) return {};
  const int n = w * h;
  auto centre = [&](int k) {
    return Vec2(x0 + (k % w + 0.5) * res, y0 + (k / w + 0.5) * res);
  };
  auto cell_of = [&](const Vec2& p) {
    const int i = std::clamp(static_cast<int>((p.x() - x0) / res), 0, w - 1);
    const int j = std::clamp(static_cast<int>((p.y() - y0) / res), 0, h - 1);
    return j * w + i;
  };
  std::vector<uint8_t> free(n), at_target(n);
  for (int k = 0; k < n; ++k) {
    const Vec2 c = centre(k);
    free[k] = costmap_->DistanceAt(c.x(), c.y()) >= config_.wall_clearance_m();
    at_target[k] = (c - target).norm() <= config_.target_radius_m();
  }
  at_target[cell_of(target)] = 1;

  const double step_s = res / config_.speed_mps();
  const int steps = static_cast<int>(std::ceil(config_.horizon_s() / step_s));
  std::vector<std::vector<uint8_t>> reach;
  reach.reserve(steps + 1);
  reach.emplace_back(n, 0);
  reach[0][cell_of(from)] = 1;
  std::vector<uint8_t> blocked(n);
  // Step k grows by the 8-neighbourhood when odd, the 4-neighbourhood when
  // even: an octagon.
  auto diagonal_step = [](int k) { return k % 2 == 1; };
  int found = -1;
  for (int k = 1; k <= steps && found < 0; ++k) {
    const std::vector<uint8_t>& last = reach[k - 1];
    const double t = k * step_s;
    std::fill(blocked.begin(), blocked.end(), 0);
    for (size_t q = 0; q < people.size(); ++q) {
      const DynamicObstacle& p = people[q];
      const Vec2 at = prediction_.Predict(people, q, t);
      const double r = p.radius + config_.person_clearance_m() + 0.5 * p.velocity.norm() * step_s;
      const int i0 = std::max(0, static_cast<int>((at.x() - r - x0) / res));
      const int i1 = std::min(w - 1, static_cast<int>((at.x() + r - x0) / res));
      const int j0 = std::max(0, static_cast<int>((at.y() - r - y0) / res));
      const int j1 = std::min(h - 1, static_cast<int>((at.y() + r - y0) / res));
      for (int j = j0; j <= j1; ++j) {
        for (int i = i0; i <= i1; ++i) {
          if ((centre(j * w + i) - at).squaredNorm() < r * r) blocked[j * w + i] = 1;
        }
      }
    }
    std::vector<uint8_t> next(n, 0);
    bool any = false;
    const bool diagonal = diagonal_step(k);
    for (int j = 0; j < h; ++j) {
      for (int i = 0; i < w; ++i) {
        const int c = j * w + i;
        if (!free[c] || blocked[c]) continue;
        bool r = last[c];
        for (int dj = -1; dj <= 1 && !r; ++dj) {
          for (int di = -1; di <= 1 && !r; ++di) {
            if ((di == 0 && dj == 0) || (!diagonal && di != 0 && dj != 0)) continue;
            const int ni = i + di, nj = j + dj;
            if (ni >= 0 && nj >= 0 && ni < w && nj < h && last[nj * w + ni]) r = true;
          }
        }
        if (r) {
          next[c] = 1;
          any = true;
          if (at_target[c] && found < 0) found = c;
        }
      }
    }
    reach.push_back(std::move(next));
    if (!any) return {};
  }
  if (found < 0) return {};
  // Back from the target: each layer's cell came from itself or a
  // neighbour (of that step's kind) reached the layer before.
  const int last_layer = static_cast<int>(reach.size()) - 1;
  std::vector<int> cells(last_layer + 1);
  cells[last_layer] = found;
  for (int k = last_layer; k > 0; --k) {
    const int c = cells[k];
    const int i = c % w, j = c / w;
    int from_cell = -1;
    if (reach[k - 1][c]) from_cell = c;
    for (int pass = 0; pass < 2 && from_cell < 0; ++pass) {  // straight, then diagonal
      for (int dj = -1; dj <= 1 && from_cell < 0; ++dj) {
        for (int di = -1; di <= 1 && from_cell < 0; ++di) {
          const bool diag = di != 0 && dj != 0;
          if ((di == 0 && dj == 0) || diag != (pass == 1)) continue;
          if (diag && !diagonal_step(k)) continue;
          const int ni = i + di, nj = j + dj;
          if (ni >= 0 && nj >= 0 && ni < w && nj < h && reach[k - 1][nj * w + ni]) {
            from_cell = nj * w + ni;
          }
        }
      }
    }
    cells[k - 1] = from_cell;  // always found: cell k was grown from one
  }
  std::vector<Vec2> way;
  way.reserve(cells.size());
  for (int c : cells) way.push_back(centre(c));
  return way;
}

const Path2* SpaceTime::Update(double time_s, const Pose2& robot, const Path2& path,
                               const std::vector<DynamicObstacle>& people) {
  leading_ = false;
  prediction_.Remember(people, time_s);
  if (path.size() < 2) return nullptr;
  const Vec2 r = robot.position();
  const Vec2 goal = path.back().position();
  if ((r - goal).norm() <= config_.goal_keep_m()) return nullptr;
  bool near = false;
  for (const DynamicObstacle& p : people) {
    near = near || (p.position - r).norm() - p.radius <= config_.engage_m();
  }
  if (!near) return nullptr;
  // The target: target_ahead_m along the path from the robot's place.
  const std::vector<double> s = Arclengths(path);
  const PathPlace place = NearestPlace(path, s, r);
  const double s_target = place.s + config_.target_ahead_m();
  Vec2 target = goal;
  for (size_t i = place.segment; i + 1 < path.size(); ++i) {
    if (s[i + 1] >= s_target) {
      const double len = s[i + 1] - s[i];
      const double f = len > 0.0 ? (s_target - s[i]) / len : 0.0;
      target = path[i].position() + std::clamp(f, 0.0, 1.0) *
                                        (path[i + 1].position() - path[i].position());
      break;
    }
  }
  const std::vector<Vec2> plan = Search(r, target, people);
  if (plan.size() < 2) return nullptr;
  const double step_s = config_.cell_m() / config_.speed_mps();
  const size_t lead = std::min(plan.size() - 1,
                               static_cast<size_t>(std::ceil(config_.lead_s() / step_s)));
  way_.clear();
  way_.push_back(robot);
  for (size_t k = 1; k <= lead; ++k) {
    const Vec2 from = way_.back().position();
    if ((plan[k] - from).norm() < 1e-9) continue;
    way_.push_back({plan[k].x(), plan[k].y(), std::atan2(plan[k].y() - from.y(),
                                                         plan[k].x() - from.x())});
  }
  // Waiting: face where the way goes next.
  if (way_.size() == 1) {
    for (size_t k = lead + 1; k < plan.size(); ++k) {
      const Vec2 d = plan[k] - r;
      if (d.norm() > 1e-9) {
        way_.push_back({r.x(), r.y(), std::atan2(d.y(), d.x())});
        break;
      }
    }
    if (way_.size() == 1) way_.push_back(robot);
  }
  leading_ = true;
  ++num_led_;
  return &way_;
}

}  // namespace aio
