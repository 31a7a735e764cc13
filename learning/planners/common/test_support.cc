#include "learning/planners/common/test_support.h"

#include <cmath>
#include <cstdlib>

#include "core/file_io.h"
#include "gtest/gtest.h"
#include "perception/perception_config.pb.h"

namespace aio {
namespace test_support {

std::string WritePolicyToTestDir(const learning::ExportedPolicy& policy,
                                 const std::string& name) {
  const std::string path = std::string(std::getenv("TEST_TMPDIR")) + "/" + name;
  EXPECT_TRUE(WriteFileAtomic(path, policy.SerializeAsString()).ok());
  return path;
}

void ExpectNamesMissingModel(const absl::Status& status,
                             const std::string& field, const std::string& path) {
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.message().find(field), std::string::npos) << status;
  EXPECT_NE(status.message().find(path), std::string::npos) << status;
}

Scan UniformScan(float range_m) {
  Scan s;
  s.angle_increment_rad = 2 * M_PI / 360;
  s.range_max_m = 3.5;
  s.ranges.assign(360, range_m);
  return s;
}

LearnedPlannerInput::LearnedPlannerInput() {
  OccupancyGrid grid;
  grid.width = grid.height = 4;
  grid.resolution_m = 1.0;
  grid.occupied.assign(16, 0);
  costmap.emplace(*Costmap::Create(grid, perception::PerceptionConfig()));
  in.scan = &scan;
  in.global_path = &path;
  in.obstacles = &agents;
  in.costmap = &*costmap;
  in.subgoal = {2.0, 0.0, 0.0};
  in.goal = {5.0, 0.0, 0.0};
}

}  // namespace test_support
}  // namespace aio
