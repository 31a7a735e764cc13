// Simulator speed on the arena eval scenarios (default eval_indoor_obs20):
// raw mj_step, one 360-beam scan, and full 0.1 s control steps (obstacle
// motion + physics substeps + scan) at physics dt 0.01 s and 0.02 s.
//   bazel run //sim:sim_benchmark
//   bazel run //sim:sim_benchmark -- --benchmark_filter=Control

#include <benchmark/benchmark.h>

#include <memory>
#include <string>

#include "sim/episode_layout.h"
#include "sim/world.h"
#include "sim/world_map.h"

namespace aio {
namespace {

constexpr char kScenarioDir[] = "data/arena_eval/scenarios/";

struct Fixture {
  proto::ExperimentSpec spec;
  WorldMap map;
  EpisodeLayout layout;
  std::unique_ptr<World> world;
};

std::unique_ptr<Fixture> MakeFixture(const std::string& scenario, double dt,
                                     bool keep_obstacles = true) {
  auto f = std::make_unique<Fixture>();
  f->spec.mutable_timing()->set_physics_dt_s(dt);
  proto::WorldSpec ws;
  ws.mutable_arena_scenario()->set_json_path(std::string(kScenarioDir) +
                                             scenario + ".json");
  auto map = BuildWorldMap(ws, f->spec, 1);
  if (!map.ok()) return nullptr;
  f->map = *std::move(map);
  auto layout = SampleEpisodeLayout(f->map, f->spec, 1);
  if (!layout.ok()) return nullptr;
  f->layout = *layout;
  if (!keep_obstacles) f->layout.obstacles.clear();
  auto world = World::Create(f->spec, f->map.grid, f->layout, 1);
  if (!world.ok()) return nullptr;
  f->world = *std::move(world);
  return f;
}

const char* ScenarioName(int64_t index) {
  static const char* kNames[] = {"eval_indoor_obs20", "eval_outdoor_obs20"};
  return kNames[index];
}

// Arg 0/1: indoor/outdoor obs20; second arg 0: without the pedestrians.
void BM_MjStep(benchmark::State& state) {
  auto f = MakeFixture(ScenarioName(state.range(0)), 0.01, state.range(1) != 0);
  if (f == nullptr) return state.SkipWithError("fixture failed");
  mjData* d = f->world->mj_data();
  const mjModel* m = f->world->mj_model();
  for (auto _ : state) {
    mj_step(m, d);
    if (d->time > 100.0) mj_resetData(m, d);
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["walls"] = f->world->num_wall_boxes();
  state.counters["wall_slots"] = f->world->num_wall_slots();
  state.counters["bodies"] = m->nbody;
}

void BM_Scan360(benchmark::State& state) {
  auto f = MakeFixture(ScenarioName(state.range(0)), 0.01);
  if (f == nullptr) return state.SkipWithError("fixture failed");
  int k = 0;
  for (auto _ : state) {
    f->world->UpdateScan();
    benchmark::DoNotOptimize(f->world->scan().ranges.data());
    // Move around so that the scans are not all from one spot.
    if (++k % 16 == 0) f->world->StepPhysicsOnly({0.3, 0.4});
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_ControlStep(benchmark::State& state) {
  const double dt = state.range(1) == 1 ? 0.01 : 0.02;
  auto f = MakeFixture(ScenarioName(state.range(0)), dt);
  if (f == nullptr) return state.SkipWithError("fixture failed");
  int k = 0;
  uint64_t seed = 1;
  for (auto _ : state) {
    f->world->Step({0.3, (k / 50) % 2 == 0 ? 0.6 : -0.4});
    if (++k == 1500) {  // a 150 s episode, then the next one
      state.PauseTiming();
      f->layout = *SampleEpisodeLayout(f->map, f->spec, ++seed);
      (void)f->world->Reset(f->layout, seed);
      k = 0;
      state.ResumeTiming();
    }
  }
  if (!f->world->status().ok()) state.SkipWithError("world error");
  state.SetItemsProcessed(state.iterations());
  state.counters["substeps"] = f->world->substeps_per_control();
}

BENCHMARK(BM_MjStep)->Args({0, 1})->Args({1, 1})->Args({0, 0});
BENCHMARK(BM_Scan360)->Arg(0)->Arg(1);
BENCHMARK(BM_ControlStep)
    ->Args({0, 1})
    ->Args({0, 2})
    ->Args({1, 1})
    ->Args({1, 2});

}  // namespace
}  // namespace aio

BENCHMARK_MAIN();
