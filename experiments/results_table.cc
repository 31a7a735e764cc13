#include "experiments/results_table.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>
#include <utility>

#include "absl/strings/match.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "core/file_io.h"
#include "absl/strings/strip.h"
#include "experiments/statistics.h"

namespace aio {
namespace {

constexpr int kEpisodeColumns = 37;
// Logs written before `door_waits` (36), before `give_ways` (35), before
// `recoveries` (34), before the metric columns (26) and before `switches`
// (25); their rows parse with 0 door waits, 0 give-ways, 0 recoveries,
// unknown metrics and 0 switches.
constexpr int kNoDoorWaitsColumns = 36;
constexpr int kNoGiveWaysColumns = 35;
constexpr int kNoRecoveriesColumns = 34;
constexpr int kNoMetricsColumns = 26;
constexpr int kOldEpisodeColumns = 25;

std::string Quote(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c == '\n' ? ' ' : c;
  }
  return out + "\"";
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

// Calls per planner name, in order of first appearance.
struct UsageWeights {
  std::vector<std::string> names;
  std::map<std::string, double> calls;
};

// Adds `calls` x each share of `usage` ("teb:0.8;drl:0.2"). Malformed
// entries are skipped: one bad log line must not cost the whole summary.
void AddUsage(const std::string& usage, int calls, UsageWeights* weights) {
  if (calls <= 0) return;
  for (absl::string_view entry : absl::StrSplit(usage, ';')) {
    const size_t colon = entry.find(':');
    if (colon == absl::string_view::npos) continue;
    const std::string name(absl::StripAsciiWhitespace(entry.substr(0, colon)));
    double share = 0.0;
    if (name.empty() || !absl::SimpleAtod(entry.substr(colon + 1), &share) ||
        !std::isfinite(share) || share < 0.0) {
      continue;
    }
    if (weights->calls.emplace(name, 0.0).second) {
      weights->names.push_back(name);
    }
    weights->calls[name] += share * calls;
  }
}

// "teb:0.81;drl:0.19". Rounds the cumulative shares to cents so that each
// share is within 0.01 of its exact value, none is negative, and they sum to
// exactly 1.00 (the rounding is absorbed along the way, not all by one name).
std::string FormatUsage(const UsageWeights& weights) {
  double total = 0.0;
  for (const auto& [name, calls] : weights.calls) total += calls;
  if (!(total > 0.0)) return "";
  std::vector<std::string> parts;
  double cumulative = 0.0;
  long previous_cents = 0;
  for (size_t i = 0; i < weights.names.size(); ++i) {
    cumulative += weights.calls.at(weights.names[i]);
    const long cents = i + 1 == weights.names.size()
                           ? 100
                           : std::lround(100.0 * cumulative / total);
    parts.push_back(absl::StrFormat("%s:%.2f", weights.names[i],
                                    (cents - previous_cents) / 100.0));
    previous_cents = cents;
  }
  return absl::StrJoin(parts, ";");
}

// Counts and sums over one (planner, map, agents) cell.
struct CellTally {
  int successes = 0, clean_successes = 0, collision_free = 0, timeouts = 0,
      collisions = 0, static_collisions = 0, switches = 0;
  double length = 0.0, time = 0.0, driven_s = 0.0;
  std::vector<double> p50, p95, it50;
  UsageWeights usage;
};

CellTally TallyCell(const std::vector<const EpisodeRow*>& group) {
  CellTally t;
  for (const EpisodeRow* r : group) {
    t.collisions += r->collisions;
    t.driven_s += r->travel_time_s;
    t.static_collisions += r->static_collisions;
    t.switches += r->switches;
    if (r->collisions == 0) ++t.collision_free;
    if (r->outcome == "timeout") ++t.timeouts;
    if (r->outcome == "success") {
      ++t.successes;
      if (r->collisions == 0) ++t.clean_successes;
      t.length += r->path_length_m;
      t.time += r->travel_time_s;
    }
    if (r->planner_calls > 0) {
      t.p50.push_back(r->planner_ms_p50);
      t.p95.push_back(r->planner_ms_p95);
      t.it50.push_back(r->iteration_ms_p50);
    }
    AddUsage(r->planner_usage, r->planner_calls, &t.usage);
  }
  return t;
}

// Means of the metric columns over the rows that have a value (successful
// episodes only for the path-quality metrics); NaN when none has.
std::vector<double> MetricMeans(const std::vector<const EpisodeRow*>& group) {
  std::vector<double> means;
  for (const EpisodeMetricColumn& c : EpisodeMetricColumns()) {
    double sum = 0.0;
    int n = 0;
    for (const EpisodeRow* r : group) {
      const double v = r->*c.field;
      if (std::isnan(v) || std::isinf(v)) continue;
      if (c.successful_only && r->outcome != "success") continue;
      sum += v;
      ++n;
    }
    means.push_back(n > 0 ? sum / n : std::nan(""));
  }
  return means;
}

// *rate = count / n, with its 95% Wilson interval.
void SetRate(int count, int n, double* rate, double* lo, double* hi) {
  *rate = n > 0 ? static_cast<double>(count) / n : 0.0;
  const RateInterval interval = WilsonInterval(count, n);
  *lo = interval.lo;
  *hi = interval.hi;
}

// Everything but the cell's key.
SummaryRow SummarizeCell(const std::vector<const EpisodeRow*>& group) {
  const CellTally t = TallyCell(group);
  SummaryRow s;
  s.episodes = static_cast<int>(group.size());
  const double n = std::max(1, s.episodes);
  SetRate(t.successes, s.episodes, &s.success_rate, &s.success_lo,
          &s.success_hi);
  SetRate(t.clean_successes, s.episodes, &s.clean_success_rate,
          &s.clean_success_lo, &s.clean_success_hi);
  SetRate(t.collision_free, s.episodes, &s.collision_free_rate,
          &s.collision_free_lo, &s.collision_free_hi);
  SetRate(t.timeouts, s.episodes, &s.timeout_rate, &s.timeout_lo,
          &s.timeout_hi);
  s.collisions_per_episode = t.collisions / n;
  s.static_collisions_per_episode = t.static_collisions / n;
  s.collisions_per_minute =
      t.driven_s > 0.0 ? 60.0 * t.collisions / t.driven_s : 0.0;
  s.path_length_m = t.successes ? t.length / t.successes : 0.0;
  s.travel_time_s = t.successes ? t.time / t.successes : 0.0;
  s.planner_ms_p50 = Median(t.p50);
  s.planner_ms_p95 = Median(t.p95);
  s.iteration_ms_p50 = Median(t.it50);
  s.switches_per_episode = t.switches / n;
  s.planner_usage = FormatUsage(t.usage);
  s.metrics = MetricMeans(group);
  return s;
}

}  // namespace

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
    // Episode order, not file order: shards merged in any order sum their
    // floating-point means in the same order and give the identical summary.
    std::vector<const EpisodeRow*>& cell = groups[key];
    std::stable_sort(cell.begin(), cell.end(), [](const EpisodeRow* a, const EpisodeRow* b) {
      return std::make_tuple(a->world_index, a->episode) <
             std::make_tuple(b->world_index, b->episode);
    });
    SummaryRow s = SummarizeCell(cell);
    std::tie(s.planner, s.map, s.agents) = key;
    out.push_back(std::move(s));
  }
  return out;
}

