#include "sim/episode_layout.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>

#include "absl/strings/str_cat.h"
#include "core/status_macros.h"
#include "sim/start_goal_sampler.h"

namespace aio {
namespace {

constexpr uint64_t kLayoutSalt = 0x6c61796f7574ULL;  // "layout"

Vec2 UniformInDisc(double radius, std::mt19937_64* rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double r = radius * std::sqrt(u(*rng));
  const double a = 2.0 * M_PI * u(*rng);
  return Vec2(r * std::cos(a), r * std::sin(a));
}

// `base` jittered within `radius`, redrawn while the disc of `clearance`
// would touch a wall; `base` itself after `attempts` failures.
Vec2 JitterInFreeSpace(const Vec2& base, double radius, double clearance,
                       int attempts, const DistanceField& field,
                       std::mt19937_64* rng) {
  if (radius <= 0.0) return base;
  for (int i = 0; i < attempts; ++i) {
    const Vec2 p = base + UniformInDisc(radius, rng);
    if (field.Clearance(p) >= clearance) return p;
  }
  return base;
}

// True if a disc of `radius` can slide from a to b without touching a wall
// (checked every half cell).
bool SegmentClear(const DistanceField& field, const Vec2& a, const Vec2& b,
                  double radius) {
  const double step = 0.5 * field.grid().resolution_m;
  const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / step)));
  for (int i = 0; i <= n; ++i) {
    if (field.Clearance(a + (b - a) * (static_cast<double>(i) / n)) < radius) {
      return false;
    }
  }
  return true;
}

// The scenario's pedestrians, varied per VariationSpec.
std::vector<ObstacleLayout> ScenarioPedestrians(
    const ArenaScenario& s, const proto::ExperimentSpec& spec,
    const FreeSpace& space, std::mt19937_64* rng) {
  const proto::VariationSpec& var = spec.variation();
  const int attempts = spec.episode().max_sampling_attempts();
  std::uniform_real_distribution<double> speed(
      -var.pedestrian_speed_jitter_frac(), var.pedestrian_speed_jitter_frac());
  std::uniform_real_distribution<double> delay(
      0.0, var.pedestrian_start_delay_max_s());
  std::vector<ObstacleLayout> pedestrians;
  for (const ArenaAgent& a : s.agents) {
    ObstacleLayout o;
    o.radius_m = s.pedestrian_radius_m;
    o.position = JitterInFreeSpace(a.position, var.pedestrian_start_jitter_m(),
                                   o.radius_m, attempts, space.field(), rng);
    o.speed_mps = std::max(0.0, a.vmax_mps * (1.0 + speed(*rng)));
    o.start_delay_s = delay(*rng);
    o.motion_model = proto::SOCIAL_FORCE;
    o.waypoints = a.waypoints;
    o.waypoint_mode = a.waypoint_mode;
    o.force_factor_desired = a.force_factor_desired;
    o.force_factor_obstacle = a.force_factor_obstacle;
    o.force_factor_social = a.force_factor_social;
    o.force_factor_robot = a.force_factor_robot;
    pedestrians.push_back(std::move(o));
  }
  return pedestrians;
}

// How far an obstacle of `radius_m` starts at least from the robot's start
// and goal: episode.start_clearance_m + both radii.
double KeepOutM(const proto::ExperimentSpec& spec, double radius_m) {
  return spec.episode().start_clearance_m() + spec.robot().radius_m() +
         radius_m;
}

// True if some pedestrian starts closer to p than KeepOutM.
bool NearAPedestrian(const Vec2& p, const std::vector<ObstacleLayout>& peds,
                     const proto::ExperimentSpec& spec) {
  for (const ObstacleLayout& o : peds) {
    if ((o.position - p).norm() < KeepOutM(spec, o.radius_m)) return true;
  }
  return false;
}

absl::StatusOr<EpisodeLayout> ScenarioLayout(const ArenaScenario& s,
                                             const proto::ExperimentSpec& spec,
                                             const FreeSpace& space,
                                             std::mt19937_64* rng) {
  EpisodeLayout layout;
  if (s.sample_start_goal) {
    // Pedestrians first, then a start/goal pair clear of their starts.
    layout.obstacles = ScenarioPedestrians(s, spec, space, rng);
    const int attempts = spec.episode().max_sampling_attempts();
    for (int i = 0; i < attempts; ++i) {
      ASSIGN_OR_RETURN(const StartGoal sg,
                       SampleStartGoal(space, spec.episode(),
                                       spec.robot().radius_m(), rng));
      if (NearAPedestrian(sg.start.position(), layout.obstacles, spec) ||
          NearAPedestrian(sg.goal, layout.obstacles, spec)) {
        continue;
      }
      layout.robot_start = sg.start;
      layout.goal = sg.goal;
      return layout;
    }
    return absl::FailedPreconditionError(absl::StrCat(
        s.name, ": no sampled start/goal pair clear of the pedestrians' starts"
        " by episode.start_clearance_m = ", spec.episode().start_clearance_m(),
        " m after episode.max_sampling_attempts = ", attempts, " pairs"));
  }
  const proto::VariationSpec& var = spec.variation();
  layout.goal = s.robot_goal;
  const Vec2 start = JitterInFreeSpace(
      s.robot_position, var.robot_start_jitter_m(), spec.robot().radius_m(),
      spec.episode().max_sampling_attempts(), space.field(), rng);
  const Vec2 to_goal = s.robot_goal - start;
  std::uniform_real_distribution<double> heading(
      -var.robot_heading_jitter_rad(), var.robot_heading_jitter_rad());
  layout.robot_start =
      Pose2{start.x(), start.y(),
            WrapAngle(std::atan2(to_goal.y(), to_goal.x()) + heading(*rng))};
  layout.obstacles = ScenarioPedestrians(s, spec, space, rng);
  return layout;
}

