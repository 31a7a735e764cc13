// bazel run //learning:ppo_benchmark [-- --spec=FILE --updates=N]
// 1. The whole PPO loop of a training spec (rollout over the VecEnv with
//    the torch policy, GAE, 3-epoch update), as `train` runs it minus
//    evaluation and checkpoints: env steps/s.
// 2. Policy inference per call: the torch-free PolicyModel (what the DRL
//    planner runs) and, for comparison, torch at batch 1 and batch num_envs.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "absl/flags/flag.h"
#include "absl/flags/parse.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_split.h"
#include "core/file_io.h"
#include "core/process_setup.h"
#include "learning/env/vec_env.h"
#include "learning/ppo/policy_model.h"
#include "learning/ppo/ppo_agent.h"
#include "learning/trainer.h"
#include "proto/text_spec.h"

ABSL_FLAG(std::string, spec, "experiments/specs/train_drl.textproto",
          "TrainSpec");
ABSL_FLAG(int, updates, 6,
          "PPO updates to time after 1 warm-up update (0: skip)");
ABSL_FLAG(int, calls, 20000, "inference calls to time");

namespace aio {
namespace {

double Now() {
  return std::chrono::duration<double>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

// Where the time of the last `updates` rows of metrics.csv went: the
// rollout (policy forward passes + env steps, and inside the steps the
// planner calls), and the PPO update.
void PrintBreakdown(const std::string& metrics_path, int updates, int threads) {
  absl::StatusOr<std::string> text = ReadFileToString(metrics_path);
  if (!text.ok()) return;
  std::vector<std::string> lines = absl::StrSplit(*text, '\n', absl::SkipEmpty());
  if (lines.size() < 2) return;
  const std::vector<std::string> header = absl::StrSplit(lines[0], ',');
  auto column = [&](const std::string& name) {
    return std::find(header.begin(), header.end(), name) - header.begin();
  };
  const size_t cols[5] = {static_cast<size_t>(column("rollout_s")),
                          static_cast<size_t>(column("update_s")),
                          static_cast<size_t>(column("act_s")),
                          static_cast<size_t>(column("env_s")),
                          static_cast<size_t>(column("planner_cpu_s"))};
  double sum[5] = {0, 0, 0, 0, 0};
  const size_t first = lines.size() > static_cast<size_t>(updates) + 1
                           ? lines.size() - updates
                           : 1;
  for (size_t i = first; i < lines.size(); ++i) {
    const std::vector<std::string> f = absl::StrSplit(lines[i], ',');
    for (int k = 0; k < 5; ++k) {
      double v = 0;
      if (cols[k] < f.size() && absl::SimpleAtod(f[cols[k]], &v)) sum[k] += v;
    }
  }
  const double total = sum[0] + sum[1];
  if (total <= 0) return;
  const double env_cpu = sum[3] * std::max(1, threads);
  std::printf(
      "  where the time goes (wall): rollout %.2f s (%.0f%%: policy forward "
      "%.2f s, env steps %.2f s), PPO update %.2f s (%.0f%%)\n"
      "  inside the env steps (%.2f CPU-s on %d threads): planner calls "
      "%.2f CPU-s (%.0f%%), physics + perception + bookkeeping the rest\n",
      sum[0], 100 * sum[0] / total, sum[2], sum[3], sum[1],
      100 * sum[1] / total, env_cpu, std::max(1, threads), sum[4],
      100 * sum[4] / std::max(1e-9, env_cpu));
}

int LoopBenchmark(learning::TrainSpec spec) {
  spec.set_eval_every_updates(0);
  spec.set_checkpoint_every_updates(1000000);
  spec.set_total_env_steps(1LL << 40);
  TrainOptions opt;
  opt.out_dir = "/tmp/aio_ppo_benchmark";
  opt.quiet = true;
  opt.max_updates = 1;
  if (absl::Status s = Train(spec, opt); !s.ok()) {  // warm-up (maps, worlds)
    std::fprintf(stderr, "%s\n", s.ToString().c_str());
    return 1;
  }
  opt.max_updates = absl::GetFlag(FLAGS_updates);
  timespec p0, p1;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &p0);
  const double t0 = Now();
  if (absl::Status s = Train(spec, opt); !s.ok()) {
    std::fprintf(stderr, "%s\n", s.ToString().c_str());
    return 1;
  }
  const double dt = Now() - t0;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &p1);
  const double cpu = (p1.tv_sec - p0.tv_sec) + 1e-9 * (p1.tv_nsec - p0.tv_nsec);
  const double steps = static_cast<double>(opt.max_updates) * spec.num_envs() *
                       spec.ppo().rollout_steps_per_env();
  std::printf(
      "whole PPO loop: %d updates x %d envs x %d steps in %.2f s = %.0f env "
      "steps/s"
      " (includes env setup and a final checkpoint)\n",
      opt.max_updates, spec.num_envs(), spec.ppo().rollout_steps_per_env(), dt,
      steps / dt);
  std::printf(
      "  process CPU %.2f s (%.2f cores busy on average): %.0f env steps per "
      "CPU-second\n",
      cpu, cpu / dt, steps / cpu);
  PrintBreakdown(opt.out_dir + "/metrics.csv", opt.max_updates,
                 spec.threads() > 0
                     ? spec.threads()
                     : static_cast<int>(std::thread::hardware_concurrency()));
  return 0;
}

// CPU time of this thread: on a shared machine wall time mostly measures
// the other processes.
double ThreadCpu() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

struct Timing {
  double wall_us, cpu_us;  // medians per call
};

template <typename F>
Timing MedianMicros(int calls, F&& f) {
  std::vector<double> wall, cpu;
  const int batch = 100;
  for (int b = 0; b < std::max(1, calls / batch); ++b) {
    const double t0 = Now(), c0 = ThreadCpu();
    for (int i = 0; i < batch; ++i) f();
    wall.push_back((Now() - t0) / batch * 1e6);
    cpu.push_back((ThreadCpu() - c0) / batch * 1e6);
  }
  std::sort(wall.begin(), wall.end());
  std::sort(cpu.begin(), cpu.end());
  return {wall[wall.size() / 2], cpu[cpu.size() / 2]};
}

int InferenceBenchmark(const learning::TrainSpec& spec) {
  auto vec = VecEnv::Create(spec, 1, 1);
  if (!vec.ok())
    return std::fprintf(stderr, "%s\n", vec.status().ToString().c_str()), 1;
  auto agent = PpoAgent::Create(spec.ppo(), spec.network(), (*vec)->layout(),
                                (*vec)->action_space(), 1, 1);
  if (!agent.ok())
    return std::fprintf(stderr, "%s\n", agent.status().ToString().c_str()), 1;
  auto model = PolicyModel::FromProto((*agent)->ExportPolicy());
  if (!model.ok()) return 1;
  const int d = model->observation_size();
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> u(0.3f, 3.5f);
  std::vector<float> obs(static_cast<size_t>(d) * spec.num_envs());
  for (float& x : obs) x = u(rng);
  float action[8];
  volatile float sink = 0;
  const int calls = absl::GetFlag(FLAGS_calls);
  const Timing fast = MedianMicros(calls, [&] {
    model->Act(obs.data(), action);
    sink = sink + action[0];
  });
  ActOutput out;
  const std::vector<float> one(obs.begin(), obs.begin() + d);
  const Timing torch1 = MedianMicros(
      calls / 4, [&] { (*agent)->Act(one, 1, true, false, &out); });
  const Timing torch_batch = MedianMicros(calls / 16, [&] {
    (*agent)->Act(obs, spec.num_envs(), false, false, &out);
  });
  const int n = spec.num_envs();
  std::printf(
      "policy inference, observation size %d (median; wall / thread CPU):\n"
      "  PolicyModel (planner, torch-free): %6.1f / %6.1f us per call\n"
      "  torch batch 1:                     %6.1f / %6.1f us per call\n"
      "  torch batch %d (rollout):          %6.1f / %6.1f us per observation\n",
      d, fast.wall_us, fast.cpu_us, torch1.wall_us, torch1.cpu_us, n,
      torch_batch.wall_us / n, torch_batch.cpu_us / n);
  return 0;
}

}  // namespace
}  // namespace aio

int main(int argc, char** argv) {
  aio::ConfigureProcess(argc, argv);
  absl::ParseCommandLine(argc, argv);
  aio::learning::TrainSpec spec;
  const absl::Status s = aio::ReadTextSpecFile(
      aio::ResolveInputPath(absl::GetFlag(FLAGS_spec)), &spec);
  if (!s.ok()) return std::fprintf(stderr, "%s\n", s.ToString().c_str()), 1;
  if (int rc = aio::InferenceBenchmark(spec)) return rc;
  return absl::GetFlag(FLAGS_updates) > 0 ? aio::LoopBenchmark(spec) : 0;
}
