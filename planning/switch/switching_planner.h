#pragma once
// SwitchingPlanner: the All-in-One planner. Itself a LocalPlanner over N
// candidate local planners, so the runner, the results and the
// trajectories treat it like any planner.
//
//  - Every decision_period_s of simulation time (the first call decides
//    too) it builds the switch observation (static + dynamic scan, goal and
//    subgoal in polar form, velocity; MakeSwitchObservation) and asks its
//    PlannerSwitch for a candidate.
//  - Each call plans with the selected candidate only; the others are not
//    called (on demand, as the paper's service calls), only shown the
//    input (Observe: what a candidate remembers of the scene, the
//    lattice's record of the people, stays current).
//  - A candidate that takes over from another is told first (TakeOver)
//    when reset_on_switch (its warm start or scan history is from before
//    its pause; by default that is a Reset), so it starts from the
//    current state.
//  - The result's driven_by names the candidate; decisions(), switches()
//    count what it did this episode.
//  - The static and dynamic scans come from the input (the navigation
//    stack's); when absent they are rendered from the costmap's grid with
//    the default PerceptionConfig (planner tests without the stack).
// Errors (Create): InvalidArgument for no or duplicate candidates, a bad
// decision period, or the switch's own config errors.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "perception/dynamic_scan.h"
#include "perception/static_scan_renderer.h"
#include "planning/local/local_planner.h"
#include "planning/switch/planner_switch.h"
#include "proto/local_planner_config.pb.h"

namespace aio {

class SwitchingPlanner : public LocalPlanner {
 public:
  static absl::StatusOr<std::unique_ptr<LocalPlanner>> Create(
      const proto::LocalPlannerConfig& config, const RobotModel& robot);
  // As Create, but with `planner_switch` deciding instead of the config's
  // `switch` (which is then ignored): the training environment's
  // CommandedSwitch. Its candidates must be the config's, in order.
  static absl::StatusOr<std::unique_ptr<SwitchingPlanner>> CreateWithSwitch(
      const proto::LocalPlannerConfig& config, const RobotModel& robot,
      std::unique_ptr<PlannerSwitch> planner_switch);
  SwitchingPlanner(const SwitchingPlanner& other);
  std::unique_ptr<LocalPlanner> Clone() const override {
    return std::make_unique<SwitchingPlanner>(*this);
  }

  void Reset() override;
  void Reseed(uint64_t episode_seed) override;

  int active() const { return active_; }  // -1 before the first decision
  int decisions() const { return decisions_; }
  int switches() const { return switches_; }
  const PlannerSwitch& planner_switch() const { return *switch_; }
  const std::vector<std::unique_ptr<LocalPlanner>>& candidates() const {
    return candidates_;
  }

 private:
  // Create / CreateWithSwitch: the config's switch when `given_switch` is
  // null.
  static absl::StatusOr<std::unique_ptr<LocalPlanner>> Build(
      const proto::LocalPlannerConfig& config, const RobotModel& robot,
      std::unique_ptr<PlannerSwitch> given_switch);
  SwitchingPlanner(std::string name, const RobotModel& robot,
                   const proto::SwitchingPlannerConfig& config,
                   std::vector<std::unique_ptr<LocalPlanner>> candidates,
                   std::unique_ptr<PlannerSwitch> planner_switch);

  LocalPlanResult DoPlan(const LocalPlanInput& input) override;
  // Runs the switch; keeps the active candidate if the switch fails.
  void Decide(const LocalPlanInput& input);
  // The input's static and dynamic scans, or ones rendered here.
  void ScansFor(const LocalPlanInput& input, const Scan** static_scan,
                const Scan** dynamic_scan);

  proto::SwitchingPlannerConfig config_;
  std::vector<std::unique_ptr<LocalPlanner>> candidates_;
  std::unique_ptr<PlannerSwitch> switch_;
  int active_ = -1;
  double next_decision_s_ = 0.0;
  int decisions_ = 0;
  int switches_ = 0;
  // Fallback scans (no navigation stack).
  const Costmap* rendered_for_ = nullptr;
  std::optional<StaticScanRenderer> renderer_;
  std::optional<DynamicScan> dynamic_;
  Scan static_scan_, dynamic_scan_;
};

}  // namespace aio