const std::vector<EpisodeMetricColumn>& EpisodeMetricColumns() {
  static const std::vector<EpisodeMetricColumn> kColumns = {
      {"curvature", &EpisodeRow::curvature, true},
      {"roughness", &EpisodeRow::roughness, true},
      {"angle_over_length_radpm", &EpisodeRow::angle_over_length_radpm, true},
      {"mean_speed_mps", &EpisodeRow::mean_speed_mps, true},
      {"jerk_mps3", &EpisodeRow::jerk_mps3, true},
      {"standstill_time_s", &EpisodeRow::standstill_time_s, true},
      {"min_pedestrian_distance_m", &EpisodeRow::min_pedestrian_distance_m, false},
      {"personal_space_time_s", &EpisodeRow::personal_space_time_s, false},
  };
  return kColumns;
}

std::string EpisodesCsvHeader() {
  std::string out =
      "planner,map,agents,world_index,episode,seed,outcome,collisions,"
      "path_length_m,travel_time_s,planner_calls,planner_ms_mean,"
      "planner_ms_p50,planner_ms_p95,iteration_ms_mean,iteration_ms_p50,"
      "planner_usage,note,success,collision_free,static_collisions,"
      "start_x_m,start_y_m,goal_x_m,goal_y_m,switches";
  for (const EpisodeMetricColumn& c : EpisodeMetricColumns()) {
    absl::StrAppend(&out, ",", c.name);
  }
  return out + ",recoveries,give_ways,door_waits\n";
}

