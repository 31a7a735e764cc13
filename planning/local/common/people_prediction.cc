#include "planning/local/common/people_prediction.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace aio {
namespace {

// A person walking at least this fast has a heading; one whose heading
// turns by more than kTurnCos from the last has turned back there.
constexpr double kWalkingMps = 0.25;
constexpr double kTurnCos = -0.5;
// A turning point is on a person's line ahead when within this of it.
constexpr double kOnLineM = 0.5;
// Turns this close together are one.
constexpr double kSameTurnM = 0.5;
// At most this many turns are followed in one prediction.
constexpr int kMaxBounces = 6;

}  // namespace

const std::vector<Vec2>& PeoplePrediction::turns(size_t index) const {
  static const std::vector<Vec2> kNone;
  return index < memory_.size() ? memory_[index].turns : kNone;
}

void PeoplePrediction::Remember(const std::vector<DynamicObstacle>& people) {
  if (!remember_turns_) return;
  if (memory_.size() < people.size()) memory_.resize(people.size());
  for (size_t q = 0; q < people.size(); ++q) {
    const double speed = people[q].velocity.norm();
    if (speed < kWalkingMps) continue;
    const Vec2 heading = people[q].velocity / speed;
    Memory& m = memory_[q];
    if (m.heading.squaredNorm() > 0.0 && heading.dot(m.heading) < kTurnCos) {
      const Vec2& at = people[q].position;
      bool known = false;
      for (Vec2& t : m.turns) {
        if ((t - at).norm() < kSameTurnM) {
          t = 0.5 * (t + at);
          known = true;
        }
      }
      if (!known) m.turns.push_back(at);
    }
    m.heading = heading;
    m.speed = speed;
  }
}

Vec2 PeoplePrediction::Predict(const std::vector<DynamicObstacle>& people, size_t index,
                               double t) const {
  const DynamicObstacle& p = people[index];
  double speed = p.velocity.norm();
  const std::vector<Vec2>& seen = turns(index);
  Vec2 heading = speed > 0.0 ? Vec2(p.velocity / speed) : Vec2::Zero();
  // Turning points this little ahead are behind them (the one they stand at).
  double min_along = 1e-6;
  if (!seen.empty() && speed < kWalkingMps) {
    // Slowed down at one of their turning points: about to walk back the
    // way they came, at the speed they came.
    const Memory& m = memory_[index];
    bool at_turn = false;
    for (const Vec2& turn : seen) at_turn = at_turn || (turn - p.position).norm() < kSameTurnM;
    if (at_turn && m.heading.squaredNorm() > 0.0) {
      heading = -m.heading;
      speed = m.speed;
      min_along = kSameTurnM;
    }
  }
  if (seen.empty() || speed < kWalkingMps) {
    return p.position + std::min(t, hold_s_) * p.velocity;
  }
  // Walk on, turning back at the turning points met on the line.
  Vec2 at = p.position;
  double left = t;
  for (int bounce = 0; bounce < kMaxBounces; ++bounce) {
    double next = std::numeric_limits<double>::infinity();
    for (const Vec2& turn : seen) {
      const Vec2 d = turn - at;
      const double along = d.dot(heading);
      const double lateral = std::abs(d.x() * heading.y() - d.y() * heading.x());
      if (along > min_along && lateral < kOnLineM) next = std::min(next, along);
    }
    if (!std::isfinite(next)) {
      return at + std::min(left, hold_s_) * speed * heading;  // as unseen
    }
    if (next / speed >= left) return at + left * speed * heading;
    at += next * heading;
    left -= next / speed;
    heading = -heading;
    min_along = 1e-6;
  }
  return at;
}

}  // namespace aio
