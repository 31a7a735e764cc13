#include "experiments/statistics.h"

#include <cmath>

#include "gtest/gtest.h"

namespace aio {
namespace {

constexpr double kZ = 1.959963984540054;
constexpr double kZ2 = kZ * kZ;  // 3.841458820694...

TEST(WilsonIntervalTest, NoSuccessesStartsAtZero) {
  // p = 0: lo = 0, hi = z^2 / (n + z^2).
  const RateInterval r = WilsonInterval(0, 10);
  EXPECT_NEAR(r.lo, 0.0, 1e-6);
  EXPECT_NEAR(r.hi, kZ2 / (10 + kZ2), 1e-6);
  EXPECT_NEAR(r.hi, 0.277533, 1e-6);
}

TEST(WilsonIntervalTest, AllSuccessesEndAtOne) {
  // p = 1: lo = n / (n + z^2), hi = 1.
  const RateInterval r = WilsonInterval(10, 10);
  EXPECT_NEAR(r.lo, 0.722467, 1e-6);
  EXPECT_NEAR(r.hi, 1.0, 1e-6);
  const RateInterval big = WilsonInterval(500, 500);
  EXPECT_NEAR(big.lo, 500 / (500 + kZ2), 1e-6);
  EXPECT_NEAR(big.lo, 0.992376, 1e-6);
  EXPECT_NEAR(big.hi, 1.0, 1e-6);
}

TEST(WilsonIntervalTest, HalfIsSymmetricAboutHalf) {
  // p = 1/2: center 1/2, half width z / (1 + z^2/n) * sqrt(1/(4n) +
  // z^2/(4n^2)).
  const double half = kZ / (1 + kZ2 / 10) * std::sqrt(0.25 / 10 + kZ2 / 400);
  const RateInterval r = WilsonInterval(5, 10);
  EXPECT_NEAR(r.lo, 0.5 - half, 1e-6);
  EXPECT_NEAR(r.hi, 0.5 + half, 1e-6);
  EXPECT_NEAR(r.lo, 0.236593, 1e-6);
  EXPECT_NEAR(r.hi, 0.763407, 1e-6);
}

TEST(WilsonIntervalTest, HighRateIsAsymmetric) {
  // 98/100: center (0.98 + z^2/200) / (1 + z^2/100) = 0.962243.
  const RateInterval r = WilsonInterval(98, 100);
  EXPECT_NEAR(r.lo, 0.929988, 1e-6);
  EXPECT_NEAR(r.hi, 0.994498, 1e-6);
}

TEST(WilsonIntervalTest, OtherQuantile) {
  // z = 1 at 0/4: hi = 1 / (4 + 1).
  EXPECT_NEAR(WilsonInterval(0, 4, 1.0).hi, 0.2, 1e-12);
}

TEST(WilsonIntervalTest, NoTrialsIsUninformative) {
  const RateInterval r = WilsonInterval(0, 0);
  EXPECT_EQ(r.lo, 0.0);
  EXPECT_EQ(r.hi, 1.0);
}

TEST(WilsonIntervalTest, ClampsSuccessesToTrials) {
  const RateInterval r = WilsonInterval(12, 10);
  EXPECT_NEAR(r.lo, WilsonInterval(10, 10).lo, 1e-12);
  EXPECT_NEAR(r.hi, 1.0, 1e-12);
}

}  // namespace
}  // namespace aio

namespace aio {
namespace {

TEST(McNemarExactTest, HandComputedCases) {
  EXPECT_DOUBLE_EQ(McNemarExactP(0, 0), 1.0);
  EXPECT_NEAR(McNemarExactP(5, 0), 2.0 / 32.0, 1e-12);         // 2 * (1/2)^5
  EXPECT_NEAR(McNemarExactP(0, 5), 2.0 / 32.0, 1e-12);         // symmetric
  EXPECT_NEAR(McNemarExactP(10, 2), 2.0 * 79.0 / 4096.0, 1e-12);  // 1+12+66
  EXPECT_DOUBLE_EQ(McNemarExactP(3, 3), 1.0);                  // capped
  EXPECT_LT(McNemarExactP(40, 10), 1e-4);
}

TEST(PairedBootstrapTest, ConstantDifferencesHaveNoSpread) {
  const MeanInterval m = PairedBootstrap({0.5, 0.5, 0.5}, 1);
  EXPECT_DOUBLE_EQ(m.mean, 0.5);
  EXPECT_DOUBLE_EQ(m.lo, 0.5);
  EXPECT_DOUBLE_EQ(m.hi, 0.5);
}

TEST(PairedBootstrapTest, IntervalCoversTheMeanAndIsSeeded) {
  std::vector<double> d;
  for (int i = 0; i < 200; ++i) d.push_back(i % 2);  // mean 0.5, sd 0.5
  const MeanInterval a = PairedBootstrap(d, 7);
  const MeanInterval b = PairedBootstrap(d, 7);
  EXPECT_DOUBLE_EQ(a.mean, 0.5);
  EXPECT_LT(a.lo, 0.5);
  EXPECT_GT(a.hi, 0.5);
  // Normal approximation: 0.5 +- 1.96 * 0.5 / sqrt(200) = 0.5 +- 0.069.
  EXPECT_NEAR(a.lo, 0.431, 0.02);
  EXPECT_NEAR(a.hi, 0.569, 0.02);
  EXPECT_DOUBLE_EQ(a.lo, b.lo);
  EXPECT_DOUBLE_EQ(a.hi, b.hi);
  EXPECT_DOUBLE_EQ(PairedBootstrap({}, 1).mean, 0.0);
}

}  // namespace
}  // namespace aio
