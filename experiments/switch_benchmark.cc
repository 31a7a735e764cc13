// bazel run //experiments:switch_benchmark [-- --benchmark_min_time=2]
// What the All-in-One switch costs:
//  - one switch decision (switch observation + choice) for the rule switch
//    and for a network of the paper's switch size (two Conv1d scan
//    branches 32@8/4 -> 64@4/2 -> 64@3/1 -> 64, MLPs 128-128; random
//    weights, torch-free inference as deployed) and the shipped learned
//    switch (learning/models/aio/teb_drl), target <= 0.1 ms;
//  - the whole control iteration with the switch in the episode loop
//    (perception + global plan + switch + the active planner; the physics
//    step is excluded), median and p95 as counters, on the original indoor
//    scenario with 20 pedestrians under the original protocol. The
//    original took 100-150 ms per iteration.

#include <algorithm>
#include <memory>
#include <vector>

#include "benchmark/benchmark.h"
#include "core/process_setup.h"
#include "episode/episode_loop.h"
#include "experiments/results_table.h"
#include "learning/env/agent_io.h"
#include "learning/ppo/policy_model.h"
#include "learning/ppo/ppo_agent.h"
#include "perception/costmap.h"
#include "planning/local/local_planner_registry.h"
#include "planning/switch/planner_switch.h"
#include "planning/switch/switching_planner.h"
#include "proto/spec_conversions.h"
#include "proto/text_spec.h"
#include "sim/world_map.h"

namespace aio {
namespace {

constexpr char kWorld[] = R"pb(
  seed: 2022
  worlds {
    arena_scenario {
      json_path: "data/arena_eval/scenarios/eval_indoor_obs20.json"
      sample_start_goal: true
    }
  }
  obstacles { social_force { time_scale: 0.2 } }
  episode {
    collision_ends_episode: true
    collision_scan_range_m: 0.355
    min_start_goal_distance_m: 1.0
  }
  timing { episode_time_limit_s: 200 }
  global_planner { astar {} replan_period_s: 1.0 subgoal_lookahead_m: 3.5 }
)pb";

// The world, costmap and loop, with the robot driven by `planner`.
struct Scene {
  proto::ExperimentSpec spec;
  std::unique_ptr<WorldMap> map;
  std::unique_ptr<Costmap> costmap;
  std::unique_ptr<EpisodeLoop> loop;
  uint64_t episode = 0;

