// FixedSwitch: always the same candidate (the fixed-planner baselines run
// through the switching machinery). Config: FixedSwitchConfig.

#include <memory>

#include "absl/strings/str_cat.h"
#include "core/status_macros.h"
#include "planning/switch/planner_switch.h"

namespace aio {
namespace {

class FixedSwitch : public PlannerSwitch {
 public:
  static absl::StatusOr<std::unique_ptr<PlannerSwitch>> Create(
      const planning::PlannerSwitchConfig& config,
      const std::vector<std::string>& candidates) {
    const planning::FixedSwitchConfig& c = config.fixed();
    int k = c.index();
    if (!c.use().empty()) {
      ASSIGN_OR_RETURN(k, CandidateIndex(candidates, c.use(), "fixed.use"));
    } else if (k < 0 || k >= static_cast<int>(candidates.size())) {
      return absl::InvalidArgumentError(
          absl::StrCat("fixed.index = ", k, ": must be in [0, ",
                       candidates.size(), ")"));
    }
    return std::unique_ptr<PlannerSwitch>(new FixedSwitch(candidates, k));
  }

  std::unique_ptr<PlannerSwitch> Clone() const override {
    return std::make_unique<FixedSwitch>(*this);
  }

 private:
  FixedSwitch(const std::vector<std::string>& candidates, int k)
      : PlannerSwitch("fixed", candidates), k_(k) {}
  absl::StatusOr<int> DoChoose(const SwitchContext&) override { return k_; }

  int k_;
};

AIO_REGISTER_PLANNER_SWITCH(kFixed, "fixed", &FixedSwitch::Create);

}  // namespace
}  // namespace aio
