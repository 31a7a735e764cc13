#include "experiments/results_table.h"

#include <cmath>

#include <fstream>
#include <map>
#include <sstream>

#include "absl/status/status.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"

#include "core/file_io.h"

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

// Column name -> value of data row `row` (0-based) of a CSV without quoted
// commas.
std::map<std::string, std::string> CsvRow(const std::string& csv, int row) {
  const std::vector<std::string> lines =
      absl::StrSplit(csv, '\n', absl::SkipEmpty());
  const std::vector<std::string> names = absl::StrSplit(lines.at(0), ',');
  const std::vector<std::string> values =
      absl::StrSplit(lines.at(row + 1), ',');
  std::map<std::string, std::string> out;
  for (size_t i = 0; i < names.size() && i < values.size(); ++i) {
    out[names[i]] = values[i];
  }
  return out;
}

// Drops the last field of every line: episodes.csv as written before the
// `switches` column.
// Drops the last `n` columns of every line (a log of an older version).
std::string WithoutLastColumns(const std::string& csv, int n) {
  std::string out;
  for (absl::string_view line : absl::StrSplit(csv, '\n', absl::SkipEmpty())) {
    for (int k = 0; k < n; ++k) line = line.substr(0, line.rfind(','));
    absl::StrAppend(&out, line, "\n");
  }
  return out;
}

constexpr int kMetricColumns = 8;

// An episodes.csv of the version before `door_waits` (36 columns).
std::string WithoutDoorWaits(const std::string& csv) {
  return WithoutLastColumns(csv, 1);
}
// ... before `give_ways` too (35 columns).
std::string WithoutGiveWays(const std::string& csv) {
  return WithoutLastColumns(csv, 2);
}
// ... before `recoveries` too (34 columns).
std::string WithoutRecoveries(const std::string& csv) {
  return WithoutLastColumns(csv, 3);
}
// ... before the metric columns too (26 columns).
std::string WithoutMetrics(const std::string& csv) {
  return WithoutLastColumns(csv, kMetricColumns + 3);
}
// ... and before `switches` too (25 columns).
std::string WithoutLastColumn(const std::string& csv) {
  return WithoutLastColumns(csv, kMetricColumns + 4);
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
  // The second success bumped into something twice: not clean.
  EXPECT_NEAR(s[0].clean_success_rate, 1.0 / 3, 1e-12);
  EXPECT_NEAR(s[0].collision_free_rate, 1.0 / 3, 1e-12);
  EXPECT_NEAR(s[0].collisions_per_episode, 1.0, 1e-12);
  EXPECT_NEAR(s[0].timeout_rate, 1.0 / 3, 1e-12);
  EXPECT_NEAR(s[0].path_length_m, 15.0, 1e-12);
  EXPECT_NEAR(s[0].travel_time_s, 30.0, 1e-12);
  EXPECT_NEAR(s[0].planner_ms_p50, 0.2, 1e-12);
  EXPECT_EQ(s[1].success_rate, 0.0);
  EXPECT_EQ(s[1].path_length_m, 0.0);
}

TEST(SummarizeTest, ShardsMergedInAnyOrderGiveTheIdenticalSummary) {
  // (0.1 + 0.2) + 0.3 != (0.3 + 0.2) + 0.1 in floating point: the summary
  // must sum in episode order, not in the order the shards were merged.
  std::vector<EpisodeRow> in_order;
  const double lengths[] = {0.1, 0.2, 0.3};
  for (int e = 0; e < 3; ++e) {
    EpisodeRow r = Row("dwa", "success", 0, lengths[e], 0.1);
    r.episode = e;
    r.planner_usage = e == 0 ? "a:1" : "b:1";
    in_order.push_back(r);
  }
  std::vector<EpisodeRow> shuffled = {in_order[2], in_order[1], in_order[0]};
  const auto a = SummarizeEpisodes(in_order), b = SummarizeEpisodes(shuffled);
  EXPECT_EQ(a[0].path_length_m, b[0].path_length_m);  // exactly
  EXPECT_EQ(a[0].planner_usage, b[0].planner_usage);
  EXPECT_EQ(SummaryToCsv(a), SummaryToCsv(b));
}

