// Per-call time of the TEB planner on the eval_indoor map (101 x 101 cells
// of 0.3 m) with a 360-beam scan and 20 moving discs near the robot.
//   bazel run -c opt //planning/local/teb:teb_benchmark

#include <memory>

#include "benchmark/benchmark.h"
#include "planning/local/local_planner_registry.h"
#include "planning/local/test_support/planner_benchmark_loop.h"

namespace aio {
namespace {

std::unique_ptr<LocalPlanner> MakeTeb(bool homotopy) {
  proto::LocalPlannerConfig config;
  config.mutable_teb()->set_enable_homotopy_class_planning(homotopy);
  return std::move(CreateLocalPlanner(config, RobotModel())).value();
}

void BM_TebClosedLoop(benchmark::State& state) {
  auto planner = MakeTeb(state.range(0) != 0);
  test_support::PlannerBenchmarkOptions options;
  test_support::RunPlannerBenchmark(state, planner.get(), options);
}
// Arg: enable_homotopy_class_planning (0 off, 1 on).
BENCHMARK(BM_TebClosedLoop)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// What the fallbacks cost: Arg 0 defaults; 1 without the reversing check
// (reversing_band_fraction > 1); 2 without evasion (stop when infeasible);
// 3 without both.
void BM_TebFallbacks(benchmark::State& state) {
  proto::LocalPlannerConfig config;
  config.mutable_teb();
  if (state.range(0) & 1) config.mutable_teb()->set_reversing_band_fraction(2.0);
  if (state.range(0) & 2) config.mutable_teb()->mutable_evasion()->set_enabled(false);
  auto planner = std::move(CreateLocalPlanner(config, RobotModel())).value();
  test_support::RunPlannerBenchmark(state, planner.get(),
                                    test_support::PlannerBenchmarkOptions());
}
BENCHMARK(BM_TebFallbacks)->DenseRange(0, 3)->Unit(benchmark::kMillisecond);

void BM_TebColdStart(benchmark::State& state) {
  auto planner = MakeTeb(false);
  test_support::PlannerBenchmarkOptions options;
  options.closed_loop = false;
  options.cold_start = true;
  test_support::RunPlannerBenchmark(state, planner.get(), options);
}
BENCHMARK(BM_TebColdStart)->Unit(benchmark::kMillisecond);

void BM_TebCorridorGrid(benchmark::State& state) {
  auto planner = MakeTeb(false);
  test_support::PlannerBenchmarkOptions options;
  options.scene.map_yaml = "";
  test_support::RunPlannerBenchmark(state, planner.get(), options);
}
BENCHMARK(BM_TebCorridorGrid)->Unit(benchmark::kMillisecond);

// The linear solvers of the LM steps (TebConfig::LinearSolver).
void BM_TebLinearSolver(benchmark::State& state) {
  proto::LocalPlannerConfig config;
  config.mutable_teb()->set_linear_solver(
      static_cast<planning::TebConfig::LinearSolver>(state.range(0)));
  auto planner = std::move(CreateLocalPlanner(config, RobotModel())).value();
  test_support::PlannerBenchmarkOptions options;
  test_support::RunPlannerBenchmark(state, planner.get(), options);
}
BENCHMARK(BM_TebLinearSolver)->DenseRange(0, 3)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace aio

int main(int argc, char** argv) {
  return aio::test_support::RunBenchmarkMain(argc, argv);
}
