#include "learning/ppo/gae.h"

#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace aio {
namespace {

using ::testing::FloatNear;
using ::testing::Pointwise;

// Two envs, three steps, gamma = lambda = 0.5, worked out by hand:
// env 0 runs through; env 1's episode ends with step 1.
TEST(GaeTest, MatchesHandComputedCase) {
  // Step-major: [t0e0, t0e1, t1e0, t1e1, t2e0, t2e1].
  const std::vector<float> rewards = {1, 1, 2, 2, 3, 3};
  const std::vector<float> values = {0.5, 0.5, 1.0, 1.0, 1.5, 1.5};
  const std::vector<unsigned char> dones = {0, 0, 0, 1, 0, 0};
  const std::vector<float> last = {2.0, 2.0};
  const GaeResult r = ComputeGae(rewards, values, dones, last, 3, 2, 0.5, 0.5);
  // env 0: delta2 = 3 + .5*2 - 1.5 = 2.5; delta1 = 2 + .5*1.5 - 1 = 1.75,
  //   A1 = 1.75 + .25*2.5 = 2.375; delta0 = 1 + .5 - .5 = 1, A0 = 1.59375.
  // env 1: A2 = 2.5; A1 = 2 - 1 = 1 (terminal); A0 = 1 + .25*1 = 1.25.
  const std::vector<float> adv = {1.59375, 1.25, 2.375, 1.0, 2.5, 2.5};
  EXPECT_THAT(r.advantages, Pointwise(FloatNear(1e-6), adv));
  std::vector<float> ret(6);
  for (int i = 0; i < 6; ++i) ret[i] = adv[i] + values[i];
  EXPECT_THAT(r.returns, Pointwise(FloatNear(1e-6), ret));
}

TEST(GaeTest, LambdaOneGivesDiscountedReturnMinusValue) {
  const std::vector<float> rewards = {1, 0, 0, 1};
  const std::vector<float> values = {0.3f, -0.2f, 0.7f, 0.1f};
  const std::vector<unsigned char> dones = {0, 0, 0, 0};
  const GaeResult r =
      ComputeGae(rewards, values, dones, {0.5f}, 4, 1, 0.9, 1.0);
  // Monte-Carlo return with bootstrap: G0 = 1 + .9^3 * 1 + .9^4 * .5.
  const double g0 = 1 + 0.729 + 0.6561 * 0.5;
  EXPECT_NEAR(r.returns[0], g0, 1e-5);
  EXPECT_NEAR(r.advantages[0], g0 - 0.3, 1e-5);
}

TEST(GaeTest, LambdaZeroIsOneStepTdError) {
  const std::vector<float> rewards = {1, 2};
  const std::vector<float> values = {0.5, 0.25};
  const GaeResult r =
      ComputeGae(rewards, values, {0, 0}, {4.0f}, 2, 1, 0.5, 0.0);
  EXPECT_NEAR(r.advantages[0], 1 + 0.5 * 0.25 - 0.5, 1e-6);
  EXPECT_NEAR(r.advantages[1], 2 + 0.5 * 4.0 - 0.25, 1e-6);
}

}  // namespace
}  // namespace aio
