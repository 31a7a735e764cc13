#include "planning/local/teb/timed_elastic_band.h"

#include <cmath>

#include "gtest/gtest.h"

namespace aio {
namespace {

TEST(TimedElasticBandTest, InitAlongPolylineSpacesPosesAndTimes) {
  TimedElasticBand band;
  band.InitAlongPolyline({0, 0, 0}, {{1.0, 0.0}, {1.0, 1.0}}, M_PI / 2, 0.1,
                         0.5, 1.0, 0.01, 3);
  ASSERT_GE(band.size(), 19);
  EXPECT_EQ(band.Pose(0).x, 0.0);
  EXPECT_DOUBLE_EQ(band.Back().x, 1.0);
  EXPECT_DOUBLE_EQ(band.Back().y, 1.0);
  EXPECT_DOUBLE_EQ(band.Back().theta, M_PI / 2);
  for (int i = 0; i + 1 < band.size(); ++i) {
    const double d = std::hypot(band.pose(i + 1)[0] - band.pose(i)[0],
                                band.pose(i + 1)[1] - band.pose(i)[1]);
    EXPECT_LE(d, 0.1 + 1e-9);
    EXPECT_GE(band.dt(i), d / 0.5 - 1e-12);
  }
  // Total time at least the length over the speed (2 m / 0.5) plus a turn.
  EXPECT_GE(band.TotalTime(), 4.0);
}

TEST(TimedElasticBandTest, InitHasAtLeastMinSamples) {
  TimedElasticBand band;
  band.InitAlongPolyline({0, 0, 0}, {{0.05, 0.0}}, 0.0, 0.1, 0.5, 1.0, 0.01, 5);
  EXPECT_EQ(band.size(), 5);
}

TEST(TimedElasticBandTest, AutoResizeKeepsIntervalsNearReference) {
  TimedElasticBand band;
  band.InitAlongPolyline({0, 0, 0}, {{2.0, 0.0}}, 0.0, 0.5, 0.5, 1.0, 0.01, 3);
  // Intervals are 1 s; dt_ref 0.3 +- 0.1 splits them.
  const double total = band.TotalTime();
  band.AutoResize(0.3, 0.1, 3, 500);
  for (int i = 0; i + 1 < band.size(); ++i) {
    EXPECT_LE(band.dt(i), 0.4 + 1e-12);
    EXPECT_GE(band.dt(i), 0.2 - 1e-12);
  }
  EXPECT_NEAR(band.TotalTime(), total, 1e-9);
  // Short intervals merge.
  TimedElasticBand dense;
  dense.InitAlongPolyline({0, 0, 0}, {{2.0, 0.0}}, 0.0, 0.02, 0.5, 1.0, 0.01,
                          3);
  dense.AutoResize(0.3, 0.1, 3, 500);
  for (int i = 0; i + 1 < dense.size(); ++i)
    EXPECT_GE(dense.dt(i), 0.2 - 1e-12);
  EXPECT_NEAR(dense.TotalTime(), 4.0, 1e-9);
}

TEST(TimedElasticBandTest, PruneDropsPassedPoses) {
  TimedElasticBand band;
  band.InitAlongPolyline({0, 0, 0}, {{2.0, 0.0}}, 0.0, 0.1, 0.5, 1.0, 0.01, 3);
  const int n = band.size();
  ASSERT_TRUE(band.PruneToStart({0.31, 0.01, 0.0}, 3, 0.5));
  EXPECT_EQ(band.size(), n - 3);
  EXPECT_DOUBLE_EQ(band.Pose(0).x, 0.31);
  EXPECT_EQ(band.size(), static_cast<int>(band.size()));
  // Far from the band: refused, unchanged.
  EXPECT_FALSE(band.PruneToStart({0.3, 1.5, 0.0}, 3, 0.5));
  EXPECT_EQ(band.size(), n - 3);
}

TEST(TimedElasticBandTest, PruneShortensTheFirstIntervalAndDropsIdleOnes) {
  TimedElasticBand band;
  band.InitAlongPolyline({0, 0, 0}, {{2.0, 0.0}}, 0.0, 0.1, 0.5, 1.0, 0.01, 3);
  const double dt0 = band.dt(0);
  // Half-way along the first segment: half of its interval is left.
  ASSERT_TRUE(band.PruneToStart({0.05, 0.0, 0.0}, 3, 0.5));
  EXPECT_NEAR(band.dt(0), 0.5 * dt0, 1e-12);
  // A band that waits before moving: the idle interval goes.
  TimedElasticBand waiting;
  waiting.InitAlongPolyline({0, 0, 0}, {{0.0, 0.0}, {1.0, 0.0}}, 0.0, 0.1, 0.5,
                            1.0, 0.01, 3);
  waiting.Insert(1, {0.0, 0.0, 0.0}, 0.3);  // pose 1 = pose 0
  const int n = waiting.size();
  ASSERT_TRUE(waiting.PruneToStart({0.0, 0.0, 0.0}, 3, 0.5));
  EXPECT_EQ(waiting.size(), n - 1);
  EXPECT_GT(std::hypot(waiting.pose(1)[0], waiting.pose(1)[1]), 1e-3);
}

TEST(TimedElasticBandTest, AverageAngleWrapsAround) {
  EXPECT_NEAR(std::abs(AverageAngle(M_PI - 0.1, -M_PI + 0.1)), M_PI, 1e-12);
  EXPECT_NEAR(AverageAngle(0.2, 0.4), 0.3, 1e-12);
}

}  // namespace
}  // namespace aio
