#include "learning/switch/learned_switch.h"

#include <algorithm>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "learning/env/agent_io.h"
#include "learning/planners/common/learned_model.h"

namespace aio {

absl::StatusOr<std::unique_ptr<PlannerSwitch>> LearnedSwitch::Create(
    const planning::PlannerSwitchConfig& config,
    const std::vector<std::string>& candidates) {
  absl::StatusOr<PolicyModel> model = LoadCheckedModel(
      "learned.model_path", config.learned().model_path(),
      [&](const PolicyModel& m) -> std::string {
        if (m.action_space().kind() != learning::ActionSpace::CATEGORICAL ||
            m.observation_spec().kind() != learning::ObservationSpec::SWITCH) {
          return "not a switch policy (need a categorical action and "
                 "observation kind SWITCH; a local planner's model goes into "
                 "drl/rlca/cadrl)";
        }
        if (m.candidates() != candidates ||
            m.action_space().size() != static_cast<int>(candidates.size())) {
          return absl::StrCat(
              "trained for the candidates (", absl::StrJoin(m.candidates(), ", "),
              "; ", m.action_space().size(),
              " actions), but this switching planner's candidates are (",
              absl::StrJoin(candidates, ", "), ")");
        }
        return "";
      });
  if (!model.ok()) return model.status();
  return std::unique_ptr<PlannerSwitch>(
      new LearnedSwitch(candidates, *std::move(model)));
}

LearnedSwitch::LearnedSwitch(const std::vector<std::string>& candidates,
                             PolicyModel model)
    : PlannerSwitch("learned", candidates),
      model_(std::move(model)),
      observation_(model_.observation_size()) {}

absl::StatusOr<int> LearnedSwitch::DoChoose(const SwitchContext& context) {
  const SwitchObservation& in = *context.observation;
  const int beams = model_.layout().scan_sizes(0);
  for (const Scan* scan : {in.static_scan, in.dynamic_scan}) {
    if (scan == nullptr || scan->size() < beams || scan->size() % beams != 0) {
      return absl::InvalidArgumentError(absl::StrCat(
          "learned switch: a scan of ", scan == nullptr ? 0 : scan->size(),
          " beams for a model of ", beams, " (need a multiple)"));
    }
  }
  static const RobotModel kDefaultRobot;
  BuildSwitchObservation(model_.observation_spec(), model_.layout(),
                         context.robot != nullptr ? *context.robot
                                                  : kDefaultRobot,
                         in, observation_.data());
  logits_ = model_.Head(observation_.data());
  return static_cast<int>(std::max_element(logits_.begin(), logits_.end()) -
                          logits_.begin());
}

AIO_REGISTER_PLANNER_SWITCH(kLearned, "learned", &LearnedSwitch::Create);

}  // namespace aio