TEST(EpisodesCsvTest, RoundTripsThroughText) {
  std::vector<EpisodeRow> rows = {Row("dwa", "success", 0, 10.5, 0.1),
                                  Row("teb", "timeout", 3, 1.25, 0.7)};
  rows[1].seed = 18446744073709551615ull;
  rows[0].start_x_m = 2.5;
  rows[0].start_y_m = -1.25;
  rows[0].goal_x_m = 20.0;
  rows[0].goal_y_m = 7.5;  // rows[1]: unknown (NaN)
  rows[0].switches = 7;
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
  EXPECT_EQ((*back)[0].switches, 7);
  EXPECT_EQ((*back)[1].switches, 0);
  // Merging shards = concatenating rows, then summarizing.
  EXPECT_EQ(SummarizeEpisodes(*back).size(), 2u);
}

// A run's folder stands for its episodes.csv, else (a run still going or
// interrupted) its episodes.partial.csv; a folder with neither is an error
// naming it, not an empty run.
TEST(EpisodesCsvTest, RunFolderReadsItsEpisodesOrPartialFile) {
  const std::string dir = std::string(std::getenv("TEST_TMPDIR")) + "/run_folder";
  ASSERT_TRUE(MakeDirs(dir).ok());
  auto none = ReadRunEpisodes(dir);
  EXPECT_TRUE(absl::IsNotFound(none.status())) << none.status();
  EXPECT_THAT(std::string(none.status().message()), ::testing::HasSubstr(dir));
  EXPECT_TRUE(absl::IsInvalidArgument(ReadEpisodesFile(dir).status()));

  ASSERT_TRUE(WriteFileAtomic(JoinPath(dir, "episodes.partial.csv"),
                              EpisodesToCsv({Row("dwa", "success", 0, 1, 0.1)}))
                  .ok());
  auto partial = ReadRunEpisodes(dir);
  ASSERT_TRUE(partial.ok()) << partial.status();
  ASSERT_EQ(partial->size(), 1u);
  EXPECT_EQ((*partial)[0].planner, "dwa");

  ASSERT_TRUE(WriteFileAtomic(JoinPath(dir, "episodes.csv"),
                              EpisodesToCsv({Row("teb", "success", 0, 1, 0.1),
                                             Row("teb", "timeout", 0, 1, 0.1)}))
                  .ok());
  auto done = ReadRunEpisodes(dir);
  ASSERT_TRUE(done.ok()) << done.status();
  EXPECT_EQ(done->size(), 2u);
  auto file = ReadRunEpisodes(JoinPath(dir, "episodes.partial.csv"));
  ASSERT_TRUE(file.ok()) << file.status();
  EXPECT_EQ(file->size(), 1u);
}

TEST(EpisodesCsvTest, BadCellNamesLineAndColumn) {
  std::string csv = EpisodesToCsv({Row("dwa", "success", 0, 1, 0.1)});
  csv.replace(csv.find(",5,"), 3, ",x,");
  auto back = ParseEpisodesCsv(csv, "e.csv");
  ASSERT_FALSE(back.ok());
  EXPECT_THAT(std::string(back.status().message()), ::testing::HasSubstr("e.csv:2"));
  EXPECT_THAT(std::string(back.status().message()), ::testing::HasSubstr("agents"));
}

TEST(EpisodesCsvTest, SwitchesThenTheMetricColumns) {
  EpisodeRow r = Row("aio_rule", "success", 0, 1, 0.1);
  r.switches = 12;
  EXPECT_THAT(EpisodesCsvHeader(),
              ::testing::HasSubstr(",goal_y_m,switches,curvature,roughness,"));
  EXPECT_THAT(EpisodesCsvHeader(),
              ::testing::EndsWith(",personal_space_time_s,recoveries,give_ways,door_waits\n"));
  EXPECT_THAT(EpisodeCsvLine(r), ::testing::EndsWith(",12,,,,,,,,,0,0,0\n"));  // unknown
}

TEST(EpisodesCsvTest, MetricsRoundTripAndOldLogsHaveNone) {
  EpisodeRow r = Row("teb", "success", 0, 1, 0.1);
  r.curvature = 0.25;
  r.jerk_mps3 = 3.5;
  r.personal_space_time_s = 1.5;
  auto back = ParseEpisodesCsv(EpisodesToCsv({r}), "m.csv");
  ASSERT_TRUE(back.ok()) << back.status();
  EXPECT_DOUBLE_EQ((*back)[0].curvature, 0.25);
  EXPECT_DOUBLE_EQ((*back)[0].jerk_mps3, 3.5);
  EXPECT_DOUBLE_EQ((*back)[0].personal_space_time_s, 1.5);
  EXPECT_TRUE(std::isnan((*back)[0].roughness));
  // A 26-column log (before the metrics), resumed by this version.
  const std::string old_csv = WithoutMetrics(EpisodesToCsv({r}));
  auto mixed = ParseEpisodesCsv(old_csv + EpisodeCsvLine(r), "partial.csv");
  ASSERT_TRUE(mixed.ok()) << mixed.status();
  ASSERT_EQ(mixed->size(), 2u);
  EXPECT_TRUE(std::isnan((*mixed)[0].curvature));
  EXPECT_DOUBLE_EQ((*mixed)[1].curvature, 0.25);
}

