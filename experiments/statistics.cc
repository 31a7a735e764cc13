#include "experiments/statistics.h"

#include <algorithm>
#include <cmath>

namespace aio {

RateInterval WilsonInterval(int successes, int trials, double z) {
  if (trials <= 0) return {0.0, 1.0};
  const double n = trials;
  const double p = std::clamp(successes, 0, trials) / n;
  const double z2 = z * z;
  const double denominator = 1.0 + z2 / n;
  const double center = (p + z2 / (2.0 * n)) / denominator;
  const double half_width =
      z / denominator * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n));
  // At 0/n and n/n one bound is exactly 0 or 1 in exact arithmetic; clamp so
  // rounding cannot push it outside [0, 1].
  return {std::max(0.0, center - half_width),
          std::min(1.0, center + half_width)};
}

}  // namespace aio
