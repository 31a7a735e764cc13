#include "episode/episode_loop.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "core/status_macros.h"
#include "perception/static_scan_renderer.h"

namespace aio {
namespace {

// Salt of the navigation stack's (localization) stream of an episode seed.
constexpr uint64_t kNavigationSalt = 0x6e6176;  // "nav"

double MsSince(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double, std::milli>(
             std::chrono::steady_clock::now() - t)
      .count();
}

double MinRange(const Scan& scan) {
  double m = scan.range_max_m;
  for (float r : scan.ranges) m = std::min<double>(m, r);
  return m;
}

absl::StatusOr<std::unique_ptr<NavigationStack>> MakeNavigation(
    const proto::ExperimentSpec& spec, const Costmap* costmap) {
  const auto& lidar = spec.lidar();
  return NavigationStack::Create(
      costmap, spec.perception(), spec.global_planner(),
      BeamLayout::FromSpan(lidar.num_beams(), lidar.angle_min_rad(),
                           lidar.angle_span_rad(), lidar.range_max_m()),
      0);
}

}  // namespace

double ArcLengthAt(const Path2& path, const Vec2& p) {
  if (path.empty()) return 0.0;
  double best_d2 = (path[0].position() - p).squaredNorm();
  double best_s = 0.0, s = 0.0;
  for (size_t i = 1; i < path.size(); ++i) {
    const Vec2 a = path[i - 1].position(), b = path[i].position();
    const Vec2 ab = b - a;
    const double len = ab.norm();
    const double t =
        len > 0 ? std::clamp((p - a).dot(ab) / (len * len), 0.0, 1.0) : 0.0;
    const double d2 = (a + t * ab - p).squaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      best_s = s + t * len;
    }
    s += len;
  }
  return best_s;
}

EpisodeLoop::EpisodeLoop(const proto::ExperimentSpec& spec, const WorldMap* map,
                         const Costmap* costmap,
                         std::unique_ptr<NavigationStack> nav,
                         std::unique_ptr<NavigationStack> scratch_nav)
    : spec_(spec),
      map_(map),
      costmap_(costmap),
      nav_(std::move(nav)),
      metrics_(spec.robot().radius_m(), spec.episode().personal_space_m(),
               spec.episode().standstill_speed_mps()),
      scratch_nav_(std::move(scratch_nav)) {}

EpisodeLoop::~EpisodeLoop() = default;

absl::StatusOr<std::unique_ptr<EpisodeLoop>> EpisodeLoop::Create(
    const proto::ExperimentSpec& spec, const WorldMap* map,
    const Costmap* costmap) {
  if (map == nullptr || costmap == nullptr) {
    return absl::InvalidArgumentError("EpisodeLoop: null map or costmap");
  }
  ASSIGN_OR_RETURN(std::unique_ptr<NavigationStack> nav,
                   MakeNavigation(spec, costmap));
  ASSIGN_OR_RETURN(std::unique_ptr<NavigationStack> scratch,
                   MakeNavigation(spec, costmap));
  std::unique_ptr<EpisodeLoop> loop(
      new EpisodeLoop(spec, map, costmap, std::move(nav), std::move(scratch)));
  if (spec.timing().time_limit_path_factor() > 0.0) {
    planning::GlobalPlannerConfig astar;
    astar.mutable_astar();
    ASSIGN_OR_RETURN(loop->shortest_path_, GlobalPlanner::Create(astar));
  }
  return loop;
}

double EpisodeLoop::EpisodeTimeLimit(const EpisodeLayout& layout) const {
  const auto& timing = spec_.timing();
  if (shortest_path_ == nullptr) return timing.episode_time_limit_s();
  const GlobalPlanResult plan = shortest_path_->Plan(
      *costmap_, layout.robot_start, Pose2{layout.goal.x(), layout.goal.y(), 0.0});
  if (!plan.ok()) return timing.episode_time_limit_s();
  return timing.time_limit_floor_s() + timing.time_limit_path_factor() *
                                           PathLength(plan.path) /
                                           spec_.robot().v_max_mps();
}

