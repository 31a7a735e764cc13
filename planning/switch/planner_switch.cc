#include "planning/switch/planner_switch.h"

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "core/kind_registry.h"

namespace aio {
namespace {

using Registry = KindRegistry<PlannerSwitchFactory>;

std::string RegisteredNames() {
  return absl::StrJoin(Registry::Get().Names(), ", ");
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
  return Registry::Get().Register(static_cast<int>(kind), name,
                                  std::move(factory), "planner switch");
}

absl::StatusOr<std::unique_ptr<PlannerSwitch>> CreatePlannerSwitch(
    const planning::PlannerSwitchConfig& config,
    const std::vector<std::string>& candidates) {
  if (config.kind_case() == planning::PlannerSwitchConfig::KIND_NOT_SET) {
    return absl::InvalidArgumentError(absl::StrCat(
        "switch: no kind set (one of: ", RegisteredNames(), ")"));
  }
  const Registry::Entry* entry =
      Registry::Get().Find(static_cast<int>(config.kind_case()));
  if (entry == nullptr) {
    return absl::InvalidArgumentError(absl::StrCat(
        "switch kind ", static_cast<int>(config.kind_case()),
        " is not linked into this binary (linked: ", RegisteredNames(), ")"));
  }
  if (candidates.empty()) {
    return absl::InvalidArgumentError(
        absl::StrCat(entry->name, " switch: no candidates"));
  }
  return entry->factory(config, candidates);
}

std::string PlannerSwitchKindName(const planning::PlannerSwitchConfig& config) {
  const Registry::Entry* entry =
      Registry::Get().Find(static_cast<int>(config.kind_case()));
  return entry == nullptr ? "unset" : entry->name;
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
