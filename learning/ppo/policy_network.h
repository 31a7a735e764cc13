#pragma once
// The actor-critic network of every PPO agent here, built from a
// NetworkSpec: one Conv1d branch per scan of the observation (ReLU after
// every layer, flatten, linear + ReLU), concatenated with the plain
// features, then separate policy and value MLPs (ReLU). The policy output
// is categorical logits or a diagonal-Gaussian mean (with a free
// state-independent log std).
//
// Parameter names (named_parameters()) are the export format's names too:
//   branch<b>.<2*i>.weight / .bias   conv layer i of branch b
//   branch<b>.<2*n+1>.weight / .bias  linear after the n conv layers
//   policy_mlp.<2*j>.weight / .bias, policy_out.weight / .bias, log_std
//   value_mlp.<2*j>..., value_out...
// Includes <torch/torch.h>: include only from the few torch .cc files.

#include <torch/torch.h>

#include <vector>

#include "absl/status/status.h"
#include "learning/ppo/ppo_state.pb.h"
#include "learning/train_spec.pb.h"

namespace aio {

struct PolicyOutput {
  torch::Tensor head;   // [B, n] logits or Gaussian mean
  torch::Tensor value;  // [B]
};

// Total length of an observation with this layout.
int ObservationSize(const learning::ObservationLayout& layout);
// Hidden widths with the (128, 128) default applied.
std::vector<int> HiddenSizes(const google::protobuf::RepeatedField<int32_t>& h);
// Output length of each conv stack and InvalidArgument when a branch does not
// fit its scan (kernel longer than the input) or counts mismatch.
absl::Status ValidateNetwork(const learning::NetworkSpec& spec,
                             const learning::ObservationLayout& layout,
                             const learning::ActionSpace& action);

class PolicyNetImpl : public torch::nn::Module {
 public:
  // Requires ValidateNetwork(...) to be OK.
  PolicyNetImpl(const learning::NetworkSpec& spec,
                const learning::ObservationLayout& layout,
                const learning::ActionSpace& action, double initial_log_std);

  // obs: [B, ObservationSize(layout)], already normalized.
  PolicyOutput forward(const torch::Tensor& obs);

  torch::Tensor log_std;  // [n], Gaussian only; undefined otherwise

 private:
  torch::Tensor Features(const torch::Tensor& obs);

  learning::ObservationLayout layout_;
  std::vector<torch::nn::Sequential> branches_;
  torch::nn::Sequential policy_mlp_{nullptr}, value_mlp_{nullptr};
  torch::nn::Linear policy_out_{nullptr}, value_out_{nullptr};
};
TORCH_MODULE(PolicyNet);

// log pi(a|s) per sample ([B]); categorical actions hold the index.
torch::Tensor ActionLogProb(const learning::ActionSpace& action,
                            const PolicyOutput& out,
                            const torch::Tensor& log_std,
                            const torch::Tensor& actions);
// Entropy per sample ([B]).
torch::Tensor ActionEntropy(const learning::ActionSpace& action,
                            const PolicyOutput& out,
                            const torch::Tensor& log_std);

// -mean(min(r A, clip(r, 1-eps, 1+eps) A)), r = exp(new - old).
torch::Tensor ClippedSurrogateLoss(const torch::Tensor& new_log_prob,
                                   const torch::Tensor& old_log_prob,
                                   const torch::Tensor& advantages,
                                   double clip_range);
// mean((v - R)^2) (the 0.5 factor lives in value_coef, as in SB3).
torch::Tensor ValueLoss(const torch::Tensor& values,
                        const torch::Tensor& returns);

}  // namespace aio
