// Per-call cost of the navigation stack's pieces on the arena eval_indoor
// map (101 x 101 cells at 0.3 m), from the eval_indoor_obs05 scenario's
// robot_position to its robot_goal:
//   grid A* and Dijkstra, OMPL RRTConnect, the static scan (360 beams,
//   3.5 m), the dynamic scan, and DWA (default config) at poses along the
//   A* path with the scenario's pedestrians in the scan and as obstacles;
//   TEB, MPC and the space-time lattice (24,000 states a call) in closed
//   loop with 20 moving discs.
// Targets: DWA <= 0.3 ms, TEB <= 1 ms, MPC <= 3 ms, A* <= 1 ms, static
// scan <= 30 us.
//
//   bazel run //planning:planner_benchmark
//
// The map and scenario are read by formats/ (one reader per file format).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <optional>
#include <vector>

#include "absl/strings/str_cat.h"
#include "benchmark/benchmark.h"
#include "core/file_io.h"
#include "core/status_macros.h"
#include "perception/costmap.h"
#include "perception/dynamic_scan.h"
#include "perception/static_scan_renderer.h"
#include "formats/arena_scenario.h"
#include "formats/ros_map.h"
#include "planning/global/global_planner.h"
#include "planning/global/grid_search_planner.h"
#include "planning/global/subgoal_sampler.h"
#include "planning/local/local_planner_registry.h"
#include "planning/local/test_support/planner_benchmark_loop.h"
#include "proto/experiment_spec.pb.h"
#include "proto/text_spec.h"

namespace aio {
namespace {

constexpr char kMapYaml[] = "data/arena_eval/maps/eval_indoor/map.yaml";
constexpr char kScenario[] = "data/arena_eval/scenarios/eval_indoor_obs05.json";
constexpr double kPedestrianRadiusM = 0.3;

template <typename T>
T OrDie(absl::StatusOr<T> v, const char* what) {
  if (!v.ok()) {
    std::fprintf(stderr, "%s: %s\n", what, v.status().ToString().c_str());
    std::exit(1);
  }
  return *std::move(v);
}

// Shortens beams that hit a disc (exact ray-circle intersection).
void DrawDiscs(const Pose2& pose, const std::vector<Vec2>& centres,
               double radius, Scan* scan) {
  for (int i = 0; i < scan->size(); ++i) {
    const double a = pose.theta + scan->angle(i);
    const Vec2 d(std::cos(a), std::sin(a));
    for (const Vec2& c : centres) {
      const Vec2 oc = c - pose.position();
      const double along = oc.dot(d);
      const double perp2 = oc.squaredNorm() - along * along;
      if (along <= 0.0 || perp2 > radius * radius) continue;
      const double t = along - std::sqrt(radius * radius - perp2);
      if (t >= 0.0 && t < scan->ranges[i]) scan->ranges[i] = float(t);
    }
  }
}

// Everything the benchmarks share, built once.
struct Arena {
  Arena() {
    grid = OrDie(LoadRosMap(ResolveInputPath(kMapYaml)), kMapYaml);
    const ArenaScenario file =
        OrDie(LoadArenaScenario(ResolveInputPath(kScenario), ""), kScenario);
    scenario.start = Pose2{file.robot_position.x(), file.robot_position.y(), 0.0};
    scenario.goal = Pose2{file.robot_goal.x(), file.robot_goal.y(), 0.0};
    for (const ArenaAgent& agent : file.agents) scenario.pedestrians.push_back(agent.position);
    costmap.emplace(OrDie(Costmap::Create(grid, perception), "costmap"));
    renderer.emplace(OrDie(
        StaticScanRenderer::Create(
            grid, BeamLayout::FromSpan(360, 0.0, 2 * M_PI, 3.5), perception),
        "renderer"));
    planning::GlobalPlannerConfig astar;
    astar.mutable_astar();
    auto planner = OrDie(GlobalPlanner::Create(astar), "astar");
    path = planner->Plan(*costmap, scenario.start, scenario.goal).path;
    if (path.empty()) {
      std::fprintf(stderr, "no A* path on %s\n", kMapYaml);
      std::exit(1);
    }
    const SubgoalSampler sampler =
        OrDie(SubgoalSampler::Create(astar), "sampler");
    for (size_t i = 0; i + 1 < path.size(); i += 2) {
      poses.push_back(path[i]);
      subgoals.push_back(sampler.Sample(path, path[i], scenario.goal));
      Scan s = renderer->Render(path[i]);
      static_scans.push_back(s);
      DrawDiscs(path[i], scenario.pedestrians, kPedestrianRadiusM, &s);
      sensor_scans.push_back(s);
    }
    for (const Vec2& p : scenario.pedestrians) {
      DynamicObstacle o;
      o.position = p;
      o.velocity = Vec2(0.3, -0.2);
      o.radius = kPedestrianRadiusM;
      obstacles.push_back(o);
    }
  }

