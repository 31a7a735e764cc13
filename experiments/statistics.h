#pragma once
// Small-sample statistics for evaluation results.
//
// A cell of an evaluation has ~100 episodes, so a rate of 0.95 is uncertain by
// several points; the intervals here say how far two rates must differ before
// the difference means anything.

#include <cstdint>
#include <vector>

namespace aio {

struct RateInterval {
  double lo = 0.0;
  double hi = 1.0;
};

// Wilson score interval for a binomial rate `successes / trials` at normal
// quantile `z` (default: 95% two-sided). Unlike the normal approximation it
// stays inside [0, 1] and is not degenerate at 0/n or n/n, which are common
// here (e.g. 100/100 successes). trials <= 0 (no information) gives {0, 1};
// successes is clamped to [0, trials].
RateInterval WilsonInterval(int successes, int trials,
                            double z = 1.959963984540054);

// Two-sided exact McNemar test of paired binary outcomes: `b` pairs where
// only the first succeeded, `c` where only the second did. Under the null
// the discordant pairs split 50/50, so p = min(1, 2 P[X <= min(b, c)]) for
// X ~ Binomial(b + c, 1/2). No discordant pairs gives 1.
double McNemarExactP(int b, int c);

struct MeanInterval {
  double mean = 0.0;
  double lo = 0.0;
  double hi = 0.0;
};

// Mean of `differences` (paired, first minus second) with its percentile
// bootstrap interval at `confidence`: `resamples` resamples with
// replacement, drawn from `seed` (so the same data give the same interval).
// Empty input gives all zeros.
MeanInterval PairedBootstrap(const std::vector<double>& differences,
                             uint64_t seed, int resamples = 10000,
                             double confidence = 0.95);

}  // namespace aio
