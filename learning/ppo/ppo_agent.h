#pragma once
// A PPO agent (Schulman et al. 2017) on libtorch: the actor-critic network,
// Adam, the running observation normalizer and the sampling RNG. The header
// is torch-free (pimpl), so trainers and tools that include it compile fast.
//
// Contract:
//  - Create validates the spec, layout and action space (InvalidArgument
//    naming the field) and seeds torch's initialization and the agent's RNG
//    from `seed`; the same seed gives the same agent.
//  - Act: raw observations in, normalized observations, actions, log
//    probabilities and values out. Categorical actions are stored as the
//    index in a float. Runs torch on one thread.
//  - Update: GAE, then `epochs` passes of shuffled minibatches of the
//    clipped-surrogate + value + entropy loss, global grad-norm clipping and
//    Adam. Runs torch on `update_threads`.
//  - SaveCheckpoint writes one file atomically (temp + rename).
//    LoadCheckpoint checks the header first: DataLoss for a corrupt or
//    truncated file, FailedPrecondition naming what differs for a checkpoint
//    of another shape (e.g. "observation size 362 != 364"). No exception
//    crosses this API.

#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "learning/ppo/ppo_state.pb.h"
#include "learning/ppo/running_normalizer.h"
#include "learning/train_spec.pb.h"

namespace aio {

// One rollout, step-major ([t * num_envs + e]).
struct Rollout {
  int num_steps = 0;
  int num_envs = 0;
  std::vector<float> observations;   // normalized, [T*N][obs_size]
  std::vector<float> actions;        // [T*N][action_dim]
  std::vector<float> log_probs;      // [T*N]
  std::vector<float> values;         // [T*N]
  std::vector<float> rewards;        // [T*N]
  std::vector<unsigned char> dones;  // [T*N]; episode ended with this step

  void Resize(int steps, int envs, int obs_size, int action_dim);
};

struct ActOutput {
  std::vector<float> normalized;  // [B][obs_size]
  std::vector<float> actions;     // [B][action_dim]
  std::vector<float> log_probs;   // [B]
  std::vector<float> values;      // [B]
};

struct UpdateStats {
  double policy_loss = 0.0;
  double value_loss = 0.0;
  double entropy = 0.0;
  double approx_kl = 0.0;
  double clip_fraction = 0.0;
  double explained_variance = 0.0;
  double grad_norm = 0.0;  // before clipping, mean over minibatches
};

// Behaviour cloning of a categorical policy (Imitate).
struct ImitationStats {
  double loss = 0.0;        // mean cross-entropy over the last epoch
  double accuracy = 0.0;    // argmax == label on the data, after training
};

class PpoAgent {
 public:
  static absl::StatusOr<std::unique_ptr<PpoAgent>> Create(
      const learning::PpoSpec& ppo, const learning::NetworkSpec& network,
      const learning::ObservationLayout& layout,
      const learning::ActionSpace& action, uint64_t seed, int update_threads);
  ~PpoAgent();

  int observation_size() const;
  // Floats per action: the Gaussian's dimension, 1 for categorical.
  int action_dim() const;
  const learning::ObservationLayout& layout() const;
  const learning::ActionSpace& action_space() const;
  const RunningNormalizer& normalizer() const;

  // `batch` raw observations (row-major). With update_normalizer the
  // running statistics absorb them first. deterministic: mean / argmax.
  void Act(const std::vector<float>& raw, int batch, bool deterministic,
           bool update_normalizer, ActOutput* out);
  // V(s) of raw observations (normalized with the current statistics).
  std::vector<float> Values(const std::vector<float>& raw, int batch);

  // value_only: only the value network (value_mlp, value_out) learns --
  // warming up a fresh critic under a warm-started policy, which stays as
  // it is (the shared scan branches included).
  UpdateStats Update(const Rollout& rollout,
                     const std::vector<float>& last_values,
                     bool value_only = false);

  // Supervised learning from a teacher (DAgger, behaviour cloning): `epochs`
  // passes of shuffled minibatches of the cross-entropy between the policy
  // and the labels (a categorical action per observation) over `raw`
  // observations normalized with the current statistics (not updated), with
  // an Adam of its own at `learning_rate`, the PPO spec's gradient clip.
  // Only the policy path learns; the value head is left to PPO. Requires a
  // categorical action space (the trainer checks) and labels in range.
  ImitationStats Imitate(const std::vector<float>& raw,
                         const std::vector<int>& labels, int epochs,
                         int minibatch_size, double learning_rate);

  absl::Status SaveCheckpoint(const std::string& path,
                              const learning::TrainerState& state) const;
  absl::StatusOr<learning::TrainerState> LoadCheckpoint(
      const std::string& path);

  // The policy path and normalizer, for PolicyModel (torch-free).
  learning::ExportedPolicy ExportPolicy() const;
  // Warm start from an exported policy: the policy path (scan branches,
  // policy MLP and head, the Gaussian's log std) and the observation
  // normalizer; the value network keeps its initialization and Adam starts
  // afresh. FailedPrecondition naming the first difference when the
  // policy's observation, action or network is not this agent's, or a
  // tensor is missing or of another shape.
  absl::Status LoadPolicyWeights(const learning::ExportedPolicy& policy);

  std::mt19937_64& rng();

 private:
  struct Impl;
  explicit PpoAgent(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// Reads only the header of a checkpoint (DataLoss when corrupt).
absl::StatusOr<learning::CheckpointHeader> ReadCheckpointHeader(
    const std::string& path);

// FailedPrecondition naming the first difference between what a checkpoint
// holds and what the caller expects; OK when they match.
absl::Status CheckCompatible(const learning::ObservationLayout& have_layout,
                             const learning::ActionSpace& have_action,
                             const learning::NetworkSpec& have_network,
                             const learning::ObservationLayout& want_layout,
                             const learning::ActionSpace& want_action,
                             const learning::NetworkSpec& want_network);

}  // namespace aio
