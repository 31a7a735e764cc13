#pragma once
// VecEnv: N NavEnvs stepped in parallel on a oneTBB arena of `threads`
// workers. Each env is stepped by exactly one task per Step(), and its
// randomness depends only on (seed, env index, episode counter), so the
// observations, rewards and outcomes do not depend on the thread count.
//
// Episodes auto-reset: when env i finishes, it starts its next episode
// (counter + 1) at the stage given to that Step() call, and observations()
// holds the first observation of the new episode.
// Errors (a reset that finds no valid layout) are returned by Step/Reset.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "learning/env/nav_env.h"

namespace aio {

class VecEnv {
 public:
  // Envs first_env .. first_env + num_envs - 1; `salt` separates streams
  // (e.g. evaluation from training). threads 0 = all cores.
  static absl::StatusOr<std::unique_ptr<VecEnv>> Create(
      const learning::TrainSpec& spec, int num_envs, int threads,
      uint64_t salt = 0, int first_env = 0);
  ~VecEnv();

  int num_envs() const { return static_cast<int>(envs_.size()); }
  int observation_size() const { return obs_size_; }
  const learning::ObservationLayout& layout() const {
    return envs_[0]->layout();
  }
  const learning::ActionSpace& action_space() const {
    return envs_[0]->action_space();
  }
  // Floats per action.
  int action_dim() const;
  // DISCRETE_PLANNER: the candidates' labels (action index order).
  std::vector<std::string> candidate_names() const {
    return envs_[0]->candidate_names();
  }

  // Resets every env to its current episode counter (all 0 at first).
  absl::Status ResetAll(int stage);
  // actions: [num_envs][action_dim].
  absl::Status Step(const std::vector<float>& actions, int stage,
                    std::vector<EnvStepInfo>* infos);

  const std::vector<float>& observations() const { return obs_; }
  const std::vector<int64_t>& episode_counters() const { return counters_; }
  void set_episode_counters(const std::vector<int64_t>& c) { counters_ = c; }
  NavEnv& env(int i) { return *envs_[i]; }

 private:
  VecEnv() = default;
  template <typename F>
  absl::Status ForEachEnv(F&& f);

  std::vector<std::unique_ptr<NavEnv>> envs_;
  struct Arena;  // a tbb::task_arena, kept out of this header
  std::unique_ptr<Arena> arena_;
  std::vector<float> obs_;
  std::vector<int64_t> counters_;
  int obs_size_ = 0;
};

}  // namespace aio
