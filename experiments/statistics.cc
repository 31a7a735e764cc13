#include "experiments/statistics.h"

#include <algorithm>
#include <cmath>
#include <random>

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

double McNemarExactP(int b, int c) {
  const int n = b + c;
  if (n <= 0) return 1.0;
  const int k_max = std::min(b, c);
  // P[X <= k_max], summed in log space: n may be in the hundreds.
  double tail = 0.0;
  for (int k = 0; k <= k_max; ++k) {
    const double log_term = std::lgamma(n + 1.0) - std::lgamma(k + 1.0) -
                            std::lgamma(n - k + 1.0) - n * std::log(2.0);
    tail += std::exp(log_term);
  }
  return std::min(1.0, 2.0 * tail);
}

MeanInterval PairedBootstrap(const std::vector<double>& differences,
                             uint64_t seed, int resamples, double confidence) {
  MeanInterval out;
  if (differences.empty()) return out;
  const size_t n = differences.size();
  double sum = 0.0;
  for (double d : differences) sum += d;
  out.mean = sum / n;
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<size_t> pick(0, n - 1);
  std::vector<double> means(std::max(1, resamples));
  for (double& m : means) {
    double s = 0.0;
    for (size_t i = 0; i < n; ++i) s += differences[pick(rng)];
    m = s / n;
  }
  std::sort(means.begin(), means.end());
  const double tail = (1.0 - confidence) / 2.0;
  const auto at = [&](double q) {
    const size_t i = std::min(means.size() - 1,
                              static_cast<size_t>(q * (means.size() - 1) + 0.5));
    return means[i];
  };
  out.lo = at(tail);
  out.hi = at(1.0 - tail);
  return out;
}

}  // namespace aio