namespace {

// ",v1,v2,..." of the metric columns (empty fields for unknown values).
std::string MetricFields(const EpisodeRow& r) {
  std::string out;
  for (const EpisodeMetricColumn& c : EpisodeMetricColumns()) {
    absl::StrAppend(&out, ",", NumOrEmpty(r.*c.field));
  }
  return out;
}

}  // namespace

std::string EpisodeCsvLine(const EpisodeRow& r) {
  return absl::StrCat(
      Quote(r.planner), ",", Quote(r.map), ",", r.agents, ",", r.world_index,
      ",", r.episode, ",", r.seed, ",", r.outcome, ",", r.collisions, ",",
      Num(r.path_length_m), ",", Num(r.travel_time_s), ",", r.planner_calls,
      ",", Num(r.planner_ms_mean), ",", Num(r.planner_ms_p50), ",",
      Num(r.planner_ms_p95), ",", Num(r.iteration_ms_mean), ",",
      Num(r.iteration_ms_p50), ",", Quote(r.planner_usage), ",", Quote(r.note),
      ",", r.outcome == "success" ? 1 : 0, ",", r.collisions == 0 ? 1 : 0, ",",
      r.static_collisions, ",", NumOrEmpty(r.start_x_m), ",",
      NumOrEmpty(r.start_y_m), ",", NumOrEmpty(r.goal_x_m), ",",
      NumOrEmpty(r.goal_y_m), ",", r.switches, MetricFields(r), ",",
      r.recoveries, ",", r.give_ways, ",", r.door_waits, "\n");
}

std::string EpisodesToCsv(const std::vector<EpisodeRow>& rows) {
  std::string out = EpisodesCsvHeader();
  for (const EpisodeRow& r : rows) out += EpisodeCsvLine(r);
  return out;
}

std::string SummaryToCsv(const std::vector<SummaryRow>& rows) {
  std::string out =
      "planner,map,agents,episodes,success_rate,success_rate_lo,"
      "success_rate_hi,clean_success_rate,clean_success_rate_lo,"
      "clean_success_rate_hi,collision_free_rate,collision_free_rate_lo,"
      "collision_free_rate_hi,collisions_per_episode,timeout_rate,"
      "timeout_rate_lo,timeout_rate_hi,path_length_m,travel_time_s,"
      "planner_ms_p50,planner_ms_p95,iteration_ms_p50,"
      "static_collisions_per_episode,collisions_per_minute,"
      "switches_per_episode,planner_usage";
  for (const EpisodeMetricColumn& c : EpisodeMetricColumns()) {
    absl::StrAppend(&out, ",", c.name);
  }
  out += "\n";
  for (const SummaryRow& s : rows) {
    absl::StrAppend(&out, Quote(s.planner), ",", Quote(s.map), ",", s.agents,
                    ",", s.episodes, ",", Num(s.success_rate), ",",
                    Num(s.success_lo), ",", Num(s.success_hi), ",",
                    Num(s.clean_success_rate), ",", Num(s.clean_success_lo), ",",
                    Num(s.clean_success_hi), ",", Num(s.collision_free_rate), ",", Num(s.collision_free_lo),
                    ",", Num(s.collision_free_hi), ",",
                    Num(s.collisions_per_episode), ",", Num(s.timeout_rate),
                    ",", Num(s.timeout_lo), ",", Num(s.timeout_hi), ",");
    absl::StrAppend(
        &out, Num(s.path_length_m), ",", Num(s.travel_time_s), ",",
        Num(s.planner_ms_p50), ",", Num(s.planner_ms_p95), ",",
        Num(s.iteration_ms_p50), ",", Num(s.static_collisions_per_episode), ",",
        Num(s.collisions_per_minute), ",", Num(s.switches_per_episode), ",",
        Quote(s.planner_usage));
    for (size_t k = 0; k < EpisodeMetricColumns().size(); ++k) {
      absl::StrAppend(&out, ",",
                      NumOrEmpty(k < s.metrics.size() ? s.metrics[k] : std::nan("")));
    }
    out += "\n";
  }
  return out;
}