absl::StatusOr<EpisodeLayout> EpisodeLoop::SampleLayout(uint64_t seed) const {
  return SampleEpisodeLayout(*map_, spec_, seed);
}

absl::Status EpisodeLoop::Reset(const EpisodeLayout& layout, uint64_t seed,
                                const std::vector<LocalPlanner*>& planners) {
  if (world_ != nullptr &&
      static_cast<size_t>(world_->obstacles().size()) ==
          layout.obstacles.size()) {
    RETURN_IF_ERROR(world_->Reset(layout, seed));
  } else {
    ASSIGN_OR_RETURN(world_, World::Create(spec_, map_->grid, layout, seed));
  }
  layout_ = layout;
  seed_ = seed;
  nav_->Reset(Pose2{layout.goal.x(), layout.goal.y(), 0.0},
              MixSeed(seed, kNavigationSalt));
  tracker_.emplace(spec_, layout, EpisodeTimeLimit(layout));
  for (LocalPlanner* p : planners) {
    p->Reset();
    p->Reseed(seed);
  }
  perceived_at_step_ = -1;
  usage_.clear();
  last_driver_.clear();
  switches_ = 0;
  plan_ms_.clear();
  iteration_ms_.clear();
  metrics_.Reset();
  scratch_fresh_ = false;
  return absl::OkStatus();
}

const NavigationFrame& EpisodeLoop::Perceive() {
  const int64_t step = static_cast<int64_t>(std::llround(
      world_->time_s() / spec_.timing().control_period_s()));
  if (perceived_at_step_ != step) {
    const auto start = std::chrono::steady_clock::now();
    nav_->Update(world_->time_s(), world_->robot_pose(),
                 world_->robot_velocity(), world_->scan(), world_->obstacles());
    perception_ms_ = MsSince(start);
    perceived_at_step_ = step;
  }
  return nav_->frame();
}

void EpisodeLoop::RecordDriver(absl::string_view driver) {
  auto it = std::find_if(usage_.begin(), usage_.end(),
                         [&](const auto& u) { return u.first == driver; });
  if (it == usage_.end()) {
    usage_.emplace_back(std::string(driver), 1);
  } else {
    ++it->second;
  }
  if (!last_driver_.empty() && last_driver_ != driver) ++switches_;
  last_driver_ = std::string(driver);
}

absl::StatusOr<ControlStep> EpisodeLoop::Step(LocalPlanner& planner) {
  const NavigationFrame& frame = Perceive();
  const double perception_ms = perception_ms_;  // of this world state
  LocalPlanInput input = frame.input;
  input.lookahead = this;
  calling_ = &input;
  absl::StatusOr<LocalPlanResult> result = planner.Plan(input);
  calling_ = nullptr;
  RETURN_IF_ERROR(result.status());
  plan_ms_.push_back(result->solve_ms);
  iteration_ms_.push_back(perception_ms + result->solve_ms);
  RecordDriver(result->driven_by);
  ControlStep step = Act(result->command);
  step.iteration_ms = iteration_ms_.back();
  step.result = *std::move(result);
  RETURN_IF_ERROR(world_->status());
  return step;
}

ControlStep EpisodeLoop::Act(const Twist& command) {
  ControlStep step;
  step.result.command = command;
  world_->Step(command);
  step.outcome = tracker_->Update(*world_);
  metrics_.Add(spec_.timing().control_period_s(), world_->robot_pose(),
               world_->robot_velocity(), world_->obstacles());
  return step;
}

std::string EpisodeLoop::UsageString() const {
  int total = 0;
  for (const auto& [name, calls] : usage_) total += calls;
  std::string out;
  for (const auto& [name, calls] : usage_) {
    absl::StrAppendFormat(&out, "%s%s:%.4f", out.empty() ? "" : ";", name,
                          static_cast<double>(calls) / total);
  }
  return out;
}

