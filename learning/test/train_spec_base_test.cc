// A training spec that names a `base` is that spec with its own fields laid
// over it (proto/text_spec.h): values and lists replace, messages merge.

#include <cstdlib>
#include <string>

#include "core/file_io.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "learning/train_spec.pb.h"
#include "proto/text_spec.h"

namespace aio {
namespace {

using ::testing::HasSubstr;

std::string Write(const std::string& name, const std::string& text) {
  const std::string path = std::string(std::getenv("TEST_TMPDIR")) + "/" + name;
  EXPECT_TRUE(WriteFileAtomic(path, text).ok());
  return path;
}

constexpr char kBase[] = R"pb(
  name: "base_run"
  seed: 29
  num_envs: 8
  ppo { learning_rate: 0.0003 entropy_coef: 0.008 epochs: 3 }
  imitation { rounds: 3 teacher { rule { otherwise: "lattice" } } }
  world {
    name: "base_world"
    episodes: 4
    planners { name: "a" dwa {} }
    planners { name: "b" mpc {} }
  }
)pb";

TEST(TrainSpecBase, FieldsGivenReplaceMessagesMergeListsReplace) {
  const std::string base = Write("base.textproto", kBase);
  const std::string derived = Write("derived.textproto", R"pb(
    base: ")pb" + base + R"pb("
    name: "derived_run"
    ppo { entropy_coef: 0.05 }
    imitation { teacher { oracle {} } }
    world { name: "derived_world" planners { name: "c" teb {} } }
  )pb");
  learning::TrainSpec spec;
  const absl::Status s = ReadTextSpecFile(derived, &spec);
  ASSERT_TRUE(s.ok()) << s;
  EXPECT_FALSE(spec.has_base());
  EXPECT_EQ(spec.name(), "derived_run");
  EXPECT_EQ(spec.seed(), 29u);              // the base's
  EXPECT_EQ(spec.num_envs(), 8);
  EXPECT_DOUBLE_EQ(spec.ppo().entropy_coef(), 0.05);   // replaced
  EXPECT_DOUBLE_EQ(spec.ppo().learning_rate(), 0.0003);  // kept
  EXPECT_EQ(spec.ppo().epochs(), 3);
  EXPECT_EQ(spec.imitation().rounds(), 3);
  EXPECT_TRUE(spec.imitation().teacher().has_oracle());  // the oneof's other member
  EXPECT_FALSE(spec.imitation().teacher().has_rule());
  EXPECT_EQ(spec.world().name(), "derived_world");
  EXPECT_EQ(spec.world().episodes(), 4);
  ASSERT_EQ(spec.world().planners_size(), 1);  // the list replaced, not appended
  EXPECT_EQ(spec.world().planners(0).name(), "c");
  EXPECT_TRUE(spec.world().planners(0).has_teb());
}

TEST(TrainSpecBase, ChainsOfBasesResolveInOrder) {
  const std::string a = Write("a.textproto", kBase);
  const std::string b = Write("b.textproto", "base: \"" + a + "\" num_envs: 4 seed: 3");
  const std::string c = Write("c.textproto", "base: \"" + b + "\" seed: 5");
  learning::TrainSpec spec;
  ASSERT_TRUE(ReadTextSpecFile(c, &spec).ok());
  EXPECT_EQ(spec.seed(), 5u);
  EXPECT_EQ(spec.num_envs(), 4);
  EXPECT_EQ(spec.name(), "base_run");
}

TEST(TrainSpecBase, ACycleIsRefusedNamingTheChain) {
  const std::string dir = std::getenv("TEST_TMPDIR");
  const std::string x = dir + "/x.textproto";
  const std::string y = dir + "/y.textproto";
  Write("x.textproto", "base: \"" + y + "\" seed: 1");
  Write("y.textproto", "base: \"" + x + "\" seed: 2");
  learning::TrainSpec spec;
  const absl::Status s = ReadTextSpecFile(x, &spec);
  ASSERT_FALSE(s.ok());
  EXPECT_THAT(std::string(s.message()), HasSubstr("a cycle"));
  EXPECT_THAT(std::string(s.message()), HasSubstr(x + " -> " + y + " -> " + x));
}

TEST(TrainSpecBase, AMissingOrBrokenBaseNamesBothFiles) {
  const std::string missing =
      Write("m.textproto", "base: \"/no/such/base.textproto\" seed: 1");
  learning::TrainSpec spec;
  absl::Status s = ReadTextSpecFile(missing, &spec);
  ASSERT_FALSE(s.ok());
  EXPECT_THAT(std::string(s.message()), HasSubstr(missing + ": base: \"/no/such/base.textproto\""));
  EXPECT_EQ(s.code(), absl::StatusCode::kNotFound);

  const std::string broken = Write("broken.textproto", "seed: 1\nnum_envz: 3\n");
  const std::string over = Write("over.textproto", "base: \"" + broken + "\"");
  s = ReadTextSpecFile(over, &spec);
  ASSERT_FALSE(s.ok());
  EXPECT_THAT(std::string(s.message()), HasSubstr(over + ": base:"));
  EXPECT_THAT(std::string(s.message()), HasSubstr(broken + ":2:"));
  EXPECT_THAT(std::string(s.message()), HasSubstr("num_envz"));
}

}  // namespace
}  // namespace aio
