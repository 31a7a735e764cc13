#include "learning/env/nav_env.h"

#include <algorithm>
#include <cmath>

#include "absl/strings/str_cat.h"
#include "core/status_macros.h"
#include "learning/env/agent_io.h"
#include "learning/env/curriculum.h"
#include "learning/planners/rlca/safety_policy.h"
#include "planning/local/local_planner_registry.h"
#include "planning/switch/commanded_switch.h"
#include "planning/local/safety/safety_filter.h"
#include "planning/switch/switching_planner.h"
#include "proto/planner_references.h"
#include "proto/spec_conversions.h"
#include "sim/episode_layout.h"

namespace aio {
namespace {

// Salts of the independent random streams drawn from one env's seeds.
constexpr uint64_t kMapSalt = 0x6d6170;      // "map"
constexpr uint64_t kEpisodeSalt = 0x657073;  // "eps"

double DistanceToPath(const Path2& path, const Vec2& p) {
  if (path.empty()) return 0.0;
  double best = (path[0].position() - p).norm();
  for (size_t i = 1; i < path.size(); ++i) {
    const Vec2 a = path[i - 1].position(), b = path[i].position();
    const Vec2 ab = b - a;
    const double len2 = ab.squaredNorm();
    const double t =
        len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, (a + t * ab - p).norm());
  }
  return best;
}

uint64_t EnvSeed(uint64_t seed, int env_index, uint64_t salt) {
  return MixSeed(MixSeed(seed, static_cast<uint64_t>(env_index) + 1), salt + 1);
}

}  // namespace

proto::LocalPlannerConfig SwitchingConfigFor(const learning::TrainSpec& spec) {
  const proto::ExperimentSpec& w = spec.world();
  if (w.planners_size() == 1 && w.planners(0).has_aio() &&
      w.planners(0).aio().switch_().has_learned()) {
    return w.planners(0);
  }
  proto::LocalPlannerConfig aio;
  aio.set_name("switch");
  for (const auto& p : w.planners()) *aio.mutable_aio()->add_candidates() = p;
  aio.mutable_aio()->set_decision_period_s(
      spec.action().control_steps_per_decision() * w.timing().control_period_s());
  return aio;
}

RobotModel RobotFromSpec(const proto::ExperimentSpec& spec) {
  return RobotModelFromSpec(spec.robot());
}

