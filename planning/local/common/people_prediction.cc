#include "planning/local/common/people_prediction.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace aio {
namespace {

// A walking person (kWalkingMps) whose heading turns by more than
// kTurnCos from the last has turned back there.
constexpr double kTurnCos = -0.5;
// A turning point is on a person's line ahead when within this of it.
constexpr double kOnLineM = 0.5;
// Turns this close together are one.
constexpr double kSameTurnM = 0.5;
// At most this many turns are followed in one prediction.
constexpr int kMaxBounces = 6;
// People keep this far beyond their radius from walls (the social force's
// obstacle term), and the wall is looked for in steps of kWallStepM.
constexpr double kWallKeepM = 0.1;
constexpr double kWallStepM = 0.1;
// Replaying: the past moment is at least this old, this near the person's
// place, its heading this close to theirs (cosine); samples closer in
// time than kHistoryStepS are not kept.
constexpr double kMinReplayS = 3.0;
constexpr double kReplayNearM = 0.3;
constexpr double kReplayCos = 0.7;
constexpr double kHistoryStepS = 0.1 - 1e-6;
// Where someone stood when first seen is where they set off from (a
// scenario waypoint: the standing was their start delay); coming back they
// turn this near it, without standing (the waypoint radius of the arena
// scenario format, sim's waypoint_radius_m).
constexpr double kSetOffReachM = 0.5;

void AddTurn(const Vec2& at, std::vector<Vec2>* turns) {
  for (Vec2& t : *turns) {
    if ((t - at).norm() < kSameTurnM) {
      t = 0.5 * (t + at);
      return;
    }
  }
  turns->push_back(at);
}

}  // namespace

const std::vector<Vec2>& PeoplePrediction::turns(size_t index) const {
  static const std::vector<Vec2> kNone;
  return index < memory_.size() ? memory_[index].turns : kNone;
}

void PeoplePrediction::Remember(const std::vector<DynamicObstacle>& people, double time_s) {
  now_s_ = time_s;
  if (!remember_turns_ && !replay_history_) return;
  if (memory_.size() < people.size()) memory_.resize(people.size());
  for (size_t q = 0; q < people.size(); ++q) {
    Memory& m = memory_[q];
    if (replay_history_ && (m.times.empty() || time_s - m.times.back() >= kHistoryStepS)) {
      m.times.push_back(time_s);
      m.places.push_back(people[q].position);
    }
    if (!remember_turns_) continue;
    const double speed = people[q].velocity.norm();
    if (!m.seen) {
      m.seen = true;
      m.first = people[q].position;
      m.stood_first = m.first_stood = speed < kWalkingMps;
    }
    if (speed < kWalkingMps) continue;
    const Vec2 heading = people[q].velocity / speed;
    if (m.stood_first) {  // walked off from where they stood
      AddTurn(m.first, &m.turns);
      m.walked_off = static_cast<int>(m.places.size()) - 1;
      m.stood_first = false;
    }
    if (m.heading.squaredNorm() > 0.0 && heading.dot(m.heading) < kTurnCos) {
      AddTurn(people[q].position, &m.turns);
    }
    m.heading = heading;
    m.speed = speed;
  }
}

double PeoplePrediction::WallAhead(const Vec2& from, const Vec2& heading, double radius,
                                   double max_m) const {
  if (map_ == nullptr) return std::numeric_limits<double>::infinity();
  for (double s = kWallStepM; s <= max_m; s += kWallStepM) {
    const Vec2 p = from + s * heading;
    if (map_->DistanceAt(p.x(), p.y()) < radius + kWallKeepM) return s - kWallStepM;
  }
  return std::numeric_limits<double>::infinity();
}

