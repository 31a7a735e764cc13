#include "experiments/results_table.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"

namespace aio {
namespace {

constexpr int kEpisodeColumns = 25;

std::string Quote(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c == '\n' ? ' ' : c;
  }
  return out + "\"";
}

// Splits one CSV line honouring double quotes.
std::vector<std::string> SplitCsvLine(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        fields.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        fields.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.emplace_back();
    } else {
      fields.back() += c;
    }
  }
  return fields;
}

double Median(std::vector<double> v) { return Percentile(std::move(v), 50.0); }

std::string Num(double v) { return absl::StrFormat("%.4f", v); }
// Empty for NaN (unknown).
std::string NumOrEmpty(double v) { return std::isnan(v) ? "" : Num(v); }
bool ParseNumOrEmpty(const std::string& field, double* v) {
  if (field.empty()) {
    *v = std::nan("");
    return true;
  }
  return absl::SimpleAtod(field, v);
}

}  // namespace

double Percentile(std::vector<double> values, double pct) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const double rank = pct / 100.0 * (values.size() - 1);
  const size_t lo = static_cast<size_t>(std::floor(rank));
  const size_t hi = std::min(values.size() - 1, lo + 1);
  const double f = rank - lo;
  return values[lo] * (1.0 - f) + values[hi] * f;
}

std::vector<SummaryRow> SummarizeEpisodes(const std::vector<EpisodeRow>& rows) {
  using Key = std::tuple<std::string, std::string, int>;
  std::vector<Key> order;
  std::map<Key, std::vector<const EpisodeRow*>> groups;
  for (const EpisodeRow& r : rows) {
    Key key{r.planner, r.map, r.agents};
    if (groups.find(key) == groups.end()) order.push_back(key);
    groups[key].push_back(&r);
  }
  std::vector<SummaryRow> out;
  for (const Key& key : order) {
    const auto& group = groups[key];
    SummaryRow s;
    std::tie(s.planner, s.map, s.agents) = key;
    s.episodes = static_cast<int>(group.size());
    int successes = 0, collision_free = 0, timeouts = 0, collisions = 0,
        static_collisions = 0;
    double length = 0.0, time = 0.0, driven_s = 0.0;
    std::vector<double> p50, p95, it50;
    for (const EpisodeRow* r : group) {
      collisions += r->collisions;
      driven_s += r->travel_time_s;
      static_collisions += r->static_collisions;
      if (r->collisions == 0) ++collision_free;
      if (r->outcome == "timeout") ++timeouts;
      if (r->outcome == "success") {
        ++successes;
        length += r->path_length_m;
        time += r->travel_time_s;
      }
      if (r->planner_calls > 0) {
        p50.push_back(r->planner_ms_p50);
        p95.push_back(r->planner_ms_p95);
        it50.push_back(r->iteration_ms_p50);
      }
    }
    const double n = std::max(1, s.episodes);
    s.success_rate = successes / n;
    s.collision_free_rate = collision_free / n;
    s.collisions_per_episode = collisions / n;
    s.static_collisions_per_episode = static_collisions / n;
    s.collisions_per_minute = driven_s > 0.0 ? 60.0 * collisions / driven_s : 0.0;
    s.timeout_rate = timeouts / n;
    s.path_length_m = successes ? length / successes : 0.0;
    s.travel_time_s = successes ? time / successes : 0.0;
    s.planner_ms_p50 = Median(p50);
    s.planner_ms_p95 = Median(p95);
    s.iteration_ms_p50 = Median(it50);
    out.push_back(s);
  }
  return out;
}

std::string EpisodesCsvHeader() {
  return "planner,map,agents,world_index,episode,seed,outcome,collisions,"
         "path_length_m,travel_time_s,planner_calls,planner_ms_mean,"
         "planner_ms_p50,planner_ms_p95,iteration_ms_mean,iteration_ms_p50,"
         "planner_usage,note,success,collision_free,static_collisions,"
         "start_x_m,start_y_m,goal_x_m,goal_y_m\n";
}

