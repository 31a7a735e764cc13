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
