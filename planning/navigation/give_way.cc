#include "planning/navigation/give_way.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "planning/navigation/field_checks.h"
#include "planning/navigation/passage.h"

namespace aio {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Arclength step at which the path's cross-section is measured (m).
constexpr double kSectionStep = 0.1;

}  // namespace

absl::Status CheckGiveWayConfig(const planning::GiveWayConfig& c) {
  constexpr absl::string_view kPrefix = "global_planner.give_way.";
  if (absl::Status s = CheckFields(kPrefix, {{"pass_width_m", c.pass_width_m()},
                                             {"lookahead_m", c.lookahead_m()},
                                             {"path_distance_m", c.path_distance_m()},
                                             {"min_approach_mps", c.min_approach_mps()},
                                             {"search_radius_m", c.search_radius_m()},
                                             {"refuge_offset_m", c.refuge_offset_m()},
                                             {"speed_mps", c.speed_mps()},
                                             {"max_wait_s", c.max_wait_s()}});
      !s.ok()) {
    return s;
  }
  return CheckFields(kPrefix,
                     {{"refuge_clearance_m", c.refuge_clearance_m()},
                      {"margin_s", c.margin_s()},
                      {"traverse_clearance_m", c.traverse_clearance_m()},
                      {"min_narrow_length_m", c.min_narrow_length_m()}},
                     /*allow_zero=*/true);
}

absl::StatusOr<GiveWay> GiveWay::Create(const planning::GiveWayConfig& config,
                                        const Costmap* costmap) {
  if (costmap == nullptr) return absl::InvalidArgumentError("GiveWay: null costmap");
  if (absl::Status s = CheckGiveWayConfig(config); !s.ok()) return s;
  return GiveWay(config, costmap);
}

void GiveWay::Reset() {
  state_ = State::kWatching;
  since_s_ = 0.0;
  way_.clear();
  num_give_ways_ = 0;
}

double GiveWay::CrossSection(const Vec2& point, const Vec2& along) const {
  return PassageWidth(costmap_->grid(), point, along, config_.pass_width_m());
}

std::vector<GiveWay::Oncoming> GiveWay::FindOncoming(
    const Pose2& robot, const Path2& path, const std::vector<DynamicObstacle>& people,
    bool require_narrow) const {
  std::vector<Oncoming> out;
  const int n = static_cast<int>(path.size());
  if (n < 2 || people.empty()) return out;
  const std::vector<double> s = Arclengths(path);
  // The robot's place on the path.
  const Vec2 r = robot.position();
  const PathPlace place = NearestPlace(path, s, r);
  const int seg0 = place.segment;
  const double s_robot = place.s;
  const double s_end = s_robot + config_.lookahead_m();
  for (const DynamicObstacle& p : people) {
    const double speed = p.velocity.norm();
    const Vec2 to_robot = r - p.position;
    const double gap = to_robot.norm();
    if (speed < config_.min_approach_mps() || gap <= 0.0 ||
        p.velocity.dot(to_robot) / gap < config_.min_approach_mps()) {
      continue;  // standing, or not closing on the robot
    }
    // Nearest point of the path ahead (robot .. robot + lookahead).
    double best = kInf, s_person = 0.0;
    Vec2 person_on_path = p.position;
    for (int i = seg0; i + 1 < n && s[i] <= s_end; ++i) {
      const Vec2 a = path[i].position(), b = path[i + 1].position();
      const double t = ProjectOnSegment(a, b, p.position);
      const double si = s[i] + t * (s[i + 1] - s[i]);
      if (si < s_robot || si > s_end) continue;
      const double d = (a + t * (b - a) - p.position).norm();
      if (d < best) {
        best = d;
        s_person = si;
        person_on_path = a + t * (b - a);
      }
    }
    if (best > config_.path_distance_m()) continue;
    // How much of the path between the two is narrow (sampled every
    // kSectionStep of arclength; only when it matters), and the person's
    // walk: the path from them back to the robot.
    double narrow_run = 0.0, longest_narrow = 0.0;  // m of path below pass_width_m
    double next_sample = s_robot;
    Oncoming o;
    o.speed = speed;
    for (int i = seg0; i + 1 < n && s[i] <= s_person; ++i) {
      const Vec2 a = path[i].position(), b = path[i + 1].position();
      const double len = s[i + 1] - s[i];
      if (len <= 0.0) continue;
      const Vec2 along = (b - a) / len;
      for (; require_narrow && next_sample <= std::min(s[i + 1], s_person);
           next_sample += kSectionStep) {
        const Vec2 at = a + (std::max(next_sample, s[i]) - s[i]) * along;
        if (CrossSection(at, along) < config_.pass_width_m()) {
          narrow_run += kSectionStep;
          longest_narrow = std::max(longest_narrow, narrow_run);
        } else {
          narrow_run = 0.0;
        }
      }
      o.walk.push_back(a + (std::max(s[i], s_robot) - s[i]) * along);
    }
    if ((require_narrow && longest_narrow < config_.min_narrow_length_m()) || o.walk.empty()) {
      continue;
    }
    // The path shifted sideways to the person (the path need not run down
    // the corridor's middle, nor the person).
    const Vec2 shift = p.position - person_on_path;
    for (Vec2& w : o.walk) w += shift;
    o.walk.push_back(p.position);
    std::reverse(o.walk.begin(), o.walk.end());
    // On past the robot's place, the way the path came.
    const Vec2 a = path[seg0].position(), b = path[seg0 + 1].position();
    const Vec2 back = (a - b).norm() > 0.0 ? Vec2((a - b).normalized()) : Vec2(-p.velocity / speed);
    o.walk.push_back(o.walk.back() + config_.search_radius_m() * back);
    out.push_back(std::move(o));
  }
  return out;
}