TEST(SummaryTest, MetricMeansSkipUnknownAndFailedWherePathQuality) {
  EpisodeRow a = Row("teb", "success", 0, 10, 0.1);
  EpisodeRow b = a, failed = a;
  a.curvature = 0.1;
  a.personal_space_time_s = 2.0;
  b.curvature = 0.3;  // b has no personal-space time (unknown)
  failed.outcome = "collision";
  failed.curvature = 9.0;             // path quality: successful only
  failed.personal_space_time_s = 4.0;  // pedestrians: every episode
  const auto s = SummarizeEpisodes({a, b, failed});
  ASSERT_EQ(s.size(), 1u);
  const auto& names = EpisodeMetricColumns();
  for (size_t k = 0; k < names.size(); ++k) {
    const std::string name = names[k].name;
    if (name == "curvature") {
      EXPECT_DOUBLE_EQ(s[0].metrics[k], 0.2);
    }
    if (name == "personal_space_time_s") {
      EXPECT_DOUBLE_EQ(s[0].metrics[k], 3.0);
    }
    if (name == "roughness") {
      EXPECT_TRUE(std::isnan(s[0].metrics[k]));
    }
  }
  EXPECT_THAT(SummaryToCsv(s), ::testing::HasSubstr(",curvature,roughness,"));
}

TEST(EpisodesCsvTest, OldRowsWithoutSwitchesParse) {
  std::vector<EpisodeRow> rows = {Row("dwa", "success", 0, 10.5, 0.1),
                                  Row("teb", "timeout", 3, 1.25, 0.7)};
  rows[0].switches = 4;  // dropped with the column
  rows[1].goal_y_m = 7.5;
  const std::string old_csv = WithoutLastColumn(EpisodesToCsv(rows));
  ASSERT_THAT(old_csv, ::testing::HasSubstr(",goal_y_m\n"));
  auto back = ParseEpisodesCsv(old_csv, "old.csv");
  ASSERT_TRUE(back.ok()) << back.status();
  ASSERT_EQ(back->size(), 2u);
  EXPECT_EQ((*back)[0].switches, 0);
  EXPECT_EQ((*back)[1].collisions, 3);
  EXPECT_DOUBLE_EQ((*back)[1].goal_y_m, 7.5);
  // A resumed old log: old header and rows, then rows of this version.
  auto mixed = ParseEpisodesCsv(old_csv + EpisodeCsvLine(rows[0]),
                                "episodes.partial.csv");
  ASSERT_TRUE(mixed.ok()) << mixed.status();
  ASSERT_EQ(mixed->size(), 3u);
  EXPECT_EQ((*mixed)[2].switches, 4);
}

TEST(EpisodesCsvTest, RecoveriesRoundTripAndOldRowsHaveNone) {
  EpisodeRow r = Row("teb", "success", 0, 10.5, 0.1);
  r.recoveries = 2;
  auto back = ParseEpisodesCsv(EpisodesToCsv({r}), "new.csv");
  ASSERT_TRUE(back.ok()) << back.status();
  EXPECT_EQ((*back)[0].recoveries, 2);
  EXPECT_THAT(EpisodesCsvHeader(), ::testing::EndsWith(",recoveries,give_ways,door_waits\n"));
  // A log of the version before the column, resumed by this one.
  const std::string old_csv = WithoutRecoveries(EpisodesToCsv({r}));
  auto mixed = ParseEpisodesCsv(old_csv + EpisodeCsvLine(r), "partial.csv");
  ASSERT_TRUE(mixed.ok()) << mixed.status();
  ASSERT_EQ(mixed->size(), 2u);
  EXPECT_EQ((*mixed)[0].recoveries, 0);
  EXPECT_EQ((*mixed)[1].recoveries, 2);
  EXPECT_EQ((*mixed)[0].switches, r.switches);
}

