#pragma once
// CommandedSwitch: a PlannerSwitch whose choice is set from outside before
// each decision — the training environment's, where the PPO agent is the
// switch (learning/env/nav_env). Built directly, not from a config: it is
// not a switch a spec can name. Training therefore drives the very
// SwitchingPlanner (decision period, on-demand calls, reset on switch) the
// evaluation runs with a `learned` switch.
//
// For learning from a teacher (DAgger), it may hold a teacher switch (e.g.
// the oracle): while labelling, every decision also asks the teacher, in the
// same context the agent's choice is made in, and keeps its answer
// (last_label); with follow_teacher the teacher's choice drives instead of
// the commanded one.

#include <memory>
#include <string>
#include <vector>

#include "planning/switch/planner_switch.h"

namespace aio {

class CommandedSwitch : public PlannerSwitch {
 public:
  explicit CommandedSwitch(std::vector<std::string> candidates,
                           std::unique_ptr<PlannerSwitch> teacher = nullptr)
      : PlannerSwitch("commanded", std::move(candidates)),
        teacher_(std::move(teacher)) {}

  // The candidate the next decision picks (Choose fails for an index out
  // of range, and the switching planner then keeps the active one).
  void set_choice(int k) { choice_ = k; }
  int choice() const { return choice_; }

  bool has_teacher() const { return teacher_ != nullptr; }
  // Ask the teacher at each decision (costly for an oracle: training only).
  void set_labelling(bool on) { labelling_ = on; }
  // The teacher's choice drives (when it has one) instead of set_choice's.
  void set_follow_teacher(bool on) { follow_teacher_ = on; }
  // The teacher's answer at the last decision since clear_label(); -1 when
  // it was not asked or failed.
  int last_label() const { return label_; }
  void clear_label() { label_ = -1; }

  void Reset(uint64_t episode_seed) override {
    if (teacher_) teacher_->Reset(episode_seed);
  }

  std::unique_ptr<PlannerSwitch> Clone() const override {
    auto copy = std::make_unique<CommandedSwitch>(
        candidates(), teacher_ ? teacher_->Clone() : nullptr);
    copy->choice_ = choice_;
    copy->labelling_ = labelling_;
    copy->follow_teacher_ = follow_teacher_;
    copy->label_ = label_;
    return copy;
  }

 private:
  absl::StatusOr<int> DoChoose(const SwitchContext& context) override {
    if (teacher_ && (labelling_ || follow_teacher_)) {
      const absl::StatusOr<int> k = teacher_->Choose(context);
      label_ = k.ok() ? *k : -1;
      if (follow_teacher_ && label_ >= 0) return label_;
    }
    return choice_;
  }

  std::unique_ptr<PlannerSwitch> teacher_;
  int choice_ = 0;
  bool labelling_ = false;
  bool follow_teacher_ = false;
  int label_ = -1;
};

}  // namespace aio
