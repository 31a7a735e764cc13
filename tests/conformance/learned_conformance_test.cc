// The conformance suite (local_planner_conformance.h) for the learned
// planners with their shipped models: DRL (learning/planners/drl),
// RLCA-style (learning/planners/rlca) and CADRL-style
// (learning/planners/cadrl).
//
// Skipped checks, and why:
// - kLimits, all three: the policies command velocities directly, as the
//   original DRL/RLCA/CADRL do, and were trained that way; they jump past
//   the acceleration limits (e.g. w 0 -> 2.7 rad/s in one 0.1 s step,
//   limit 0.32). Clamping at deployment would differ from training; the
//   fix is an acceleration-limited action space in training (open work).
// - kUnreachableGoal, DRL: with the goal inside an obstacle the policy
//   drives at it until it touches the obstacle (after ~20 s). It has no
//   safety layer (RLCA's hand-coded one passes this check).
// - kWallInFront, CADRL: it sees only the agents, never walls, by design.
#include "tests/conformance/local_planner_conformance.h"

namespace aio {
namespace {

AIO_LOCAL_PLANNER_CONFORMANCE(
    Drl, MakeConformanceCase("drl", "drl {}",
                             ConformanceChecks::All().Without(kLimits |
                                                              kUnreachableGoal)));
AIO_LOCAL_PLANNER_CONFORMANCE(
    Rlca, MakeConformanceCase("rlca", "rlca {}",
                              ConformanceChecks::All().Without(kLimits)));
AIO_LOCAL_PLANNER_CONFORMANCE(
    Cadrl, MakeConformanceCase("cadrl", "cadrl {}",
                               ConformanceChecks::All().Without(kLimits |
                                                                kWallInFront)));

}  // namespace
}  // namespace aio
