#pragma once
// SpaceTime: a way through the people, planned in space and time
// (SpaceTimeConfig).
//
// With people near, every update searches the places the robot can be at
// each moment of the next horizon_s: a grid of cell_m over the map round
// the robot and its target (the global path's point target_ahead_m ahead,
// or the goal), one layer per step_s (the time to cross a cell at
// speed_mps), each layer the last one grown by a cell (8-neighbour and
// 4-neighbour steps in turn: an octagon, within 6 % of a disc) and cut by
// the walls (wall_clearance_m from the known map) and by the people where
// they are predicted then (a disc of their radius + person_clearance_m,
// grown by half the way they walk in a step). People are predicted by
// PeoplePrediction (planning/local/common/people_prediction.h, without the
// map or the replay): their velocity for prediction_s, then standing --
// unless they have been seen turning back this episode (remember_turns),
// where they are predicted to turn at the same places again. The first layer that reaches the target gives
// the earliest way there, waiting where waiting is what it takes; the local
// planner is led along its first lead_s (Update() returns that stretch).
// With nobody within engage_m, or no way within the horizon, the global path
// leads as before.
//
// The people are the navigation stack's obstacle list.

#include <optional>
#include <vector>

#include "absl/status/statusor.h"
#include "core/geometry.h"
#include "perception/costmap.h"
#include "planning/local/common/people_prediction.h"
#include "planning/global/global_planner_config.pb.h"

namespace aio {

// Checks a SpaceTimeConfig; InvalidArgument names the field and value.
absl::Status CheckSpaceTimeConfig(const planning::SpaceTimeConfig& config);

class SpaceTime {
 public:
  // `costmap` (the known map) is borrowed and must outlive this object.
  static absl::StatusOr<SpaceTime> Create(const planning::SpaceTimeConfig& config,
                                          const Costmap* costmap);

  // New episode.
  void Reset();

  // One update at simulation time `time_s`: `path` is the global path
  // (robot to goal, may be empty).
  // Returns the first lead_s of the planned way while it leads, null
  // otherwise. The pointer stays valid until the next Update() or Reset().
  const Path2* Update(double time_s, const Pose2& robot, const Path2& path,
                      const std::vector<DynamicObstacle>& people);

  bool leading() const { return leading_; }
  // Updates this episode that led the local planner.
  int num_led() const { return num_led_; }

  // The earliest way from `from` to within target_radius_m of `target`:
  // the robot's place at every step_s from now (the first is `from`'s
  // cell), empty when there is none within horizon_s.
  std::vector<Vec2> Search(const Vec2& from, const Vec2& target,
                           const std::vector<DynamicObstacle>& people) const;

  // The people's prediction (velocity, remembered turns), fed by Update().
  const PeoplePrediction& prediction() const { return prediction_; }

 private:
  SpaceTime(const planning::SpaceTimeConfig& config, const Costmap* costmap)
      : config_(config),
        costmap_(costmap),
        prediction_(config.prediction_s(), config.remember_turns()) {}

  planning::SpaceTimeConfig config_;
  const Costmap* costmap_;
  PeoplePrediction prediction_;
  Path2 way_;
  bool leading_ = false;
  int num_led_ = 0;
};

}  // namespace aio
