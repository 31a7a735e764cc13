// The shipped DRL models (learning/models/drl/drl_policy.pb, written before
// scan_history_frames / nearest_agents existed, and drl_crowd_policy.pb,
// fine-tuned from it) resolve to the same observation: one 360-beam scan +
// subgoal + last command, and the observation agent_io builds for them is
// exactly that vector.
#include <cmath>

#include "gtest/gtest.h"
#include "learning/env/agent_io.h"
#include "learning/ppo/policy_model.h"

namespace aio {
namespace {

class DrlModelCompatTest : public testing::TestWithParam<const char*> {};

TEST_P(DrlModelCompatTest, ShippedModelLayoutAndObservationUnchanged) {
  auto model = PolicyModel::Load(GetParam());
  ASSERT_TRUE(model.ok()) << model.status();
  const learning::ObservationSpec& spec = model->observation_spec();
  EXPECT_EQ(spec.scan_history_frames(), 1);
  EXPECT_EQ(spec.nearest_agents(), 0);
  EXPECT_TRUE(CheckModelLayout(spec, model->layout()).ok());
  ASSERT_EQ(model->layout().scan_sizes_size(), 1);
  EXPECT_EQ(model->layout().scan_sizes(0), 360);
  EXPECT_EQ(model->layout().feature_size(), 4);
  Scan scan;
  scan.range_max_m = 3.5;
  scan.ranges.assign(360, 3.5f);
  for (int i = 0; i < 40; ++i) scan.ranges[i] = 1.0f + 0.01f * i;
  LocalObservationInput in;
  in.scan = &scan;
  in.pose = {2.0, 1.0, 0.3};
  in.subgoal = Vec2(4.0, 2.0);
  in.last_command = {0.2, 0.5};
  RobotModel robot;
  std::vector<float> obs(364), expect(364);
  BuildLocalObservation(spec, model->layout(), robot, in, obs.data());
  // The pre-extension layout, built by hand.
  for (int i = 0; i < 360; ++i) expect[i] = scan.ranges[i];
  expect[360] = static_cast<float>(std::hypot(2.0, 1.0));
  expect[361] = static_cast<float>(std::atan2(1.0, 2.0) - 0.3);
  expect[362] = static_cast<float>(0.2 / 0.3);
  expect[363] = static_cast<float>(0.5 / 2.7);
  for (int i = 0; i < 364; ++i) EXPECT_FLOAT_EQ(obs[i], expect[i]) << i;
  float a[2], b[2];
  model->Act(obs.data(), a);
  model->Act(expect.data(), b);
  EXPECT_EQ(a[0], b[0]);
  EXPECT_EQ(a[1], b[1]);
}

INSTANTIATE_TEST_SUITE_P(ShippedModels, DrlModelCompatTest,
                         testing::Values("learning/models/drl/drl_policy.pb",
                                         "learning/models/drl/drl_crowd_policy.pb"));

}  // namespace
}  // namespace aio
