#include "planning/local/test_support/planner_benchmark_loop.h"

#include <time.h>

#include <algorithm>
#include <string>
#include <vector>

#include "core/process_setup.h"

namespace aio {
namespace test_support {
namespace {

double ThreadCpuMs() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

double Quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  const size_t k = std::min(v.size() - 1, static_cast<size_t>(q * v.size()));
  std::nth_element(v.begin(), v.begin() + k, v.end());
  return v[k];
}

}  // namespace

void RunPlannerBenchmark(benchmark::State& state, LocalPlanner* planner,
                         const PlannerBenchmarkOptions& options) {
  auto initial = MakeBenchmarkScene(options.scene);
  if (!initial.ok()) {
    state.SkipWithError(std::string(initial.status().message()).c_str());
    return;
  }
  PlannerScene scene = *initial;
  planner->Reset();
  std::vector<double> ms, cpu_ms;
  int infeasible = 0, step = 0, episodes = 0;
  double progress = 0.0;  // summed over finished episodes
  const double start_dist = Distance(initial->pose, initial->goal);
  double iterations = 0.0;
  for (auto _ : state) {
    if (options.cold_start) planner->Reset();
    const double cpu_start = ThreadCpuMs();
    auto result = planner->Plan(scene.Input());
    const double cpu = ThreadCpuMs() - cpu_start;
    state.PauseTiming();
    if (!result.ok()) {
      state.SkipWithError(std::string(result.status().message()).c_str());
      break;
    }
    ms.push_back(result->solve_ms);
    cpu_ms.push_back(cpu);
    iterations += result->iterations;
    infeasible += result->termination == PlanTermination::kInfeasible;
    if (options.closed_loop) {
      if (++step >= options.episode_steps) {
        progress += start_dist - Distance(scene.pose, scene.goal);
        ++episodes;
        scene = *initial;
        planner->Reset();
        step = 0;
      } else {
        scene.Step(result->command, options.control_period_s);
      }
    }
    state.ResumeTiming();
  }
  const double n = std::max<size_t>(1, ms.size());
  state.counters["median_ms"] = Quantile(ms, 0.5);
  state.counters["p90_ms"] = Quantile(ms, 0.9);
  state.counters["max_ms"] =
      ms.empty() ? 0.0 : *std::max_element(ms.begin(), ms.end());
  state.counters["cpu_median_ms"] = Quantile(cpu_ms, 0.5);
  state.counters["cpu_p90_ms"] = Quantile(cpu_ms, 0.9);
  state.counters["infeasible"] = infeasible / n;
  state.counters["iterations"] = iterations / n;
  if (episodes > 0) state.counters["progress_m"] = progress / episodes;
}

int RunBenchmarkMain(int argc, char** argv) {
  ConfigureProcess(argc, argv);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

}  // namespace test_support
}  // namespace aio
