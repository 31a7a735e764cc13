#include "sim/episode.h"

namespace aio {

const char* EpisodeOutcomeName(EpisodeOutcome outcome) {
  switch (outcome) {
    case EpisodeOutcome::kRunning:
      return "running";
    case EpisodeOutcome::kSuccess:
      return "success";
    case EpisodeOutcome::kCollision:
      return "collision";
    case EpisodeOutcome::kTimeout:
      return "timeout";
  }
  return "unknown";
}

EpisodeTracker::EpisodeTracker(const proto::ExperimentSpec& spec,
                               const Pose2& start, const Vec2& goal)
    : goal_radius_m_(spec.episode().goal_radius_m()),
      collision_ends_(spec.episode().collision_ends_episode()),
      time_limit_s_(spec.timing().episode_time_limit_s()),
      goal_(goal),
      last_(start) {}

EpisodeOutcome EpisodeTracker::Update(const Pose2& pose, double time_s,
                                      int collision_count) {
  if (done()) return outcome_;
  path_length_m_ += Distance(pose, last_);
  last_ = pose;
  time_s_ = time_s;
  ++steps_;
  const bool new_collision = collision_count > collisions_;
  collisions_ = collision_count;
  if ((pose.position() - goal_).norm() <= goal_radius_m_) {
    outcome_ = EpisodeOutcome::kSuccess;
  } else if (new_collision && collision_ends_) {
    outcome_ = EpisodeOutcome::kCollision;
  } else if (time_s >= time_limit_s_ - 1e-9) {
    outcome_ = EpisodeOutcome::kTimeout;
  }
  return outcome_;
}

}  // namespace aio
