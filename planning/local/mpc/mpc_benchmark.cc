// Per-call time of the MPC planner on the eval_indoor map (101 x 101 cells
// of 0.3 m) with a 360-beam scan and 20 moving discs near the robot.
//   bazel run -c opt //planning/local/mpc:mpc_benchmark

#include <memory>

#include "benchmark/benchmark.h"
#include "planning/local/local_planner_registry.h"
#include "planning/local/test_support/planner_benchmark_loop.h"

namespace aio {
namespace {

using planning::MpcConfig;

std::unique_ptr<LocalPlanner> MakeMpc(MpcConfig::Objective objective) {
  proto::LocalPlannerConfig config;
  config.mutable_mpc()->set_objective(objective);
  return std::move(CreateLocalPlanner(config, RobotModel())).value();
}

// Arg: the objective (0 minimum_time, 1 quadratic).
void BM_MpcClosedLoop(benchmark::State& state) {
  auto planner = MakeMpc(static_cast<MpcConfig::Objective>(state.range(0)));
  test_support::PlannerBenchmarkOptions options;
  test_support::RunPlannerBenchmark(state, planner.get(), options);
}
BENCHMARK(BM_MpcClosedLoop)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_MpcColdStart(benchmark::State& state) {
  auto planner = MakeMpc(MpcConfig::MINIMUM_TIME);
  test_support::PlannerBenchmarkOptions options;
  options.closed_loop = false;
  options.cold_start = true;
  test_support::RunPlannerBenchmark(state, planner.get(), options);
}
BENCHMARK(BM_MpcColdStart)->Unit(benchmark::kMillisecond);

void BM_MpcCorridorGrid(benchmark::State& state) {
  auto planner = MakeMpc(MpcConfig::MINIMUM_TIME);
  test_support::PlannerBenchmarkOptions options;
  options.scene.map_yaml = "";
  test_support::RunPlannerBenchmark(state, planner.get(), options);
}
BENCHMARK(BM_MpcCorridorGrid)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace aio

int main(int argc, char** argv) {
  return aio::test_support::RunBenchmarkMain(argc, argv);
}
