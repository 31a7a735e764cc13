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
// walks off started from a turning point: where they stood counts as one.
// Given the map (SetMap), a person whose line meets a wall within hold_s
// is predicted to turn back there, clear of it.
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

  PeoplePrediction(double hold_s, bool remember_turns)
      : hold_s_(hold_s), remember_turns_(remember_turns) {}

  // The map whose walls people turn back at (borrowed; null: no walls).
  void SetMap(const Costmap* map) { map_ = map; }

  // New episode: forgets every turn seen.
  void Reset() { memory_.clear(); }

  // Watches the people for turning back (no-op unless remember_turns).
  void Remember(const std::vector<DynamicObstacle>& people);

  // Person `index` of `people`'s predicted walk.
  Track Predict(const std::vector<DynamicObstacle>& people, size_t index) const;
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
    bool stood_first = false;     // standing when first seen, not walked since
    Vec2 first = Vec2::Zero();    // where first seen
    Vec2 heading = Vec2::Zero();  // last walking direction (unit), zero before
    double speed = 0.0;           // last walking speed
    std::vector<Vec2> turns;
  };
  // How far a person of `radius` walks from `from` along `heading` before
  // coming near a wall; infinite without a map or beyond `max_m`.
  double WallAhead(const Vec2& from, const Vec2& heading, double radius, double max_m) const;

  double hold_s_;
  bool remember_turns_;
  const Costmap* map_ = nullptr;
  std::vector<Memory> memory_;
};

}  // namespace aio
