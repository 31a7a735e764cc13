#pragma once
// PeoplePrediction: where each tracked person will be, from their velocity,
// the places they were seen turning back and the walls.
//
// A person is predicted to walk on at their velocity for hold_s, then
// stand -- unless they have been seen turning back this episode
// (remember_turns): people who pace a line turn at the same places again,
// so where one of their turning points lies ahead on their line they are
// predicted to turn there and walk back, for any horizon. One who has
// slowed down at one of their turning points is about to walk back the way
// they came, at the speed they came. A person first seen standing who then
// walks off started from a turning point (a scenario waypoint; the stand
// was their start delay): coming back they turn 0.5 m short of where they
// stood (the waypoint radius) without standing again.
// Given the map (SetMap), a person whose line meets a wall within hold_s
// is predicted to turn back there, clear of it.
//
// Before all that comes what they did before (replay_history): someone
// walking the same way through the same place as at least
// kMinReplayS ago (within 0.3 m, heading within 45 degrees) is predicted
// to walk on as they did then, at the pace they did; someone walking back
// the way they came through a place is predicted to retrace their walk
// there backwards (and, back near where they stood when first seen, walks
// off again as they did then, the stand left out). People who pace a line,
// or walk a loop, repeat themselves; the prediction above is for the first
// time round.
//
// People are identified by their place in the obstacle list (the episode's
// order); Remember() is called once per update with the current list.

#include <cstddef>
#include <utility>
#include <vector>

#include "core/geometry.h"
#include "perception/costmap.h"

namespace aio {

class PeoplePrediction {
 public:
  // Where a person will be: (time from now, place) corners of a piecewise
  // linear walk, the first at time 0; they stand at the last.
  using Track = std::vector<std::pair<double, Vec2>>;
  // People at least this fast are walking (have a heading); slower, they
  // stand or are held up.
  static constexpr double kWalkingMps = 0.25;
  static bool Walking(const DynamicObstacle& person) {
    return person.velocity.squaredNorm() >= kWalkingMps * kWalkingMps;
  }

  PeoplePrediction(double hold_s, bool remember_turns, bool replay_history = false)
      : hold_s_(hold_s), remember_turns_(remember_turns), replay_history_(replay_history) {}

  // The map whose walls people turn back at (borrowed; null: no walls).
  void SetMap(const Costmap* map) { map_ = map; }

  // New episode: forgets every turn seen.
  void Reset() { memory_.clear(); }

  // Watches the people for turning back (remember_turns) and keeps their
  // walks (replay_history); `time_s` is the simulation time, increasing.
  void Remember(const std::vector<DynamicObstacle>& people, double time_s);

  // Person `index` of `people`'s predicted walk; `foreseen` (optional):
  // whether it comes from what they did before (a replay, or one of their
  // turning points ahead of them), not from their velocity and the walls
  // alone.
  Track Predict(const std::vector<DynamicObstacle>& people, size_t index,
                bool* foreseen = nullptr) const;
  // Where on `track` they are `t` s from now.
  static Vec2 At(const Track& track, double t);
  // Where person `index` of `people` is predicted `t` s from now.
  Vec2 Predict(const std::vector<DynamicObstacle>& people, size_t index, double t) const {
    return At(Predict(people, index), t);
  }

  // The places person `index` was seen turning back this episode.
  const std::vector<Vec2>& turns(size_t index) const;

 private:
  struct Memory {
    bool seen = false;            // in a list before
    bool first_stood = false;     // standing when first seen
    bool stood_first = false;     // ... and not walked since
    Vec2 first = Vec2::Zero();    // where first seen
    Vec2 heading = Vec2::Zero();  // last walking direction (unit), zero before
    double speed = 0.0;           // last walking speed
    std::vector<Vec2> turns;
    std::vector<double> times;    // replay_history: when they were seen ...
    std::vector<Vec2> places;     // ... where
    int walked_off = -1;          // the sample they first walked at
  };
  // The walk replayed from memory (empty: nothing to replay).
  Track Replay(const DynamicObstacle& person, const Memory& memory, double speed,
               const Vec2& heading) const;
  // How far a person of `radius` walks from `from` along `heading` before
  // coming near a wall; infinite without a map or beyond `max_m`.
  double WallAhead(const Vec2& from, const Vec2& heading, double radius, double max_m) const;

  double hold_s_;
  bool remember_turns_;
  bool replay_history_;
  double now_s_ = 0.0;
  const Costmap* map_ = nullptr;
  std::vector<Memory> memory_;
};

}  // namespace aio
