// RuleSwitch: an ordered list of conditions on the switch observation,
// each naming the candidate it selects (RuleSwitchConfig). With no rules
// it is the original All-in-One "simple all in one" switch: DRL when the
// nearest dynamic beam is within 1.1 m, else TEB.

#include <cmath>
#include <memory>

#include "absl/strings/str_cat.h"
#include "core/status_macros.h"
#include "planning/switch/planner_switch.h"

namespace aio {
namespace {

using planning::SwitchCondition;

constexpr double kOriginalDynamicThresholdM = 1.1;

struct Rule {
  std::vector<SwitchCondition> all_of;
  int candidate = 0;
};

double Feature(const SwitchCondition& c, const SwitchContext& context) {
  const SwitchObservation& o = *context.observation;
  switch (c.feature()) {
    case SwitchCondition::NEAREST_DYNAMIC_M:
      return o.nearest_dynamic_m;
    case SwitchCondition::NEAREST_STATIC_M:
      return o.nearest_static_m;
    case SwitchCondition::DYNAMIC_BEAMS:
      return o.dynamic_beams;
    case SwitchCondition::GOAL_DISTANCE_M:
      return o.goal_rho_m;
    case SwitchCondition::SPEED_MPS:
      return std::abs(o.velocity.v);
    case SwitchCondition::DYNAMIC_GROUPS:
      return o.dynamic_groups;
    case SwitchCondition::PREDICTED_CLEARANCE_M:
      return PredictedClearance(*context.input, c.horizon_s(), c.step_s(),
                                c.min_crossing_angle_rad());
    default:
      return 0.0;  // rejected by Create
  }
}

bool Holds(const SwitchCondition& c, const SwitchContext& context) {
  const double x = Feature(c, context);
  switch (c.op()) {
    case SwitchCondition::LESS_EQUAL:
      return x <= c.threshold();
    case SwitchCondition::LESS:
      return x < c.threshold();
    case SwitchCondition::GREATER_EQUAL:
      return x >= c.threshold();
    case SwitchCondition::GREATER:
      return x > c.threshold();
    default:
      return false;  // rejected by Create
  }
}

absl::Status CheckCondition(const SwitchCondition& c, const std::string& field) {
  if (c.feature() == SwitchCondition::FEATURE_UNSPECIFIED) {
    return absl::InvalidArgumentError(absl::StrCat(field, ".feature: not set"));
  }
  if (c.op() == SwitchCondition::COMPARISON_UNSPECIFIED) {
    return absl::InvalidArgumentError(absl::StrCat(field, ".op: not set"));
  }
  if (!c.has_threshold()) {
    return absl::InvalidArgumentError(absl::StrCat(field, ".threshold: not set"));
  }
  if (c.feature() == SwitchCondition::PREDICTED_CLEARANCE_M) {
    if (!(c.horizon_s() > 0)) {
      return absl::InvalidArgumentError(
          absl::StrCat(field, ".horizon_s = ", c.horizon_s(), ": must be > 0"));
    }
    if (!(c.step_s() > 0)) {
      return absl::InvalidArgumentError(
          absl::StrCat(field, ".step_s = ", c.step_s(), ": must be > 0"));
    }
    if (!(c.min_crossing_angle_rad() >= 0 && c.min_crossing_angle_rad() <= M_PI / 2)) {
      return absl::InvalidArgumentError(
          absl::StrCat(field, ".min_crossing_angle_rad = ", c.min_crossing_angle_rad(),
                       ": must be in [0, pi/2]"));
    }
  }
  return absl::OkStatus();
}

class RuleSwitch : public PlannerSwitch {
 public:
  static absl::StatusOr<std::unique_ptr<PlannerSwitch>> Create(
      const planning::PlannerSwitchConfig& config,
      const std::vector<std::string>& candidates) {
    planning::RuleSwitchConfig c = config.rule();
    if (c.rules().empty()) {  // the original simple switch
      planning::SwitchRule* r = c.add_rules();
      SwitchCondition* cond = r->add_all_of();
      cond->set_feature(SwitchCondition::NEAREST_DYNAMIC_M);
      cond->set_op(SwitchCondition::LESS_EQUAL);
      cond->set_threshold(kOriginalDynamicThresholdM);
      r->set_use("drl");
    }
    std::vector<Rule> rules;
    for (int i = 0; i < c.rules_size(); ++i) {
      const std::string field = absl::StrCat("rule.rules[", i, "]");
      Rule rule;
      for (int j = 0; j < c.rules(i).all_of_size(); ++j) {
        RETURN_IF_ERROR(CheckCondition(c.rules(i).all_of(j),
                                       absl::StrCat(field, ".all_of[", j, "]")));
        rule.all_of.push_back(c.rules(i).all_of(j));
      }
      ASSIGN_OR_RETURN(rule.candidate,
                       CandidateIndex(candidates, c.rules(i).use(),
                                      absl::StrCat(field, ".use")));
      rules.push_back(std::move(rule));
    }
    ASSIGN_OR_RETURN(const int otherwise,
                     CandidateIndex(candidates, c.otherwise(), "rule.otherwise"));
    return std::unique_ptr<PlannerSwitch>(
        new RuleSwitch(candidates, std::move(rules), otherwise));
  }

  std::unique_ptr<PlannerSwitch> Clone() const override {
    return std::make_unique<RuleSwitch>(*this);
  }

 private:
  RuleSwitch(const std::vector<std::string>& candidates,
             std::vector<Rule> rules, int otherwise)
      : PlannerSwitch("rule", candidates),
        rules_(std::move(rules)),
        otherwise_(otherwise) {}

  absl::StatusOr<int> DoChoose(const SwitchContext& context) override {
    for (const Rule& rule : rules_) {
      bool all = true;
      for (const SwitchCondition& c : rule.all_of) {
        all = all && Holds(c, context);
      }
      if (all) return rule.candidate;
    }
    return otherwise_;
  }

  std::vector<Rule> rules_;
  int otherwise_;
};

AIO_REGISTER_PLANNER_SWITCH(kRule, "rule", &RuleSwitch::Create);

}  // namespace
}  // namespace aio
