#include "planning/navigation/door_wait.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "planning/navigation/field_checks.h"
#include "planning/navigation/passage.h"

namespace aio {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Arclength step at which the path's passage is measured (m).
constexpr double kStep = 0.1;
// Directions over which a point's narrowest chord is sought.
constexpr int kChordDirections = 8;
// A person walks the robot's way through the door (or against it) when the
// cosine between their heading and the path's exceeds this; else they cross.
constexpr double kAlongCos = 0.3;
// The waiting spot lies at least this far before the door's middle.
constexpr double kSpotBeforeDoorM = 0.3;
// A waiting spot is chosen for its distance to the door plus this times
// the way there: the robot moves up beside the door.
constexpr double kWaitWayWeight = 0.25;
// A door's mouth: the robot through it is led off its users' way until this
// far past its middle.
constexpr double kMouthM = 2.0;
// A door found again within this of the one waited at is the same door.
constexpr double kSameDoorM = 0.5;

// Distance from p to the segment a-b.
double SegmentDistance(const Vec2& a, const Vec2& b, const Vec2& p) {
  const double t = ProjectOnSegment(a, b, p);
  return (a + t * (b - a) - p).norm();
}

}  // namespace

absl::Status CheckDoorWaitConfig(const planning::DoorWaitConfig& c) {
  constexpr absl::string_view kPrefix = "global_planner.door_wait.";
  if (absl::Status s = CheckFields(kPrefix, {{"door_width_m", c.door_width_m()},
                                             {"max_door_length_m", c.max_door_length_m()},
                                             {"lookahead_m", c.lookahead_m()},
                                             {"min_speed_mps", c.min_speed_mps()},
                                             {"lane_width_m", c.lane_width_m()},
                                             {"horizon_s", c.horizon_s()},
                                             {"clear_offset_m", c.clear_offset_m()},
                                             {"search_radius_m", c.search_radius_m()},
                                             {"max_wait_s", c.max_wait_s()},
                                             {"lane_reach_m", c.lane_reach_m()}});
      !s.ok()) {
    return s;
  }
  return CheckFields(kPrefix,
                     {{"follow_gap_m", c.follow_gap_m()},
                      {"commit_m", c.commit_m()},
                      {"spot_clearance_m", c.spot_clearance_m()},
                      {"traverse_clearance_m", c.traverse_clearance_m()},
                      {"turn_back_distance_m", c.turn_back_distance_m()}},
                     /*allow_zero=*/true);
}

absl::StatusOr<DoorWait> DoorWait::Create(const planning::DoorWaitConfig& config,
                                          const Costmap* costmap) {
  if (costmap == nullptr) return absl::InvalidArgumentError("DoorWait: null costmap");
  if (absl::Status s = CheckDoorWaitConfig(config); !s.ok()) return s;
  return DoorWait(config, costmap);
}

void DoorWait::Reset() {
  state_ = State::kWatching;
  passing_.reset();
  num_clears_ = 0;
  since_s_ = 0.0;
  way_.clear();
  num_waits_ = 0;
}

double DoorWait::Passage(const Vec2& point) const {
  const OccupancyGrid& g = costmap_->grid();
  if (g.OccupiedAt(point.x(), point.y())) return 0.0;
  double narrowest = config_.door_width_m();
  for (int k = 0; k < kChordDirections; ++k) {
    const double a = M_PI * k / kChordDirections;
    // PassageWidth measures across its direction: this chord runs along a.
    narrowest = std::min(narrowest, PassageWidth(g, point, Vec2(std::sin(a), -std::cos(a)),
                                                 config_.door_width_m()));
  }
  return narrowest;
}

std::optional<DoorWait::Door> DoorWait::FindDoor(const Pose2& robot, const Path2& path) const {
  if (path.size() < 2) return std::nullopt;
  const std::vector<double> s = Arclengths(path);
  const PathPlace place = NearestPlace(path, s, robot.position());
  const double s_last = s.back();
  size_t seg = place.segment;
  double run_start = -1.0, narrowest = kInf;
  bool corridor = false;
  Door door;
  for (double q = place.s; q <= s_last; q += kStep) {
    if (run_start < 0.0 && q > place.s + config_.lookahead_m()) break;
    while (seg + 2 < path.size() && s[seg + 1] < q) ++seg;
    const Vec2 a = path[seg].position(), b = path[seg + 1].position();
    const double len = s[seg + 1] - s[seg];
    const Vec2 along = len > 0.0 ? Vec2((b - a) / len) : Vec2::UnitX();
    const Vec2 point = a + std::clamp(q - s[seg], 0.0, len) * along;
    const double width = Passage(point);
    if (width < config_.door_width_m()) {
      if (run_start < 0.0) {
        run_start = q;
        narrowest = kInf;
        corridor = false;
      }
      if (width < narrowest) {
        narrowest = width;
        door.middle = point;
        door.along = along;
        door.ahead_m = run_start - place.s;
      }
      if (q - run_start > config_.max_door_length_m()) corridor = true;
    } else if (run_start >= 0.0) {
      if (!corridor) return door;
      run_start = -1.0;  // a corridor: past it, look on
    }
  }
  if (run_start >= 0.0 && !corridor) return door;  // the path ends in it
  return std::nullopt;
}

