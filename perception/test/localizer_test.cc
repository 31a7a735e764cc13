#include "perception/localizer.h"

#include <cmath>

#include "gtest/gtest.h"

namespace aio {
namespace {

TEST(LocalizerTest, ZeroNoiseReturnsTheTruePose) {
  auto loc = Localizer::Create(perception::PerceptionConfig(), 5);
  ASSERT_TRUE(loc.ok());
  const Pose2 p = loc->Localize(Pose2{1.5, -2.0, 0.7});
  EXPECT_EQ(p.x, 1.5);
  EXPECT_EQ(p.y, -2.0);
  EXPECT_EQ(p.theta, 0.7);
  // Headings are wrapped.
  EXPECT_NEAR(loc->Localize(Pose2{0, 0, 3 * M_PI}).theta, M_PI, 1e-12);
}

TEST(LocalizerTest, NoiseHasTheConfiguredStatistics) {
  perception::PerceptionConfig config;
  config.set_localization_noise_m(0.05);
  config.set_localization_noise_rad(0.02);
  auto loc = Localizer::Create(config, 42);
  ASSERT_TRUE(loc.ok());
  const Pose2 truth{3.0, 4.0, 1.0};
  const int n = 20000;
  double sx = 0, sy = 0, st = 0, sxx = 0, syy = 0, stt = 0;
  for (int i = 0; i < n; ++i) {
    const Pose2 p = loc->Localize(truth);
    const double ex = p.x - truth.x, ey = p.y - truth.y,
                 et = p.theta - truth.theta;
    sx += ex, sy += ey, st += et;
    sxx += ex * ex, syy += ey * ey, stt += et * et;
  }
  // Standard errors of the mean are ~0.00035 m; of the stddev ~0.5%.
  EXPECT_NEAR(sx / n, 0.0, 0.002);
  EXPECT_NEAR(sy / n, 0.0, 0.002);
  EXPECT_NEAR(st / n, 0.0, 0.001);
  EXPECT_NEAR(std::sqrt(sxx / n), 0.05, 0.002);
  EXPECT_NEAR(std::sqrt(syy / n), 0.05, 0.002);
  EXPECT_NEAR(std::sqrt(stt / n), 0.02, 0.001);
}

TEST(LocalizerTest, SeedDeterminesTheSequence) {
  perception::PerceptionConfig config;
  config.set_localization_noise_m(0.1);
  config.set_localization_noise_rad(0.1);
  auto a = Localizer::Create(config, 7);
  auto b = Localizer::Create(config, 7);
  auto c = Localizer::Create(config, 8);
  ASSERT_TRUE(a.ok() && b.ok() && c.ok());
  bool any_differs = false;
  std::vector<Pose2> first;
  for (int i = 0; i < 10; ++i) {
    const Pose2 pa = a->Localize(Pose2{}), pb = b->Localize(Pose2{}),
                pc = c->Localize(Pose2{});
    EXPECT_EQ(pa.x, pb.x);
    EXPECT_EQ(pa.theta, pb.theta);
    any_differs |= pa.x != pc.x;
    first.push_back(pa);
  }
  EXPECT_TRUE(any_differs);
  a->Reseed(7);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(a->Localize(Pose2{}).y, first[i].y);
}

TEST(LocalizerTest, RejectsNegativeNoise) {
  perception::PerceptionConfig config;
  config.set_localization_noise_m(-0.1);
  auto status = Localizer::Create(config, 1).status();
  EXPECT_FALSE(status.ok());
  EXPECT_NE(status.message().find("localization_noise_m"), std::string::npos);
  config = perception::PerceptionConfig();
  config.set_localization_noise_rad(-1);
  EXPECT_FALSE(Localizer::Create(config, 1).ok());
}

}  // namespace
}  // namespace aio
