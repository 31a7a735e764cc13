#include "learning/env/vec_env.h"

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <thread>

#include "absl/strings/str_cat.h"
#include "core/status_macros.h"

namespace aio {

struct VecEnv::Arena {
  explicit Arena(int threads) : arena(threads) {}
  tbb::task_arena arena;
};

VecEnv::~VecEnv() = default;

absl::StatusOr<std::unique_ptr<VecEnv>> VecEnv::Create(
    const learning::TrainSpec& spec, int num_envs, int threads, uint64_t salt,
    int first_env) {
  if (num_envs < 1) {
    return absl::InvalidArgumentError(
        absl::StrCat("num_envs = ", num_envs, ": must be >= 1"));
  }
  if (threads < 0) {
    return absl::InvalidArgumentError(
        absl::StrCat("threads = ", threads, ": must be >= 0"));
  }
  std::unique_ptr<VecEnv> v(new VecEnv());
  for (int i = 0; i < num_envs; ++i) {
    ASSIGN_OR_RETURN(std::unique_ptr<NavEnv> env,
                     NavEnv::Create(spec, first_env + i, salt));
    v->envs_.push_back(std::move(env));
  }
  const int workers =
      threads > 0 ? threads
                  : static_cast<int>(std::thread::hardware_concurrency());
  v->arena_ = std::make_unique<Arena>(std::max(1, workers));
  v->obs_size_ = v->envs_[0]->observation_size();
  v->obs_.assign(static_cast<size_t>(num_envs) * v->obs_size_, 0.0f);
  v->counters_.assign(num_envs, 0);
  return v;
}

int VecEnv::action_dim() const {
  return action_space().kind() == learning::ActionSpace::GAUSSIAN
             ? action_space().size()
             : 1;
}

template <typename F>
absl::Status VecEnv::ForEachEnv(F&& f) {
  std::vector<absl::Status> status(envs_.size());
  arena_->arena.execute([&] {
    tbb::parallel_for(0, num_envs(), [&](int i) { status[i] = f(i); });
  });
  for (const absl::Status& s : status) RETURN_IF_ERROR(s);
  return absl::OkStatus();
}

absl::Status VecEnv::ResetAll(int stage) {
  return ForEachEnv([&](int i) -> absl::Status {
    RETURN_IF_ERROR(envs_[i]->Reset(counters_[i], stage));
    envs_[i]->Observe(obs_.data() + static_cast<size_t>(i) * obs_size_);
    return absl::OkStatus();
  });
}

absl::Status VecEnv::Step(const std::vector<float>& actions, int stage,
                          std::vector<EnvStepInfo>* infos) {
  infos->resize(envs_.size());
  const int dim = action_dim();
  return ForEachEnv([&](int i) -> absl::Status {
    (*infos)[i] = envs_[i]->Step(actions.data() + static_cast<size_t>(i) * dim);
    if ((*infos)[i].done) {
      ++counters_[i];
      RETURN_IF_ERROR(envs_[i]->Reset(counters_[i], stage));
    }
    envs_[i]->Observe(obs_.data() + static_cast<size_t>(i) * obs_size_);
    return absl::OkStatus();
  });
}

}  // namespace aio