  perception::PerceptionConfig perception;
  OccupancyGrid grid;
  struct {
    Pose2 start, goal;
    std::vector<Vec2> pedestrians;  // the agents' start positions
  } scenario;
  std::optional<Costmap> costmap;
  std::optional<StaticScanRenderer> renderer;
  Path2 path;
  std::vector<Pose2> poses, subgoals;
  std::vector<Scan> static_scans, sensor_scans;
  std::vector<DynamicObstacle> obstacles;
};

const Arena& GetArena() {
  static const Arena* arena = new Arena();
  return *arena;
}

void RunGlobal(benchmark::State& state,
               const planning::GlobalPlannerConfig& config) {
  const Arena& a = GetArena();
  auto planner = OrDie(GlobalPlanner::Create(config), "planner");
  GlobalPlanResult r;
  for (auto _ : state) {
    r = planner->Plan(*a.costmap, a.scenario.start, a.scenario.goal);
    benchmark::DoNotOptimize(r.path.data());
  }
  state.counters["ok"] = r.ok();
  state.counters["path_m"] = PathLength(r.path);
  if (auto* grid = dynamic_cast<GridSearchPlanner*>(planner.get())) {
    state.counters["expanded"] = grid->last_expansions();
  }
}

void BM_GlobalAStar(benchmark::State& state) {
  planning::GlobalPlannerConfig c;
  c.mutable_astar();
  RunGlobal(state, c);
}
BENCHMARK(BM_GlobalAStar)->Unit(benchmark::kMicrosecond);

void BM_GlobalDijkstra(benchmark::State& state) {
  planning::GlobalPlannerConfig c;
  c.mutable_dijkstra();
  RunGlobal(state, c);
}
BENCHMARK(BM_GlobalDijkstra)->Unit(benchmark::kMicrosecond);

void BM_GlobalOmplRrtConnect(benchmark::State& state) {
  planning::GlobalPlannerConfig c;
  c.mutable_ompl()->set_algorithm(planning::OmplConfig::RRT_CONNECT);
  c.mutable_ompl()->set_time_limit_s(1.0);
  RunGlobal(state, c);
}
BENCHMARK(BM_GlobalOmplRrtConnect)->Unit(benchmark::kMicrosecond);

void BM_StaticScan(benchmark::State& state) {
  const Arena& a = GetArena();
  Scan scan;
  size_t i = 0;
  for (auto _ : state) {
    a.renderer->Render(a.poses[i], &scan);
    benchmark::DoNotOptimize(scan.ranges.data());
    if (++i == a.poses.size()) i = 0;
  }
}
BENCHMARK(BM_StaticScan)->Unit(benchmark::kMicrosecond);

void BM_DynamicScan(benchmark::State& state) {
  const Arena& a = GetArena();
  const DynamicScan dyn = OrDie(DynamicScan::Create(a.perception), "dynamic");
  Scan out;
  size_t i = 0;
  for (auto _ : state) {
    const absl::Status s =
        dyn.Compute(a.sensor_scans[i], a.static_scans[i], &out);
    benchmark::DoNotOptimize(s.ok());
    if (++i == a.poses.size()) i = 0;
  }
}
BENCHMARK(BM_DynamicScan)->Unit(benchmark::kMicrosecond);

void BM_Dwa(benchmark::State& state) {
  const Arena& a = GetArena();
  proto::LocalPlannerConfig config;
  config.mutable_dwa();
  auto planner = OrDie(CreateLocalPlanner(config, RobotModel()), "dwa");
  size_t i = 0;
  int infeasible = 0, calls = 0;
  for (auto _ : state) {
    LocalPlanInput in;
    in.pose = a.poses[i];
    in.velocity = Twist{0.2, 0.1};
    in.scan = &a.sensor_scans[i];
    in.costmap = &*a.costmap;
    in.global_path = &a.path;
    in.subgoal = a.subgoals[i];
    in.goal = a.scenario.goal;
    in.obstacles = &a.obstacles;
    auto r = planner->Plan(in);
    infeasible += r->termination == PlanTermination::kInfeasible;
    ++calls;
    if (++i == a.poses.size()) i = 0;
  }
  state.counters["infeasible_share"] = double(infeasible) / calls;
}
BENCHMARK(BM_Dwa)->Unit(benchmark::kMicrosecond);

// TEB and MPC (default configs) in closed loop on eval_indoor with 20
// moving discs of 0.2-0.3 m at 0.3 m/s around the robot (the driver of
// //planning/local/{teb,mpc}:*_benchmark; counters median_ms, p90_ms,
// cpu_median_ms, infeasible, progress_m). Targets: TEB <= 1 ms median,
// MPC <= 3 ms.
void BM_ModelBasedClosedLoop(benchmark::State& state,
                             proto::LocalPlannerConfig config) {
  auto planner = OrDie(CreateLocalPlanner(config, RobotModel()),
                       LocalPlannerLabel(config).c_str());
  test_support::RunPlannerBenchmark(state, planner.get(),
                                    test_support::PlannerBenchmarkOptions());
}

proto::LocalPlannerConfig TebDefaults() {
  proto::LocalPlannerConfig c;
  c.mutable_teb();
  return c;
}

proto::LocalPlannerConfig MpcDefaults() {
  proto::LocalPlannerConfig c;
  c.mutable_mpc();
  return c;
}

proto::LocalPlannerConfig TebWithoutGuard() {
  proto::LocalPlannerConfig c = TebDefaults();
  c.mutable_teb()->mutable_evasion()->set_guard_plan(false);
  return c;
}

// A planner row of a shipped spec, read when the benchmark runs (not at
// registration, before main).
absl::StatusOr<proto::LocalPlannerConfig> SpecRow(const std::string& spec_path,
                                                  const std::string& name) {
  proto::ExperimentSpec spec;
  RETURN_IF_ERROR(ReadTextSpecFile(ResolveInputPath(spec_path), &spec));
  for (const proto::LocalPlannerConfig& row : spec.planners()) {
    if (row.name() == name) return row;
  }
  return absl::NotFoundError(absl::StrCat(spec_path, ": no planner row named ", name));
}

// The space-time lattice as the stress suite's lattice_nudge_x24k row runs
// it (24,000 states a call; target: within the 100 ms control period).
void BM_LatticeX24k(benchmark::State& state) {
  BM_ModelBasedClosedLoop(
      state, OrDie(SpecRow("experiments/specs/stress.textproto", "lattice_nudge_x24k"),
                   "lattice_nudge_x24k"));
}

BENCHMARK_CAPTURE(BM_ModelBasedClosedLoop, teb, TebDefaults())
    ->Unit(benchmark::kMillisecond);
// The same without the pedestrian guard (planning/local/common/evasion.h).
BENCHMARK_CAPTURE(BM_ModelBasedClosedLoop, teb_without_guard, TebWithoutGuard())
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ModelBasedClosedLoop, mpc, MpcDefaults())
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LatticeX24k)
    ->Name("BM_ModelBasedClosedLoop/lattice_x24k")
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace aio

int main(int argc, char** argv) {
  return aio::test_support::RunBenchmarkMain(argc, argv);
}
