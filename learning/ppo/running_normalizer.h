#pragma once
// Running observation normalization: per-element mean and population
// variance merged batch by batch (Chan et al.'s parallel Welford update),
// normalized value = clip((x - mean) / sqrt(var + 1e-8), -clip, clip).
// A clip of 0 disables normalization (Normalize copies).
//
// The state round-trips through NormalizerState (saved in checkpoints and
// exported policies). FromProto returns InvalidArgument when the sizes do
// not match or a variance is negative.

#include <vector>

#include "absl/status/statusor.h"
#include "learning/ppo/ppo_state.pb.h"

namespace aio {

class RunningNormalizer {
 public:
  RunningNormalizer(int dim, double clip);

  static absl::StatusOr<RunningNormalizer> FromProto(
      const learning::NormalizerState& state, int expected_dim);
  learning::NormalizerState ToProto() const;

  // Merges `rows` observations of dim() floats each (row-major).
  void Update(const float* data, int rows);
  // Writes dim() normalized floats to `out` (may alias `in`).
  void Normalize(const float* in, float* out) const;

  int dim() const { return static_cast<int>(mean_.size()); }
  double count() const { return count_; }
  double clip() const { return clip_; }
  const std::vector<double>& mean() const { return mean_; }
  const std::vector<double>& var() const { return var_; }

 private:
  void RefreshScale();

  double count_ = 0.0;
  double clip_ = 10.0;
  std::vector<double> mean_;
  std::vector<double> var_;
  std::vector<float> fmean_;    // cached float mean
  std::vector<float> inv_std_;  // cached 1 / sqrt(var + eps)
};

}  // namespace aio