bool DoorWait::WalksThrough(const Vec2& middle, const DynamicObstacle& p, Vec2* heading,
                            double* ahead) const {
  const double speed = p.velocity.norm();
  if (speed < config_.min_speed_mps()) return false;
  *heading = p.velocity / speed;
  const Vec2 to_door = middle - p.position;
  *ahead = to_door.dot(*heading);
  const double lateral = std::abs(to_door.x() * heading->y() - to_door.y() * heading->x());
  return lateral <= config_.lane_width_m() && std::abs(*ahead) <= config_.lane_reach_m();
}

std::vector<DynamicObstacle> DoorWait::InTheWay(const Door& door, const Vec2& robot,
                                                const std::vector<DynamicObstacle>& people,
                                                bool catching_up_only) const {
  std::vector<DynamicObstacle> out;
  for (const DynamicObstacle& p : people) {
    const double speed = p.velocity.norm();
    const Vec2 to_door = door.middle - p.position;
    if (speed < config_.min_speed_mps()) {
      // Standing in it.
      if (!catching_up_only && to_door.norm() < config_.lane_width_m()) out.push_back(p);
      continue;
    }
    Vec2 heading;
    double ahead;  // their way to the door's middle
    if (!WalksThrough(door.middle, p, &heading, &ahead)) continue;
    const bool soon = ahead > 0.0 && ahead / speed <= config_.horizon_s();
    const double along = heading.dot(door.along);
    bool in_the_way;
    if (along > kAlongCos) {
      // Going the robot's way: until they are ahead of it, they would
      // catch it up in the door.
      in_the_way = soon && (p.position - robot).dot(door.along) < config_.follow_gap_m();
    } else if (catching_up_only) {
      in_the_way = false;
    } else if (along < -kAlongCos) {
      // Coming towards the robot.
      // Until they are through and past it, and far enough off that
      // turning back would not bring them to the door before the robot is
      // through (people pace, and go back for what they forgot).
      in_the_way = soon || (ahead <= 0.0 &&
                            ((robot - p.position).dot(heading) > -config_.clear_offset_m() ||
                             to_door.norm() < config_.turn_back_distance_m()));
    } else {
      // Crossing the door's mouth: until they are by.
      in_the_way = soon || (ahead > -config_.clear_offset_m() && ahead <= 0.0);
    }
    if (in_the_way) out.push_back(p);
  }
  return out;
}

std::vector<DynamicObstacle> DoorWait::Users(const Vec2& middle,
                                             const std::vector<DynamicObstacle>& people) const {
  std::vector<DynamicObstacle> out;
  Vec2 heading;
  double ahead;
  for (const DynamicObstacle& p : people) {
    if (WalksThrough(middle, p, &heading, &ahead)) out.push_back(p);
  }
  return out;
}

bool DoorWait::OffTheirWay(const Vec2& p, const std::vector<DynamicObstacle>& in_the_way) const {
  for (const DynamicObstacle& o : in_the_way) {
    const double speed = o.velocity.norm();
    double d;
    if (speed < config_.min_speed_mps()) {
      d = (p - o.position).norm();
    } else {
      const Vec2 reach = config_.lane_reach_m() * o.velocity / speed;
      d = SegmentDistance(o.position - reach, o.position + reach, p);
    }
    if (d < config_.clear_offset_m()) return false;
  }
  return true;
}