double GiveWay::OffsetFrom(const Oncoming& o, const Vec2& p, double* along) {
  double best = kInf, best_along = 0.0, walked = 0.0;
  for (size_t i = 0; i + 1 < o.walk.size(); ++i) {
    const Vec2& a = o.walk[i];
    const Vec2& b = o.walk[i + 1];
    const double t = ProjectOnSegment(a, b, p);
    const double d = (a + t * (b - a) - p).norm();
    const double len = (b - a).norm();
    if (d < best) {
      best = d;
      best_along = walked + t * len;
    }
    walked += len;
  }
  if (along != nullptr) *along = best_along;
  return best;
}

bool GiveWay::FindRefuge(const Pose2& robot, const Vec2& goal,
                         const std::vector<Oncoming>& oncoming,
                         const std::vector<DynamicObstacle>& people) {
  const WayTree tree(*costmap_, robot.position(), config_.search_radius_m(),
                     config_.traverse_clearance_m(), people);
  int best_in_time = -1, best_late = -1;
  double best_score = kInf, best_slack = -kInf;
  for (const WayTree::Cell& cell : tree.cells()) {
    if (cell.wall_m < config_.refuge_clearance_m()) continue;
    double arrive_s = kInf;  // when the first oncoming person gets near
    bool off_every_line = true;
    for (const Oncoming& o : oncoming) {
      double along = 0.0;
      if (OffsetFrom(o, cell.centre, &along) < config_.refuge_offset_m()) off_every_line = false;
      arrive_s = std::min(arrive_s, std::max(0.0, along - config_.refuge_offset_m()) / o.speed);
    }
    if (!off_every_line) continue;
    const double slack = arrive_s - cell.way_m / config_.speed_mps() - config_.margin_s();
    const double score = cell.way_m + (cell.centre - goal).norm();
    if (slack >= 0.0 && score < best_score) {
      best_score = score;
      best_in_time = cell.key;
    }
    if (slack > best_slack) {
      best_slack = slack;
      best_late = cell.key;
    }
  }
  int chosen = best_in_time;
  if (chosen < 0 && best_late >= 0 && best_slack >= -config_.margin_s()) chosen = best_late;
  if (chosen < 0) return false;
  way_ = tree.WayTo(robot, chosen);
  refuge_ = way_.back().position();
  return true;
}

const Path2* GiveWay::Update(double time_s, const Pose2& robot, const Path2& path,
                             const std::vector<DynamicObstacle>& people) {
  // While giving way, anyone still coming counts, narrow stretch or not
  // (next to the refuge the passage is wider by it).
  const std::vector<Oncoming> oncoming =
      FindOncoming(robot, path, people, /*require_narrow=*/state_ != State::kGivingWay);
  const Vec2 goal = path.empty() ? robot.position() : path.back().position();
  switch (state_) {
    case State::kGaveUp:
      if (oncoming.empty()) state_ = State::kWatching;
      return nullptr;
    case State::kWatching:
      if (oncoming.empty() || !FindRefuge(robot, goal, oncoming, people)) return nullptr;
      state_ = State::kGivingWay;
      since_s_ = time_s;
      ++num_give_ways_;
      return &way_;
    case State::kGivingWay:
      if (oncoming.empty()) {
        state_ = State::kWatching;
        return nullptr;
      }
      if (time_s - since_s_ > config_.max_wait_s() || time_s < since_s_) {
        state_ = State::kGaveUp;
        return nullptr;
      }
      // The refuge is kept: the path replanned from it runs through it, so
      // the walks the people are now taken to have would not fit it.
      return &way_;
  }
  return nullptr;
}

}  // namespace aio
