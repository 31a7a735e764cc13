#include "learning/env/curriculum.h"

#include "gtest/gtest.h"

namespace aio {
namespace {

learning::CurriculumSpec ThreeStages() {
  learning::CurriculumSpec s;
  for (int n : {0, 4, 10}) s.add_stages()->set_dynamic_obstacles(n);
  s.set_window_episodes(10);
  return s;  // promote > 0.85, demote < 0.6
}

TEST(CurriculumTest, PromotesAboveAndDemotesBelowThresholdsOverFullWindow) {
  Curriculum c(ThreeStages());
  for (int i = 0; i < 9; ++i) EXPECT_EQ(c.Record(true), 0);  // window not full
  EXPECT_EQ(c.Record(true), +1);
  EXPECT_EQ(c.stage(), 1);
  EXPECT_EQ(c.window().size(), 0u);  // restarted
  // 8 of 10 = 0.8: neither above 0.85 nor below 0.6.
  for (int i = 0; i < 10; ++i) EXPECT_EQ(c.Record(i >= 2), 0);
  EXPECT_EQ(c.stage(), 1);
  // Sliding window: failures push the rate below 0.6.
  int change = 0;
  for (int i = 0; i < 10 && change == 0; ++i) change = c.Record(false);
  EXPECT_EQ(change, -1);
  EXPECT_EQ(c.stage(), 0);
}

TEST(CurriculumTest, StaysAtLastAndFirstStage) {
  learning::CurriculumSpec s = ThreeStages();
  s.set_initial_stage(2);
  Curriculum c(s);
  for (int i = 0; i < 30; ++i) EXPECT_EQ(c.Record(true), 0);
  EXPECT_EQ(c.stage(), 2);
  s.set_initial_stage(0);
  Curriculum d(s);
  for (int i = 0; i < 30; ++i) EXPECT_EQ(d.Record(false), 0);
  EXPECT_EQ(d.stage(), 0);
}

TEST(CurriculumTest, RestoreKeepsWindow) {
  Curriculum c(ThreeStages());
  c.Restore(1, {1, 1, 1, 1, 1, 1, 1, 1, 1});
  EXPECT_EQ(c.stage(), 1);
  EXPECT_EQ(c.Record(true), +1);
  EXPECT_EQ(c.stage(), 2);
}

TEST(CurriculumTest, ValidateNamesBadFields) {
  learning::CurriculumSpec s = ThreeStages();
  s.set_demote_success_rate(0.9);
  EXPECT_FALSE(Curriculum::Validate(s).ok());
  s = ThreeStages();
  s.set_initial_stage(3);
  const absl::Status st = Curriculum::Validate(s);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.message().find("initial_stage = 3"), std::string::npos) << st;
  s = ThreeStages();
  s.mutable_stages(1)->set_map_difficulty(2.0);
  EXPECT_FALSE(Curriculum::Validate(s).ok());
}

TEST(CurriculumTest, ApplyStageOverridesWorld) {
  proto::ExperimentSpec base;
  base.mutable_obstacles()->set_count(3);
  base.add_worlds()->mutable_outdoor();
  base.add_worlds()->mutable_indoor();
  learning::CurriculumSpec s = ThreeStages();
  s.mutable_stages(2)->set_map_difficulty(0.5);
  s.mutable_stages(2)->set_static_obstacles(12);
  const proto::ExperimentSpec out = ApplyStage(base, s, 2);
  EXPECT_EQ(out.obstacles().count(), 10);
  EXPECT_EQ(out.worlds(0).difficulty(), 0.5);
  EXPECT_EQ(out.worlds(1).difficulty(), 0.5);
  EXPECT_EQ(out.worlds(0).outdoor().obstacles_easy(), 12);
  EXPECT_EQ(out.worlds(0).outdoor().obstacles_hard(), 12);
  EXPECT_EQ(ApplyStage(base, s, 0).worlds(0).difficulty(), 0.0);
}

}  // namespace
}  // namespace aio