TEST(EpisodesCsvTest, GiveWaysRoundTripAndOldRowsHaveNone) {
  EpisodeRow r = Row("teb", "success", 0, 10.5, 0.1);
  r.recoveries = 1;
  r.give_ways = 3;
  auto back = ParseEpisodesCsv(EpisodesToCsv({r}), "new.csv");
  ASSERT_TRUE(back.ok()) << back.status();
  EXPECT_EQ((*back)[0].give_ways, 3);
  // A log of the version before the column, resumed by this one.
  auto mixed = ParseEpisodesCsv(WithoutGiveWays(EpisodesToCsv({r})) + EpisodeCsvLine(r),
                                "partial.csv");
  ASSERT_TRUE(mixed.ok()) << mixed.status();
  ASSERT_EQ(mixed->size(), 2u);
  EXPECT_EQ((*mixed)[0].give_ways, 0);
  EXPECT_EQ((*mixed)[0].recoveries, 1);
  EXPECT_EQ((*mixed)[1].give_ways, 3);
}

TEST(EpisodesCsvTest, DoorWaitsRoundTripAndOldRowsHaveNone) {
  EpisodeRow r = Row("teb", "success", 0, 10.5, 0.1);
  r.give_ways = 2;
  r.door_waits = 4;
  auto back = ParseEpisodesCsv(EpisodesToCsv({r}), "new.csv");
  ASSERT_TRUE(back.ok()) << back.status();
  EXPECT_EQ((*back)[0].door_waits, 4);
  // A log of the version before the column, resumed by this one.
  auto mixed = ParseEpisodesCsv(WithoutDoorWaits(EpisodesToCsv({r})) + EpisodeCsvLine(r),
                                "partial.csv");
  ASSERT_TRUE(mixed.ok()) << mixed.status();
  ASSERT_EQ(mixed->size(), 2u);
  EXPECT_EQ((*mixed)[0].door_waits, 0);
  EXPECT_EQ((*mixed)[0].give_ways, 2);
  EXPECT_EQ((*mixed)[1].door_waits, 4);
}

TEST(EpisodesCsvTest, ShortRowUnderNewHeaderIsAnError) {
  // Under a header with `switches`, a 25-field row is a torn line.
  const EpisodeRow r = Row("dwa", "success", 0, 1, 0.1);
  const std::string csv = EpisodesCsvHeader() + EpisodeCsvLine(r) +
                          WithoutLastColumn(EpisodeCsvLine(r));
  auto back = ParseEpisodesCsv(csv, "new.csv");
  ASSERT_FALSE(back.ok());
  EXPECT_THAT(std::string(back.status().message()),
              ::testing::HasSubstr("new.csv:3: expected 37 columns"));
  EXPECT_THAT(std::string(back.status().message()), ::testing::HasSubstr("got 25"));
}

TEST(EpisodesCsvTest, BadSwitchesNamesLineAndColumn) {
  std::string csv = EpisodesToCsv({Row("dwa", "success", 0, 1, 0.1)});
  csv.replace(csv.rfind(",0,,,,,,,,,0,0,0\n"), 3, ",x,");
  auto back = ParseEpisodesCsv(csv, "e.csv");
  ASSERT_FALSE(back.ok());
  EXPECT_THAT(std::string(back.status().message()),
              ::testing::HasSubstr("e.csv:2: bad value in column 'switches'"));
}

TEST(SummaryCsvTest, EveryRateHasItsWilsonInterval) {
  // 10 episodes: 8 successes, 9 without collision, 2 timeouts.
  std::vector<EpisodeRow> rows;
  for (int i = 0; i < 10; ++i) {
    rows.push_back(
        Row("teb", i < 8 ? "success" : "timeout", i == 9 ? 1 : 0, 10, 0.1));
  }
  const std::string csv = SummaryToCsv(SummarizeEpisodes(rows));
  EXPECT_THAT(csv,
              ::testing::StartsWith(
                  "planner,map,agents,episodes,success_rate,success_rate_lo,"
                  "success_rate_hi,clean_success_rate,clean_success_rate_lo,"
                  "clean_success_rate_hi,collision_free_rate,collision_free_rate_lo,"
                  "collision_free_rate_hi,collisions_per_episode,timeout_rate,"
                  "timeout_rate_lo,timeout_rate_hi,path_length_m,"));
  auto c = CsvRow(csv, 0);
  // Wilson 95%: 8/10 -> [0.4902, 0.9433], 9/10 -> [0.5958, 0.9821],
  // 2/10 -> [0.0567, 0.5098] (the mirror image of 8/10).
  EXPECT_EQ(c["success_rate"], "0.8000");
  EXPECT_EQ(c["success_rate_lo"], "0.4902");
  EXPECT_EQ(c["success_rate_hi"], "0.9433");
  EXPECT_EQ(c["clean_success_rate"], "0.8000");  // no success collided
  EXPECT_EQ(c["collision_free_rate"], "0.9000");
  EXPECT_EQ(c["collision_free_rate_lo"], "0.5958");
  EXPECT_EQ(c["collision_free_rate_hi"], "0.9821");
  EXPECT_EQ(c["timeout_rate"], "0.2000");
  EXPECT_EQ(c["timeout_rate_lo"], "0.0567");
  EXPECT_EQ(c["timeout_rate_hi"], "0.5098");
  EXPECT_EQ(c["planner_usage"], "dwa:1.00");
}

