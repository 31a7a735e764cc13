#include "planning/switch/switching_planner.h"

#include <set>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "core/status_macros.h"
#include "perception/perception_config.pb.h"
#include "planning/local/local_planner_registry.h"

namespace aio {
namespace {

// Decisions are due at multiples of the period; this slack absorbs the
// rounding of accumulated control periods (0.1 s steps).
constexpr double kTimeSlackS = 1e-6;

}  // namespace

absl::StatusOr<std::unique_ptr<LocalPlanner>> SwitchingPlanner::Create(
    const proto::LocalPlannerConfig& config, const RobotModel& robot) {
  return Build(config, robot, nullptr);
}

absl::StatusOr<std::unique_ptr<SwitchingPlanner>>
SwitchingPlanner::CreateWithSwitch(const proto::LocalPlannerConfig& config,
                                   const RobotModel& robot,
                                   std::unique_ptr<PlannerSwitch> planner_switch) {
  if (planner_switch == nullptr) {
    return absl::InvalidArgumentError("SwitchingPlanner: null switch");
  }
  ASSIGN_OR_RETURN(std::unique_ptr<LocalPlanner> planner,
                   Build(config, robot, std::move(planner_switch)));
  return std::unique_ptr<SwitchingPlanner>(
      static_cast<SwitchingPlanner*>(planner.release()));
}

absl::StatusOr<std::unique_ptr<LocalPlanner>> SwitchingPlanner::Build(
    const proto::LocalPlannerConfig& config, const RobotModel& robot,
    std::unique_ptr<PlannerSwitch> given_switch) {
  const proto::SwitchingPlannerConfig& c = config.aio();
  const std::string name = LocalPlannerLabel(config);
  if (config.kind_case() != proto::LocalPlannerConfig::kAio) {
    return absl::InvalidArgumentError(
        absl::StrCat(name, ": not an aio (switching) planner config"));
  }
  if (c.candidates().empty()) {
    return absl::InvalidArgumentError(
        absl::StrCat(name, ": aio.candidates: at least one planner needed"));
  }
  if (!(c.decision_period_s() > 0.0)) {
    return absl::InvalidArgumentError(
        absl::StrCat(name, ": aio.decision_period_s = ", c.decision_period_s(),
                     ": must be > 0"));
  }
  std::vector<std::unique_ptr<LocalPlanner>> candidates;
  std::vector<std::string> names;
  std::set<std::string> seen;
  for (int i = 0; i < c.candidates_size(); ++i) {
    const std::string label = LocalPlannerLabel(c.candidates(i));
    if (!seen.insert(label).second) {
      return absl::InvalidArgumentError(absl::StrCat(
          name, ": aio.candidates[", i, "]: a second candidate named '", label,
          "' (give one a `name`)"));
    }
    auto planner = CreateLocalPlanner(c.candidates(i), robot);
    if (!planner.ok()) {
      return absl::InvalidArgumentError(
          absl::StrCat(name, ": aio.candidates[", i, "] '", label,
                       "': ", planner.status().message()));
    }
    candidates.push_back(std::move(*planner));
    names.push_back(label);
  }
  std::unique_ptr<PlannerSwitch> planner_switch = std::move(given_switch);
  if (planner_switch != nullptr) {
    if (planner_switch->candidates() != names) {
      return absl::InvalidArgumentError(absl::StrCat(
          name, ": the ", planner_switch->kind(), " switch's candidates (",
          absl::StrJoin(planner_switch->candidates(), ", "),
          ") are not aio.candidates (", absl::StrJoin(names, ", "), ")"));
    }
  } else {
    auto created = CreatePlannerSwitch(c.switch_(), names);
    if (!created.ok()) {
      return absl::InvalidArgumentError(absl::StrCat(
          name, ": aio.switch: ", created.status().message()));
    }
    planner_switch = std::move(*created);
  }
  return std::unique_ptr<LocalPlanner>(
      new SwitchingPlanner(name, robot, c, std::move(candidates),
                           std::move(planner_switch)));
}

SwitchingPlanner::SwitchingPlanner(
    std::string name, const RobotModel& robot,
    const proto::SwitchingPlannerConfig& config,
    std::vector<std::unique_ptr<LocalPlanner>> candidates,
    std::unique_ptr<PlannerSwitch> planner_switch)
    : LocalPlanner(std::move(name), robot),
      config_(config),
      candidates_(std::move(candidates)),
      switch_(std::move(planner_switch)) {}

SwitchingPlanner::SwitchingPlanner(const SwitchingPlanner& other)
    : LocalPlanner(other),
      config_(other.config_),
      switch_(other.switch_->Clone()),
      active_(other.active_),
      next_decision_s_(other.next_decision_s_),
      decisions_(other.decisions_),
      switches_(other.switches_),
      rendered_for_(other.rendered_for_),
      renderer_(other.renderer_),
      dynamic_(other.dynamic_) {
  for (const auto& c : other.candidates_) candidates_.push_back(c->Clone());
}

void SwitchingPlanner::Reset() {
  for (auto& c : candidates_) c->Reset();
  switch_->Reset(0);
  active_ = -1;
  next_decision_s_ = 0.0;
  decisions_ = 0;
  switches_ = 0;
}

void SwitchingPlanner::Reseed(uint64_t episode_seed) {
  for (auto& c : candidates_) c->Reseed(episode_seed);
  switch_->Reset(episode_seed);
}

void SwitchingPlanner::ScansFor(const LocalPlanInput& input,
                                const Scan** static_scan,
                                const Scan** dynamic_scan) {
  if (input.static_scan != nullptr && input.dynamic_scan != nullptr) {
    *static_scan = input.static_scan;
    *dynamic_scan = input.dynamic_scan;
    return;
  }
  const perception::PerceptionConfig defaults;
  if (rendered_for_ != input.costmap || !renderer_.has_value()) {
    auto renderer = StaticScanRenderer::Create(
        input.costmap->grid(), BeamLayout::FromScan(*input.scan), defaults);
    auto dynamic = DynamicScan::Create(defaults);
    if (renderer.ok() && dynamic.ok()) {
      renderer_.emplace(std::move(*renderer));
      dynamic_.emplace(*dynamic);
      rendered_for_ = input.costmap;
    }
  }
  if (renderer_.has_value()) {
    renderer_->Render(input.pose, &static_scan_);
    if (!dynamic_->Compute(*input.scan, static_scan_, &dynamic_scan_).ok()) {
      dynamic_scan_ = static_scan_;
    }
  } else {  // an unusable grid: treat everything as static
    static_scan_ = *input.scan;
    dynamic_scan_ = *input.scan;
    for (float& r : dynamic_scan_.ranges) r = input.scan->range_max_m + 1.0f;
  }
  *static_scan = &static_scan_;
  *dynamic_scan = &dynamic_scan_;
}

void SwitchingPlanner::Decide(const LocalPlanInput& input) {
  const Scan* static_scan = nullptr;
  const Scan* dynamic_scan = nullptr;
  ScansFor(input, &static_scan, &dynamic_scan);
  const SwitchObservation observation =
      MakeSwitchObservation(input, *static_scan, *dynamic_scan);
  SwitchContext context;
  context.observation = &observation;
  context.input = &input;
  context.active = active_;
  context.candidates = &candidates_;
  context.reset_on_switch = config_.reset_on_switch();
  context.robot = &robot();
  absl::StatusOr<int> k = switch_->Choose(context);
  ++decisions_;
  const int chosen = k.ok() ? *k : (active_ >= 0 ? active_ : 0);
  if (chosen != active_) {
    if (active_ >= 0) ++switches_;
    if (active_ >= 0 && config_.reset_on_switch()) candidates_[chosen]->TakeOver();
    active_ = chosen;
  }
}

LocalPlanResult SwitchingPlanner::DoPlan(const LocalPlanInput& input) {
  if (active_ < 0 || input.time_s + kTimeSlackS >= next_decision_s_) {
    Decide(input);
    next_decision_s_ = input.time_s + config_.decision_period_s();
  }
  for (size_t k = 0; k < candidates_.size(); ++k) {
    if (static_cast<int>(k) != active_) candidates_[k]->Observe(input);
  }
  LocalPlanner& driver = *candidates_[active_];
  absl::StatusOr<LocalPlanResult> result = driver.Plan(input);
  if (!result.ok()) {  // the input was validated: a candidate's bug
    LocalPlanResult stop;
    stop.termination = PlanTermination::kInfeasible;
    stop.trajectory = {input.pose};
    stop.driven_by = driver.name();
    return stop;
  }
  result->driven_by = driver.name();
  return *std::move(result);
}

AIO_REGISTER_LOCAL_PLANNER(kAio, "aio", &SwitchingPlanner::Create);

}  // namespace aio
