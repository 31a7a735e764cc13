// Paired comparison on hand-made episode rows.

#include "experiments/paired_comparison.h"

#include "gtest/gtest.h"

namespace aio {
namespace {

EpisodeRow Row(const std::string& planner, int episode, bool success,
               int collisions, double time_s) {
  EpisodeRow r;
  r.planner = planner;
  r.map = "eval_indoor";
  r.agents = 5;
  r.episode = episode;
  r.outcome = success ? "success" : "collision";
  r.collisions = collisions;
  r.travel_time_s = time_s;
  r.path_length_m = time_s * 0.3;
  return r;
}

TEST(PairedComparisonTest, PairsBySeedAndCountsDiscordantPairs) {
  std::vector<EpisodeRow> rows;
  // 10 trials: the switch succeeds in all; TEB fails trials 0-5.
  for (int e = 0; e < 10; ++e) {
    rows.push_back(Row("teb", e, e >= 6, e < 6 ? 1 : 0, 50));
    rows.push_back(Row("aio", e, true, 0, 40));
  }
  rows.push_back(Row("aio", 99, false, 3, 10));  // no TEB trial: unpaired
  const auto c = CompareToBaseline(rows, "teb");
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].pairs, 10);
  EXPECT_DOUBLE_EQ(c[0].success, 1.0);
  EXPECT_DOUBLE_EQ(c[0].baseline_success, 0.4);
  EXPECT_EQ(c[0].only_planner, 6);
  EXPECT_EQ(c[0].only_baseline, 0);
  EXPECT_NEAR(c[0].mcnemar_p, 2.0 / 64.0, 1e-12);  // 2 * (1/2)^6
  EXPECT_DOUBLE_EQ(c[0].collisions.mean, -0.6);
  EXPECT_LT(c[0].collisions.hi, 0.0);
  EXPECT_TRUE(c[0].significant);
  EXPECT_EQ(c[0].both_succeeded, 4);
  EXPECT_DOUBLE_EQ(c[0].travel_time_s.mean, -10.0);
}

TEST(PairedComparisonTest, EqualPlannersAreNotSignificant) {
  std::vector<EpisodeRow> rows;
  for (int e = 0; e < 20; ++e) {
    rows.push_back(Row("teb", e, e % 2 == 0, 0, 50));
    rows.push_back(Row("mpc", e, e % 2 == 1, 0, 50));
  }
  const auto c = CompareToBaseline(rows, "teb");
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].only_planner, 10);
  EXPECT_EQ(c[0].only_baseline, 10);
  EXPECT_DOUBLE_EQ(c[0].mcnemar_p, 1.0);
  EXPECT_FALSE(c[0].significant);
  const std::string table = FormatComparisonTable(c);
  EXPECT_NE(table.find("mpc"), std::string::npos);
  EXPECT_NE(ComparisonToCsv(c).find("mpc,teb,eval_indoor,5,20,"), std::string::npos);
}

// Clean success: reached with no collision. Both succeed in every trial,
// but the baseline bumps into someone on the way in trials 0-6: success
// cannot tell them apart, clean success can.
TEST(PairedComparisonTest, CleanSuccessHasItsOwnMcNemarTest) {
  std::vector<EpisodeRow> rows;
  for (int e = 0; e < 10; ++e) {
    rows.push_back(Row("teb", e, true, e < 7 ? 2 : 0, 50));
    rows.push_back(Row("aio", e, true, e == 9 ? 1 : 0, 50));
  }
  const auto c = CompareToBaseline(rows, "teb");
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].only_planner, 0);
  EXPECT_DOUBLE_EQ(c[0].mcnemar_p, 1.0);
  EXPECT_DOUBLE_EQ(c[0].clean, 0.9);
  EXPECT_DOUBLE_EQ(c[0].baseline_clean, 0.3);
  EXPECT_EQ(c[0].only_planner_clean, 7);
  EXPECT_EQ(c[0].only_baseline_clean, 1);
  EXPECT_NEAR(c[0].clean_mcnemar_p, 2.0 * 9.0 / 256.0, 1e-12);  // 2 * P(X <= 1), X ~ B(8, 1/2)
  EXPECT_TRUE(c[0].significant);
  EXPECT_NE(FormatComparisonTable(c).find(" k"), std::string::npos);
  EXPECT_NE(ComparisonToCsv(c).find(",0.9000,0.3000,7,1,"), std::string::npos);
}

}  // namespace
}  // namespace aio