absl::Status ValidateEnvSpec(const learning::TrainSpec& spec) {
  if (spec.world().worlds_size() == 0) {
    return absl::InvalidArgumentError(
        "world.worlds: at least one world needed");
  }
  if (spec.action().control_steps_per_decision() < 1) {
    return absl::InvalidArgumentError(absl::StrCat(
        "action.control_steps_per_decision = ",
        spec.action().control_steps_per_decision(), ": must be >= 1"));
  }
  if (spec.action().kind() == learning::ActionSpec::DISCRETE_PLANNER) {
    if (spec.world().planners_size() < 1) {
      return absl::InvalidArgumentError(
          "action.kind DISCRETE_PLANNER: world.planners needs a planner");
    }
    const proto::LocalPlannerConfig aio = SwitchingConfigFor(spec);
    const double decision_s = spec.action().control_steps_per_decision() *
                              spec.world().timing().control_period_s();
    if (std::abs(aio.aio().decision_period_s() - decision_s) > 1e-6) {
      return absl::InvalidArgumentError(absl::StrCat(
          "action.control_steps_per_decision = ",
          spec.action().control_steps_per_decision(), " (", decision_s,
          " s) but world.planners[0].aio.decision_period_s = ",
          aio.aio().decision_period_s(), ": they must match"));
    }
  }
  if (spec.action().kind() == learning::ActionSpec::KIND_UNSPECIFIED) {
    return absl::InvalidArgumentError("action.kind must be set");
  }
  const learning::ImitationSpec& im = spec.imitation();
  if (im.rounds() < 0) {
    return absl::InvalidArgumentError(
        absl::StrCat("imitation.rounds = ", im.rounds(), ": must be >= 0"));
  }
  if (im.rounds() > 0) {
    if (spec.action().kind() != learning::ActionSpec::DISCRETE_PLANNER) {
      return absl::InvalidArgumentError(
          "imitation.rounds > 0: a teacher switch needs action.kind DISCRETE_PLANNER");
    }
    if (im.decisions_per_round() < 1 || im.epochs() < 1 || im.minibatch_size() < 1 ||
        im.max_pairs() < 1 || !(im.learning_rate() > 0)) {
      return absl::InvalidArgumentError(
          "imitation: decisions_per_round, epochs, minibatch_size, max_pairs must be "
          ">= 1 and learning_rate > 0");
    }
    if (!(im.beta_initial() >= 0 && im.beta_initial() <= 1 && im.beta_decay() >= 0 &&
          im.beta_decay() <= 1)) {
      return absl::InvalidArgumentError(absl::StrCat(
          "imitation.beta_initial = ", im.beta_initial(), ", beta_decay = ",
          im.beta_decay(), ": both must be in [0, 1]"));
    }
  }
  if (spec.action().has_safety()) {
    RETURN_IF_ERROR(
        ValidateRlcaSafety(spec.action().safety(), "action.safety"));
  }
  if (spec.episodes_per_map() < 1 || spec.max_layout_attempts() < 1) {
    return absl::InvalidArgumentError(
        absl::StrCat("episodes_per_map = ", spec.episodes_per_map(),
                     ", max_layout_attempts = ", spec.max_layout_attempts(),
                     ": both must be >= 1"));
  }
  return Curriculum::Validate(spec.curriculum());
}

NavEnv::NavEnv(const learning::TrainSpec& spec, int env_index, uint64_t salt)
    : spec_(spec), env_index_(env_index), salt_(salt) {}
NavEnv::~NavEnv() = default;

absl::StatusOr<std::unique_ptr<NavEnv>> NavEnv::Create(
    const learning::TrainSpec& given, int env_index, uint64_t salt) {
  learning::TrainSpec spec = given;
  RETURN_IF_ERROR(ResolvePlannerReferences(spec.mutable_world(), "train spec", "world."));
  RETURN_IF_ERROR(ValidateEnvSpec(spec));
  std::unique_ptr<NavEnv> env(new NavEnv(spec, env_index, salt));
  RETURN_IF_ERROR(env->Init());
  return env;
}

