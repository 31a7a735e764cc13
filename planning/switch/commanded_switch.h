#pragma once
// CommandedSwitch: a PlannerSwitch whose choice is set from outside before
// each decision — the training environment's, where the PPO agent is the
// switch (learning/env/nav_env). Built directly, not from a config: it is
// not a switch a spec can name. Training therefore drives the very
// SwitchingPlanner (decision period, on-demand calls, reset on switch) the
// evaluation runs with a `learned` switch.

#include <memory>
#include <string>
#include <vector>

#include "planning/switch/planner_switch.h"

namespace aio {

class CommandedSwitch : public PlannerSwitch {
 public:
  explicit CommandedSwitch(std::vector<std::string> candidates)
      : PlannerSwitch("commanded", std::move(candidates)) {}

  // The candidate the next decision picks (Choose fails for an index out
  // of range, and the switching planner then keeps the active one).
  void set_choice(int k) { choice_ = k; }
  int choice() const { return choice_; }

  std::unique_ptr<PlannerSwitch> Clone() const override {
    return std::make_unique<CommandedSwitch>(*this);
  }

 private:
  absl::StatusOr<int> DoChoose(const SwitchContext&) override {
    return choice_;
  }

  int choice_ = 0;
};

}  // namespace aio