absl::StatusOr<ObstacleLayout> SampleObstacle(const proto::ExperimentSpec& spec,
                                              const FreeSpace& space,
                                              const EpisodeLayout& layout,
                                              const std::vector<int>& cells,
                                              std::mt19937_64* rng) {
  const proto::ObstacleSpec& os = spec.obstacles();
  const OccupancyGrid& g = space.grid();
  ObstacleLayout o;
  o.radius_m = std::uniform_real_distribution<double>(
      os.radius_min_m(), std::max(os.radius_min_m(), os.radius_max_m()))(*rng);
  o.speed_mps = os.speed_mps();
  o.motion_model = os.motion_model();
  o.heading_rad = std::uniform_real_distribution<double>(-M_PI, M_PI)(*rng);
  o.force_factor_desired = os.social_force().force_factor_desired();
  o.force_factor_obstacle = os.social_force().force_factor_obstacle();
  o.force_factor_social = os.social_force().force_factor_social();
  o.force_factor_robot = os.social_force().force_factor_robot();
  std::uniform_int_distribution<size_t> pick(0, cells.size() - 1);
  const double keep_out = KeepOutM(spec, o.radius_m);
  const auto cell = [&](int i) {
    return g.CellCenter(i % g.width, i / g.width);
  };
  bool placed = false;
  for (int i = 0; i < spec.episode().max_sampling_attempts() && !placed; ++i) {
    const Vec2 p = cell(cells[pick(*rng)]);
    if ((p - layout.robot_start.position()).norm() < keep_out ||
        (p - layout.goal).norm() < keep_out) {
      continue;
    }
    o.position = p;
    placed = true;
  }
  if (!placed) {
    return absl::FailedPreconditionError(absl::StrCat(
        "no free place for a dynamic obstacle at least ", keep_out,
        " m from start and goal after episode.max_sampling_attempts = ",
        spec.episode().max_sampling_attempts()));
  }
  if (o.motion_model != proto::RANDOM_WALK) {
    // Prefer waypoints in straight-line sight of the previous one, so that
    // obstacles do not walk into walls between them.
    Vec2 from = o.position;
    for (int k = 0; k < os.waypoints_per_obstacle(); ++k) {
      Vec2 wp = cell(cells[pick(*rng)]);
      for (int i = 0; i < spec.episode().max_sampling_attempts() &&
                      !SegmentClear(space.field(), from, wp, o.radius_m);
           ++i) {
        wp = cell(cells[pick(*rng)]);
      }
      o.waypoints.push_back(wp);
      from = wp;
    }
  }
  return o;
}

absl::StatusOr<EpisodeLayout> GeneratedLayout(const proto::ExperimentSpec& spec,
                                              const FreeSpace& space,
                                              std::mt19937_64* rng) {
  const double robot_r = spec.robot().radius_m();
  ASSIGN_OR_RETURN(const StartGoal sg,
                   SampleStartGoal(space, spec.episode(), robot_r, rng));
  EpisodeLayout layout;
  layout.robot_start = sg.start;
  layout.goal = sg.goal;
  if (spec.obstacles().count() <= 0) return layout;
  if (spec.obstacles().motion_model() == proto::MOTION_MODEL_UNSPECIFIED) {
    return absl::InvalidArgumentError("obstacles.motion_model must be set");
  }
  // Cells in the robot's component where the largest obstacle fits.
  const int component = space.ComponentAt(sg.start.position());
  std::vector<int> cells;
  const OccupancyGrid& g = space.grid();
  for (int i : space.CellsWithClearance(
           std::max(robot_r, spec.obstacles().radius_max_m()))) {
    if (space.Component(i % g.width, i / g.width) == component)
      cells.push_back(i);
  }
  for (int k = 0; k < spec.obstacles().count(); ++k) {
    ASSIGN_OR_RETURN(ObstacleLayout o,
                     SampleObstacle(spec, space, layout, cells, rng));
    layout.obstacles.push_back(std::move(o));
  }
  return layout;
}

}  // namespace

uint64_t MixSeed(uint64_t seed, uint64_t salt) {
  uint64_t z = seed + 0x9e3779b97f4a7c15ULL * (salt + 1);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

absl::StatusOr<EpisodeLayout> SampleEpisodeLayout(
    const WorldMap& map, const proto::ExperimentSpec& spec,
    uint64_t episode_seed) {
  std::mt19937_64 rng(MixSeed(episode_seed, kLayoutSalt));
  std::shared_ptr<const FreeSpace> cached = map.free_space;
  if (cached == nullptr ||
      cached->robot_radius_m() != spec.robot().radius_m()) {
    cached =
        std::make_shared<const FreeSpace>(map.grid, spec.robot().radius_m());
  }
  const FreeSpace& space = *cached;
  if (map.scenario.has_value()) {
    return ScenarioLayout(*map.scenario, spec, space, &rng);
  }
  auto layout = GeneratedLayout(spec, space, &rng);
  if (!layout.ok()) {
    return absl::Status(
        layout.status().code(),
        absl::StrCat(map.name, ": ", layout.status().message()));
  }
  return layout;
}

}  // namespace aio
