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

// Residuals of a SegmentCost for a -> b in dt.
std::vector<double> Segment(const SegmentCost& cost, const double* a,
                            const double* b, double dt) {
  std::vector<double> r(cost.num_residuals());
  const double* p[] = {a, b, &dt};
  cost.Evaluate(p, r.data(), nullptr);
  return r;
}

SegmentCost::Weights UnitWeights() {
  SegmentCost::Weights w;
  w.v = w.w = w.nh = w.fd = w.time = 1.0;
  return w;
}

TEST(TebCostsTest, SegmentJacobianMatchesNumericAtRandomPoses) {
  SegmentCost::Weights w = UnitWeights();
  w.length = 0.5;
  const SegmentCost cost(Limits{}, w);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    const double a[3] = {u(rng), u(rng), 3.0 * u(rng)};
    const double b[3] = {a[0] + 0.2 * u(rng), a[1] + 0.2 * u(rng),
                         a[2] + u(rng)};
    const double dt = 0.2 + 0.15 * (u(rng) + 1.0);
    EXPECT_TRUE(GradientsMatch(cost, {a, b, &dt})) << "trial " << trial;
  }
}

TEST(TebCostsTest, SegmentPenalisesVelocityOnlyOutsideLimits) {
  const SegmentCost cost(Limits{}, UnitWeights());
  const double a[3] = {0, 0, 0};
  const double slow[3] = {0.05, 0, 0}, fast[3] = {0.2, 0, 0},
               back[3] = {-0.1, 0, 0};
  EXPECT_EQ(Segment(cost, a, slow, 0.5)[0], 0.0);  // 0.1 in [-0.05, 0.2]
  EXPECT_NEAR(Segment(cost, a, fast, 0.5)[0], 0.4 * 0.99 - 0.2, 1e-3);
  EXPECT_NEAR(Segment(cost, a, back, 0.5)[0], -0.2 * 0.99 + 0.05, 1e-3);
  EXPECT_NEAR(Segment(cost, a, back, 0.5)[3], 0.1, 1e-12);  // backwards
  EXPECT_NEAR(Segment(cost, a, fast, 0.5)[4], 0.5, 1e-12);  // time
  const double spin[3] = {0, 0, 2.0};  // 4 rad/s > 2.7 - 0.1
  EXPECT_NEAR(Segment(cost, a, spin, 0.5)[1], 4.0 - 2.6, 1e-9);
}

TEST(TebCostsTest, SegmentKinematicsZeroOnArcNonzeroSideways) {
  const SegmentCost cost(Limits{}, UnitWeights());
  const double a[3] = {0, 0, 0};
  const double arc[3] = {std::sin(0.3), 1.0 - std::cos(0.3), 0.3};
  EXPECT_NEAR(Segment(cost, a, arc, 0.3)[2], 0.0, 1e-12);
  const double side[3] = {0.0, 0.1, 0.0};
  EXPECT_NEAR(std::abs(Segment(cost, a, side, 0.3)[2]), 0.2, 1e-12);
}

TEST(TebCostsTest, AccelerationJacobianMatchesNumeric) {
  const AccelerationCost cost(Limits{}, 1.0, 2.0);
  const double a[3] = {0, 0, 0}, b[3] = {0.2, 0.01, 0.1},
               c[3] = {0.5, 0.05, 0.9};
  const double dt1 = 0.1, dt2 = 0.3;
  EXPECT_TRUE(GradientsMatch(cost, {a, b, c, &dt1, &dt2}));
  double r[2];
  const double* p[] = {a, b, c, &dt1, &dt2};
  cost.Evaluate(p, r, nullptr);
  EXPECT_LT(r[0], 0.0);  // decelerating from ~2 m/s to ~1 m/s in 0.2 s
  EXPECT_GT(r[1], 0.0);  // from 1 rad/s to 2.7 rad/s
}

TEST(TebCostsTest, BoundaryAccelerationJacobianMatchesNumeric) {
  const double a[3] = {0, 0, 0.2}, b[3] = {0.3, 0.1, 0.6};
  const double dt = 0.15;
  for (bool start : {true, false}) {
    const BoundaryAccelerationCost cost(Limits{}, 1.0, 1.0, Twist{0.1, -0.5},
                                        start);
    EXPECT_TRUE(GradientsMatch(cost, {a, b, &dt})) << start;
  }
}

TEST(TebCostsTest, PoseCostValuesAndJacobian) {
  PoseCost cost(0.3);
  PoseCost::ObstacleParams params;
  params.sqrt_w = 7.0;
  params.sqrt_w_inflation = 0.3;
  cost.AddObstacle(Vec2(1.0, 0.5), 0.1, params);
  cost.AddObstacle(Vec2(1.9, 1.2), 0.0, params);
  cost.AddViaPoint(Vec2(2.0, 2.0), 1.5);
  cost.Finalize();
  ASSERT_EQ(cost.num_residuals(), 6);
  const double pose[3] = {1.4, 0.9, 0.3};
  EXPECT_TRUE(GradientsMatch(cost, {pose}));
  double r[6];
  const double* p[] = {pose};
  cost.Evaluate(p, r, nullptr);
  const double d = std::hypot(0.4, 0.4) - 0.1 - 0.3;
  EXPECT_NEAR(r[0], 7.0 * (0.3 + 0.1 - d), 1e-12);
  EXPECT_NEAR(r[1], 0.3 * (0.6 - d), 1e-12);
  EXPECT_NEAR(r[4], 1.5 * (1.4 - 2.0), 1e-12);
  PoseCost far(0.3);
  far.AddObstacle(Vec2(5.0, 5.0), 0.1, params);
  far.Finalize();
  far.Evaluate(p, r, nullptr);
  EXPECT_EQ(r[0], 0.0);
  EXPECT_EQ(r[1], 0.0);
}

TEST(TebCostsTest, IntervalManifoldStaysAboveFloor) {
  const IntervalManifold manifold(0.01);
  const double x = 0.3;
  double y, d, jac;
  for (double delta : {-10.0, -0.5, -0.01, 0.0, 0.01, 0.5, 3.0}) {
    manifold.Plus(&x, &delta, &y);
    EXPECT_GT(y, 0.01);
    manifold.Minus(&y, &x, &d);  // Minus inverts Plus
    EXPECT_NEAR(d, delta, 1e-9 * (1 + std::abs(delta)));
  }
  const double small = 1e-4;
  manifold.Plus(&x, &small, &y);
  EXPECT_NEAR(y, x + small, 1e-7);  // unit derivative at 0
  manifold.PlusJacobian(&x, &jac);
  EXPECT_EQ(jac, 1.0);
}

}  // namespace
}  // namespace teb
}  // namespace aio
