#pragma once
// EpisodeLoop: the one episode loop, stepped by the evaluation runner
// (experiments/) and by the training environments (learning/env/) alike,
// so the pedestrian clock, the collision rule, the goal radius, the
// subgoal and the scans a policy is trained in are those it is judged in.
//
// One control step:
//   Perceive(): localization -> static scan (known map) and dynamic scan
//     -> global plan (replanned at its period) -> subgoal, from the world's
//     current state (NavigationStack; computed once per world state);
//   Step(planner): the planner plans on that frame (LocalPlanInput, with
//     this loop as its WorldLookahead) and its command is applied; or
//   Act(command): a command from outside the planner interface (a policy
//     being trained) is applied;
//   then the world advances one control period and the EpisodeTracker
//   decides the outcome (goal / collision / timeout, sim/episode.h).
// The time limit is fixed (timing.episode_time_limit_s) or, with
// timing.time_limit_path_factor, scaled per episode by the shortest path.
//
// Seeds: episode `seed` gives the layout (SampleEpisodeLayout(seed)), the
// world's noise (World seed = seed) and localization noise (salted): the
// same spec, map, seed and planner replay bit-exactly.
//
// Look-ahead: RollOut() copies the whole simulated state (MuJoCo state,
// pedestrians and their RNG, navigation stack, tracker) into a scratch
// copy and drives a planner there; only valid while a planner is being
// called from Step().
//
// Not thread-safe; one loop per thread. `map` and `costmap` are borrowed.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "absl/status/statusor.h"
#include "episode/episode_metrics.h"
#include "perception/costmap.h"
#include "planning/global/global_planner.h"
#include "planning/local/local_planner.h"
#include "planning/navigation/navigation_stack.h"
#include "planning/switch/world_lookahead.h"
#include "proto/experiment_spec.pb.h"
#include "sim/episode.h"
#include "sim/episode_layout.h"
#include "sim/world.h"
#include "sim/world_map.h"

namespace aio {

// What one control step did.
struct ControlStep {
  LocalPlanResult result;     // of the planner (Act: just the command)
  double iteration_ms = 0.0;  // perception + global plan + local plan
  EpisodeOutcome outcome = EpisodeOutcome::kRunning;
};

class EpisodeLoop : public WorldLookahead {
 public:
  // The navigation stack's config errors (InvalidArgument).
  static absl::StatusOr<std::unique_ptr<EpisodeLoop>> Create(
      const proto::ExperimentSpec& spec, const WorldMap* map,
      const Costmap* costmap);
  ~EpisodeLoop() override;

  // The layout of episode `seed` on this map.
  absl::StatusOr<EpisodeLayout> SampleLayout(uint64_t seed) const;

  // Starts an episode: the world (reused when the obstacle count matches),
  // the navigation stack, the tracker, and Reset() + Reseed(seed) of every
  // planner given. World errors (MuJoCo) are returned.
  absl::Status Reset(const EpisodeLayout& layout, uint64_t seed,
                     const std::vector<LocalPlanner*>& planners = {});

  // The navigation frame of the world's current state.
  const NavigationFrame& Perceive();

  // One control step driven by `planner`. Errors: the planner's (invalid
  // input) and the world's (a MuJoCo failure); the episode then stops.
  absl::StatusOr<ControlStep> Step(LocalPlanner& planner);
  // One control step with `command` (clamped to the robot's limits by the
  // world). A MuJoCo failure shows in world().status().
  ControlStep Act(const Twist& command);

  bool done() const { return tracker_->done(); }
  const EpisodeTracker& tracker() const { return *tracker_; }
  // This episode's time limit: timing.episode_time_limit_s, or with
  // timing.time_limit_path_factor > 0 the floor plus that factor times the
  // shortest path's time at full speed.
  double time_limit_s() const { return tracker_->time_limit_s(); }
  const World& world() const { return *world_; }
  const EpisodeLayout& layout() const { return layout_; }
  const NavigationStack& navigation() const { return *nav_; }
  const proto::ExperimentSpec& spec() const { return spec_; }

  // Local-planner calls this episode per planner that drove (driven_by),
  // in order of first use, and how often the driver changed.
  const std::vector<std::pair<std::string, int>>& usage() const {
    return usage_;
  }
  // "teb:0.8100;drl:0.1900" (shares of the calls; empty before a call).
  std::string UsageString() const;
  int switches() const { return switches_; }
  const std::vector<double>& plan_ms() const { return plan_ms_; }
  // Path-quality and social metrics of the episode so far.
  EpisodeMetricValues metrics() const { return metrics_.Values(); }
  const std::vector<double>& iteration_ms() const { return iteration_ms_; }

  absl::StatusOr<RolloutOutcome> RollOut(LocalPlanner* planner,
                                         double horizon_s) override;
  absl::StatusOr<ForeseenPeople> ForeseePeople(double horizon_s) override;

 private:
  EpisodeLoop(const proto::ExperimentSpec& spec, const WorldMap* map,
              const Costmap* costmap, std::unique_ptr<NavigationStack> nav,
              std::unique_ptr<NavigationStack> scratch_nav);
  void RecordDriver(absl::string_view driver);
  double EpisodeTimeLimit(const EpisodeLayout& layout) const;
  absl::Status PrepareScratchWorld();
  // The scratch world, prepared and set to the current state; only during
  // a planner call from Step() (FailedPrecondition naming `caller`).
  absl::StatusOr<World*> ScratchCopy(absl::string_view caller);

  proto::ExperimentSpec spec_;
  const WorldMap* map_;
  const Costmap* costmap_;
  std::unique_ptr<NavigationStack> nav_;
  // A* for the path-scaled time limit; null when the limit is fixed.
  std::unique_ptr<GlobalPlanner> shortest_path_;
  std::unique_ptr<World> world_;
  std::optional<EpisodeTracker> tracker_;
  EpisodeLayout layout_;
  uint64_t seed_ = 0;
  int64_t perceived_at_step_ = -1;  // world step of the cached frame
  double perception_ms_ = 0.0;      // of the cached frame

  std::vector<std::pair<std::string, int>> usage_;
  std::string last_driver_;
  int switches_ = 0;
  std::vector<double> plan_ms_, iteration_ms_;
  EpisodeMetrics metrics_;

  // Look-ahead: the input of the planner call in progress, and the scratch
  // copies rollouts run in.
  const LocalPlanInput* calling_ = nullptr;
  std::unique_ptr<World> scratch_world_;
  bool scratch_fresh_ = false;  // built for this episode's layout
  std::unique_ptr<NavigationStack> scratch_nav_;
};

// Arc length (m) along `path` of the point of `path` nearest to `p`
// (0 for an empty path).
double ArcLengthAt(const Path2& path, const Vec2& p);

}  // namespace aio