namespace {

// Fills `r` from the fields of one episodes.csv row (25 or 26 of them);
// `where` is "source:line" for the error.
absl::Status ParseEpisodeFields(const std::vector<std::string>& f,
                                const std::string& where, EpisodeRow* r) {
  auto bad = [&](const char* column) {
    return absl::InvalidArgumentError(
        absl::StrCat(where, ": bad value in column '", column, "'"));
  };
  r->planner = f[0];
  r->map = f[1];
  r->outcome = f[6];
  r->planner_usage = f[16];
  r->note = f[17];
  if (!absl::SimpleAtoi(f[2], &r->agents)) return bad("agents");
  if (!absl::SimpleAtoi(f[3], &r->world_index)) return bad("world_index");
  if (!absl::SimpleAtoi(f[4], &r->episode)) return bad("episode");
  if (!absl::SimpleAtoi(f[5], &r->seed)) return bad("seed");
  if (!absl::SimpleAtoi(f[7], &r->collisions)) return bad("collisions");
  if (!absl::SimpleAtoi(f[20], &r->static_collisions)) {
    return bad("static_collisions");
  }
  if (!absl::SimpleAtod(f[8], &r->path_length_m)) return bad("path_length_m");
  if (!absl::SimpleAtod(f[9], &r->travel_time_s)) return bad("travel_time_s");
  if (!absl::SimpleAtoi(f[10], &r->planner_calls)) return bad("planner_calls");
  if (!absl::SimpleAtod(f[11], &r->planner_ms_mean)) {
    return bad("planner_ms_mean");
  }
  if (!absl::SimpleAtod(f[12], &r->planner_ms_p50)) {
    return bad("planner_ms_p50");
  }
  if (!absl::SimpleAtod(f[13], &r->planner_ms_p95)) {
    return bad("planner_ms_p95");
  }
  if (!absl::SimpleAtod(f[14], &r->iteration_ms_mean)) {
    return bad("iteration_ms_mean");
  }
  if (!absl::SimpleAtod(f[15], &r->iteration_ms_p50)) {
    return bad("iteration_ms_p50");
  }
  if (!ParseNumOrEmpty(f[21], &r->start_x_m)) return bad("start_x_m");
  if (!ParseNumOrEmpty(f[22], &r->start_y_m)) return bad("start_y_m");
  if (!ParseNumOrEmpty(f[23], &r->goal_x_m)) return bad("goal_x_m");
  if (!ParseNumOrEmpty(f[24], &r->goal_y_m)) return bad("goal_y_m");
  if (f.size() > kOldEpisodeColumns && !absl::SimpleAtoi(f[25], &r->switches)) {
    return bad("switches");
  }
  if (f.size() > kNoMetricsColumns) {
    const auto& columns = EpisodeMetricColumns();
    for (size_t k = 0; k < columns.size(); ++k) {
      if (!ParseNumOrEmpty(f[kNoMetricsColumns + k], &(r->*columns[k].field))) {
        return bad(columns[k].name);
      }
    }
  }
  if (f.size() > kNoRecoveriesColumns &&
      !absl::SimpleAtoi(f[kNoRecoveriesColumns], &r->recoveries)) {
    return bad("recoveries");
  }
  if (f.size() > kNoGiveWaysColumns &&
      !absl::SimpleAtoi(f[kNoGiveWaysColumns], &r->give_ways)) {
    return bad("give_ways");
  }
  if (f.size() > kNoDoorWaitsColumns &&
      !absl::SimpleAtoi(f[kNoDoorWaitsColumns], &r->door_waits)) {
    return bad("door_waits");
  }
  return absl::OkStatus();
}

}  // namespace