TEST(SummaryTest, SwitchesPerEpisodeIsTheMean) {
  EpisodeRow a = Row("aio_rule", "success", 0, 10, 0.1);
  EpisodeRow b = a;
  a.switches = 3;
  b.switches = 0;
  const auto s = SummarizeEpisodes({a, b, b});
  ASSERT_EQ(s.size(), 1u);
  EXPECT_DOUBLE_EQ(s[0].switches_per_episode, 1.0);
  EXPECT_THAT(SummaryToCsv(s), ::testing::HasSubstr(",1.0000,dwa:1.00,"));
}

TEST(SummaryTest, PlannerUsageIsWeightedByCalls) {
  EpisodeRow a = Row("aio_rule", "success", 0, 10, 0.1);
  EpisodeRow b = a;
  a.planner_calls = 100;
  a.planner_usage = "teb:0.8;drl:0.2";
  b.planner_calls = 200;
  b.planner_usage = "drl:0.7;teb:0.3";
  // teb: 80 + 60 = 140 of 300 calls (an unweighted mean would say 0.55).
  const auto s = SummarizeEpisodes({a, b});
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].planner_usage, "teb:0.47;drl:0.53");
}

TEST(SummaryTest, PlannerUsageSkipsMalformedEntries) {
  EpisodeRow a = Row("aio_rule", "success", 0, 10, 0.1);
  a.planner_usage = "teb:0.5;garbage;drl:abc;:0.2;mpc:-1;dwa:nan;mpc:0.5";
  EpisodeRow no_calls = a;
  no_calls.planner_calls = 0;  // e.g. an error episode: no weight
  no_calls.planner_usage = "rlca:1";
  EXPECT_EQ(SummarizeEpisodes({a, no_calls})[0].planner_usage,
            "teb:0.50;mpc:0.50");
  a.planner_usage = "nothing valid";
  EXPECT_EQ(SummarizeEpisodes({a})[0].planner_usage, "");
}

TEST(SummaryTest, PlannerUsageSharesSumToOne) {
  EpisodeRow a = Row("aio_rule", "success", 0, 10, 0.1);
  a.planner_usage = "a:0.3333;b:0.3333;c:0.3334";
  EpisodeRow b = a;
  b.planner_usage = "c:0.005;d:0.995";
  b.planner_calls = 7;
  const std::string usage = SummarizeEpisodes({a, b})[0].planner_usage;
  // Exact shares: a, b 3.333/17 = 0.196; c 3.369/17 = 0.198; d 6.965/17 =
  // 0.410.
  const std::map<std::string, double> exact = {{"a", 3.333 / 17},
                                               {"b", 3.333 / 17},
                                               {"c", 3.369 / 17},
                                               {"d", 6.965 / 17}};
  double sum = 0.0;
  std::vector<std::string> names;
  for (absl::string_view entry : absl::StrSplit(usage, ';')) {
    const std::vector<std::string> kv = absl::StrSplit(entry, ':');
    ASSERT_EQ(kv.size(), 2u) << usage;
    double share = 0.0;
    ASSERT_TRUE(absl::SimpleAtod(kv[1], &share)) << usage;
    EXPECT_NEAR(share, exact.at(kv[0]), 0.01) << usage;
    names.push_back(kv[0]);
    sum += share;
  }
  EXPECT_NEAR(sum, 1.0, 0.011) << usage;
  EXPECT_THAT(names, ::testing::ElementsAre("a", "b", "c", "d"));
}

