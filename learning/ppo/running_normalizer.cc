#include "learning/ppo/running_normalizer.h"

#include <algorithm>
#include <cmath>

#include "absl/strings/str_cat.h"

namespace aio {
namespace {
constexpr double kVarEpsilon = 1e-8;
}  // namespace

RunningNormalizer::RunningNormalizer(int dim, double clip)
    : clip_(clip), mean_(dim, 0.0), var_(dim, 1.0) {
  RefreshScale();
}

absl::StatusOr<RunningNormalizer> RunningNormalizer::FromProto(
    const learning::NormalizerState& state, int expected_dim) {
  if (state.mean_size() != expected_dim || state.var_size() != expected_dim) {
    return absl::InvalidArgumentError(
        absl::StrCat("normalizer size ", state.mean_size(), " (var ",
                     state.var_size(), ") != observation size ", expected_dim));
  }
  if (!(state.count() >= 0.0) || !(state.clip() >= 0.0)) {
    return absl::InvalidArgumentError(
        absl::StrCat("normalizer count ", state.count(), " / clip ",
                     state.clip(), ": must be >= 0"));
  }
  RunningNormalizer n(expected_dim, state.clip());
  n.count_ = state.count();
  for (int i = 0; i < expected_dim; ++i) {
    if (!(state.var(i) >= 0.0) || !std::isfinite(state.mean(i))) {
      return absl::InvalidArgumentError(
          absl::StrCat("normalizer element ", i, ": mean ", state.mean(i),
                       ", var ", state.var(i), " invalid"));
    }
    n.mean_[i] = state.mean(i);
    n.var_[i] = state.var(i);
  }
  n.RefreshScale();
  return n;
}

learning::NormalizerState RunningNormalizer::ToProto() const {
  learning::NormalizerState s;
  s.set_count(count_);
  s.set_clip(clip_);
  for (double m : mean_) s.add_mean(m);
  for (double v : var_) s.add_var(v);
  return s;
}

void RunningNormalizer::Update(const float* data, int rows) {
  if (rows <= 0) return;
  const int d = dim();
  for (int j = 0; j < d; ++j) {
    double sum = 0.0;
    for (int r = 0; r < rows; ++r) sum += data[static_cast<size_t>(r) * d + j];
    const double batch_mean = sum / rows;
    double m2 = 0.0;
    for (int r = 0; r < rows; ++r) {
      const double dx = data[static_cast<size_t>(r) * d + j] - batch_mean;
      m2 += dx * dx;
    }
    const double batch_var = m2 / rows;
    const double total = count_ + rows;
    const double delta = batch_mean - mean_[j];
    const double new_mean = mean_[j] + delta * rows / total;
    const double combined_m2 = var_[j] * count_ + batch_var * rows +
                               delta * delta * count_ * rows / total;
    mean_[j] = new_mean;
    var_[j] = combined_m2 / total;
  }
  count_ += rows;
  RefreshScale();
}

void RunningNormalizer::Normalize(const float* in, float* out) const {
  const int d = dim();
  if (clip_ <= 0.0) {
    std::copy(in, in + d, out);
    return;
  }
  const float c = static_cast<float>(clip_);
  for (int j = 0; j < d; ++j) {
    const float z = (in[j] - fmean_[j]) * inv_std_[j];
    out[j] = std::min(c, std::max(-c, z));
  }
}

void RunningNormalizer::RefreshScale() {
  const int d = dim();
  fmean_.resize(d);
  inv_std_.resize(d);
  for (int j = 0; j < d; ++j) {
    fmean_[j] = static_cast<float>(mean_[j]);
    inv_std_[j] = static_cast<float>(1.0 / std::sqrt(var_[j] + kVarEpsilon));
  }
}

}  // namespace aio
