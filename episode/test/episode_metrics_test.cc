// The episode metrics on hand-made trajectories with known answers.

#include "episode/episode_metrics.h"

#include <cmath>
#include <limits>

#include "gtest/gtest.h"

namespace aio {
namespace {

constexpr double kDt = 0.1;

TEST(EpisodeMetricsTest, StraightLineAtConstantSpeed) {
  EpisodeMetrics m(0.3, 0.5, 0.02);
  for (int i = 0; i < 50; ++i) m.Add(kDt, Pose2{0.03 * i, 1.0, 0.0}, Twist{0.3, 0.0}, {});
  const EpisodeMetricValues v = m.Values();
  EXPECT_NEAR(v.curvature, 0.0, 1e-9);
  EXPECT_NEAR(v.roughness, 0.0, 1e-9);
  EXPECT_NEAR(v.angle_over_length_radpm, 0.0, 1e-12);
  EXPECT_NEAR(v.mean_speed_mps, 0.3, 1e-12);
  EXPECT_NEAR(v.jerk_mps3, 0.0, 1e-9);
  EXPECT_EQ(v.standstill_time_s, 0.0);
  EXPECT_EQ(v.min_pedestrian_distance_m, std::numeric_limits<double>::infinity());
}

TEST(EpisodeMetricsTest, CircleHasCurvatureOneOverRadius) {
  const double r = 2.0, step = 0.05;  // rad per sample
  EpisodeMetrics m(0.3, 0.5, 0.02);
  for (int i = 0; i < 60; ++i) {
    const double a = i * step;
    m.Add(kDt, Pose2{r * std::cos(a), r * std::sin(a), a + M_PI / 2}, Twist{0.3, 0.0}, {});
  }
  const EpisodeMetricValues v = m.Values();
  const double chord = 2 * r * std::sin(step / 2);
  EXPECT_NEAR(v.curvature, (1.0 / r) * 2 * chord, 1e-9);   // Menger 1/r, x (ab+bc)
  EXPECT_NEAR(v.roughness, std::tan(step / 2) / 2, 1e-9);  // sagitta / |ac|
  EXPECT_NEAR(v.angle_over_length_radpm, step / chord, 1e-9);
}

TEST(EpisodeMetricsTest, JerkOfACubicSpeedProfile) {
  EpisodeMetrics m(0.3, 0.5, 0.0);
  const double c = 0.001;  // s_i = c i^3: third difference 6 c per sample
  for (int i = 0; i < 10; ++i) {
    m.Add(kDt, Pose2{0.01 * i * i, 0.0, 0.0}, Twist{c * i * i * i, 0.0}, {});
  }
  EXPECT_NEAR(m.Values().jerk_mps3, 6 * c / (kDt * kDt * kDt), 1e-9);
}

TEST(EpisodeMetricsTest, PedestrianGapPersonalSpaceAndStandstill) {
  EpisodeMetrics m(0.3, 0.5, 0.02);
  DynamicObstacle person;
  person.radius = 0.25;
  // The robot waits 1 s (10 steps) with a person 1.5 m away, then the
  // person comes to 0.9 m (gap 0.35 m < 0.5) for 0.5 s.
  for (int i = 0; i < 10; ++i) {
    person.position = Vec2(1.5, 0.0);
    m.Add(kDt, Pose2{0, 0, 0}, Twist{0.0, 0.0}, {person});
  }
  for (int i = 0; i < 5; ++i) {
    person.position = Vec2(0.9, 0.0);
    m.Add(kDt, Pose2{0, 0, 0}, Twist{0.1, 0.0}, {person});
  }
  const EpisodeMetricValues v = m.Values();
  EXPECT_NEAR(v.min_pedestrian_distance_m, 0.35, 1e-12);
  EXPECT_NEAR(v.personal_space_time_s, 0.5, 1e-12);
  EXPECT_NEAR(v.standstill_time_s, 1.0, 1e-12);
  EXPECT_EQ(v.curvature, 0.0);  // standing still adds no path
  m.Reset();
  EXPECT_EQ(m.Values().personal_space_time_s, 0.0);
}

}  // namespace
}  // namespace aio
