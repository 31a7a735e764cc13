#pragma once
// Torch-free inference of an exported PPO policy (ExportedPolicy, written by
// PpoAgent::ExportPolicy): the running normalizer, the Conv1d scan branches,
// the policy MLP and the head, evaluated with plain C++ loops (channels-last
// im2col-free convolution, runtime-dispatched AVX2 kernels). Used by the
// learned planners, which therefore load no torch at all.
//
// Contract:
//  - FromProto / Load check the format version, the network against the
//    observation layout, and every parameter's shape; InvalidArgument names
//    the parameter and both shapes. Load: NotFound / DataLoss for the file.
//  - Act() is deterministic (Gaussian mean or categorical argmax) and
//    matches the torch network to float rounding. Not thread-safe (uses
//    scratch buffers): one model per planner instance.

#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "learning/ppo/ppo_state.pb.h"
#include "learning/ppo/running_normalizer.h"

namespace aio {

// Reads a binary ExportedPolicy file: NotFound / DataLoss naming the file.
absl::StatusOr<learning::ExportedPolicy> ReadExportedPolicy(
    const std::string& path);

class PolicyModel {
 public:
  static absl::StatusOr<PolicyModel> FromProto(
      const learning::ExportedPolicy& policy);
  // Reads a binary ExportedPolicy file.
  static absl::StatusOr<PolicyModel> Load(const std::string& path);

  int observation_size() const { return obs_size_; }
  const learning::ActionSpace& action_space() const { return action_; }
  const learning::ObservationLayout& layout() const { return layout_; }
  // The training environment's observation spec and provenance, as stored
  // by the trainer (defaults when the file has none).
  const learning::ObservationSpec& observation_spec() const {
    return obs_spec_;
  }
  const std::string& trained_by() const { return trained_by_; }
  // A switch policy's candidate labels (action index order); else empty.
  const std::vector<std::string>& candidates() const { return candidates_; }

  // raw: observation_size() floats. Returns the head: the Gaussian mean
  // (action size floats) or the logits (one per choice).
  const std::vector<float>& Head(const float* raw);
  // Deterministic action into `action` (Gaussian: mean; categorical: the
  // argmax index as a float). Returns the number of floats written.
  int Act(const float* raw, float* action);

 private:
  // y = W x + b with W stored transposed ([in][out]), optional ReLU.
  struct Dense {
    int in = 0, out = 0;
    bool relu = true;
    std::vector<float> wt, b;
  };
  struct Conv {
    int in_ch = 0, out_ch = 0, kernel = 0, stride = 0, in_len = 0, out_len = 0;
    std::vector<float> wt, b;  // wt: [(k * in_ch + c)][out]
  };
  struct Branch {
    std::vector<Conv> convs;
    Dense linear;  // over the channels-last flattened conv output
  };

  PolicyModel() : normalizer_(0, 0.0) {}
  void RunBranch(const Branch& br, const float* scan, float* out);

  learning::ObservationLayout layout_;
  learning::ActionSpace action_;
  learning::ObservationSpec obs_spec_;
  std::string trained_by_;
  std::vector<std::string> candidates_;
  int obs_size_ = 0;
  RunningNormalizer normalizer_;
  std::vector<Branch> branches_;
  std::vector<Dense> mlp_;  // hidden layers, then the head (no ReLU)
  std::vector<float> norm_, feat_, buf_a_, buf_b_, head_;
};

}  // namespace aio
