#pragma once
// Episode bookkeeping, fed once per control step: path length, collisions
// and the outcome. Checked in this order each update: goal reached (robot
// centre within episode.goal_radius_m of the goal) -> kSuccess; a new
// collision when episode.collision_ends_episode -> kCollision; time >= the
// time limit (timing.episode_time_limit_s unless given) -> kTimeout. Once
// decided the outcome stays and further updates are ignored.

#include "core/geometry.h"
#include "proto/experiment_spec.pb.h"
#include "sim/world.h"

namespace aio {

enum class EpisodeOutcome { kRunning, kSuccess, kCollision, kTimeout };

const char* EpisodeOutcomeName(EpisodeOutcome outcome);

class EpisodeTracker {
 public:
  EpisodeTracker(const proto::ExperimentSpec& spec, const Pose2& start,
                 const Vec2& goal);
  EpisodeTracker(const proto::ExperimentSpec& spec, const EpisodeLayout& layout)
      : EpisodeTracker(spec, layout.robot_start, layout.goal) {}
  // With this episode's own time limit (the spec's is ignored).
  EpisodeTracker(const proto::ExperimentSpec& spec, const EpisodeLayout& layout,
                 double time_limit_s)
      : EpisodeTracker(spec, layout) {
    time_limit_s_ = time_limit_s;
  }

  // World-independent form: robot pose, episode time and the world's running
  // collision count after the step.
  EpisodeOutcome Update(const Pose2& pose, double time_s, int collision_count);
  EpisodeOutcome Update(const World& world) {
    return Update(world.robot_pose(), world.time_s(), world.collision_count());
  }

  EpisodeOutcome outcome() const { return outcome_; }
  bool done() const { return outcome_ != EpisodeOutcome::kRunning; }
  int collisions() const { return collisions_; }
  double path_length_m() const { return path_length_m_; }
  double time_s() const { return time_s_; }
  int steps() const { return steps_; }
  double time_limit_s() const { return time_limit_s_; }
  double distance_to_goal_m() const {
    return (last_.position() - goal_).norm();
  }

 private:
  double goal_radius_m_;
  bool collision_ends_;
  double time_limit_s_;
  Vec2 goal_;
  Pose2 last_;
  EpisodeOutcome outcome_ = EpisodeOutcome::kRunning;
  int collisions_ = 0;
  double path_length_m_ = 0.0;
  double time_s_ = 0.0;
  int steps_ = 0;
};

}  // namespace aio