bool DoorWait::FindSpot(const Pose2& robot, const Door& door,
                        const std::vector<DynamicObstacle>& in_the_way,
                        const std::vector<DynamicObstacle>& people, const Vec2* goal) {
  const WayTree tree(*costmap_, robot.position(), config_.search_radius_m(),
                     config_.traverse_clearance_m(), people);
  int best = -1;
  double best_score = kInf;
  for (const WayTree::Cell& cell : tree.cells()) {
    const double past = (cell.centre - door.middle).dot(door.along);
    if (cell.wall_m < config_.spot_clearance_m() ||
        (goal == nullptr ? past > -kSpotBeforeDoorM : past < kSpotBeforeDoorM) ||
        !OffTheirWay(cell.centre, in_the_way)) {
      continue;
    }
    // Beside the door (so as to follow someone through without losing
    // time), or -- clearing the door's mouth -- the quickest off their way,
    // towards the goal.
    const double score = goal == nullptr
                             ? kWaitWayWeight * cell.way_m + (cell.centre - door.middle).norm()
                             : cell.way_m + kWaitWayWeight * (cell.centre - *goal).norm();
    if (score < best_score) {
      best_score = score;
      best = cell.key;
    }
  }
  if (best < 0) return false;
  way_ = tree.WayTo(robot, best);
  spot_ = way_.back().position();
  if (goal == nullptr) {
    // Wait facing the door, ready to go (turning on the spot when the way
    // is clear would lose the seconds a follow has).
    if (way_.size() == 1) way_.push_back(way_.back());
    const Vec2 to_door = door.middle - spot_;
    way_.back().theta = std::atan2(to_door.y(), to_door.x());
  }
  return true;
}

const Path2* DoorWait::Update(double time_s, const Pose2& robot, const Path2& path,
                              const std::vector<DynamicObstacle>& people) {
  const Vec2 r = robot.position();
  const std::optional<Door> door = FindDoor(robot, path);
  // The door the robot is about to pass: its mouth is cleared once through.
  if (door && door->ahead_m <= config_.commit_m()) passing_ = *door;
  if (passing_) {
    const double past = (r - passing_->middle).dot(passing_->along);
    if (past > kMouthM || (r - passing_->middle).norm() > config_.lane_reach_m()) {
      passing_.reset();  // out of its mouth (or off elsewhere): forget it
    } else if (past >= kSpotBeforeDoorM && state_ != State::kClearing) {
      // Through, in its mouth: off the way of whoever else uses the door.
      const std::vector<DynamicObstacle> users = Users(passing_->middle, people);
      const Vec2 goal = path.empty() ? r : path.back().position();
      if (!users.empty() && !OffTheirWay(r, users) &&
          FindSpot(robot, *passing_, users, people, &goal)) {
        state_ = State::kClearing;
        since_s_ = time_s;
        door_ = passing_->middle;
        passing_.reset();  // once per passage
        ++num_clears_;
        return &way_;
      }
    }
  }
  if (state_ == State::kClearing) {
    const std::vector<DynamicObstacle> users = Users(door_, people);
    if (!users.empty() && !OffTheirWay(r, users) && time_s - since_s_ <= config_.max_wait_s() &&
        time_s >= since_s_) {
      return &way_;
    }
    state_ = State::kWatching;
  }
  const bool same_door = door && (door->middle - door_).norm() <= kSameDoorM;
  // On the way through after a wait, only someone catching the robot up
  // stops it again.
  const bool going = state_ == State::kGoing && same_door;
  if (state_ == State::kGoing && !same_door) state_ = State::kWatching;
  const std::vector<DynamicObstacle> in_the_way =
      door ? InTheWay(*door, r, people, /*catching_up_only=*/going)
           : std::vector<DynamicObstacle>();
  switch (state_) {
    case State::kGaveUp:
      if (in_the_way.empty()) state_ = State::kWatching;
      return nullptr;
    case State::kGoing:
    case State::kWatching:
      if (in_the_way.empty() || door->ahead_m <= config_.commit_m() ||
          !FindSpot(robot, *door, in_the_way, people)) {
        return nullptr;
      }
      state_ = State::kWaiting;
      since_s_ = time_s;
      door_ = door->middle;
      ++num_waits_;
      return &way_;
    case State::kWaiting:
      if (in_the_way.empty()) {
        state_ = State::kGoing;
        return nullptr;
      }
      if (time_s - since_s_ > config_.max_wait_s() || time_s < since_s_) {
        state_ = State::kGaveUp;
        return nullptr;
      }
      // Someone new whose way runs through the spot: wait elsewhere.
      if (!OffTheirWay(spot_, in_the_way)) FindSpot(robot, *door, in_the_way, people);
      return &way_;
    case State::kClearing:
      break;
  }
  return nullptr;
}

}  // namespace aio