absl::Status EpisodeLoop::PrepareScratchWorld() {
  if (scratch_world_ != nullptr && scratch_fresh_) return absl::OkStatus();
  if (scratch_world_ != nullptr &&
      scratch_world_->obstacles().size() == layout_.obstacles.size()) {
    scratch_fresh_ = true;
    return absl::OkStatus();
  }
  ASSIGN_OR_RETURN(scratch_world_,
                   World::Create(spec_, map_->grid, layout_, seed_));
  scratch_fresh_ = true;
  return absl::OkStatus();
}

absl::StatusOr<World*> EpisodeLoop::ScratchCopy(absl::string_view caller) {
  if (calling_ == nullptr) {
    return absl::FailedPreconditionError(absl::StrCat(
        "EpisodeLoop::", caller, ": only during a planner call from Step()"));
  }
  RETURN_IF_ERROR(PrepareScratchWorld());
  RETURN_IF_ERROR(scratch_world_->CopyStateFrom(*world_));
  return scratch_world_.get();
}

absl::StatusOr<RolloutOutcome> EpisodeLoop::RollOut(LocalPlanner* planner,
                                                    double horizon_s) {
  ASSIGN_OR_RETURN(World* const scratch, ScratchCopy("RollOut"));
  World& w = *scratch;
  scratch_nav_->CopyStateFrom(*nav_);
  EpisodeTracker tracker = *tracker_;
  const Path2 path = *calling_->global_path;
  const double start_arc = ArcLengthAt(path, w.robot_pose().position());
  const int collisions_before = w.collision_count();
  const double start_time = w.time_s();
  const int steps = std::max(1, static_cast<int>(std::lround(
                                    horizon_s / spec_.timing().control_period_s())));
  RolloutOutcome out;
  out.min_clearance_m = std::numeric_limits<double>::infinity();
  LocalPlanInput input = *calling_;
  input.lookahead = nullptr;  // no rollouts inside a rollout
  for (int k = 0; k < steps; ++k) {
    if (k > 0) {
      input = scratch_nav_->Update(w.time_s(), w.robot_pose(),
                                   w.robot_velocity(), w.scan(), w.obstacles())
                  .input;
    }
    ASSIGN_OR_RETURN(LocalPlanResult r, planner->Plan(input));
    w.Step(r.command);
    RETURN_IF_ERROR(w.status());
    const EpisodeOutcome outcome = tracker.Update(w);
    ++out.steps;
    out.min_clearance_m = std::min(
        out.min_clearance_m, MinRange(w.scan()) - spec_.robot().radius_m());
    if (w.collision_count() > collisions_before) {
      out.collided = true;
      out.collision_time_s = w.time_s() - start_time;
      break;
    }
    if (outcome == EpisodeOutcome::kSuccess) {
      out.reached_goal = true;
      break;
    }
    if (outcome != EpisodeOutcome::kRunning) break;
  }
  out.progress_m = ArcLengthAt(path, w.robot_pose().position()) - start_arc;
  return out;
}

absl::StatusOr<ForeseenPeople> EpisodeLoop::ForeseePeople(double horizon_s) {
  ASSIGN_OR_RETURN(World* const scratch, ScratchCopy("ForeseePeople"));
  World& w = *scratch;
  const int steps = std::max(1, static_cast<int>(std::lround(
                                    horizon_s / spec_.timing().control_period_s())));
  ForeseenPeople future;
  future.period_s = spec_.timing().control_period_s();
  future.at.reserve(steps + 1);
  auto record = [&future](const std::vector<DynamicObstacle>& people) {
    std::vector<Vec2>& at = future.at.emplace_back();
    at.reserve(people.size());
    for (const DynamicObstacle& p : people) at.push_back(p.position);
  };
  record(*calling_->obstacles);
  for (int k = 0; k < steps; ++k) {
    w.Step(Twist{0.0, 0.0});
    RETURN_IF_ERROR(w.status());
    record(w.obstacles());
  }
  return future;
}

}  // namespace aio
