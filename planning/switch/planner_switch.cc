#include "planning/switch/planner_switch.h"

#include <cstdio>
#include <cstdlib>
#include <map>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"

namespace aio {
namespace {

struct Entry {
  std::string name;
  PlannerSwitchFactory factory;
};

std::map<int, Entry>& Registry() {
  static auto* registry = new std::map<int, Entry>();
  return *registry;
}

std::string RegisteredNames() {
  std::vector<std::string> names;
  for (const auto& [kind, entry] : Registry()) names.push_back(entry.name);
  return absl::StrJoin(names, ", ");
}

}  // namespace

absl::StatusOr<int> PlannerSwitch::Choose(const SwitchContext& context) {
  if (context.observation == nullptr || context.input == nullptr) {
    return absl::InvalidArgumentError(
        absl::StrCat(kind_, " switch: null observation or input"));
  }
  if (context.active < -1 || context.active >= num_candidates()) {
    return absl::InvalidArgumentError(absl::StrCat(
        kind_, " switch: active candidate ", context.active, " of ",
        num_candidates()));
  }
  absl::StatusOr<int> k = DoChoose(context);
  if (k.ok() && (*k < 0 || *k >= num_candidates())) {
    return absl::InternalError(absl::StrCat(kind_, " switch chose ", *k,
                                            " of ", num_candidates()));
  }
  return k;
}

bool RegisterPlannerSwitch(planning::PlannerSwitchConfig::KindCase kind,
                           const std::string& name,
                           PlannerSwitchFactory factory) {
  if (!Registry().emplace(static_cast<int>(kind), Entry{name, factory}).second) {
    std::fprintf(stderr, "planner switch '%s' registered twice\n", name.c_str());
    std::abort();
  }
  return true;
}

absl::StatusOr<std::unique_ptr<PlannerSwitch>> CreatePlannerSwitch(
    const planning::PlannerSwitchConfig& config,
    const std::vector<std::string>& candidates) {
  if (config.kind_case() == planning::PlannerSwitchConfig::KIND_NOT_SET) {
    return absl::InvalidArgumentError(absl::StrCat(
        "switch: no kind set (one of: ", RegisteredNames(), ")"));
  }
  auto it = Registry().find(static_cast<int>(config.kind_case()));
  if (it == Registry().end()) {
    return absl::InvalidArgumentError(absl::StrCat(
        "switch kind ", static_cast<int>(config.kind_case()),
        " is not linked into this binary (linked: ", RegisteredNames(), ")"));
  }
  if (candidates.empty()) {
    return absl::InvalidArgumentError(
        absl::StrCat(it->second.name, " switch: no candidates"));
  }
  return it->second.factory(config, candidates);
}

std::string PlannerSwitchKindName(const planning::PlannerSwitchConfig& config) {
  auto it = Registry().find(static_cast<int>(config.kind_case()));
  return it == Registry().end() ? "unset" : it->second.name;
}

absl::StatusOr<int> CandidateIndex(const std::vector<std::string>& candidates,
                                   absl::string_view name,
                                   absl::string_view field) {
  for (size_t i = 0; i < candidates.size(); ++i) {
    if (candidates[i] == name) return static_cast<int>(i);
  }
  return absl::InvalidArgumentError(
      absl::StrCat(field, " = \"", name, "\": not a candidate (candidates: ",
                   absl::StrJoin(candidates, ", "), ")"));
}

}  // namespace aio
