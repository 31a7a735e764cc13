#pragma once
// Everything that varies between episodes on one static map: the robot's
// start pose, the goal, and the dynamic obstacles / pedestrians.
//
// Arena scenario: the scenario's start, goal and pedestrians, varied by the
// episode seed within VariationSpec (robot start jitter and heading jitter
// around the start->goal direction, pedestrian start jitter, speed jitter
// and start delay); jittered positions that would put a disc into a wall are
// redrawn (up to episode.max_sampling_attempts, then the scenario's own
// position is kept). Pedestrians use the SOCIAL_FORCE model with the
// scenario's force factors. With ArenaScenarioSpec.sample_start_goal the
// file's robot start/goal are replaced by a SampleStartGoal pair (uniform
// heading) whose start and goal are both at least episode.start_clearance_m
// + both radii from every pedestrian's start (FailedPrecondition after
// episode.max_sampling_attempts pairs).
// Generated / ROS maps: start and goal from SampleStartGoal, then
// obstacles.count discs in the robot's free component, at least
// episode.start_clearance_m + both radii from start and goal, with
// obstacles.waypoints_per_obstacle waypoints for WAYPOINTS / SOCIAL_FORCE.
// Deterministic in episode_seed (bit-exact replay). Errors: those of
// SampleStartGoal, or FailedPrecondition when obstacles do not fit.

#include <cstdint>
#include <vector>

#include "absl/status/statusor.h"
#include "core/geometry.h"
#include "proto/experiment_spec.pb.h"
#include "sim/world_map.h"

namespace aio {

struct ObstacleLayout {
  Vec2 position = Vec2::Zero();  // m, initial
  double radius_m = 0.3;
  double speed_mps = 0.3;    // cruise / desired speed
  double heading_rad = 0.0;  // initial heading (random walk)
  proto::MotionModel motion_model = proto::RANDOM_WALK;
  std::vector<Vec2> waypoints;
  int waypoint_mode = 0;  // 0: cycle, 1: random next waypoint
  double force_factor_desired = 1.0;
  double force_factor_obstacle = 1.0;
  double force_factor_social = 5.0;
  double force_factor_robot = 0.0;
  double start_delay_s = 0.0;  // stands still until then
};

struct EpisodeLayout {
  Pose2 robot_start;
  Vec2 goal = Vec2::Zero();
  std::vector<ObstacleLayout> obstacles;
};

absl::StatusOr<EpisodeLayout> SampleEpisodeLayout(
    const WorldMap& map, const proto::ExperimentSpec& spec,
    uint64_t episode_seed);

// Mixes a seed with a salt (SplitMix64) so that independent streams drawn
// from one episode seed (layout, world noise) are decorrelated.
uint64_t MixSeed(uint64_t seed, uint64_t salt);

}  // namespace aio
