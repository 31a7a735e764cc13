// PPO loss math and the network built from a spec.
#include <torch/torch.h>

#include <cmath>

#include "gtest/gtest.h"
#include "learning/ppo/policy_network.h"

namespace aio {
namespace {

TEST(ClippedSurrogateTest, MatchesHandComputedValues) {
  // ratios exp(d): 1.5, 0.5, 1.1, 0.9; clip 0.2; advantages +1, +1, -2, -2.
  const torch::Tensor old_lp = torch::zeros({4});
  const torch::Tensor new_lp =
      torch::log(torch::tensor({1.5f, 0.5f, 1.1f, 0.9f}));
  const torch::Tensor adv = torch::tensor({1.0f, 1.0f, -2.0f, -2.0f});
  // min(r A, clip(r) A) per sample: 1.2 (clipped at 1.2), 0.5 (unclipped
  // 0.5 < 0.8), -2.2 (1.1 is inside the range), -1.8 (0.9 inside too).
  const double expected = -(1.2 + 0.5 - 2.2 - 1.8) / 4.0;
  EXPECT_NEAR(ClippedSurrogateLoss(new_lp, old_lp, adv, 0.2).item<double>(),
              expected, 1e-6);
}

TEST(ClippedSurrogateTest, NoGradientThroughClippedSamples) {
  torch::Tensor new_lp =
      torch::log(torch::tensor({1.5f, 1.1f})).requires_grad_();
  const torch::Tensor adv = torch::tensor({1.0f, 1.0f});
  ClippedSurrogateLoss(new_lp, torch::zeros({2}), adv, 0.2).backward();
  // d/dlp of -mean(r A) = -r A / 2 for the unclipped sample only.
  EXPECT_NEAR(new_lp.grad()[0].item<double>(), 0.0, 1e-7);
  EXPECT_NEAR(new_lp.grad()[1].item<double>(), -1.1 / 2.0, 1e-6);
}

TEST(ValueLossTest, IsMeanSquaredError) {
  EXPECT_NEAR(
      ValueLoss(torch::tensor({1.0f, 2.0f}), torch::tensor({0.0f, 4.0f}))
          .item<double>(),
      (1.0 + 4.0) / 2.0, 1e-6);
}

TEST(DistributionTest, GaussianLogProbAndEntropy) {
  learning::ActionSpace a;
  a.set_kind(learning::ActionSpace::GAUSSIAN);
  a.set_size(2);
  PolicyOutput out;
  out.head = torch::tensor({{0.0f, 1.0f}});
  const torch::Tensor log_std = torch::tensor({0.0f, std::log(2.0f)});
  const torch::Tensor act = torch::tensor({{1.0f, 2.0f}});
  // N(1; 0, 1) * N(2; 1, 2): -0.5 - log(2pi)/2 + (-0.125 - log 2 - log(2pi)/2).
  const double expected = -0.5 - 0.125 - std::log(2.0) - std::log(2.0 * M_PI);
  EXPECT_NEAR(ActionLogProb(a, out, log_std, act).item<double>(), expected,
              1e-5);
  const double h = 2 * (0.5 + 0.5 * std::log(2 * M_PI)) + std::log(2.0);
  EXPECT_NEAR(ActionEntropy(a, out, log_std).item<double>(), h, 1e-5);
}

TEST(DistributionTest, CategoricalLogProbAndEntropy) {
  learning::ActionSpace a;
  a.set_kind(learning::ActionSpace::CATEGORICAL);
  a.set_size(4);
  PolicyOutput out;
  out.head = torch::tensor(
      {{0.0f, 0.0f, 0.0f, 0.0f}, {std::log(3.0f), 0.0f, 0.0f, 0.0f}});
  const torch::Tensor lp =
      ActionLogProb(a, out, torch::Tensor(), torch::tensor({2.0f, 0.0f}));
  EXPECT_NEAR(lp[0].item<double>(), std::log(0.25), 1e-6);
  EXPECT_NEAR(lp[1].item<double>(), std::log(0.5), 1e-6);
  const torch::Tensor h = ActionEntropy(a, out, torch::Tensor());
  EXPECT_NEAR(h[0].item<double>(), std::log(4.0), 1e-6);
  EXPECT_NEAR(h[1].item<double>(),
              -(0.5 * std::log(0.5) + 3 * (1.0 / 6) * std::log(1.0 / 6)), 1e-6);
}

learning::NetworkSpec TwoBranchSpec() {
  learning::NetworkSpec spec;
  for (int b = 0; b < 2; ++b) {
    auto* br = spec.add_scan_branches();
    auto* c1 = br->add_conv();
    c1->set_channels(8), c1->set_kernel(8), c1->set_stride(4);
    auto* c2 = br->add_conv();
    c2->set_channels(16), c2->set_kernel(4), c2->set_stride(2);
    br->set_output_size(32);
  }
  return spec;
}

TEST(PolicyNetTest, BuildsSwitchShapedNetworkFromSpec) {
  learning::ObservationLayout layout;
  layout.add_scan_sizes(360);
  layout.add_scan_sizes(360);
  layout.set_feature_size(4);
  learning::ActionSpace a;
  a.set_kind(learning::ActionSpace::CATEGORICAL);
  a.set_size(3);
  const learning::NetworkSpec spec = TwoBranchSpec();
  ASSERT_TRUE(ValidateNetwork(spec, layout, a).ok());
  PolicyNet net(spec, layout, a, 0.0);
  const PolicyOutput out = net->forward(torch::randn({5, 724}));
  EXPECT_EQ(out.head.sizes(), (std::vector<int64_t>{5, 3}));
  EXPECT_EQ(out.value.sizes(), (std::vector<int64_t>{5}));
  // Conv lengths: (360-8)/4+1 = 89, (89-4)/2+1 = 43 -> linear 16*43 -> 32.
  bool found = false;
  for (const auto& p : net->named_parameters()) {
    if (p.key() == "branch1.5.weight") {
      found = true;
      EXPECT_EQ(p.value().sizes(), (std::vector<int64_t>{32, 16 * 43}));
    }
  }
  EXPECT_TRUE(found);
}

TEST(PolicyNetTest, RejectsKernelLongerThanScan) {
  learning::ObservationLayout layout;
  layout.add_scan_sizes(6);
  layout.add_scan_sizes(360);
  learning::ActionSpace a;
  a.set_kind(learning::ActionSpace::GAUSSIAN);
  a.set_size(2);
  const absl::Status s = ValidateNetwork(TwoBranchSpec(), layout, a);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("input length 6"), std::string::npos) << s;
}

}  // namespace
}  // namespace aio