std::string EpisodeCsvLine(const EpisodeRow& r) {
  return absl::StrCat(
      Quote(r.planner), ",", Quote(r.map), ",", r.agents, ",", r.world_index,
      ",", r.episode, ",", r.seed, ",", r.outcome, ",", r.collisions, ",",
      Num(r.path_length_m), ",", Num(r.travel_time_s), ",", r.planner_calls,
      ",", Num(r.planner_ms_mean), ",", Num(r.planner_ms_p50), ",",
      Num(r.planner_ms_p95), ",", Num(r.iteration_ms_mean), ",",
      Num(r.iteration_ms_p50), ",", Quote(r.planner_usage), ",", Quote(r.note),
      ",", r.outcome == "success" ? 1 : 0, ",", r.collisions == 0 ? 1 : 0,
      ",", r.static_collisions, ",", NumOrEmpty(r.start_x_m), ",",
      NumOrEmpty(r.start_y_m), ",", NumOrEmpty(r.goal_x_m), ",",
      NumOrEmpty(r.goal_y_m), "\n");
}

std::string EpisodesToCsv(const std::vector<EpisodeRow>& rows) {
  std::string out = EpisodesCsvHeader();
  for (const EpisodeRow& r : rows) out += EpisodeCsvLine(r);
  return out;
}

std::string SummaryToCsv(const std::vector<SummaryRow>& rows) {
  std::string out =
      "planner,map,agents,episodes,success_rate,collision_free_rate,"
      "collisions_per_episode,timeout_rate,path_length_m,travel_time_s,"
      "planner_ms_p50,planner_ms_p95,iteration_ms_p50,"
      "static_collisions_per_episode,collisions_per_minute\n";
  for (const SummaryRow& s : rows) {
    absl::StrAppend(&out, Quote(s.planner), ",", Quote(s.map), ",", s.agents,
                    ",", s.episodes, ",", Num(s.success_rate), ",",
                    Num(s.collision_free_rate), ",",
                    Num(s.collisions_per_episode), ",", Num(s.timeout_rate),
                    ",", Num(s.path_length_m), ",", Num(s.travel_time_s), ",",
                    Num(s.planner_ms_p50), ",", Num(s.planner_ms_p95), ",",
                    Num(s.iteration_ms_p50), ",",
                    Num(s.static_collisions_per_episode), ",",
                    Num(s.collisions_per_minute), "\n");
  }
  return out;
}

