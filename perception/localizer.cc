#include "perception/localizer.h"

#include <cmath>

#include "absl/strings/str_cat.h"

namespace aio {

absl::StatusOr<Localizer> Localizer::Create(
    const perception::PerceptionConfig& config, uint64_t seed) {
  const double m = config.localization_noise_m();
  const double rad = config.localization_noise_rad();
  if (!(m >= 0.0) || !std::isfinite(m)) {
    return absl::InvalidArgumentError(absl::StrCat(
        "perception.localization_noise_m = ", m, ": must be >= 0"));
  }
  if (!(rad >= 0.0) || !std::isfinite(rad)) {
    return absl::InvalidArgumentError(absl::StrCat(
        "perception.localization_noise_rad = ", rad, ": must be >= 0"));
  }
  return Localizer(m, rad, seed);
}

Pose2 Localizer::Localize(const Pose2& true_pose) {
  Pose2 estimate = true_pose;
  if (noise_m_ > 0.0) {
    estimate.x += noise_m_ * normal_(rng_);
    estimate.y += noise_m_ * normal_(rng_);
  }
  if (noise_rad_ > 0.0) estimate.theta += noise_rad_ * normal_(rng_);
  // WrapAngle rounds; leave headings that are already in range untouched.
  if (!(estimate.theta > -M_PI && estimate.theta <= M_PI)) {
    estimate.theta = WrapAngle(estimate.theta);
  }
  return estimate;
}

}  // namespace aio