absl::Status NavEnv::Init() {
  const proto::ExperimentSpec& w = spec_.world();
  ASSIGN_OR_RETURN(layout_, MakeObservationLayout(spec_.observation(),
                                                  w.lidar().num_beams()));
  obs_size_ = layout_.feature_size();
  for (int s : layout_.scan_sizes()) obs_size_ += s;
  if (layout_.scan_sizes_size() > 1 &&
      spec_.observation().kind() == learning::ObservationSpec::LOCAL_PLANNER) {
    scan_history_.emplace(layout_.scan_sizes_size(), layout_.scan_sizes(0));
  }
  if (spec_.action().kind() == learning::ActionSpec::CONTINUOUS_TWIST) {
    action_.set_kind(learning::ActionSpace::GAUSSIAN);
    action_.set_size(2);
  } else {
    action_.set_kind(learning::ActionSpace::CATEGORICAL);
  }
  robot_ = RobotFromSpec(w);
  const int stages = std::max(1, spec_.curriculum().stages_size());
  for (int s = 0; s < stages; ++s) {
    staged_.push_back(ApplyStage(w, spec_.curriculum(), s));
  }
  ASSIGN_OR_RETURN(GlobalPlanScheduler sched,
                   GlobalPlanScheduler::Create(w.global_planner()));
  scheduler_.emplace(std::move(sched));
  if (spec_.action().kind() == learning::ActionSpec::DISCRETE_PLANNER) {
    const proto::LocalPlannerConfig aio = SwitchingConfigFor(spec_);
    std::vector<std::string> names;
    for (const auto& c : aio.aio().candidates()) {
      names.push_back(LocalPlannerLabel(c));
    }
    std::unique_ptr<PlannerSwitch> teacher;
    if (spec_.imitation().rounds() > 0) {
      planning::PlannerSwitchConfig tc = spec_.imitation().teacher();
      if (tc.kind_case() == planning::PlannerSwitchConfig::KIND_NOT_SET) {
        tc.mutable_oracle();
      }
      absl::StatusOr<std::unique_ptr<PlannerSwitch>> t = CreatePlannerSwitch(tc, names);
      if (!t.ok()) {
        return absl::InvalidArgumentError(
            absl::StrCat("imitation.teacher: ", t.status().message()));
      }
      teacher = *std::move(t);
    }
    auto commanded = std::make_unique<CommandedSwitch>(names, std::move(teacher));
    commanded_ = commanded.get();
    ASSIGN_OR_RETURN(std::unique_ptr<SwitchingPlanner> switching,
                     SwitchingPlanner::CreateWithSwitch(aio, robot_, std::move(commanded)));
    switching_ = switching.get();
    if (aio.has_safety()) {
      RETURN_IF_ERROR(CheckSafetyFilterConfig(aio.safety()));
      driver_ = std::make_unique<SafetyFilteredPlanner>(std::move(switching), aio.safety());
    } else {
      driver_ = std::move(switching);
    }
    action_.set_size(static_cast<int>(names.size()));
  }
  return absl::OkStatus();
}

absl::Status NavEnv::BuildMap(int64_t map_index, int stage) {
  const proto::ExperimentSpec& staged = staged_[stage];
  const int wi =
      static_cast<int>((env_index_ + map_index) % staged.worlds_size());
  const uint64_t seed =
      MixSeed(EnvSeed(spec_.seed(), env_index_, salt_ ^ kMapSalt),
              static_cast<uint64_t>(map_index));
  ASSIGN_OR_RETURN(WorldMap map,
                   BuildWorldMap(staged.worlds(wi), staged, seed));
  ASSIGN_OR_RETURN(Costmap costmap,
                   Costmap::Create(map.grid, staged.perception()));
  loop_.reset();
  map_.emplace(std::move(map));
  costmap_.emplace(std::move(costmap));
  ASSIGN_OR_RETURN(loop_, EpisodeLoop::Create(staged, &*map_, &*costmap_));
  map_index_ = map_index;
  map_stage_ = stage;
  return absl::OkStatus();
}

absl::Status NavEnv::PlaceEpisode(uint64_t seed) {
  for (int attempt = 0; attempt < spec_.max_layout_attempts(); ++attempt) {
    const uint64_t s = MixSeed(seed, static_cast<uint64_t>(attempt));
    absl::StatusOr<EpisodeLayout> layout = loop_->SampleLayout(s);
    if (!layout.ok()) continue;
    const Pose2 goal{layout->goal.x(), layout->goal.y(), 0.0};
    scheduler_->Reset();
    scheduler_->Update(0.0, *costmap_, layout->robot_start, goal);
    if (!scheduler_->has_path()) continue;
    std::vector<LocalPlanner*> planners;
    if (driver_) planners.push_back(driver_.get());
    RETURN_IF_ERROR(loop_->Reset(*layout, s, planners));
    episode_seed_ = s;
    return absl::OkStatus();
  }
  return absl::FailedPreconditionError(absl::StrCat(
      "env ", env_index_, ": no layout with a global path in ",
      spec_.max_layout_attempts(), " attempts on map ", map_->name));
}

