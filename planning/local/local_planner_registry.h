#pragma once
// The registry of local planners, keyed by the LocalPlannerConfig oneof case.
// Each planner registers itself once, in its own .cc, with
//   AIO_REGISTER_LOCAL_PLANNER(kDwa, "dwa", &DwaPlanner::Create);
// and its cc_library sets alwayslink = True. There is no hand-kept list of
// planner names anywhere else.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "core/robot_model.h"
#include "planning/local/local_planner.h"
#include "proto/local_planner_config.pb.h"

namespace aio {

using LocalPlannerFactory =
    std::function<absl::StatusOr<std::unique_ptr<LocalPlanner>>(
        const proto::LocalPlannerConfig& config, const RobotModel& robot)>;

// Returns true so that it can initialize a static. Aborts on a duplicate
// registration (a programmer bug).
bool RegisterLocalPlanner(proto::LocalPlannerConfig::KindCase kind,
                          const std::string& default_name,
                          LocalPlannerFactory factory);

// Builds the planner the config selects. InvalidArgument when no kind is
// set or the kind is not linked into this binary; the factory's own status
// when its config is invalid.
absl::StatusOr<std::unique_ptr<LocalPlanner>> CreateLocalPlanner(
    const proto::LocalPlannerConfig& config, const RobotModel& robot);

// The result label of `config`: its name, or the registered default name.
std::string LocalPlannerLabel(const proto::LocalPlannerConfig& config);

// Default names of all planners linked into this binary, sorted.
std::vector<std::string> RegisteredLocalPlanners();

}  // namespace aio

#define AIO_LOCAL_PLANNER_CONCAT_INNER_(a, b) a##b
#define AIO_LOCAL_PLANNER_CONCAT_(a, b) AIO_LOCAL_PLANNER_CONCAT_INNER_(a, b)
#define AIO_REGISTER_LOCAL_PLANNER(kind_case, default_name, factory)     \
  static const bool AIO_LOCAL_PLANNER_CONCAT_(aio_registered_, __LINE__) = \
      ::aio::RegisterLocalPlanner(                                         \
          ::aio::proto::LocalPlannerConfig::kind_case, default_name, factory)