  Scene() {
    ParseTextSpec(kWorld, "switch_benchmark", &spec).IgnoreError();
    ResolveSpecDefaults(&spec);
    map = std::make_unique<WorldMap>(*BuildWorldMap(spec.worlds(0), spec, 1));
    costmap = std::make_unique<Costmap>(
        *Costmap::Create(map->grid, spec.perception()));
    loop = *EpisodeLoop::Create(spec, map.get(), costmap.get());
  }
  void NextEpisode(LocalPlanner* planner) {
    const uint64_t seed = 1000 + episode++;
    loop->Reset(*loop->SampleLayout(seed), seed, {planner}).IgnoreError();
  }
};

std::unique_ptr<LocalPlanner> MakePlanner(const char* text,
                                          const proto::ExperimentSpec& spec) {
  proto::LocalPlannerConfig config;
  ParseTextSpec(text, "planner", &config).IgnoreError();
  return *CreateLocalPlanner(config, RobotModelFromSpec(spec.robot()));
}

constexpr char kRule[] =
    "name: \"aio_rule\" aio { switch { rule {} } candidates { teb { evasion "
    "{ horizon_s: 5 } } } candidates { drl {} } }";

// The navigation frame 5 s into an episode driven by the rule switch: a
// realistic observation to decide on.
NavigationFrame FrameAfterFiveSeconds(Scene& scene, std::unique_ptr<LocalPlanner>* planner) {
  *planner = MakePlanner(kRule, scene.spec);
  scene.NextEpisode(planner->get());
  for (int k = 0; k < 50; ++k) scene.loop->Step(**planner).IgnoreError();
  return scene.loop->Perceive();
}

// One decision as the switching planner makes it: the switch observation
// from the frame, then the switch's choice.
absl::StatusOr<int> Decide(PlannerSwitch& sw, const NavigationFrame& frame,
                           const RobotModel& robot) {
  const SwitchObservation obs =
      MakeSwitchObservation(frame.input, frame.static_scan, frame.dynamic_scan);
  SwitchContext ctx;
  ctx.observation = &obs;
  ctx.input = &frame.input;
  ctx.robot = &robot;
  return sw.Choose(ctx);
}

void BM_RuleDecision(benchmark::State& state) {
  Scene scene;
  std::unique_ptr<LocalPlanner> planner;
  const NavigationFrame frame = FrameAfterFiveSeconds(scene, &planner);
  auto sw = static_cast<SwitchingPlanner&>(*planner).planner_switch().Clone();
  const RobotModel robot = RobotModelFromSpec(scene.spec.robot());
  for (auto _ : state) benchmark::DoNotOptimize(Decide(*sw, frame, robot));
}
BENCHMARK(BM_RuleDecision);

// A learned-size switch network (random weights): observation vector +
// forward pass + argmax. Arg: beams per scan.
void BM_LearnedSizeDecision(benchmark::State& state) {
  Scene scene;
  std::unique_ptr<LocalPlanner> planner;
  const NavigationFrame frame = FrameAfterFiveSeconds(scene, &planner);
  learning::ObservationSpec obs_spec;
  obs_spec.set_kind(learning::ObservationSpec::SWITCH);
  obs_spec.set_scan_beams(static_cast<int>(state.range(0)));
  const learning::ObservationLayout layout =
      *MakeObservationLayout(obs_spec, scene.spec.lidar().num_beams());
  learning::NetworkSpec net;
  for (int b = 0; b < 2; ++b) {
    learning::ScanBranchSpec* branch = net.add_scan_branches();
    for (auto [ch, k, s] : {std::tuple{32, 8, 4}, {64, 4, 2}, {64, 3, 1}}) {
      learning::ConvLayerSpec* c = branch->add_conv();
      c->set_channels(ch);
      c->set_kernel(k);
      c->set_stride(s);
    }
  }
  learning::ActionSpace action;
  action.set_kind(learning::ActionSpace::CATEGORICAL);
  action.set_size(2);
  auto agent = PpoAgent::Create(learning::PpoSpec(), net, layout, action, 1, 1);
  if (!agent.ok()) {
    state.SkipWithError(std::string(agent.status().message()).c_str());
    return;
  }
  PolicyModel model = *PolicyModel::FromProto((*agent)->ExportPolicy());
  std::vector<float> x(model.observation_size());
  float choice = 0;
  for (auto _ : state) {
    const SwitchObservation obs =
        MakeSwitchObservation(frame.input, frame.static_scan, frame.dynamic_scan);
    BuildSwitchObservation(obs_spec, layout, RobotModelFromSpec(scene.spec.robot()),
                           obs, x.data());
    model.Act(x.data(), &choice);
    benchmark::DoNotOptimize(choice);
  }
}
// Arg: beams per scan fed to the network (360 = the paper's full scans;
// 90 = min-pooled 4:1, ObservationSpec.scan_beams).
BENCHMARK(BM_LearnedSizeDecision)->Arg(360)->Arg(90);

constexpr char kLearned[] =
    "name: \"aio_learned\" aio { switch { learned {} } candidates { teb { "
    "evasion { horizon_s: 5 } } } candidates { drl {} } }";

// The shipped learned switch (learning/models/aio/teb_drl), as deployed:
// switch observation + the exported network + argmax.
void BM_LearnedDecision(benchmark::State& state) {
  Scene scene;
  std::unique_ptr<LocalPlanner> rule;
  const NavigationFrame frame = FrameAfterFiveSeconds(scene, &rule);
  proto::LocalPlannerConfig config;
  ParseTextSpec(kLearned, "planner", &config).IgnoreError();
  auto sw = CreatePlannerSwitch(config.aio().switch_(), {"teb", "drl"});
  if (!sw.ok()) {
    state.SkipWithError(std::string(sw.status().message()).c_str());
    return;
  }
  const RobotModel robot = RobotModelFromSpec(scene.spec.robot());
  for (auto _ : state) benchmark::DoNotOptimize(Decide(**sw, frame, robot));
}
BENCHMARK(BM_LearnedDecision);

// Closed loop: each iteration is one control step of the episode loop; the
// counters are the per-step perception + planning times it recorded.
void ControlIteration(benchmark::State& state, const char* planner_text) {
  Scene scene;
  auto planner = MakePlanner(planner_text, scene.spec);
  scene.NextEpisode(planner.get());
  std::vector<double> ms;
  for (auto _ : state) {
    if (scene.loop->done()) {
      state.PauseTiming();
      scene.NextEpisode(planner.get());
      state.ResumeTiming();
    }
    auto step = scene.loop->Step(*planner);
    if (step.ok()) ms.push_back(step->iteration_ms);
  }
  state.counters["median_ms"] = Percentile(ms, 50);
  state.counters["p95_ms"] = Percentile(ms, 95);
}
BENCHMARK_CAPTURE(ControlIteration, aio_rule, kRule);
BENCHMARK_CAPTURE(ControlIteration, aio_learned, kLearned);
BENCHMARK_CAPTURE(ControlIteration, aio_oracle,
                  "name: \"aio_oracle\" aio { switch { oracle {} } candidates "
                  "{ teb { evasion { horizon_s: 5 } } } candidates { drl {} } }");
BENCHMARK_CAPTURE(ControlIteration, teb, "teb { evasion { horizon_s: 5 } }");

}  // namespace
}  // namespace aio

int main(int argc, char** argv) {
  aio::ConfigureProcess(argc, argv);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  return 0;
}