absl::Status NavEnv::Reset(int64_t episode, int stage) {
  stage = std::clamp(stage, 0, static_cast<int>(staged_.size()) - 1);
  const uint64_t ep_seed =
      MixSeed(EnvSeed(spec_.seed(), env_index_, salt_ ^ kEpisodeSalt),
              static_cast<uint64_t>(episode));
  int64_t map_index = episode / spec_.episodes_per_map();
  absl::Status placed;
  for (int tries = 0; tries < 3; ++tries, map_index += 1000003) {
    if (!map_ || map_index != map_index_ || stage != map_stage_) {
      RETURN_IF_ERROR(BuildMap(map_index, stage));
    }
    placed = PlaceEpisode(ep_seed);
    if (placed.ok()) break;
    map_index_ = -1;  // force a fresh map
  }
  RETURN_IF_ERROR(placed);
  if (scan_history_) {
    scan_history_->Clear();
    scan_history_->Push(loop_->world().scan());
  }
  last_command_ = Twist();
  episode_return_ = 0.0;
  decisions_ = 0;
  planner_ms_ = 0.0;
  planner_calls_ = 0;
  return absl::OkStatus();
}

void NavEnv::Observe(float* out) const {
  const NavigationFrame& frame = loop_->Perceive();
  if (spec_.observation().kind() == learning::ObservationSpec::LOCAL_PLANNER) {
    LocalObservationInput in;
    in.scan = frame.input.scan;
    in.pose = frame.input.pose;
    in.subgoal = frame.input.subgoal.position();
    in.goal = frame.input.goal.position();
    in.last_command = last_command_;
    in.velocity = frame.input.velocity;
    in.scan_history = scan_history_ ? &*scan_history_ : nullptr;
    if (spec_.observation().nearest_agents() > 0) in.agents = frame.input.obstacles;
    BuildLocalObservation(spec_.observation(), layout_, robot_, in, out);
    return;
  }
  const SwitchObservation in = MakeSwitchObservation(
      frame.input, frame.static_scan, frame.dynamic_scan);
  BuildSwitchObservation(spec_.observation(), layout_, robot_, in, out);
}

// One control step: the switching planner drives with the selected
// candidate (DISCRETE_PLANNER), or the action is the command
// (CONTINUOUS_TWIST, then the RLCA safety policy).
ControlStep NavEnv::ControlOnce(const float* action) {
  if (!switching_) {
    const NavigationFrame& frame = loop_->Perceive();
    Twist t = ActionToTwist(action, robot_);
    if (spec_.action().has_safety()) {
      t = ApplyRlcaSafety(spec_.action().safety(), *frame.input.scan, robot_, t)
              .command;
    }
    return loop_->Act(t);
  }
  commanded_->set_choice(std::clamp(static_cast<int>(action[0]), 0,
                                     commanded_->num_candidates() - 1));
  absl::StatusOr<ControlStep> step = loop_->Step(*driver_);
  if (!step.ok()) return loop_->Act(Twist());  // invalid input: stand still
  planner_ms_ += step->result.solve_ms;
  ++planner_calls_;
  return *std::move(step);
}

void NavEnv::SetImitation(bool label, bool follow_teacher) {
  if (commanded_ == nullptr) return;
  commanded_->set_labelling(label);
  commanded_->set_follow_teacher(follow_teacher);
}

