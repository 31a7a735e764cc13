// same_as: a switch's candidate (or a row) written as a reference to
// another planner row is replaced by that row's config under its own name;
// bad references are refused naming the field and the value.
#include "proto/planner_references.h"

#include <string>

#include "google/protobuf/text_format.h"
#include "gtest/gtest.h"
#include "proto/text_spec.h"

namespace aio {
namespace {

// The spec as written (ParseTextSpec leaves references as they are).
proto::ExperimentSpec Parse(const std::string& text) {
  proto::ExperimentSpec spec;
  EXPECT_TRUE(google::protobuf::TextFormat::ParseFromString(text, &spec)) << text;
  return spec;
}

constexpr char kRows[] = R"pb(
  planners {
    name: "lattice_x24k"
    safety { keep_wall_margin: true }
    lattice { max_expansions: 24000 nudge_after_s: 5 }
  }
  planners { name: "mpc_fast" episodes: 7 mpc { horizon_steps: 12 } }
)pb";

TEST(PlannerReferencesTest, CandidatesBecomeTheNamedRowsUnderTheirOwnNames) {
  const std::string text = std::string(kRows) + R"pb(
    planners {
      name: "rule"
      aio {
        switch { rule { otherwise: "lattice" } }
        candidates { same_as: "lattice_x24k" }
        candidates { name: "fast" same_as: "mpc_fast" }
      }
    }
    planners { name: "again" episodes: 3 same_as: "rule" }
  )pb";
  proto::ExperimentSpec spec = Parse(text);
  ASSERT_EQ(spec.planners(2).aio().candidates(0).same_as(), "lattice_x24k");
  ASSERT_TRUE(ResolvePlannerReferences(&spec, "refs_test").ok());
  const proto::LocalPlannerConfig& rule = spec.planners(2);
  ASSERT_EQ(rule.aio().candidates_size(), 2);
  const proto::LocalPlannerConfig& lattice = rule.aio().candidates(0);
  // The row's kind, parameters and filter, without its name or episodes.
  EXPECT_FALSE(lattice.has_name());
  EXPECT_TRUE(lattice.has_lattice());
  EXPECT_EQ(lattice.lattice().max_expansions(), 24000);
  EXPECT_DOUBLE_EQ(lattice.lattice().nudge_after_s(), 5.0);
  EXPECT_TRUE(lattice.safety().keep_wall_margin());
  const proto::LocalPlannerConfig& fast = rule.aio().candidates(1);
  EXPECT_EQ(fast.name(), "fast");
  EXPECT_EQ(fast.mpc().horizon_steps(), 12);
  EXPECT_FALSE(fast.has_episodes());
  // A row copied whole: the switch with its resolved candidates.
  const proto::LocalPlannerConfig& again = spec.planners(3);
  EXPECT_EQ(again.name(), "again");
  EXPECT_EQ(again.episodes(), 3);
  ASSERT_TRUE(again.has_aio());
  EXPECT_EQ(again.aio().candidates(0).lattice().max_expansions(), 24000);
  EXPECT_EQ(again.aio().switch_().rule().otherwise(), "lattice");
  // The rows referred to are as they were.
  EXPECT_EQ(spec.planners(0).name(), "lattice_x24k");
  EXPECT_EQ(spec.planners(1).episodes(), 7);

  // Written out, it is the spec one would have written by hand.
  proto::ExperimentSpec by_hand = Parse(std::string(kRows) + R"pb(
    planners {
      name: "rule"
      aio {
        switch { rule { otherwise: "lattice" } }
        candidates {
          safety { keep_wall_margin: true }
          lattice { max_expansions: 24000 nudge_after_s: 5 }
        }
        candidates { name: "fast" mpc { horizon_steps: 12 } }
      }
    }
  )pb");
  EXPECT_EQ(ToTextSpec(spec.planners(2)), ToTextSpec(by_hand.planners(2)));
}

TEST(PlannerReferencesTest, BadReferencesNameTheFieldAndValue) {
  auto error = [](const std::string& rows) {
    proto::ExperimentSpec spec = Parse(std::string(kRows) + rows);
    const absl::Status s = ResolvePlannerReferences(&spec, "refs_test");
    EXPECT_FALSE(s.ok());
    return std::string(s.message());
  };
  std::string m = error(R"pb(
    planners { name: "sw" aio { candidates { same_as: "latice_x24k" } } }
  )pb");
  EXPECT_NE(m.find("refs_test: planners[2].aio.candidates[0].same_as = \"latice_x24k\""),
            std::string::npos) << m;
  EXPECT_NE(m.find("lattice_x24k, mpc_fast, sw"), std::string::npos) << m;

  m = error(R"pb(
    planners {
      name: "sw"
      aio { candidates { same_as: "mpc_fast" safety {} } }
    }
  )pb");
  EXPECT_NE(m.find("candidates[0].same_as = \"mpc_fast\""), std::string::npos) << m;
  EXPECT_NE(m.find("safety"), std::string::npos) << m;

  m = error(R"pb(
    planners { name: "a" aio { candidates { same_as: "b" } } }
    planners { name: "b" same_as: "a" }
  )pb");
  EXPECT_NE(m.find("cycle"), std::string::npos) << m;
  EXPECT_NE(m.find("a -> b -> a"), std::string::npos) << m;

  m = error(R"pb(
    planners { name: "self" aio { candidates { same_as: "self" } } }
  )pb");
  EXPECT_NE(m.find("self -> self"), std::string::npos) << m;

  // Within a train spec: the path from its root.
  proto::ExperimentSpec world = Parse(R"pb(planners { same_as: "none" })pb");
  const absl::Status s = ResolvePlannerReferences(&world, "train.textproto", "world.");
  EXPECT_NE(s.message().find(
                "train.textproto: world.planners[0].same_as = \"none\": no planner row"),
            std::string::npos)
      << s;
}

}  // namespace
}  // namespace aio
