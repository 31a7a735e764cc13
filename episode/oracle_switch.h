#pragma once
// OracleSwitch (`switch { oracle {} }`): the upper bound of any switch over
// a candidate list. At each decision it copies the whole simulated state
// (MuJoCo state, pedestrians and their RNG, navigation stack, every
// candidate's internal state via LocalPlanner::Clone), rolls each candidate
// out for horizon_s against the true pedestrian motion
// (WorldLookahead::RollOut, implemented by the EpisodeLoop), scores the
// rollout (OracleSwitchConfig: progress along the global path, clearance,
// goal, collision), and picks the best; another candidate replaces the
// active one only when it scores switch_margin more.
//
// It sees the future, so it is an evaluation tool and a teacher for the
// learned switch, NOT a deployable planner. It needs the simulator: with no
// lookahead in the input (a planner test without the episode loop) it keeps
// the active candidate (candidate 0 at the first decision). A rollout
// error is returned (the switching planner then keeps the active one).
// Cost: one rollout per candidate per decision, i.e. with the default 3 s
// horizon and 2 Hz decisions every candidate is run 6x as often as the
// driving planner alone.

#include "planning/switch/planner_switch.h"
#include "planning/switch/planner_switch_config.pb.h"
#include "planning/switch/world_lookahead.h"

namespace aio {

// The oracle's score of one rollout (higher is better).
double OracleScore(const planning::OracleSwitchConfig& config,
                   const RolloutOutcome& outcome);

}  // namespace aio
