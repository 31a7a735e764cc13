#include "episode/oracle_switch.h"

#include <algorithm>
#include <memory>
#include <vector>

#include "absl/strings/str_cat.h"

namespace aio {
namespace {

class OracleSwitch : public PlannerSwitch {
 public:
  static absl::StatusOr<std::unique_ptr<PlannerSwitch>> Create(
      const planning::PlannerSwitchConfig& config,
      const std::vector<std::string>& candidates) {
    const planning::OracleSwitchConfig& c = config.oracle();
    if (!(c.horizon_s() > 0.0)) {
      return absl::InvalidArgumentError(absl::StrCat(
          "oracle.horizon_s = ", c.horizon_s(), ": must be > 0"));
    }
    if (!(c.clearance_cap_m() >= 0.0) || !(c.switch_margin() >= 0.0) ||
        !(c.collision_penalty() >= 0.0)) {
      return absl::InvalidArgumentError(absl::StrCat(
          "oracle: clearance_cap_m = ", c.clearance_cap_m(),
          ", switch_margin = ", c.switch_margin(), ", collision_penalty = ",
          c.collision_penalty(), ": must be >= 0"));
    }
    return std::unique_ptr<PlannerSwitch>(new OracleSwitch(candidates, c));
  }

  std::unique_ptr<PlannerSwitch> Clone() const override {
    return std::make_unique<OracleSwitch>(*this);
  }

 private:
  OracleSwitch(const std::vector<std::string>& candidates,
               const planning::OracleSwitchConfig& config)
      : PlannerSwitch("oracle", candidates), config_(config) {}

  absl::StatusOr<int> DoChoose(const SwitchContext& context) override {
    const int keep = std::max(context.active, 0);
    WorldLookahead* world = context.input->lookahead;
    if (world == nullptr || context.candidates == nullptr) return keep;
    std::vector<double> scores;
    for (int k = 0; k < num_candidates(); ++k) {
      std::unique_ptr<LocalPlanner> copy = (*context.candidates)[k]->Clone();
      // Start it as the switching planner would if it took over now.
      if (k != context.active && context.active >= 0 && context.reset_on_switch) {
        copy->TakeOver();
      }
      absl::StatusOr<RolloutOutcome> outcome =
          world->RollOut(copy.get(), config_.horizon_s());
      if (!outcome.ok()) return outcome.status();
      scores.push_back(OracleScore(config_, *outcome));
    }
    const int best = static_cast<int>(
        std::max_element(scores.begin(), scores.end()) - scores.begin());
    if (context.active >= 0 &&
        scores[best] < scores[context.active] + config_.switch_margin()) {
      return context.active;
    }
    return best;
  }

  planning::OracleSwitchConfig config_;
};

AIO_REGISTER_PLANNER_SWITCH(kOracle, "oracle", &OracleSwitch::Create);

}  // namespace

double OracleScore(const planning::OracleSwitchConfig& c,
                   const RolloutOutcome& o) {
  double score = c.progress_weight() * o.progress_m +
                 c.clearance_weight() *
                     std::min(c.clearance_cap_m(), o.min_clearance_m);
  if (o.reached_goal) score += c.goal_bonus();
  if (o.collided) score -= c.collision_penalty();
  return score;
}

}  // namespace aio
