#include "learning/env/curriculum.h"

#include <algorithm>

#include "absl/strings/str_cat.h"

namespace aio {

absl::Status Curriculum::Validate(const learning::CurriculumSpec& s) {
  auto in01 = [](double v) { return v >= 0.0 && v <= 1.0; };
  if (!in01(s.promote_success_rate()) || !in01(s.demote_success_rate()) ||
      s.demote_success_rate() > s.promote_success_rate()) {
    return absl::InvalidArgumentError(absl::StrCat(
        "curriculum: promote_success_rate ", s.promote_success_rate(),
        " / demote_success_rate ", s.demote_success_rate(),
        ": need 0 <= demote <= promote <= 1"));
  }
  if (s.window_episodes() < 1) {
    return absl::InvalidArgumentError(
        absl::StrCat("curriculum.window_episodes = ", s.window_episodes(),
                     ": must be >= 1"));
  }
  const int stages = std::max(1, s.stages_size());
  if (s.initial_stage() < 0 || s.initial_stage() >= stages) {
    return absl::InvalidArgumentError(
        absl::StrCat("curriculum.initial_stage = ", s.initial_stage(),
                     ": must be in [0, ", stages, ")"));
  }
  for (int i = 0; i < s.stages_size(); ++i) {
    const auto& st = s.stages(i);
    if ((st.has_dynamic_obstacles() && st.dynamic_obstacles() < 0) ||
        (st.has_static_obstacles() && st.static_obstacles() < 0) ||
        (st.has_map_difficulty() &&
         !(st.map_difficulty() >= 0 && st.map_difficulty() <= 1)) ||
        (st.has_obstacle_speed_mps() && !(st.obstacle_speed_mps() >= 0))) {
      return absl::InvalidArgumentError(absl::StrCat(
          "curriculum.stages[", i, "]: ", st.ShortDebugString(),
          ": counts and speed must be >= 0, difficulty in [0, 1]"));
    }
  }
  return absl::OkStatus();
}

Curriculum::Curriculum(const learning::CurriculumSpec& spec)
    : spec_(spec),
      num_stages_(std::max(1, spec.stages_size())),
      stage_(spec.initial_stage()) {}

int Curriculum::Record(bool success) {
  window_.push_back(success ? 1 : 0);
  successes_ += success ? 1 : 0;
  if (static_cast<int>(window_.size()) > spec_.window_episodes()) {
    successes_ -= window_.front();
    window_.pop_front();
  }
  if (static_cast<int>(window_.size()) < spec_.window_episodes()) return 0;
  const double rate = window_success_rate();
  int change = 0;
  if (rate > spec_.promote_success_rate() && stage_ + 1 < num_stages_) {
    change = +1;
  } else if (rate < spec_.demote_success_rate() && stage_ > 0) {
    change = -1;
  }
  if (change != 0) {
    stage_ += change;
    window_.clear();
    successes_ = 0;
  }
  return change;
}

double Curriculum::window_success_rate() const {
  return window_.empty() ? 0.0
                         : static_cast<double>(successes_) / window_.size();
}

void Curriculum::Restore(int stage, const std::vector<int>& window) {
  stage_ = std::clamp(stage, 0, num_stages_ - 1);
  window_.assign(window.begin(), window.end());
  successes_ = 0;
  for (int w : window_) successes_ += w;
}

proto::ExperimentSpec ApplyStage(const proto::ExperimentSpec& base,
                                 const learning::CurriculumSpec& spec,
                                 int stage) {
  proto::ExperimentSpec out = base;
  if (stage < 0 || stage >= spec.stages_size()) return out;
  const learning::CurriculumStage& st = spec.stages(stage);
  if (st.has_dynamic_obstacles()) {
    out.mutable_obstacles()->set_count(st.dynamic_obstacles());
  }
  if (st.has_obstacle_speed_mps()) {
    out.mutable_obstacles()->set_speed_mps(st.obstacle_speed_mps());
  }
  for (proto::WorldSpec& w : *out.mutable_worlds()) {
    if (st.has_map_difficulty()) w.set_difficulty(st.map_difficulty());
    if (st.has_static_obstacles() && w.has_outdoor()) {
      w.mutable_outdoor()->set_obstacles_easy(st.static_obstacles());
      w.mutable_outdoor()->set_obstacles_hard(st.static_obstacles());
    }
  }
  return out;
}

}  // namespace aio
