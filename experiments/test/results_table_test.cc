#include "experiments/results_table.h"

#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace aio {
namespace {

EpisodeRow Row(const std::string& planner, const std::string& outcome,
               int collisions, double length, double p50) {
  EpisodeRow r;
  r.planner = planner;
  r.map = "eval_indoor";
  r.agents = 5;
  r.outcome = outcome;
  r.collisions = collisions;
  r.path_length_m = length;
  r.travel_time_s = 2 * length;
  r.planner_calls = 10;
  r.planner_ms_p50 = p50;
  r.planner_ms_p95 = 2 * p50;
  r.planner_usage = "dwa:1";
  r.note = "has, comma and \"quote\"";
  return r;
}

TEST(PercentileTest, InterpolatesLinearly) {
  EXPECT_DOUBLE_EQ(Percentile({4, 1, 3, 2}, 50), 2.5);
  EXPECT_DOUBLE_EQ(Percentile({1, 2, 3, 4, 5}, 95), 4.8);
  EXPECT_DOUBLE_EQ(Percentile({}, 50), 0.0);
}

TEST(SummarizeTest, RatesAndMeansOverSuccessfulEpisodes) {
  std::vector<EpisodeRow> rows = {Row("dwa", "success", 0, 10, 0.1),
                                  Row("dwa", "success", 2, 20, 0.3),
                                  Row("dwa", "timeout", 1, 99, 0.2),
                                  Row("teb", "collision", 1, 5, 1.0)};
  auto s = SummarizeEpisodes(rows);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].planner, "dwa");
  EXPECT_EQ(s[0].episodes, 3);
  EXPECT_NEAR(s[0].success_rate, 2.0 / 3, 1e-12);
  EXPECT_NEAR(s[0].collision_free_rate, 1.0 / 3, 1e-12);
  EXPECT_NEAR(s[0].collisions_per_episode, 1.0, 1e-12);
  EXPECT_NEAR(s[0].timeout_rate, 1.0 / 3, 1e-12);
  EXPECT_NEAR(s[0].path_length_m, 15.0, 1e-12);
  EXPECT_NEAR(s[0].travel_time_s, 30.0, 1e-12);
  EXPECT_NEAR(s[0].planner_ms_p50, 0.2, 1e-12);
  EXPECT_EQ(s[1].success_rate, 0.0);
  EXPECT_EQ(s[1].path_length_m, 0.0);
}

TEST(EpisodesCsvTest, RoundTripsThroughText) {
  std::vector<EpisodeRow> rows = {Row("dwa", "success", 0, 10.5, 0.1),
                                  Row("teb", "timeout", 3, 1.25, 0.7)};
  rows[1].seed = 18446744073709551615ull;
  rows[0].start_x_m = 2.5;
  rows[0].start_y_m = -1.25;
  rows[0].goal_x_m = 20.0;
  rows[0].goal_y_m = 7.5;  // rows[1]: unknown (NaN)
  const std::string csv = EpisodesToCsv(rows);
  auto back = ParseEpisodesCsv(csv, "episodes.csv");
  ASSERT_TRUE(back.ok()) << back.status();
  ASSERT_EQ(back->size(), 2u);
  EXPECT_EQ((*back)[1].planner, "teb");
  EXPECT_EQ((*back)[1].seed, rows[1].seed);
  EXPECT_EQ((*back)[1].collisions, 3);
  EXPECT_DOUBLE_EQ((*back)[0].path_length_m, 10.5);
  EXPECT_EQ((*back)[0].note, rows[0].note);
  EXPECT_DOUBLE_EQ((*back)[0].start_x_m, 2.5);
  EXPECT_DOUBLE_EQ((*back)[0].start_y_m, -1.25);
  EXPECT_DOUBLE_EQ((*back)[0].goal_x_m, 20.0);
  EXPECT_DOUBLE_EQ((*back)[0].goal_y_m, 7.5);
  EXPECT_TRUE(std::isnan((*back)[1].goal_x_m));
  // Merging shards = concatenating rows, then summarizing.
  EXPECT_EQ(SummarizeEpisodes(*back).size(), 2u);
}

TEST(EpisodesCsvTest, BadCellNamesLineAndColumn) {
  std::string csv = EpisodesToCsv({Row("dwa", "success", 0, 1, 0.1)});
  csv.replace(csv.find(",5,"), 3, ",x,");
  auto back = ParseEpisodesCsv(csv, "e.csv");
  ASSERT_FALSE(back.ok());
  EXPECT_THAT(std::string(back.status().message()), ::testing::HasSubstr("e.csv:2"));
  EXPECT_THAT(std::string(back.status().message()), ::testing::HasSubstr("agents"));
}

TEST(SummaryTableTest, ShowsReferenceRowsWhenPresent) {
  auto s = SummarizeEpisodes({Row("dwa", "success", 0, 10, 0.1)});
  const std::string table = FormatSummaryTable(
      s, "map,agents,planner,success_rate\neval_indoor,5,dwa,0.350,0.130,"
         "38.714,10.903,10.447,\n");
  EXPECT_THAT(table, ::testing::HasSubstr("(original)"));
  EXPECT_THAT(table, ::testing::HasSubstr("0.350"));
  // 0.130 collisions over 38.714 s.
  EXPECT_THAT(table, ::testing::HasSubstr("~0.201"));
}

TEST(SummaryTest, CollisionsPerMinuteCountEveryEpisodesDrivingTime) {
  EpisodeRow a = Row("teb", "success", 2, 10, 0.1);
  EpisodeRow b = Row("teb", "timeout", 1, 10, 0.1);
  a.travel_time_s = 60.0;
  b.travel_time_s = 120.0;
  const auto s = SummarizeEpisodes({a, b});
  ASSERT_EQ(s.size(), 1u);
  EXPECT_DOUBLE_EQ(s[0].collisions_per_episode, 1.5);
  EXPECT_DOUBLE_EQ(s[0].collisions_per_minute, 1.0);  // 3 in 3 minutes
  EXPECT_DOUBLE_EQ(s[0].travel_time_s, 60.0);  // successful episodes only
}

}  // namespace
}  // namespace aio