absl::StatusOr<std::vector<EpisodeRow>> ParseEpisodesCsv(
    const std::string& text, const std::string& source) {
  std::vector<EpisodeRow> rows;
  // A row has one of the layouts this code wrote over time (25: before
  // `switches`, 26: before the metric columns, 34: before `recoveries`, 35:
  // before `give_ways`, 36: before `door_waits`, 37: now), and at least as many
  // columns as the file's header: an older log resumed by a newer version
  // gets longer rows appended, while a row shorter than its header is a line
  // torn before its end.
  size_t header_columns = kEpisodeColumns;
  int line_no = 0;
  for (absl::string_view raw : absl::StrSplit(text, '\n')) {
    ++line_no;
    const std::string line(raw);
    if (line.empty()) continue;
    const std::vector<std::string> f = SplitCsvLine(line);
    if (line_no == 1 && line.rfind("planner,", 0) == 0) {
      header_columns = f.size();
      continue;
    }
    const std::string where = absl::StrCat(source, ":", line_no);
    const bool known = f.size() == kEpisodeColumns ||
                       f.size() == kNoDoorWaitsColumns ||
                       f.size() == kNoGiveWaysColumns ||
                       f.size() == kNoRecoveriesColumns ||
                       f.size() == kNoMetricsColumns ||
                       f.size() == kOldEpisodeColumns;
    if (!known || f.size() < header_columns) {
      return absl::InvalidArgumentError(absl::StrCat(
          where, ": expected ", kEpisodeColumns, " columns (", kNoGiveWaysColumns, ", ", kNoRecoveriesColumns,
          ", ", kNoMetricsColumns, " or ", kOldEpisodeColumns, " in older logs, not fewer than the header's ",
          header_columns, "), got ", f.size()));
    }
    EpisodeRow r;
    if (absl::Status s = ParseEpisodeFields(f, where, &r); !s.ok()) return s;
    rows.push_back(std::move(r));
  }
  return rows;
}

absl::StatusOr<std::vector<EpisodeRow>> ReadEpisodesFile(const std::string& path) {
  absl::StatusOr<std::string> text = ReadFileToString(path);
  if (!text.ok()) return text.status();
  if (!text->empty() && text->back() != '\n') {
    const size_t last = text->find_last_of('\n');
    text->resize(last == std::string::npos ? 0 : last + 1);
  }
  return ParseEpisodesCsv(*text, path);
}

absl::StatusOr<std::vector<EpisodeRow>> ReadRunEpisodes(const std::string& path) {
  if (!IsDirectory(path)) return ReadEpisodesFile(path);
  auto rows = ReadEpisodesFile(JoinPath(path, "episodes.csv"));
  if (!absl::IsNotFound(rows.status())) return rows;
  rows = ReadEpisodesFile(JoinPath(path, "episodes.partial.csv"));
  if (absl::IsNotFound(rows.status())) {
    return absl::NotFoundError(
        absl::StrCat(path, ": a folder with neither episodes.csv nor episodes.partial.csv"));
  }
  return rows;
}

