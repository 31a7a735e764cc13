#pragma once
// NavEnv: one training environment over the episode loop
// (episode/episode_loop.h: the MuJoCo world, the navigation stack and the
// outcome tracking the evaluation runner steps too), adding what training
// needs: maps and layouts drawn per episode, the curriculum, observations
// and rewards.
//
// Contract:
//  - Create validates the spec (InvalidArgument naming the field).
//  - Reset(episode, stage) starts episode number `episode` of this env with
//    curriculum `stage`: EpisodeLoop::Reset with the layout drawn from
//    episode_seed() — the same layout, world and navigation as the
//    evaluation runner's episode of that seed on that map. All randomness (map, layout, world noise) derives
//    from (spec.seed, env_index, episode, salt) only, so a run does not depend
//    on which thread steps which env. A map is kept for episodes_per_map
//    episodes (and redrawn when the stage changes). Layouts without a
//    global path are redrawn (max_layout_attempts, then a new map);
//    FailedPrecondition when none is found.
//  - Step(action) runs action.control_steps_per_decision control steps
//    (World::Step, 0.1 s each): CONTINUOUS_TWIST maps the action through
//    ActionToTwist (then the RLCA safety policy when action.safety is set
//    and enabled); DISCRETE_PLANNER drives the switching planner of
//    SwitchingConfigFor (the one the runner evaluates) with the agent's
//    choice as its switch: it decides at the decision's first control
//    step and calls only the chosen candidate. Returns the summed reward and, when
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
#include "episode/episode_loop.h"
#include "perception/costmap.h"
#include "planning/global/global_plan_scheduler.h"
#include "planning/local/local_planner.h"
#include "planning/switch/commanded_switch.h"
#include "planning/switch/switching_planner.h"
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
  // The same for this step only (every step, done or not).
  double step_planner_ms = 0.0;
  int planner_calls = 0;
  // DISCRETE_PLANNER with a teacher, while labelling: the teacher's choice
  // at this step's decision (-1: not asked, or it failed).
  int teacher_label = -1;
};

// Validates the fields NavEnv reads (TrainSpec level, not the world).
absl::Status ValidateEnvSpec(const learning::TrainSpec& spec);

// The robot model of an experiment spec.
RobotModel RobotFromSpec(const proto::ExperimentSpec& spec);

// DISCRETE_PLANNER: the switching planner the agent's choice drives —
// world.planners[0] when it is the only planner and an `aio` with a
// `learned` switch (its candidates, decision period, reset_on_switch; the
// agent is its switch), else an `aio` named "switch" over world.planners
// (any planner, a rule-switched `aio` too) with the decision period
// control_steps_per_decision * control_period_s.
proto::LocalPlannerConfig SwitchingConfigFor(const learning::TrainSpec& spec);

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

  const World& world() const { return loop_->world(); }
  const EpisodeLoop& loop() const { return *loop_; }
  // The navigation frame the next decision sees (what Observe encodes).
  const NavigationFrame& frame() const { return loop_->Perceive(); }
  // The seed of the current episode's layout and world (see Reset).
  uint64_t episode_seed() const { return episode_seed_; }
  // The map of the current episode.
  const WorldMap& map() const { return *map_; }
  // DISCRETE_PLANNER: the candidates' labels (action index order); empty
  // otherwise.
  // DISCRETE_PLANNER with spec.imitation.rounds > 0: whether the teacher
  // labels each decision, and whether its choice drives instead of the
  // action's.
  void SetImitation(bool label, bool follow_teacher);
  std::vector<std::string> candidate_names() const {
    return commanded_ != nullptr ? commanded_->candidates()
                                 : std::vector<std::string>();
  }

 private:
  NavEnv(const learning::TrainSpec& spec, int env_index, uint64_t salt);
  absl::Status Init();
  absl::Status BuildMap(int64_t map_index, int stage);
  absl::Status PlaceEpisode(uint64_t seed);
  ControlStep ControlOnce(const float* action);
  float ControlStepReward(const Twist& cmd, const Vec2& prev_position,
                          const Vec2& subgoal, const Path2& path,
                          int prev_collisions);

  learning::TrainSpec spec_;
  int env_index_;
  uint64_t salt_;
  learning::ObservationLayout layout_;
  learning::ActionSpace action_;
  int obs_size_ = 0;
  RobotModel robot_;
  std::vector<proto::ExperimentSpec> staged_;  // world spec per stage

  // Per map.
  int64_t map_index_ = -1;
  int map_stage_ = -1;
  std::optional<WorldMap> map_;
  std::optional<Costmap> costmap_;
  std::unique_ptr<EpisodeLoop> loop_;

  // Per env.
  std::optional<GlobalPlanScheduler> scheduler_;  // layouts' path check
  // DISCRETE_PLANNER: the switching planner the agent drives through, and
  // its switch (owned by it), whose choice is the agent's action.
  // With `safety` on the switching planner's config, the loop steps the
  // safety filter behind it (as the registry builds it for evaluation);
  // driver_ owns what the loop steps, switching_ points into it.
  std::unique_ptr<LocalPlanner> driver_;
  SwitchingPlanner* switching_ = nullptr;
  CommandedSwitch* commanded_ = nullptr;

  // Per episode.
  uint64_t episode_seed_ = 0;
  Twist last_command_;
  double episode_return_ = 0.0;
  int decisions_ = 0;
  double planner_ms_ = 0.0;
  int planner_calls_ = 0;
  std::optional<ScanHistory> scan_history_;  // scan_history_frames > 1
};

}  // namespace aio
