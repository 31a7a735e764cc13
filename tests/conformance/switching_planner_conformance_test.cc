// The local-planner conformance suite (local_planner_conformance.h) for the
// All-in-One switching planner: a switching planner is a local planner, so
// it passes the same checks as the planners it switches between.
//
// Skipped checks, and why:
// - kLimits, the rule switch over TEB + DRL: when DRL drives, its policy
//   jumps past the acceleration limits (see learned_conformance_test.cc).
// - kUnreachableGoal, likewise: DRL drives at a goal inside an obstacle.
#include "tests/conformance/local_planner_conformance.h"

namespace aio {
namespace {

AIO_LOCAL_PLANNER_CONFORMANCE(
    AioFixedTeb,
    MakeConformanceCase("aio_fixed", "aio { switch { fixed { use: \"teb\" } } "
                                     "candidates { teb {} } candidates { mpc {} } }"));
AIO_LOCAL_PLANNER_CONFORMANCE(
    AioRandomModelBased,
    MakeConformanceCase("aio_random", "aio { switch { random {} } candidates "
                                      "{ teb {} } candidates { mpc {} } }"));
AIO_LOCAL_PLANNER_CONFORMANCE(
    AioRule,
    MakeConformanceCase(
        "aio_rule",
        "aio { switch { rule {} } candidates { teb {} } candidates { drl {} } }",
        ConformanceChecks::All().Without(kLimits | kUnreachableGoal)));

}  // namespace
}  // namespace aio
