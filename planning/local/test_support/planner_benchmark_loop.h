#pragma once
// Google Benchmark driver for local planners: each benchmark iteration is
// one LocalPlanner::Plan call on a realistic scene (MakeBenchmarkScene).
// Between calls (timing paused) the robot executes the command for one
// control period and the discs move, so warm starts see realistic changes;
// the episode restarts every `episode_steps` calls (planner Reset()).
// Reports counters median_ms, p90_ms, max_ms (per call wall time, from
// solve_ms), cpu_median_ms, cpu_p90_ms (per call thread CPU time: the
// honest number on a shared machine),
// infeasible (share of calls), iterations (mean solver iterations) and,
// in closed loop, progress_m (mean distance gained towards the goal per
// episode: a planner that is fast because it stands still shows here).

#include <functional>
#include <memory>

#include "benchmark/benchmark.h"
#include "planning/local/local_planner.h"
#include "planning/local/test_support/planner_scene.h"

namespace aio {
namespace test_support {

struct PlannerBenchmarkOptions {
  BenchmarkSceneOptions scene;
  double control_period_s = 0.1;
  int episode_steps = 100;
  // Closed loop (true) or the same input on every call (false).
  bool closed_loop = true;
  // Reset the planner before every call (cold start).
  bool cold_start = false;
};

// Skips the benchmark with an error message when the scene cannot be built
// or a call returns an error.
void RunPlannerBenchmark(benchmark::State& state, LocalPlanner* planner,
                         const PlannerBenchmarkOptions& options);

// main() of the planner benchmark binaries: core/process_setup first (so
// that timings do not swing with malloc trimming), then every registered
// benchmark. Returns the exit code.
int RunBenchmarkMain(int argc, char** argv);

}  // namespace test_support
}  // namespace aio
