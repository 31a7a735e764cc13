#pragma once
// What a look-ahead switch (the oracle) may ask of the simulated world it
// runs in. Planning knows no simulator: the episode loop (episode/)
// implements this interface and hands it to planners through
// LocalPlanInput::lookahead; outside a simulator it is null.

#include <vector>

#include "absl/status/statusor.h"
#include "core/geometry.h"
#include "planning/local/local_planner.h"

namespace aio {

// What happened in one rollout.
struct RolloutOutcome {
  int steps = 0;                // control steps driven
  bool collided = false;        // a new collision (the episode's rule)
  double collision_time_s = 0;  // from the rollout's start, when collided
  bool reached_goal = false;
  double progress_m = 0.0;      // gained along the current global path
  double min_clearance_m = 0;   // smallest scan range minus robot radius
};

// The people's places every period_s from now: at[k][i] is obstacle i's
// (the input's order) k periods from now, at[0] where they are.
struct ForeseenPeople {
  double period_s = 0.0;
  std::vector<std::vector<Vec2>> at;
};

class WorldLookahead {
 public:
  virtual ~WorldLookahead() = default;

  // Drives `planner` (a copy the caller owns, in the state it should start
  // from) for up to horizon_s from the current simulated state, starting
  // with the current control step's input, in a copy of the world: the
  // episode itself is unchanged. Stops early at a collision or the goal.
  // Errors: the simulator's (e.g. a MuJoCo failure in the copy).
  virtual absl::StatusOr<RolloutOutcome> RollOut(LocalPlanner* planner,
                                                 double horizon_s) = 0;

  // Where each dynamic obstacle of the current control step's input will
  // be for up to horizon_s, in a copy of the world with the robot told to
  // stand. People who ignore the robot walk as they will in the episode;
  // those who avoid it, as round a robot that stands. For diagnostics
  // (planners given the true future instead of a prediction). Errors: the
  // simulator's.
  virtual absl::StatusOr<ForeseenPeople> ForeseePeople(double horizon_s) = 0;
};

}  // namespace aio
