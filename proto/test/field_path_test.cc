#include "proto/field_path.h"

#include <string>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "proto/experiment_spec.pb.h"
#include "proto/text_spec.h"

namespace aio {
namespace {

using ::testing::HasSubstr;

proto::ExperimentSpec Base() {
  proto::ExperimentSpec spec;
  EXPECT_TRUE(ParseTextSpec(R"pb(
    name: "base"
    worlds { arena_scenario { json_path: "a.json" } }
    worlds { arena_scenario { json_path: "b.json" } }
    planners { teb { evasion { horizon_s: 5 } } }
    planners { mpc {} }
  )pb", "base", &spec).ok());
  return spec;
}

TEST(FieldPathTest, SetsNestedScalarsCreatingMessages) {
  proto::ExperimentSpec spec = Base();
  ASSERT_TRUE(SetFieldPath(&spec, "obstacles.social_force.time_scale", "0.3").ok());
  EXPECT_DOUBLE_EQ(spec.obstacles().social_force().time_scale(), 0.3);
  ASSERT_TRUE(SetFieldPath(&spec, "seed", "7").ok());
  EXPECT_EQ(spec.seed(), 7u);
  ASSERT_TRUE(SetFieldPath(&spec, "episode.collision_ends_episode", "true").ok());
  EXPECT_TRUE(spec.episode().collision_ends_episode());
  ASSERT_TRUE(SetFieldPath(&spec, "name", "\"quoted\"").ok());
  EXPECT_EQ(spec.name(), "quoted");
}

TEST(FieldPathTest, IndexesAndFansOutRepeatedFields) {
  proto::ExperimentSpec spec = Base();
  ASSERT_TRUE(SetFieldPath(&spec, "planners[0].teb.evasion.horizon_s", "3").ok());
  EXPECT_DOUBLE_EQ(spec.planners(0).teb().evasion().horizon_s(), 3.0);
  EXPECT_TRUE(spec.planners(1).has_mpc());  // untouched
  ASSERT_TRUE(SetFieldPath(&spec, "worlds[*].arena_scenario.json_path", "c.json").ok());
  EXPECT_EQ(spec.worlds(0).arena_scenario().json_path(), "c.json");
  EXPECT_EQ(spec.worlds(1).arena_scenario().json_path(), "c.json");
}

TEST(FieldPathTest, MessageValuesMergeOntoTheExistingMessage) {
  proto::ExperimentSpec spec = Base();
  ASSERT_TRUE(SetFieldPath(&spec, "planners[0].teb", "{ evasion { enabled: false } }").ok());
  EXPECT_FALSE(spec.planners(0).teb().evasion().enabled());
  EXPECT_DOUBLE_EQ(spec.planners(0).teb().evasion().horizon_s(), 5.0);  // kept
}

TEST(FieldPathTest, ErrorsNameThePathTheTypeAndTheValue) {
  proto::ExperimentSpec spec = Base();
  absl::Status s = SetFieldPath(&spec, "obstacles.social_force.time_scal", "0.3");
  EXPECT_THAT(std::string(s.message()),
              HasSubstr("no field \"time_scal\" in aio.proto.SocialForceSpec"));
  EXPECT_THAT(std::string(s.message()), HasSubstr("time_scale"));  // listed

  s = SetFieldPath(&spec, "planners[2].teb.evasion.horizon_s", "3");
  EXPECT_THAT(std::string(s.message()),
              HasSubstr("index 2 past the end of planners in aio.proto.ExperimentSpec (2 elements)"));

  s = SetFieldPath(&spec, "obstacles.social_force.time_scale", "fast");
  EXPECT_THAT(std::string(s.message()), HasSubstr("\"fast\""));
  EXPECT_THAT(std::string(s.message()), HasSubstr("not a number"));
  EXPECT_THAT(std::string(s.message()), HasSubstr("SocialForceSpec.time_scale"));

  s = SetFieldPath(&spec, "planners[1].teb.evasion.horizon_s", "3");
  EXPECT_THAT(std::string(s.message()), HasSubstr("sets \"mpc\""));
  EXPECT_TRUE(spec.planners(1).has_mpc());  // not switched to teb

  s = SetFieldPath(&spec, "planners.teb", "{}");
  EXPECT_THAT(std::string(s.message()), HasSubstr("is repeated (2 elements)"));
  s = SetFieldPath(&spec, "seed[0]", "1");
  EXPECT_THAT(std::string(s.message()), HasSubstr("is not repeated"));
  s = SetFieldPath(&spec, "seed.x", "1");
  EXPECT_THAT(std::string(s.message()), HasSubstr("not a message"));
  s = SetFieldPath(&spec, "seed", "-1");
  EXPECT_THAT(std::string(s.message()), HasSubstr("not a uint64"));
  s = SetFieldPath(&spec, "planners[0].teb", "{ no_such: 1 }");
  EXPECT_THAT(std::string(s.message()), HasSubstr("not a text aio.planning.TebConfig"));
  s = SetFieldPath(&spec, "worlds[x].name", "w");
  EXPECT_THAT(std::string(s.message()), HasSubstr("index must be a number"));
}

}  // namespace
}  // namespace aio
