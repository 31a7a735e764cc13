#include "learning/ppo/running_normalizer.h"

#include <cmath>
#include <random>

#include "gtest/gtest.h"

namespace aio {
namespace {

TEST(RunningNormalizerTest, BatchedUpdatesMatchDirectMoments) {
  std::mt19937 rng(7);
  std::normal_distribution<float> a(3.0f, 2.0f), b(-1.0f, 0.5f);
  std::vector<float> all;
  RunningNormalizer n(2, 10.0);
  for (int batch : {1, 5, 17, 64, 3}) {
    std::vector<float> rows;
    for (int r = 0; r < batch; ++r) {
      rows.push_back(a(rng));
      rows.push_back(b(rng));
    }
    n.Update(rows.data(), batch);
    all.insert(all.end(), rows.begin(), rows.end());
  }
  const int count = static_cast<int>(all.size() / 2);
  ASSERT_EQ(n.count(), count);
  for (int j = 0; j < 2; ++j) {
    double mean = 0.0, var = 0.0;
    for (int r = 0; r < count; ++r) mean += all[2 * r + j];
    mean /= count;
    for (int r = 0; r < count; ++r) var += std::pow(all[2 * r + j] - mean, 2);
    var /= count;
    EXPECT_NEAR(n.mean()[j], mean, 1e-9);
    EXPECT_NEAR(n.var()[j], var, 1e-9);
  }
  const float x[2] = {static_cast<float>(n.mean()[0] + std::sqrt(n.var()[0])),
                      static_cast<float>(n.mean()[1])};
  float z[2];
  n.Normalize(x, z);
  EXPECT_NEAR(z[0], 1.0, 1e-4);
  EXPECT_NEAR(z[1], 0.0, 1e-4);
}

TEST(RunningNormalizerTest, ClipsAndDisables) {
  RunningNormalizer n(1, 2.0);
  const float data[4] = {0, 1, 0, 1};  // mean 0.5, std 0.5
  n.Update(data, 4);
  float z;
  const float far = 100.0f;
  n.Normalize(&far, &z);
  EXPECT_FLOAT_EQ(z, 2.0f);
  RunningNormalizer off(1, 0.0);
  off.Update(data, 4);
  off.Normalize(&far, &z);
  EXPECT_FLOAT_EQ(z, 100.0f);
}

TEST(RunningNormalizerTest, ProtoRoundTripAndSizeMismatch) {
  RunningNormalizer n(3, 5.0);
  const float data[6] = {1, 2, 3, 4, 5, 7};
  n.Update(data, 2);
  const learning::NormalizerState s = n.ToProto();
  absl::StatusOr<RunningNormalizer> back = RunningNormalizer::FromProto(s, 3);
  ASSERT_TRUE(back.ok()) << back.status();
  EXPECT_EQ(back->count(), 2);
  EXPECT_EQ(back->mean(), n.mean());
  EXPECT_EQ(back->var(), n.var());
  float z1[3], z2[3];
  n.Normalize(data, z1);
  back->Normalize(data, z2);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(z1[i], z2[i]);
  absl::StatusOr<RunningNormalizer> bad = RunningNormalizer::FromProto(s, 4);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("normalizer size 3"), std::string::npos)
      << bad.status();
  learning::NormalizerState neg = s;
  neg.set_var(1, -1.0);
  EXPECT_FALSE(RunningNormalizer::FromProto(neg, 3).ok());
}

}  // namespace
}  // namespace aio
