#pragma once
// LearnedSwitch: the All-in-One switch as the paper trains it — a PPO
// policy (categorical over the switching planner's candidates) over the
// switch observation: static scan, dynamic scan, goal and subgoal
// (rho, theta) (+ the velocity), built by BuildSwitchObservation, the code
// the training environment (learning/env/nav_env) builds it with.
// Torch-free (learning/ppo/policy_model): argmax of the logits, so it is
// deterministic.
//
// Config: LearnedSwitchConfig (learned_switch_config.proto). Errors
// (Create), each starting "learned.model_path: <file>": NotFound /
// DataLoss from the loader; InvalidArgument for a model that is not a
// switch policy (categorical action, observation kind SWITCH), whose
// layout does not match its stored observation spec, or whose candidate
// list is not the switching planner's (the message names both lists).
// Choose fails (and the switching planner keeps the active candidate) when
// the scan's beam count is not a multiple of the model's.

#include <memory>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "learning/ppo/policy_model.h"
#include "planning/switch/planner_switch.h"

namespace aio {

class LearnedSwitch : public PlannerSwitch {
 public:
  static absl::StatusOr<std::unique_ptr<PlannerSwitch>> Create(
      const planning::PlannerSwitchConfig& config,
      const std::vector<std::string>& candidates);

  std::unique_ptr<PlannerSwitch> Clone() const override {
    return std::unique_ptr<PlannerSwitch>(new LearnedSwitch(*this));
  }

  // The logits of the last decision (one per candidate).
  const std::vector<float>& last_logits() const { return logits_; }

 private:
  LearnedSwitch(const std::vector<std::string>& candidates, PolicyModel model);
  LearnedSwitch(const LearnedSwitch&) = default;
  absl::StatusOr<int> DoChoose(const SwitchContext& context) override;

  PolicyModel model_;
  std::vector<float> observation_;
  std::vector<float> logits_;
};

}  // namespace aio
