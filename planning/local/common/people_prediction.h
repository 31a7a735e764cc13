#pragma once
// PeoplePrediction: where each tracked person will be, from their velocity
// and the places they were seen turning back.
//
// A person is predicted to walk on at their velocity for hold_s, then
// stand -- unless they have been seen turning back this episode
// (remember_turns): people who pace a line turn at the same places again,
// so where one of their turning points lies ahead on their line they are
// predicted to turn there and walk back, for any horizon; one who has slowed
// down at one of their turning points is about to walk back the way they
// came, at the speed they came.
//
// People are identified by their place in the obstacle list (the episode's
// order); Remember() is called once per update with the current list.

#include <cstddef>
#include <vector>

#include "core/geometry.h"

namespace aio {

class PeoplePrediction {
 public:
  PeoplePrediction(double hold_s, bool remember_turns)
      : hold_s_(hold_s), remember_turns_(remember_turns) {}

  // New episode: forgets every turn seen.
  void Reset() { memory_.clear(); }

  // Watches the people for turning back (no-op unless remember_turns).
  void Remember(const std::vector<DynamicObstacle>& people);

  // Where person `index` of `people` is predicted `t` s from now.
  Vec2 Predict(const std::vector<DynamicObstacle>& people, size_t index, double t) const;

  // The places person `index` was seen turning back this episode.
  const std::vector<Vec2>& turns(size_t index) const;

 private:
  struct Memory {
    Vec2 heading = Vec2::Zero();  // last walking direction (unit), zero before
    double speed = 0.0;           // last walking speed
    std::vector<Vec2> turns;
  };
  double hold_s_;
  bool remember_turns_;
  std::vector<Memory> memory_;
};

}  // namespace aio