EnvStepInfo NavEnv::Step(const float* action) {
  EnvStepInfo info;
  if (commanded_ != nullptr) commanded_->clear_label();
  const double planner_ms_before = planner_ms_;
  for (int k = 0; k < spec_.action().control_steps_per_decision(); ++k) {
    const NavigationFrame& frame = loop_->Perceive();
    // The subgoal steered towards and the path before this step's replan.
    const Vec2 subgoal = frame.input.subgoal.position();
    const Path2 path = *frame.input.global_path;
    const Vec2 prev = loop_->world().robot_pose().position();
    const int prev_collisions = loop_->world().collision_count();
    const ControlStep step = ControlOnce(action);
    const Twist cmd = step.result.command;
    if (scan_history_) scan_history_->Push(loop_->world().scan());
    info.reward += ControlStepReward(cmd, prev, subgoal, path, prev_collisions);
    last_command_ = cmd;
    if (!loop_->world().status().ok() && step.outcome == EpisodeOutcome::kRunning) {
      info.done = true;  // MuJoCo failure: end the episode as a timeout
      info.outcome = EpisodeOutcome::kTimeout;
      break;
    }
    if (step.outcome != EpisodeOutcome::kRunning) {
      info.done = true;
      info.outcome = step.outcome;
      break;
    }
  }
  ++decisions_;
  if (commanded_ != nullptr) info.teacher_label = commanded_->last_label();
  episode_return_ += info.reward;
  info.step_planner_ms = planner_ms_ - planner_ms_before;
  if (info.done) {
    info.episode_return = episode_return_;
    info.episode_steps = decisions_;
    info.collisions = loop_->tracker().collisions();
    info.time_s = loop_->tracker().time_s();
    info.path_length_m = loop_->tracker().path_length_m();
    info.planner_ms = planner_ms_;
    info.planner_calls = planner_calls_;
  }
  return info;
}

// The reward terms of RewardSpec for one control step. The subgoal is the
// one the agent steered towards (before this step's resampling).
float NavEnv::ControlStepReward(const Twist& cmd, const Vec2& prev_position,
                                const Vec2& subgoal, const Path2& path,
                                int prev_collisions) {
  const World& world = loop_->world();
  const learning::RewardSpec& r = spec_.reward();
  const Vec2 now = world.robot_pose().position();
  double reward = r.step_penalty();
  const double delta = (prev_position - subgoal).norm() -
                       (now - subgoal).norm();
  reward += delta > 0 ? r.approach_reward_factor() * delta
                      : -r.approach_penalty_factor() * std::abs(delta);
  const auto& ranges = r.safe_distance_dynamic_only()
                           ? loop_->Perceive().dynamic_scan.ranges
                           : world.scan().ranges;
  const double min_beam =
      ranges.empty() ? 1e9 : *std::min_element(ranges.begin(), ranges.end());
  const bool unsafe = min_beam - robot_.radius_m < r.safe_clearance_m();
  if (unsafe) reward += r.safe_distance_penalty();
  if (r.idle_penalty() != 0 && std::abs(cmd.v) < r.idle_speed_mps()) {
    // Every beam of the lidar scan, the safe-distance term's own when it is
    // not on the dynamic scan.
    const auto& all = world.scan().ranges;
    const double nearest = !r.safe_distance_dynamic_only() ? min_beam
                           : all.empty() ? 1e9
                                         : *std::min_element(all.begin(), all.end());
    if (nearest - robot_.radius_m > r.idle_clearance_m()) reward += r.idle_penalty();
  }
  if (world.collision_count() > prev_collisions) reward += r.collision();
  if (r.plan_distance_reward_factor() != 0 ||
      r.plan_distance_penalty_factor() != 0 || r.plan_follow_factor() != 0) {
    const double d_prev = DistanceToPath(path, prev_position),
                 d_now = DistanceToPath(path, now);
    if (!unsafe) {
      const double dd = d_prev - d_now;
      reward += dd > 0 ? r.plan_distance_reward_factor() * dd
                       : -r.plan_distance_penalty_factor() * std::abs(dd);
    }
    if (d_now < r.plan_follow_radius_m())
      reward += r.plan_follow_factor() * cmd.v;
  }
  if (r.abrupt_turn_factor() != 0) {
    reward -=
        r.abrupt_turn_factor() * std::pow(std::abs(cmd.w - last_command_.w), 4);
  }
  switch (loop_->tracker().outcome()) {
    case EpisodeOutcome::kSuccess:
      reward += r.goal_reached();
      break;
    case EpisodeOutcome::kTimeout:
      reward += r.timeout();
      break;
    default:
      break;
  }
  return static_cast<float>(reward);
}

}  // namespace aio
