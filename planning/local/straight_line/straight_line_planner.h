#pragma once
// Turn-then-drive towards the subgoal, ignoring obstacles: the trivial
// baseline and a smoke test for the navigation loop.

#include <memory>

#include "absl/status/statusor.h"
#include "planning/local/local_planner.h"
#include "proto/local_planner_config.pb.h"

namespace aio {

class StraightLinePlanner : public LocalPlanner {
 public:
  static absl::StatusOr<std::unique_ptr<LocalPlanner>> Create(
      const proto::LocalPlannerConfig& config, const RobotModel& robot);
  std::unique_ptr<LocalPlanner> Clone() const override {
    return std::make_unique<StraightLinePlanner>(*this);
  }

 private:
  StraightLinePlanner(std::string name, const RobotModel& robot,
                      const planning::StraightLineConfig& config)
      : LocalPlanner(std::move(name), robot), config_(config) {}

  LocalPlanResult DoPlan(const LocalPlanInput& input) override;

  planning::StraightLineConfig config_;
};

}  // namespace aio