PeoplePrediction::Track PeoplePrediction::Predict(const std::vector<DynamicObstacle>& people,
                                                  size_t index, bool* foreseen) const {
  bool known = false;
  if (foreseen == nullptr) foreseen = &known;
  *foreseen = false;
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
  // Walking (or about to walk back from a turn): as they did before, if
  // they walked here before. Someone slow anywhere else is not replayed.
  if (replay_history_ && index < memory_.size() && speed >= kWalkingMps) {
    Track replayed = Replay(p, memory_[index], speed, heading);
    if (!replayed.empty()) {
      *foreseen = true;
      return replayed;
    }
  }
  Track track = {{0.0, p.position}};
  if (speed < kWalkingMps) {  // standing or slow: velocity held for hold_s
    track.push_back({hold_s_, p.position + hold_s_ * p.velocity});
    return track;
  }
  // Walk on, turning back at the turning points met on the line and at
  // walls met within hold_s.
  Vec2 at = p.position;
  double time = 0.0;
  const bool set_off = index < memory_.size() && memory_[index].first_stood;
  const Vec2 first = set_off ? memory_[index].first : Vec2::Zero();
  for (int bounce = 0; bounce < kMaxBounces; ++bounce) {
    double next = std::numeric_limits<double>::infinity();
    for (const Vec2& turn : seen) {
      const Vec2 d = turn - at;
      double along = d.dot(heading);
      if (set_off && (turn - first).norm() < kSameTurnM) along -= kSetOffReachM;
      const double lateral = std::abs(d.x() * heading.y() - d.y() * heading.x());
      if (along > min_along && lateral < kOnLineM) next = std::min(next, along);
    }
    if (bounce == 0 && std::isfinite(next)) *foreseen = true;
    next = std::min(next, WallAhead(at, heading, p.radius, hold_s_ * speed));
    if (!std::isfinite(next)) {  // nothing ahead: on for hold_s, then stand
      track.push_back({time + hold_s_, at + hold_s_ * speed * heading});
      return track;
    }
    at += next * heading;
    time += next / speed;
    track.push_back({time, at});
    heading = -heading;
    min_along = 1e-6;
  }
  return track;
}

PeoplePrediction::Track PeoplePrediction::Replay(const DynamicObstacle& person,
                                                 const Memory& m, double speed,
                                                 const Vec2& heading) const {
  const int n = static_cast<int>(m.places.size());
  if (n < 3 || speed < kWalkingMps || heading.squaredNorm() == 0.0) return {};
  // The most recent pass here walking the same way (forward) or the other
  // way (backward), each at its sample nearest the person; forward
  // preferred.
  int forward = -1, backward = -1;
  double forward_d = 0.0, backward_d = 0.0;
  bool in_forward = false, in_backward = false;  // inside the latest pass
  for (int i = n - 2; i >= 1; --i) {
    bool fits_forward = false, fits_backward = false;
    const double d = (m.places[i] - person.position).norm();
    if (now_s_ - m.times[i] >= kMinReplayS && d <= kReplayNearM) {
      const Vec2 step = m.places[i + 1] - m.places[i - 1];
      const double len = step.norm();
      if (len >= kWalkingMps * (m.times[i + 1] - m.times[i - 1])) {  // walking then
        const double cos = step.dot(heading) / len;
        fits_forward = cos > kReplayCos;
        fits_backward = cos < -kReplayCos;
      }
    }
    if (fits_forward && (forward < 0 || in_forward) && (forward < 0 || d < forward_d)) {
      forward = i;
      forward_d = d;
    }
    if (fits_backward && (backward < 0 || in_backward) && (backward < 0 || d < backward_d)) {
      backward = i;
      backward_d = d;
    }
    in_forward = fits_forward && forward >= 0 && (in_forward || forward == i);
    in_backward = fits_backward && backward >= 0 && (in_backward || backward == i);
    if (forward >= 0 && !in_forward) break;  // the latest forward pass is over
  }
  Track track = {{0.0, person.position}};
  const Vec2 offset = person.position - m.places[forward >= 0 ? forward : std::max(backward, 0)];
  if (forward >= 0) {
    for (int j = forward + 1; j < n; ++j) {
      track.push_back({m.times[j] - m.times[forward], m.places[j] + offset});
    }
  } else if (backward >= 0) {
    // Back near where they stood when first seen (kSetOffReachM): off again
    // as they went then, without the stand.
    const bool set_off = m.first_stood && m.walked_off > 0;
    int stop = 0;
    if (set_off) {
      stop = std::min(m.walked_off, backward);
      while (stop < backward && (m.places[stop] - m.first).norm() < kSetOffReachM) ++stop;
    }
    for (int j = backward - 1; j >= stop; --j) {
      track.push_back({m.times[backward] - m.times[j], m.places[j] + offset});
    }
    if (set_off) {
      const double back_s = m.times[backward] - m.times[stop];
      for (int j = stop + 1; j < n; ++j) {
        track.push_back({back_s + m.times[j] - m.times[stop], m.places[j] + offset});
      }
    }
  } else {
    return {};
  }
  return track;
}

Vec2 PeoplePrediction::At(const Track& track, double t) {
  for (size_t i = 1; i < track.size(); ++i) {
    if (t < track[i].first) {
      const double span = track[i].first - track[i - 1].first;
      const double f = span > 0.0 ? (t - track[i - 1].first) / span : 1.0;
      return track[i - 1].second + f * (track[i].second - track[i - 1].second);
    }
  }
  return track.back().second;
}

}  // namespace aio
