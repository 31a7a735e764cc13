#pragma once
// Small-sample statistics for evaluation results.
//
// A cell of an evaluation has ~100 episodes, so a rate of 0.95 is uncertain by
// several points; the intervals here say how far two rates must differ before
// the difference means anything.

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

}  // namespace aio
