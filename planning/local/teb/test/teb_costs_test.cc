#include "planning/local/teb/teb_costs.h"

#include <cmath>
#include <random>
#include <vector>

#include "gtest/gtest.h"

namespace aio {
namespace teb {
namespace {

// Compares the analytic Jacobian with central differences (step 1e-6).
bool GradientsMatch(const ceres::CostFunction& cost,
                    std::vector<const double*> params) {
  const int nr = cost.num_residuals();
  const std::vector<int32_t>& sizes = cost.parameter_block_sizes();
  std::vector<std::vector<double>> values(params.size());
  std::vector<const double*> ptrs(params.size());
  std::vector<std::vector<double>> jac(params.size());
  std::vector<double*> jptrs(params.size());
  for (size_t b = 0; b < params.size(); ++b) {
    values[b].assign(params[b], params[b] + sizes[b]);
    ptrs[b] = values[b].data();
    jac[b].resize(nr * sizes[b]);
    jptrs[b] = jac[b].data();
  }
  std::vector<double> r(nr), rp(nr), rm(nr);
  cost.Evaluate(ptrs.data(), r.data(), jptrs.data());
  bool ok = true;
  for (size_t b = 0; b < params.size(); ++b) {
    for (int k = 0; k < sizes[b]; ++k) {
      const double h = 1e-6, x = values[b][k];
      values[b][k] = x + h;
      cost.Evaluate(ptrs.data(), rp.data(), nullptr);
      values[b][k] = x - h;
      cost.Evaluate(ptrs.data(), rm.data(), nullptr);
      values[b][k] = x;
      for (int i = 0; i < nr; ++i) {
        const double numeric = (rp[i] - rm[i]) / (2 * h);
        const double analytic = jac[b][i * sizes[b] + k];
        if (std::abs(numeric - analytic) > 1e-5 * (1.0 + std::abs(numeric))) {
          ADD_FAILURE() << "block " << b << " coord " << k << " residual " << i
                        << ": analytic " << analytic << " numeric " << numeric;
          ok = false;
        }
      }
    }
  }
  return ok;
}

// A knot (x, y, theta, u) with the interval dt to the next pose.
std::vector<double> Knot(double x, double y, double theta, double dt) {
  return {x, y, theta, LogFromInterval(dt, Limits().dt_min)};
}

StepCost::Weights UnitWeights() {
  StepCost::Weights w;
  w.v = w.w = w.nh = w.fd = w.time = w.acc_v = w.acc_w = 1.0;
  return w;
}

std::vector<double> Residuals(const StepCost& cost,
                              std::vector<const double*> knots) {
  std::vector<double> r(cost.num_residuals());
  EXPECT_TRUE(cost.Evaluate(knots.data(), r.data(), nullptr));
  return r;
}

// Residuals of the segment a -> b in dt (2-knot step, 5 shape residuals).
std::vector<double> Segment(const StepCost& cost, const double* a,
                            const double* b, double dt) {
  const std::vector<double> ka = Knot(a[0], a[1], a[2], dt);
  const std::vector<double> kb = Knot(b[0], b[1], b[2], 0.3);
  return Residuals(cost, {ka.data(), kb.data()});
}

TEST(TebCostsTest, StepJacobianMatchesNumericAtRandomKnots) {
  StepCost::Weights w = UnitWeights();
  w.length = 0.5;
  w.acc_v = 3.0;  // large enough to activate with the random steps
  ObstacleParams params;
  params.sqrt_w = 3.0;
  params.sqrt_w_inflation = 0.5;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 30; ++trial) {
    StepCost cost(Limits{}, w, 0.3, /*with_next=*/trial % 3 != 0);
    if (trial % 2 == 0) cost.SetStartVelocity({0.2, -1.0});
    if (trial % 3 == 0) cost.SetGoalVelocity({});
    cost.AddSegmentObstacle({Vec2(0.05, 0.3), 0.1, params});
    cost.AddSegmentObstacle({Vec2(-0.3, 0.0), 0.0, params});
    cost.AddPoseObstacle({Vec2(0.2, 0.1), 0.25, params});
    cost.AddViaPoint(Vec2(0.5, 0.5), 0.7);
    cost.Finalize();
    const std::vector<double> a = Knot(0.3 * u(rng), 0.3 * u(rng), 3.0 * u(rng),
                                       0.05 + 0.1 * (u(rng) + 1));
    const std::vector<double> b =
        Knot(a[0] + 0.2 * u(rng), a[1] + 0.2 * u(rng), a[2] + u(rng),
             0.05 + 0.1 * (u(rng) + 1));
    const std::vector<double> c =
        Knot(b[0] + 0.2 * u(rng), b[1] + 0.2 * u(rng), b[2] + u(rng), 0.3);
    std::vector<const double*> knots = {a.data(), b.data()};
    if (trial % 3 != 0) knots.push_back(c.data());
    EXPECT_TRUE(GradientsMatch(cost, knots)) << "trial " << trial;
  }
}

TEST(TebCostsTest, SegmentObstacleUsesDistanceToTheSegment) {
  StepCost cost(Limits{}, UnitWeights(), 0.3, false);
  ObstacleParams params;  // sqrt_w 1, min 0.3 + eps 0.1
  cost.AddSegmentObstacle({Vec2(0.5, 0.2), 0.0, params});
  cost.Finalize();
  ASSERT_EQ(cost.num_residuals(), 7);
  // The obstacle is 0.2 from the middle of the segment but 0.54 from both
  // ends: clearance 0.2 - 0.3 = -0.1, shortfall 0.5.
  const double a[3] = {0, 0, 0}, b[3] = {1.0, 0, 0};
  EXPECT_NEAR(Segment(cost, a, b, 3.0)[5], 0.5, 1e-12);
}

TEST(TebCostsTest, SegmentPenalisesVelocityOnlyOutsideLimits) {
  StepCost cost(Limits{}, UnitWeights(), 0.3, false);
  const double a[3] = {0, 0, 0};
  const double slow[3] = {0.05, 0, 0}, fast[3] = {0.2, 0, 0},
               back[3] = {-0.1, 0, 0};
  EXPECT_EQ(Segment(cost, a, slow, 0.5)[0], 0.0);  // 0.1 in [-0.05, 0.2]
  EXPECT_NEAR(Segment(cost, a, fast, 0.5)[0], 0.4 - 0.2, 1e-9);
  EXPECT_NEAR(Segment(cost, a, back, 0.5)[0], -0.2 + 0.05, 1e-9);
  EXPECT_NEAR(Segment(cost, a, back, 0.5)[3], 0.1, 1e-12);  // backwards
  EXPECT_NEAR(Segment(cost, a, fast, 0.5)[4], 0.5, 1e-9);   // time
  const double spin[3] = {0, 0, 2.0};  // 4 rad/s > 2.7 - 0.1
  EXPECT_NEAR(Segment(cost, a, spin, 0.5)[1], 4.0 - 2.6, 1e-9);
}

TEST(TebCostsTest, SegmentKinematicsZeroOnArcNonzeroSideways) {
  StepCost cost(Limits{}, UnitWeights(), 0.3, false);
  const double a[3] = {0, 0, 0};
  const double arc[3] = {std::sin(0.3), 1.0 - std::cos(0.3), 0.3};
  EXPECT_NEAR(Segment(cost, a, arc, 0.3)[2], 0.0, 1e-12);
  const double side[3] = {0.0, 0.1, 0.0};
  EXPECT_NEAR(std::abs(Segment(cost, a, side, 0.3)[2]), 0.2, 1e-12);
}

TEST(TebCostsTest, AccelerationPenalisesHardBraking) {
  StepCost cost(Limits{}, UnitWeights(), 0.3, true);
  // 2 m/s for 0.1 s, then 1 m/s: -6.7 m/s^2 < -2.4; 1 -> 2.7 rad/s.
  const std::vector<double> a = Knot(0, 0, 0, 0.1), b = Knot(0.2, 0, 0.1, 0.3),
                            c = Knot(0.5, 0, 0.9, 0.3);
  const std::vector<double> r = Residuals(cost, {a.data(), b.data(), c.data()});
  EXPECT_LT(r[5], 0.0);
  EXPECT_GT(r[6], 0.0);
  // Constant speed: no acceleration penalty.
  const std::vector<double> a2 = Knot(0, 0, 0, 0.3), b2 = Knot(0.06, 0, 0, 0.3),
                            c2 = Knot(0.12, 0, 0, 0.3);
  const std::vector<double> r2 =
      Residuals(cost, {a2.data(), b2.data(), c2.data()});
  EXPECT_EQ(r2[5], 0.0);
  EXPECT_EQ(r2[6], 0.0);
}

TEST(TebCostsTest, StartVelocityBoundsTheFirstAcceleration) {
  StepCost cost(Limits{}, UnitWeights(), 0.3, false);
  cost.SetStartVelocity({0.0, 0.0});
  cost.Finalize();
  // From rest to 0.3 m/s in 0.05 s: 6 m/s^2 > 2.4.
  const std::vector<double> a = Knot(0, 0, 0, 0.05), b = Knot(0.015, 0, 0, 0.3);
  EXPECT_NEAR(Residuals(cost, {a.data(), b.data()})[5], 6.0 - 2.4, 1e-6);
}

TEST(TebCostsTest, PoseTermsValues) {
  StepCost cost(Limits{}, UnitWeights(), 0.3, false);
  ObstacleParams params;
  params.sqrt_w = 7.0;
  params.sqrt_w_inflation = 0.3;
  cost.AddPoseObstacle({Vec2(1.0, 0.5), 0.1, params});
  cost.AddViaPoint(Vec2(2.0, 2.0), 1.5);
  cost.Finalize();
  ASSERT_EQ(cost.num_residuals(), 5 + 4);
  const std::vector<double> a = Knot(1.3, 0.9, 0.3, 0.3),
                            b = Knot(1.4, 0.9, 0.3, 0.3);
  const std::vector<double> r = Residuals(cost, {a.data(), b.data()});
  const double d = std::hypot(0.4, 0.4) - 0.1 - 0.3;
  EXPECT_NEAR(r[5], 7.0 * (0.3 + 0.1 - d), 1e-12);
  EXPECT_NEAR(r[6], 0.3 * (0.6 - d), 1e-12);
  EXPECT_NEAR(r[7], 1.5 * (1.4 - 2.0), 1e-12);
  EXPECT_NEAR(r[8], 1.5 * (0.9 - 2.0), 1e-12);
}

TEST(TebCostsTest, LogIntervalRoundTrip) {
  double dt, ddt;
  ASSERT_TRUE(IntervalFromLog(LogFromInterval(0.3, 0.01), 0.01, &dt, &ddt));
  EXPECT_NEAR(dt, 0.3, 1e-12);
  EXPECT_NEAR(ddt, 0.29 / kLogIntervalScale, 1e-12);
  ASSERT_TRUE(IntervalFromLog(-50.0, 0.01, &dt, &ddt));
  EXPECT_GT(dt, 0.01);
  EXPECT_FALSE(IntervalFromLog(1e3, 0.01, &dt, &ddt));
}

}  // namespace
}  // namespace teb
}  // namespace aio