namespace {

// Column names and widths of the terminal table; a negative width aligns
// left. The last column (usage) is not padded: it may be long.
struct TableColumn {
  const char* name;
  int width;
};
constexpr TableColumn kTableColumns[] = {
    {"planner", -18}, {"map", -20},   {"agents", 6},   {"eps", 5},
    {"success", -19}, {"clean", 5},   {"coll/ep", 8}, {"coll/min", 8},
    {"timeout", 8},
    {"path_m", 8},    {"time_s", 8},  {"plan_p50", 9}, {"plan_p95", 9},
    {"switch/ep", 9}, {"usage", 0}};

std::string TableLine(const std::vector<std::string>& cells) {
  std::string line;
  for (size_t i = 0; i < cells.size(); ++i) {
    const int width = kTableColumns[i].width;
    const int pad = std::abs(width) - static_cast<int>(cells[i].size());
    const std::string spaces(std::max(0, pad), ' ');
    absl::StrAppend(&line, i > 0 ? " " : "", width < 0 ? "" : spaces, cells[i],
                    width < 0 ? spaces : "");
  }
  return absl::StrCat(absl::StripTrailingAsciiWhitespace(line), "\n");
}

// "0.980 [0.930,0.994]": a rate with its 95% Wilson interval.
std::string RateWithInterval(double rate, const RateInterval& interval) {
  return absl::StrFormat("%.3f [%.3f,%.3f]", rate, interval.lo, interval.hi);
}

std::string OwnRow(const SummaryRow& s) {
  return TableLine(
      {s.planner, s.map, absl::StrCat(s.agents), absl::StrCat(s.episodes),
       RateWithInterval(s.success_rate, {s.success_lo, s.success_hi}),
       absl::StrFormat("%.3f", s.clean_success_rate),
       absl::StrFormat("%.3f", s.collisions_per_episode),
       absl::StrFormat("%.3f", s.collisions_per_minute),
       absl::StrFormat("%.3f", s.timeout_rate),
       absl::StrFormat("%.2f", s.path_length_m),
       absl::StrFormat("%.2f", s.travel_time_s),
       absl::StrFormat("%.3f", s.planner_ms_p50),
       absl::StrFormat("%.3f", s.planner_ms_p95),
       absl::StrFormat("%.2f", s.switches_per_episode), s.planner_usage});
}

// reference_results.csv: map, agents, planner, success_rate,
// collisions_per_episode, travel_time_s, distance_m,
// local_planner_ms_per_call, share_drl. Each published cell has 100 episodes.
constexpr size_t kReferenceColumns = 9;
constexpr int kReferenceEpisodes = 100;
// The agents of a map-level reference row (an empty agents field): numbers
// published per map type only, shown under every agent count of the map.
constexpr int kAnyAgents = -1;

// (map, agents, planner) -> the row's fields, padded to kReferenceColumns.
using ReferenceTable = std::map<std::tuple<std::string, int, std::string>,
                                std::vector<std::string>>;

ReferenceTable ParseReference(const std::string& csv) {
  ReferenceTable table;
  for (absl::string_view line : absl::StrSplit(csv, '\n')) {
    std::vector<std::string> f = SplitCsvLine(std::string(line));
    if (f.size() < 4) continue;
    int agents = kAnyAgents;
    // Non-empty and not an integer: the header.
    if (!f[1].empty() && !absl::SimpleAtoi(f[1], &agents)) continue;
    if (f.size() < kReferenceColumns) f.resize(kReferenceColumns);
    const std::string map = f[0], planner = f[2];
    table[{map, agents, planner}] = std::move(f);
  }
  return table;
}

// The cell's own row if published, else the map-level one; null if neither.
const std::vector<std::string>* FindReference(const ReferenceTable& table,
                                              const SummaryRow& s,
                                              const std::string& planner) {
  auto it = table.find({s.map, s.agents, planner});
  if (it == table.end()) it = table.find({s.map, kAnyAgents, planner});
  return it == table.end() ? nullptr : &it->second;
}

// (label, reference planner) pairs to print under a row of `planner`. Our
// switching planners ("aio...") are compared with both of the original's
// switches, whatever their own label.
std::vector<std::pair<std::string, std::string>> ReferencesFor(
    const std::string& planner) {
  const bool switching = absl::StartsWith(planner, "aio");
  std::vector<std::pair<std::string, std::string>> out;
  if (!switching || (planner != "aio_learned" && planner != "aio_rule")) {
    out.push_back({"(original)", planner});
  }
  if (switching) {
    out.push_back({"(orig. learned)", "aio_learned"});
    out.push_back({"(orig. rule)", "aio_rule"});
  }
  return out;
}

std::string ReferenceRow(const std::string& label,
                         const std::vector<std::string>& f) {
  // The original reports travel time of successful episodes only: its
  // collisions per minute are approximate ("~").
  double coll = 0.0, time = 0.0, rate = 0.0, share_drl = 0.0;
  std::string per_minute, success = f[3], usage;
  if (absl::SimpleAtod(f[4], &coll) && absl::SimpleAtod(f[5], &time) &&
      time > 0.0) {
    per_minute = absl::StrFormat("~%.3f", 60.0 * coll / time);
  }
  if (absl::SimpleAtod(f[3], &rate)) {
    const int successes =
        static_cast<int>(std::lround(rate * kReferenceEpisodes));
    success =
        RateWithInterval(rate, WilsonInterval(successes, kReferenceEpisodes));
  }
  if (absl::SimpleAtod(f[8], &share_drl)) {
    usage = absl::StrFormat("drl:%.2f", share_drl);
  }
  return TableLine({absl::StrCat("  ", label), "", f[1].empty() ? "map" : "",
                    absl::StrCat(kReferenceEpisodes), success, "", f[4], per_minute,
                    "", f[6], f[5], f[7], "", "", usage});
}

}  // namespace

std::string FormatSummaryTable(const std::vector<SummaryRow>& rows,
                               const std::string& reference_csv) {
  const ReferenceTable reference = ParseReference(reference_csv);
  std::vector<std::string> header;
  for (const TableColumn& column : kTableColumns) header.push_back(column.name);
  std::string out = TableLine(header);
  for (const SummaryRow& s : rows) {
    out += OwnRow(s);
    for (const auto& [label, planner] : ReferencesFor(s.planner)) {
      const std::vector<std::string>* f = FindReference(reference, s, planner);
      if (f != nullptr) out += ReferenceRow(label, *f);
    }
  }
  return out;
}

}  // namespace aio
