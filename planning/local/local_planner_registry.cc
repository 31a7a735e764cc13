#include "planning/local/local_planner_registry.h"

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "core/kind_registry.h"
#include "planning/local/safety/safety_filter.h"

namespace aio {
namespace {

using Registry = KindRegistry<LocalPlannerFactory>;

}  // namespace

bool RegisterLocalPlanner(proto::LocalPlannerConfig::KindCase kind,
                          const std::string& default_name,
                          LocalPlannerFactory factory) {
  return Registry::Get().Register(static_cast<int>(kind), default_name,
                                  std::move(factory), "local planner");
}

absl::StatusOr<std::unique_ptr<LocalPlanner>> CreateLocalPlanner(
    const proto::LocalPlannerConfig& config, const RobotModel& robot) {
  if (config.kind_case() == proto::LocalPlannerConfig::KIND_NOT_SET) {
    return absl::InvalidArgumentError(absl::StrCat(
        "planner '", config.name(), "': no planner kind set (one of: ",
        absl::StrJoin(RegisteredLocalPlanners(), ", "), ")"));
  }
  if (config.kind_case() == proto::LocalPlannerConfig::kSameAs) {
    return absl::InvalidArgumentError(absl::StrCat(
        "planner '", config.name(), "': same_as \"", config.same_as(),
        "\" is not resolved: a spec's references are resolved when the runner or the "
        "trainer loads it (proto/planner_references.h)"));
  }
  const Registry::Entry* entry =
      Registry::Get().Find(static_cast<int>(config.kind_case()));
  if (entry == nullptr) {
    return absl::InvalidArgumentError(absl::StrCat(
        "planner kind ", static_cast<int>(config.kind_case()),
        " is not linked into this binary (linked: ",
        absl::StrJoin(RegisteredLocalPlanners(), ", "), ")"));
  }
  absl::StatusOr<std::unique_ptr<LocalPlanner>> planner = entry->factory(config, robot);
  if (!planner.ok() || !config.has_safety()) return planner;
  if (absl::Status ok = CheckSafetyFilterConfig(config.safety()); !ok.ok()) {
    return absl::InvalidArgumentError(absl::StrCat(
        "planner '", LocalPlannerLabel(config), "': ", ok.message()));
  }
  return std::unique_ptr<LocalPlanner>(
      std::make_unique<SafetyFilteredPlanner>(*std::move(planner), config.safety()));
}

std::string LocalPlannerLabel(const proto::LocalPlannerConfig& config) {
  if (!config.name().empty()) return config.name();
  const Registry::Entry* entry =
      Registry::Get().Find(static_cast<int>(config.kind_case()));
  return entry == nullptr ? "unknown" : entry->name;
}

std::vector<std::string> RegisteredLocalPlanners() {
  return Registry::Get().Names();
}

}  // namespace aio
