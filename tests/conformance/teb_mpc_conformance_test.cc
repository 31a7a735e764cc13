// The conformance suite (local_planner_conformance.h) for the Ceres-based
// planners: TEB (planning/local/teb) and MPC (planning/local/mpc).
#include "tests/conformance/local_planner_conformance.h"

namespace aio {
namespace {

AIO_LOCAL_PLANNER_CONFORMANCE(Teb, MakeConformanceCase("teb", "teb {}"));

AIO_LOCAL_PLANNER_CONFORMANCE(
    Mpc,
    MakeConformanceCase("mpc_minimum_time", "mpc { objective: MINIMUM_TIME }"),
    MakeConformanceCase("mpc_quadratic", "mpc { objective: QUADRATIC }"));

}  // namespace
}  // namespace aio
