// Runs the conformance suite for every local planner linked in (see
// local_planner_conformance.h for how to add one).
#include "tests/conformance/local_planner_conformance.h"

namespace aio {
namespace {

AIO_LOCAL_PLANNER_CONFORMANCE(Dwa, MakeConformanceCase("dwa", "dwa {}"));

// straight_line ignores obstacles and does not limit acceleration: only the
// empty-room and bad-input checks apply to it.
AIO_LOCAL_PLANNER_CONFORMANCE(
    StraightLine, MakeConformanceCase("straight_line", "straight_line {}",
                                      ConformanceChecks::Only(kReachGoal | kBadInput)));

// The lattice plans against the map and the tracked people only; an
// obstacle seen only in the scan is not one of them (the stress and arena
// scenes map every static obstacle), so that check is skipped.
AIO_LOCAL_PLANNER_CONFORMANCE(
    Lattice, MakeConformanceCase("lattice", "lattice {}",
                                 ConformanceChecks::Only(kWallInFront | kReachGoal | kLimits |
                                                         kUnreachableGoal | kBadInput)));

}  // namespace
}  // namespace aio