TEST(SummaryTableTest, ShowsRateIntervalSwitchesAndUsage) {
  std::vector<EpisodeRow> rows(10, Row("aio_rule", "success", 0, 10, 0.1));
  rows[0].switches = 5;
  rows[0].planner_usage = "teb:0.5;drl:0.5";
  const std::string table = FormatSummaryTable(SummarizeEpisodes(rows), "");
  EXPECT_THAT(table, ::testing::HasSubstr("switch/ep"));
  EXPECT_THAT(table, ::testing::HasSubstr("usage"));
  // 10/10: Wilson [10 / (10 + z^2), 1].
  EXPECT_THAT(table, ::testing::HasSubstr(" 1.000 [0.722,1.000] "));
  EXPECT_THAT(table,
              ::testing::HasSubstr(" 0.50 teb:0.05;drl:0.05;dwa:0.90\n"));
}

constexpr char kReference[] =
    "map,agents,planner,success_rate,collisions_per_episode,travel_time_s,"
    "distance_m,local_planner_ms_per_call,share_drl\n"
    "eval_indoor,10,teb,0.860,0.140,40.680,13.094,5.862,\n"
    "eval_indoor,10,aio_learned,0.940,0.030,52.569,16.642,2.508,0.793\n"
    "eval_indoor,,aio_rule,0.960,0.040,,,,\n";

std::vector<std::string> TableLines(const std::string& planner,
                                    const std::string& reference) {
  EpisodeRow r = Row(planner, "success", 0, 10, 0.1);
  r.agents = 10;
  const std::string table =
      FormatSummaryTable(SummarizeEpisodes({r}), reference);
  return absl::StrSplit(table, '\n', absl::SkipEmpty());
}

TEST(SummaryTableTest, SwitchingPlannerShowsBothOriginalSwitches) {
  const std::vector<std::string> lines = TableLines("aio_rule", kReference);
  ASSERT_EQ(lines.size(), 4u) << absl::StrJoin(lines, "\n");
  EXPECT_THAT(lines[1], ::testing::StartsWith("aio_rule "));
  EXPECT_THAT(lines[2], ::testing::StartsWith("  (orig. learned)"));
  EXPECT_THAT(lines[2], ::testing::HasSubstr("0.940 [0.875,0.972]"));
  EXPECT_THAT(lines[2], ::testing::EndsWith(" drl:0.79"));
  // The map-level rule row holds for any agent count; its agents say so.
  EXPECT_THAT(lines[3], ::testing::StartsWith("  (orig. rule)"));
  EXPECT_THAT(lines[3],
              ::testing::HasSubstr(" map   100 0.960 [0.902,0.984]          0.040"));
}

TEST(SummaryTableTest, OtherSwitchingPlannersShowThemToo) {
  const std::vector<std::string> lines = TableLines("aio_oracle", kReference);
  ASSERT_EQ(lines.size(), 4u) << absl::StrJoin(lines, "\n");
  EXPECT_THAT(lines[2], ::testing::StartsWith("  (orig. learned)"));
  EXPECT_THAT(lines[3], ::testing::StartsWith("  (orig. rule)"));
}

TEST(SummaryTableTest, FixedPlannerShowsOnlyItsOwnOriginal) {
  const std::vector<std::string> lines = TableLines("teb", kReference);
  ASSERT_EQ(lines.size(), 3u) << absl::StrJoin(lines, "\n");
  EXPECT_THAT(lines[2], ::testing::StartsWith("  (original)"));
  EXPECT_THAT(lines[2], ::testing::HasSubstr("0.860 [0.779,0.915]"));
  const std::string table = absl::StrJoin(lines, "\n");
  EXPECT_THAT(table, ::testing::Not(::testing::HasSubstr("(orig. rule)")));
  EXPECT_THAT(table, ::testing::Not(::testing::HasSubstr("(orig. learned)")));
}

TEST(SummaryTableTest, ShippedReferenceHasMapLevelRuleRows) {
  std::ifstream file("data/arena_eval/reference_results.csv");
  ASSERT_TRUE(file.good());
  std::stringstream text;
  text << file.rdbuf();
  EpisodeRow r = Row("aio_rule", "success", 0, 10, 0.1);
  r.map = "eval_outdoor";
  r.agents = 20;
  const std::string table =
      FormatSummaryTable(SummarizeEpisodes({r}), text.str());
  EXPECT_THAT(table, ::testing::HasSubstr("(orig. rule)"));
  EXPECT_THAT(table, ::testing::HasSubstr("1.000 [0.963,1.000]          0.000"));
  EXPECT_THAT(table, ::testing::HasSubstr("drl:0.77"));  // outdoor 20 learned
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
