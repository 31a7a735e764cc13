#include "proto/text_spec.h"

#include <cstdlib>

#include "core/file_io.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "proto/experiment_spec.pb.h"
#include "proto/experiment_spec_validation.h"

namespace aio {
namespace {

using ::testing::HasSubstr;

TEST(TextSpecTest, ParsesAndKeepsDefaults) {
  proto::ExperimentSpec spec;
  ASSERT_TRUE(ParseTextSpec("name: 'x'\nseed: 7\nlidar { num_beams: 90 }",
                            "s.textproto", &spec)
                  .ok());
  EXPECT_EQ(spec.seed(), 7u);
  EXPECT_EQ(spec.lidar().num_beams(), 90);
  EXPECT_DOUBLE_EQ(spec.lidar().range_max_m(), 3.5);
  EXPECT_DOUBLE_EQ(spec.robot().radius_m(), 0.3);
  EXPECT_DOUBLE_EQ(spec.timing().control_period_s(), 0.1);
  EXPECT_TRUE(ValidateExperimentSpec(spec, "s.textproto").ok());
}

TEST(TextSpecTest, UnknownFieldNamesFileLineAndField) {
  proto::ExperimentSpec spec;
  absl::Status s =
      ParseTextSpec("name: 'x'\nlidar {\n  num_beamz: 3\n}\n", "bad.textproto",
                    &spec);
  ASSERT_FALSE(s.ok());
  EXPECT_THAT(std::string(s.message()), HasSubstr("bad.textproto:3:"));
  EXPECT_THAT(std::string(s.message()), HasSubstr("num_beamz"));
}

TEST(TextSpecTest, BadValueNamesLine) {
  proto::ExperimentSpec spec;
  absl::Status s = ParseTextSpec("episodes: many\n", "e.textproto", &spec);
  ASSERT_FALSE(s.ok());
  EXPECT_THAT(std::string(s.message()), HasSubstr("e.textproto:1:"));
  EXPECT_THAT(std::string(s.message()), HasSubstr("many"));
}

TEST(TextSpecTest, MissingFileIsNotFound) {
  proto::ExperimentSpec spec;
  absl::Status s = ReadTextSpecFile("/no/such/spec.textproto", &spec);
  EXPECT_EQ(s.code(), absl::StatusCode::kNotFound);
  EXPECT_THAT(std::string(s.message()), HasSubstr("/no/such/spec.textproto"));
}

TEST(TextSpecTest, OutOfRangeValueNamesFieldPathAndValue) {
  proto::ExperimentSpec spec;
  ASSERT_TRUE(ParseTextSpec("robot { v_max_mps: -1 }", "r.textproto", &spec).ok());
  absl::Status s = ValidateExperimentSpec(spec, "r.textproto");
  ASSERT_FALSE(s.ok());
  EXPECT_THAT(std::string(s.message()), HasSubstr("robot.v_max_mps = -1"));
  ASSERT_TRUE(
      ParseTextSpec("worlds { difficulty: 0.5 }", "w.textproto", &spec).ok());
  s = ValidateExperimentSpec(spec, "w.textproto");
  EXPECT_THAT(std::string(s.message()), HasSubstr("worlds[0]"));
}

TEST(TextSpecTest, WriteAtomicRoundTrips) {
  proto::ExperimentSpec spec;
  spec.set_name("round");
  spec.set_seed(42);
  const std::string path =
      JoinPath(std::getenv("TEST_TMPDIR"), "resolved.textproto");
  ASSERT_TRUE(WriteTextSpecFileAtomic(path, spec).ok());
  proto::ExperimentSpec back;
  ASSERT_TRUE(ReadTextSpecFile(path, &back).ok());
  EXPECT_EQ(back.name(), "round");
  EXPECT_EQ(back.seed(), 42u);
}

}  // namespace
}  // namespace aio
