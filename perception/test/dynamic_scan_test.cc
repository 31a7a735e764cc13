#include "perception/dynamic_scan.h"

#include "gtest/gtest.h"

namespace aio {
namespace {

Scan MakeScan(std::vector<float> ranges) {
  Scan s;
  s.angle_min_rad = -M_PI;
  s.angle_increment_rad = 2 * M_PI / ranges.size();
  s.range_max_m = 3.5;
  s.ranges = std::move(ranges);
  return s;
}

TEST(DynamicScanTest, KeepsBeamsTheStaticMapDoesNotExplain) {
  perception::PerceptionConfig config;  // epsilon 0.1, fill offset 1.0
  auto dyn = DynamicScan::Create(config);
  ASSERT_TRUE(dyn.ok()) << dyn.status();
  // Pedestrian at 1.2 m where the wall is 3.0 m away; sensor noise of 5 cm
  // on a wall; open space on both; a beam 0.25 m too long (a gap).
  const Scan sensor = MakeScan({1.2f, 2.05f, 3.5f, 2.25f});
  const Scan stat = MakeScan({3.0f, 2.0f, 3.5f, 2.0f});
  auto out = dyn->Compute(sensor, stat);
  ASSERT_TRUE(out.ok()) << out.status();
  ASSERT_EQ(out->size(), 4);
  EXPECT_FLOAT_EQ(out->ranges[0], 1.2f);
  EXPECT_FLOAT_EQ(out->ranges[1], 4.5f);
  EXPECT_FLOAT_EQ(out->ranges[2], 4.5f);
  EXPECT_FLOAT_EQ(out->ranges[3], 2.25f);
  EXPECT_EQ(out->range_max_m, 3.5);
  EXPECT_EQ(out->angle_min_rad, sensor.angle_min_rad);
}

TEST(DynamicScanTest, EpsilonAndFillOffsetComeFromTheConfig) {
  perception::PerceptionConfig config;
  config.set_dynamic_scan_epsilon_m(0.5);
  config.set_dynamic_fill_offset_m(0.0);
  auto dyn = DynamicScan::Create(config);
  ASSERT_TRUE(dyn.ok());
  const Scan sensor = MakeScan({1.0f, 1.0f});
  const Scan stat = MakeScan({1.4f, 1.6f});
  Scan out;
  ASSERT_TRUE(dyn->Compute(sensor, stat, &out).ok());
  EXPECT_FLOAT_EQ(out.ranges[0], 3.5f);  // 0.4 <= 0.5: explained
  EXPECT_FLOAT_EQ(out.ranges[1], 1.0f);  // 0.6 > 0.5: dynamic
}

TEST(DynamicScanTest, RejectsMismatchedLayoutsAndBadConfig) {
  auto dyn = DynamicScan::Create(perception::PerceptionConfig());
  ASSERT_TRUE(dyn.ok());
  EXPECT_FALSE(dyn->Compute(MakeScan({1, 2, 3}), MakeScan({1, 2})).ok());
  Scan shifted = MakeScan({1, 2});
  shifted.angle_min_rad += 0.1;
  EXPECT_FALSE(dyn->Compute(MakeScan({1, 2}), shifted).ok());
  perception::PerceptionConfig bad;
  bad.set_dynamic_scan_epsilon_m(-0.1);
  auto status = DynamicScan::Create(bad).status();
  EXPECT_FALSE(status.ok());
  EXPECT_NE(status.message().find("dynamic_scan_epsilon_m"), std::string::npos);
  bad = perception::PerceptionConfig();
  bad.set_dynamic_fill_offset_m(-1.0);
  EXPECT_FALSE(DynamicScan::Create(bad).ok());
}

}  // namespace
}  // namespace aio
