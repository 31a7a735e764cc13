#pragma once
// Test helpers shared by the learned planners' unit tests (testonly): write
// a hand-built exported policy to the test's temp dir, and a planning input
// whose borrowed members (360-beam 3.5 m scan, empty 4 x 4 m costmap, empty
// path, agents) live in the fixture, subgoal (2, 0) and goal (5, 0).

#include <optional>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "core/geometry.h"
#include "core/scan.h"
#include "learning/ppo/ppo_state.pb.h"
#include "perception/costmap.h"
#include "planning/local/local_planner.h"

namespace aio {
namespace test_support {

// TEST_TMPDIR/<name>; fails the test when it cannot be written.
std::string WritePolicyToTestDir(const learning::ExportedPolicy& policy,
                                 const std::string& name);

// A 360-beam scan (angle_min 0, 1 degree apart), every range `range_m`.
Scan UniformScan(float range_m);

// Expects `status` to be an error naming `field` (e.g. "rlca.model_path")
// and the missing file `path`.
void ExpectNamesMissingModel(const absl::Status& status,
                             const std::string& field, const std::string& path);

struct LearnedPlannerInput {
  Scan scan = UniformScan(3.5f);
  Path2 path;
  std::vector<DynamicObstacle> agents;
  std::optional<Costmap> costmap;
  LocalPlanInput in;
  LearnedPlannerInput();
  // Points into this object: neither copy nor move it.
  LearnedPlannerInput(const LearnedPlannerInput&) = delete;
  LearnedPlannerInput& operator=(const LearnedPlannerInput&) = delete;
};

}  // namespace test_support
}  // namespace aio
