#pragma once
// Localizer: the pose estimate the planners see. It is the simulator's true
// pose plus optional zero-mean Gaussian noise (localization_noise_m per
// axis, localization_noise_rad on the heading), drawn independently on each
// call from a generator seeded at construction, so a seeded run reproduces
// the same estimates. With zero noise the estimate is the true pose.

#include <cstdint>
#include <random>

#include "absl/status/statusor.h"
#include "core/geometry.h"
#include "perception/perception_config.pb.h"

namespace aio {

class Localizer {
 public:
  // InvalidArgument when a noise standard deviation is negative or not
  // finite.
  static absl::StatusOr<Localizer> Create(
      const perception::PerceptionConfig& config, uint64_t seed);

  // The estimate of `true_pose`; heading wrapped to (-pi, pi].
  Pose2 Localize(const Pose2& true_pose);

  // Restarts the noise sequence (e.g. per episode).
  void Reseed(uint64_t seed) {
    rng_.seed(seed);
    normal_.reset();
  }

  double noise_m() const { return noise_m_; }
  double noise_rad() const { return noise_rad_; }

 private:
  Localizer(double noise_m, double noise_rad, uint64_t seed)
      : noise_m_(noise_m), noise_rad_(noise_rad), rng_(seed) {}

  double noise_m_;
  double noise_rad_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

}  // namespace aio