absl::StatusOr<std::vector<EpisodeRow>> ParseEpisodesCsv(
    const std::string& text, const std::string& source) {
  std::vector<EpisodeRow> rows;
  int line_no = 0;
  for (absl::string_view raw : absl::StrSplit(text, '\n')) {
    ++line_no;
    std::string line(raw);
    if (line.empty() || (line_no == 1 && line.rfind("planner,", 0) == 0)) continue;
    const std::vector<std::string> f = SplitCsvLine(line);
    auto bad = [&](const char* column) {
      return absl::InvalidArgumentError(absl::StrCat(
          source, ":", line_no, ": bad value in column '", column, "'"));
    };
    if (f.size() != kEpisodeColumns) {
      return absl::InvalidArgumentError(absl::StrCat(
          source, ":", line_no, ": expected ", kEpisodeColumns, " columns, got ",
          f.size()));
    }
    EpisodeRow r;
    r.planner = f[0];
    r.map = f[1];
    r.outcome = f[6];
    r.planner_usage = f[16];
    r.note = f[17];
    if (!absl::SimpleAtoi(f[2], &r.agents)) return bad("agents");
    if (!absl::SimpleAtoi(f[3], &r.world_index)) return bad("world_index");
    if (!absl::SimpleAtoi(f[4], &r.episode)) return bad("episode");
    if (!absl::SimpleAtoi(f[5], &r.seed)) return bad("seed");
    if (!absl::SimpleAtoi(f[7], &r.collisions)) return bad("collisions");
    if (!absl::SimpleAtoi(f[20], &r.static_collisions)) {
      return bad("static_collisions");
    }
    if (!absl::SimpleAtod(f[8], &r.path_length_m)) return bad("path_length_m");
    if (!absl::SimpleAtod(f[9], &r.travel_time_s)) return bad("travel_time_s");
    if (!absl::SimpleAtoi(f[10], &r.planner_calls)) return bad("planner_calls");
    if (!absl::SimpleAtod(f[11], &r.planner_ms_mean)) return bad("planner_ms_mean");
    if (!absl::SimpleAtod(f[12], &r.planner_ms_p50)) return bad("planner_ms_p50");
    if (!absl::SimpleAtod(f[13], &r.planner_ms_p95)) return bad("planner_ms_p95");
    if (!absl::SimpleAtod(f[14], &r.iteration_ms_mean)) return bad("iteration_ms_mean");
    if (!absl::SimpleAtod(f[15], &r.iteration_ms_p50)) return bad("iteration_ms_p50");
    if (!ParseNumOrEmpty(f[21], &r.start_x_m)) return bad("start_x_m");
    if (!ParseNumOrEmpty(f[22], &r.start_y_m)) return bad("start_y_m");
    if (!ParseNumOrEmpty(f[23], &r.goal_x_m)) return bad("goal_x_m");
    if (!ParseNumOrEmpty(f[24], &r.goal_y_m)) return bad("goal_y_m");
    rows.push_back(std::move(r));
  }
  return rows;
}

std::string FormatSummaryTable(const std::vector<SummaryRow>& rows,
                               const std::string& reference_csv) {
  // (map, agents, planner) -> reference row fields.
  std::map<std::tuple<std::string, int, std::string>, std::vector<std::string>>
      reference;
  for (absl::string_view line : absl::StrSplit(reference_csv, '\n')) {
    const std::vector<std::string> f = SplitCsvLine(std::string(line));
    int agents = 0;
    if (f.size() < 8 || !absl::SimpleAtoi(f[1], &agents)) continue;
    reference[{f[0], agents, f[2]}] = f;
  }
  std::string out = absl::StrFormat(
      "%-16s %-20s %6s %5s %8s %8s %8s %8s %8s %8s %9s %9s\n", "planner", "map",
      "agents", "eps", "success", "coll/ep", "coll/min", "timeout", "path_m",
      "time_s", "plan_p50", "plan_p95");
  for (const SummaryRow& s : rows) {
    absl::StrAppendFormat(
        &out,
        "%-16s %-20s %6d %5d %8.3f %8.3f %8.3f %8.3f %8.2f %8.2f %9.3f %9.3f\n",
        s.planner, s.map, s.agents, s.episodes, s.success_rate,
        s.collisions_per_episode, s.collisions_per_minute, s.timeout_rate,
        s.path_length_m, s.travel_time_s, s.planner_ms_p50, s.planner_ms_p95);
    auto it = reference.find({s.map, s.agents, s.planner});
    if (it != reference.end()) {
      const auto& f = it->second;
      // The original reports travel time of successful episodes only:
      // its collisions per minute are approximate ("~").
      double coll = 0.0, time = 0.0;
      std::string per_minute;
      if (absl::SimpleAtod(f[4], &coll) && absl::SimpleAtod(f[5], &time) &&
          time > 0.0) {
        per_minute = absl::StrFormat("~%.3f", 60.0 * coll / time);
      }
      absl::StrAppendFormat(
          &out, "  %-14s %-20s %6s %5s %8s %8s %8s %8s %8s %8s %9s\n",
          "(original)", "", "", "100", f[3], f[4], per_minute, "", f[6], f[5],
          f[7]);
    }
  }
  return out;
}

}  // namespace aio
