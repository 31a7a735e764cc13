#pragma once
// PlannerSwitch: what picks, at each decision of a switching planner, the
// candidate local planner that drives until the next decision.
//
// Contract (non-virtual interface, like LocalPlanner):
//  - Built only by CreatePlannerSwitch from its PlannerSwitchConfig and the
//    candidates' names; a config naming an unknown candidate is an
//    InvalidArgument error naming the field and the value.
//  - Choose() validates the context once (non-null observation and input,
//    `active` in range), calls DoChoose, and checks the answer is an index
//    into the candidates (Internal otherwise: a bug in the switch).
//  - Reset(seed) starts an episode; randomized switches seed from it only,
//    so a switch is deterministic for a seed.
//  - Each switch registers itself by its oneof case, in its own .cc, with
//    AIO_REGISTER_PLANNER_SWITCH(kRule, "rule", &RuleSwitch::Create) and an
//    alwayslink cc_library.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"
#include "planning/local/local_planner.h"
#include "planning/switch/planner_switch_config.pb.h"
#include "planning/switch/switch_observation.h"

namespace aio {

struct SwitchContext {
  const SwitchObservation* observation = nullptr;
  const LocalPlanInput* input = nullptr;
  // The candidate that drove until now; -1 at the episode's first decision.
  int active = -1;
  // The candidates, for look-ahead switches that copy them (Clone) and
  // roll the copies out through input->lookahead. Never call Plan on them.
  const std::vector<std::unique_ptr<LocalPlanner>>* candidates = nullptr;
  // Whether a candidate that takes over is Reset first (the switching
  // planner's reset_on_switch), so that rollouts start it the same way.
  bool reset_on_switch = true;
  // The robot the candidates drive (limits, for normalizing the velocity).
  const RobotModel* robot = nullptr;
};

class PlannerSwitch {
 public:
  virtual ~PlannerSwitch() = default;

  absl::StatusOr<int> Choose(const SwitchContext& context);
  virtual void Reset(uint64_t /*episode_seed*/) {}
  virtual std::unique_ptr<PlannerSwitch> Clone() const = 0;

  const std::string& kind() const { return kind_; }
  const std::vector<std::string>& candidates() const { return candidates_; }
  int num_candidates() const { return static_cast<int>(candidates_.size()); }

 protected:
  PlannerSwitch(std::string kind, std::vector<std::string> candidates)
      : kind_(std::move(kind)), candidates_(std::move(candidates)) {}

 private:
  virtual absl::StatusOr<int> DoChoose(const SwitchContext& context) = 0;

  std::string kind_;
  std::vector<std::string> candidates_;
};

using PlannerSwitchFactory =
    std::function<absl::StatusOr<std::unique_ptr<PlannerSwitch>>(
        const planning::PlannerSwitchConfig& config,
        const std::vector<std::string>& candidates)>;

// Returns true so that it can initialize a static; aborts on a duplicate.
bool RegisterPlannerSwitch(planning::PlannerSwitchConfig::KindCase kind,
                           const std::string& name,
                           PlannerSwitchFactory factory);

// InvalidArgument when no kind is set, the kind is not linked into this
// binary, or there are no candidates; else the factory's status.
absl::StatusOr<std::unique_ptr<PlannerSwitch>> CreatePlannerSwitch(
    const planning::PlannerSwitchConfig& config,
    const std::vector<std::string>& candidates);

// The registered name of the config's kind ("rule", ...), or "unset".
std::string PlannerSwitchKindName(const planning::PlannerSwitchConfig& config);

// Index of candidate `name` in `candidates`; InvalidArgument naming
// `field`, the value and the candidates when it is not one of them.
absl::StatusOr<int> CandidateIndex(const std::vector<std::string>& candidates,
                                   absl::string_view name,
                                   absl::string_view field);

}  // namespace aio

#define AIO_PLANNER_SWITCH_CONCAT_INNER_(a, b) a##b
#define AIO_PLANNER_SWITCH_CONCAT_(a, b) AIO_PLANNER_SWITCH_CONCAT_INNER_(a, b)
#define AIO_REGISTER_PLANNER_SWITCH(kind_case, name, factory)             \
  static const bool AIO_PLANNER_SWITCH_CONCAT_(aio_switch_, __LINE__) =   \
      ::aio::RegisterPlannerSwitch(                                       \
          ::aio::planning::PlannerSwitchConfig::kind_case, name, factory)
