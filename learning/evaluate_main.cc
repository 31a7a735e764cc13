// bazel run //learning:evaluate_planner -- --spec=FILE [--episodes=N]
// [--out=CSV] Runs the local planner(s) of a TrainSpec's world.planners through
// the LocalPlanner interface (NavEnv with DISCRETE_PLANNER: costmap, 1 Hz
// global replanning, subgoal sampling, collisions counted per the world's
// episode spec) on every world of the spec, episodes from fixed seeds, and
// prints per world and planner: success rate, collisions per episode, travel
// time and distance (successful episodes), and the planner's ms per call.
// Torch-free: learned planners run their exported policies.
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "absl/flags/flag.h"
#include "absl/flags/parse.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "core/file_io.h"
#include "core/process_setup.h"
#include "learning/env/vec_env.h"
#include "learning/train_spec.pb.h"
#include "planning/local/local_planner_registry.h"
#include "proto/planner_references.h"
#include "proto/text_spec.h"

ABSL_FLAG(std::string, spec, "learning/models/drl/arena_eval.textproto",
          "TrainSpec");
ABSL_FLAG(int, episodes, 0,
          "episodes per world (0: the world spec's `episodes`)");
ABSL_FLAG(std::string, out, "", "optional CSV output");

namespace aio {
namespace {

struct Cell {
  std::string world, planner;
  int episodes = 0, success = 0, collisions = 0, calls = 0;
  double time_s = 0, path_m = 0, planner_ms = 0;
};

absl::StatusOr<Cell> RunCell(learning::TrainSpec spec, int world, int planner,
                             int episodes) {
  proto::ExperimentSpec& w = *spec.mutable_world();
  const proto::WorldSpec chosen = w.worlds(world);
  w.clear_worlds();
  *w.add_worlds() = chosen;
  const proto::LocalPlannerConfig pc = w.planners(planner);
  w.clear_planners();
  *w.add_planners() = pc;
  spec.mutable_action()->set_kind(learning::ActionSpec::DISCRETE_PLANNER);
  spec.mutable_action()->set_control_steps_per_decision(1);
  spec.set_episodes_per_map(1 << 30);
  const int n = std::min(episodes, std::max(1, spec.num_envs()));
  auto vec = VecEnv::Create(spec, n, spec.threads(), /*salt=*/0x5eed);
  if (!vec.ok()) return vec.status();
  if (absl::Status s = (*vec)->ResetAll(0); !s.ok()) return s;
  Cell c;
  c.world =
      chosen.name().empty() ? absl::StrCat("world", world) : chosen.name();
  c.planner = LocalPlannerLabel(pc);
  std::vector<int> todo(n, 0);
  for (int k = 0; k < episodes; ++k) ++todo[k % n];
  const std::vector<float> actions(n, 0.0f);
  std::vector<EnvStepInfo> infos;
  while (c.episodes < episodes) {
    if (absl::Status s = (*vec)->Step(actions, 0, &infos); !s.ok()) return s;
    for (int e = 0; e < n; ++e) {
      if (!infos[e].done || todo[e] == 0) continue;
      --todo[e];
      ++c.episodes;
      const bool ok = infos[e].outcome == EpisodeOutcome::kSuccess;
      c.success += ok;
      c.collisions += infos[e].collisions;
      if (ok) c.time_s += infos[e].time_s, c.path_m += infos[e].path_length_m;
      c.planner_ms += infos[e].planner_ms;
      c.calls += infos[e].planner_calls;
    }
  }
  return c;
}

int Main() {
  learning::TrainSpec spec;
  const absl::Status read =
      ReadTextSpecFile(ResolveInputPath(absl::GetFlag(FLAGS_spec)), &spec);
  if (!read.ok())
    return std::fprintf(stderr, "%s\n", read.ToString().c_str()), 1;
  // Before a row is picked out of the world: a candidate may name another.
  const absl::Status refs = ResolvePlannerReferences(
      spec.mutable_world(), absl::GetFlag(FLAGS_spec), "world.");
  if (!refs.ok()) return std::fprintf(stderr, "%s\n", refs.ToString().c_str()), 1;
  const int episodes = absl::GetFlag(FLAGS_episodes) > 0
                           ? absl::GetFlag(FLAGS_episodes)
                           : spec.world().episodes();
  std::string csv =
      "world,planner,episodes,success_rate,collisions_per_episode,travel_time_"
      "s,"
      "distance_m,planner_ms_per_call\n";
  std::printf("%-16s %-14s %5s %8s %10s %8s %8s %9s\n", "world", "planner",
              "eps", "success", "coll/ep", "time_s", "dist_m", "ms/call");
  for (int w = 0; w < spec.world().worlds_size(); ++w) {
    for (int p = 0; p < spec.world().planners_size(); ++p) {
      absl::StatusOr<Cell> c = RunCell(spec, w, p, episodes);
      if (!c.ok())
        return std::fprintf(stderr, "%s\n", c.status().ToString().c_str()), 1;
      const double k = c->episodes, s = std::max(1, c->success);
      const double ms = c->calls > 0 ? c->planner_ms / c->calls : 0.0;
      std::printf("%-16s %-14s %5d %8.2f %10.2f %8.1f %8.1f %9.3f\n",
                  c->world.c_str(), c->planner.c_str(), c->episodes,
                  c->success / k, c->collisions / k, c->time_s / s,
                  c->path_m / s, ms);
      std::fflush(stdout);
      csv +=
          absl::StrFormat("%s,%s,%d,%.4f,%.4f,%.2f,%.2f,%.4f\n", c->world,
                          c->planner, c->episodes, c->success / k,
                          c->collisions / k, c->time_s / s, c->path_m / s, ms);
    }
  }
  if (!absl::GetFlag(FLAGS_out).empty()) {
    const absl::Status s =
        WriteFileAtomic(ResolveOutputPath(absl::GetFlag(FLAGS_out)), csv);
    if (!s.ok()) return std::fprintf(stderr, "%s\n", s.ToString().c_str()), 1;
  }
  return 0;
}

}  // namespace
}  // namespace aio

int main(int argc, char** argv) {
  aio::ConfigureProcess(argc, argv);
  absl::ParseCommandLine(argc, argv);
  return aio::Main();
}
