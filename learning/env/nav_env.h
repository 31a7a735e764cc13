#pragma once
// NavEnv: one training environment over the MuJoCo world and the navigation
// stack (costmap, global plan scheduler + subgoal sampler, localizer, and
// for the switch the static/dynamic scans and the local planners).
//
// Contract:
//  - Create validates the spec (InvalidArgument naming the field).
//  - Reset(episode, stage) starts episode number `episode` of this env with
//    curriculum `stage`. All randomness (map, layout, world noise) derives
//    from (spec.seed, env_index, episode, salt) only, so a run does not depend
//    on which thread steps which env. A map is kept for episodes_per_map
//    episodes (and redrawn when the stage changes). Layouts without a
//    global path are redrawn (max_layout_attempts, then a new map);
//    FailedPrecondition when none is found.
//  - Step(action) runs action.control_steps_per_decision control steps
//    (World::Step, 0.1 s each): CONTINUOUS_TWIST maps the action through
//    ActionToTwist (then the RLCA safety policy when action.safety is set
//    and enabled); DISCRETE_PLANNER runs the selected planner of
//    world.planners each control step. Returns the summed reward and, when
//    the episode ended, its outcome. After done the caller must Reset.
//  - Stacked-scan observations (observation.scan_history_frames > 1): the
//    env pushes every control step's scan into its ScanHistory; agent
//    observations (nearest_agents > 0) see the simulator's obstacles.
//  - Not thread-safe; distinct envs may step concurrently.

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "absl/status/statusor.h"
#include "core/robot_model.h"
#include "learning/env/agent_io.h"
#include "learning/ppo/ppo_state.pb.h"
#include "learning/train_spec.pb.h"
#include "perception/costmap.h"
#include "perception/dynamic_scan.h"
#include "perception/localizer.h"
#include "perception/static_scan_renderer.h"
#include "planning/global/global_plan_scheduler.h"
#include "planning/local/local_planner.h"
#include "sim/episode.h"
#include "sim/world.h"
#include "sim/world_map.h"

namespace aio {

struct EnvStepInfo {
  float reward = 0.0f;
  bool done = false;
  EpisodeOutcome outcome = EpisodeOutcome::kRunning;
  // Filled when done:
  double episode_return = 0.0;
  int episode_steps = 0;  // decisions
  int collisions = 0;
  double time_s = 0.0;         // simulated
  double path_length_m = 0.0;  // travelled
  // DISCRETE_PLANNER: wall time of the local planners' Plan() calls.
  double planner_ms = 0.0;
  int planner_calls = 0;
};

// Validates the fields NavEnv reads (TrainSpec level, not the world).
absl::Status ValidateEnvSpec(const learning::TrainSpec& spec);

// The robot model of an experiment spec.
RobotModel RobotFromSpec(const proto::ExperimentSpec& spec);

class NavEnv {
 public:
  static absl::StatusOr<std::unique_ptr<NavEnv>> Create(
      const learning::TrainSpec& spec, int env_index, uint64_t salt = 0);
  ~NavEnv();

  const learning::ObservationLayout& layout() const { return layout_; }
  const learning::ActionSpace& action_space() const { return action_; }
  int observation_size() const { return obs_size_; }

  absl::Status Reset(int64_t episode, int stage);
  void Observe(float* out) const;
  EnvStepInfo Step(const float* action);

  const World& world() const { return *world_; }
  const Pose2& subgoal() const { return subgoal_; }
  const Pose2& goal() const { return goal_; }

 private:
  NavEnv(const learning::TrainSpec& spec, int env_index, uint64_t salt);
  absl::Status Init();
  absl::Status BuildMap(int64_t map_index, int stage);
  absl::Status PlaceEpisode(uint64_t seed);
  Twist Command(const float* action);
  float ControlStepReward(const Twist& cmd, const Vec2& prev_position,
                          int prev_collisions);
  double DistanceToPath(const Vec2& p) const;

  learning::TrainSpec spec_;
  int env_index_;
  uint64_t salt_;
  learning::ObservationLayout layout_;
  learning::ActionSpace action_;
  int obs_size_ = 0;
  RobotModel robot_;
  std::vector<proto::ExperimentSpec> staged_;  // world spec per stage
  const proto::ExperimentSpec* current_ = nullptr;

  // Per map.
  int64_t map_index_ = -1;
  int map_stage_ = -1;
  std::optional<WorldMap> map_;
  std::optional<Costmap> costmap_;
  std::optional<StaticScanRenderer> static_renderer_;
  std::unique_ptr<World> world_;
  int world_obstacles_ = -1;

  // Per env.
  std::optional<GlobalPlanScheduler> scheduler_;
  std::optional<Localizer> localizer_;
  std::optional<DynamicScan> dynamic_scan_;
  std::vector<std::unique_ptr<LocalPlanner>> planners_;

  // Per episode.
  std::optional<EpisodeTracker> tracker_;
  Pose2 goal_, pose_, subgoal_;
  Twist last_command_;
  double episode_return_ = 0.0;
  int decisions_ = 0;
  double planner_ms_ = 0.0;
  int planner_calls_ = 0;
  Scan static_scan_, dyn_scan_;
  std::optional<ScanHistory> scan_history_;  // scan_history_frames > 1
};

}  // namespace aio
