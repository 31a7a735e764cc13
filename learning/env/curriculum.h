#pragma once
// A staged training curriculum (the original AIO / arena-rosnav scheme):
// the success rate over a window of finished episodes promotes the agent to
// the next stage above promote_success_rate and demotes it below
// demote_success_rate. The window restarts at every stage change, and a
// decision is only taken once the window is full.
//
// Stages override parts of the world spec (ApplyStage); a spec without
// stages has a single implicit stage 0 that changes nothing.

#include <deque>
#include <vector>

#include "absl/status/status.h"
#include "learning/train_spec.pb.h"
#include "proto/experiment_spec.pb.h"

namespace aio {

class Curriculum {
 public:
  // InvalidArgument naming the field for thresholds outside [0, 1],
  // demote > promote, a non-positive window or an initial stage out of range.
  static absl::Status Validate(const learning::CurriculumSpec& spec);

  explicit Curriculum(const learning::CurriculumSpec& spec);

  int stage() const { return stage_; }
  int num_stages() const { return num_stages_; }
  // Records one finished episode. Returns +1 on promotion, -1 on demotion,
  // 0 otherwise.
  int Record(bool success);
  // Success rate of the current (possibly partial) window; 0 when empty.
  double window_success_rate() const;

  // For checkpoints.
  std::vector<int> window() const { return {window_.begin(), window_.end()}; }
  void Restore(int stage, const std::vector<int>& window);

 private:
  learning::CurriculumSpec spec_;
  int num_stages_ = 1;
  int stage_ = 0;
  std::deque<int> window_;
  int successes_ = 0;
};

// `base` with the stage's overrides applied: obstacle count and speed, map
// difficulty of every world, and outdoor static obstacle counts.
proto::ExperimentSpec ApplyStage(const proto::ExperimentSpec& base,
                                 const learning::CurriculumSpec& spec,
                                 int stage);

}  // namespace aio
