#include "planning/local/local_planner_registry.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <map>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"

namespace aio {
namespace {

struct Entry {
  std::string name;
  LocalPlannerFactory factory;
};

std::map<int, Entry>& Registry() {
  static auto* registry = new std::map<int, Entry>();
  return *registry;
}

}  // namespace

bool RegisterLocalPlanner(proto::LocalPlannerConfig::KindCase kind,
                          const std::string& default_name,
                          LocalPlannerFactory factory) {
  auto [it, inserted] =
      Registry().emplace(static_cast<int>(kind), Entry{default_name, factory});
  if (!inserted) {
    std::fprintf(stderr, "local planner '%s' registered twice\n",
                 default_name.c_str());
    std::abort();
  }
  return true;
}

absl::StatusOr<std::unique_ptr<LocalPlanner>> CreateLocalPlanner(
    const proto::LocalPlannerConfig& config, const RobotModel& robot) {
  if (config.kind_case() == proto::LocalPlannerConfig::KIND_NOT_SET) {
    return absl::InvalidArgumentError(absl::StrCat(
        "planner '", config.name(), "': no planner kind set (one of: ",
        absl::StrJoin(RegisteredLocalPlanners(), ", "), ")"));
  }
  auto it = Registry().find(static_cast<int>(config.kind_case()));
  if (it == Registry().end()) {
    return absl::InvalidArgumentError(absl::StrCat(
        "planner kind ", static_cast<int>(config.kind_case()),
        " is not linked into this binary (linked: ",
        absl::StrJoin(RegisteredLocalPlanners(), ", "), ")"));
  }
  return it->second.factory(config, robot);
}

std::string LocalPlannerLabel(const proto::LocalPlannerConfig& config) {
  if (!config.name().empty()) return config.name();
  auto it = Registry().find(static_cast<int>(config.kind_case()));
  return it == Registry().end() ? "unknown" : it->second.name;
}

std::vector<std::string> RegisteredLocalPlanners() {
  std::vector<std::string> names;
  for (const auto& [kind, entry] : Registry()) names.push_back(entry.name);
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace aio
