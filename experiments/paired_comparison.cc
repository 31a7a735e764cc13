#include "experiments/paired_comparison.h"

#include <algorithm>
#include <map>
#include <tuple>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"

namespace aio {
namespace {

using Cell = std::pair<std::string, int>;          // map, agents
using Trial = std::tuple<std::string, int, int, int>;  // map, agents, world, episode

bool Success(const EpisodeRow& r) { return r.outcome == "success"; }
bool Clean(const EpisodeRow& r) { return Success(r) && r.collisions == 0; }

bool Excludes0(const MeanInterval& m) { return m.lo > 0.0 || m.hi < 0.0; }

std::string Marks(const PairedComparison& c) {
  std::string m;
  if (c.mcnemar_p < 0.05) m += 's';
  if (c.clean_mcnemar_p < 0.05) m += 'k';
  if (Excludes0(c.collisions)) m += 'c';
  if (c.both_succeeded > 0 && Excludes0(c.travel_time_s)) m += 't';
  return m;
}

PairedComparison Compare(const std::string& planner, const std::string& baseline,
                         const Cell& cell,
                         const std::vector<std::pair<const EpisodeRow*,
                                                     const EpisodeRow*>>& pairs,
                         uint64_t seed) {
  PairedComparison c;
  c.planner = planner;
  c.baseline = baseline;
  c.map = cell.first;
  c.agents = cell.second;
  c.pairs = static_cast<int>(pairs.size());
  std::vector<double> collisions, time, length;
  for (const auto& [p, b] : pairs) {
    c.success += Success(*p);
    c.baseline_success += Success(*b);
    c.only_planner += Success(*p) && !Success(*b);
    c.only_baseline += !Success(*p) && Success(*b);
    c.clean += Clean(*p);
    c.baseline_clean += Clean(*b);
    c.only_planner_clean += Clean(*p) && !Clean(*b);
    c.only_baseline_clean += !Clean(*p) && Clean(*b);
    collisions.push_back(p->collisions - b->collisions);
    if (Success(*p) && Success(*b)) {
      time.push_back(p->travel_time_s - b->travel_time_s);
      length.push_back(p->path_length_m - b->path_length_m);
    }
  }
  if (c.pairs > 0) {
    c.success /= c.pairs;
    c.baseline_success /= c.pairs;
    c.clean /= c.pairs;
    c.baseline_clean /= c.pairs;
  }
  c.mcnemar_p = McNemarExactP(c.only_planner, c.only_baseline);
  c.clean_mcnemar_p = McNemarExactP(c.only_planner_clean, c.only_baseline_clean);
  c.collisions = PairedBootstrap(collisions, seed);
  c.both_succeeded = static_cast<int>(time.size());
  c.travel_time_s = PairedBootstrap(time, seed + 1);
  c.path_length_m = PairedBootstrap(length, seed + 2);
  c.significant =
      c.mcnemar_p < 0.05 || c.clean_mcnemar_p < 0.05 || Excludes0(c.collisions);
  return c;
}

}  // namespace

std::vector<PairedComparison> CompareToBaseline(const std::vector<EpisodeRow>& rows,
                                                const std::string& baseline,
                                                uint64_t seed) {
  std::map<Trial, const EpisodeRow*> base;
  std::vector<std::string> planners;
  std::vector<Cell> cells;
  for (const EpisodeRow& r : rows) {
    const Cell cell{r.map, r.agents};
    if (std::find(cells.begin(), cells.end(), cell) == cells.end()) cells.push_back(cell);
    if (r.planner == baseline) {
      base[{r.map, r.agents, r.world_index, r.episode}] = &r;
    } else if (std::find(planners.begin(), planners.end(), r.planner) == planners.end()) {
      planners.push_back(r.planner);
    }
  }
  std::vector<PairedComparison> out;
  for (const std::string& p : planners) {
    for (const Cell& cell : cells) {
      std::vector<std::pair<const EpisodeRow*, const EpisodeRow*>> pairs;
      for (const EpisodeRow& r : rows) {
        if (r.planner != p || r.map != cell.first || r.agents != cell.second) continue;
        auto it = base.find({r.map, r.agents, r.world_index, r.episode});
        if (it != base.end()) pairs.emplace_back(&r, it->second);
      }
      if (!pairs.empty()) out.push_back(Compare(p, baseline, cell, pairs, seed));
    }
  }
  return out;
}

std::string ComparisonToCsv(const std::vector<PairedComparison>& rows) {
  std::string out =
      "planner,baseline,map,agents,pairs,success,baseline_success,only_planner,"
      "only_baseline,mcnemar_p,collisions_diff,collisions_diff_lo,"
      "collisions_diff_hi,both_succeeded,travel_time_diff_s,travel_time_diff_lo,"
      "travel_time_diff_hi,path_length_diff_m,path_length_diff_lo,"
      "path_length_diff_hi,significant,clean,baseline_clean,only_planner_clean,"
      "only_baseline_clean,clean_mcnemar_p\n";
  for (const PairedComparison& c : rows) {
    absl::StrAppendFormat(
        &out, "%s,%s,%s,%d,%d,%.4f,%.4f,%d,%d,%.6g,%.4f,%.4f,%.4f,%d,%.3f,%.3f,%.3f,"
              "%.3f,%.3f,%.3f,%d,%.4f,%.4f,%d,%d,%.6g\n",
        c.planner, c.baseline, c.map, c.agents, c.pairs, c.success,
        c.baseline_success, c.only_planner, c.only_baseline, c.mcnemar_p,
        c.collisions.mean, c.collisions.lo, c.collisions.hi, c.both_succeeded,
        c.travel_time_s.mean, c.travel_time_s.lo, c.travel_time_s.hi,
        c.path_length_m.mean, c.path_length_m.lo, c.path_length_m.hi,
        c.significant ? 1 : 0, c.clean, c.baseline_clean, c.only_planner_clean,
        c.only_baseline_clean, c.clean_mcnemar_p);
  }
  return out;
}

std::string FormatComparisonTable(const std::vector<PairedComparison>& rows) {
  std::string out = absl::StrFormat(
      "%-16s %-10s %-14s %6s %5s %15s %9s %15s %9s %24s %22s %s\n", "planner", "vs",
      "map", "agents", "pairs", "success", "McNemar p", "clean success", "McNemar p",
      "collisions diff [95%]", "time diff s [95%]", "marks");
  for (const PairedComparison& c : rows) {
    absl::StrAppendFormat(
        &out,
        "%-16s %-10s %-14s %6d %5d %6.3f - %6.3f %9.3g %6.3f - %6.3f %9.3g %7.3f [%6.3f,%6.3f] "
        "%6.1f [%5.1f,%5.1f] %s\n",
        c.planner, c.baseline, c.map, c.agents, c.pairs, c.success,
        c.baseline_success, c.mcnemar_p, c.clean, c.baseline_clean, c.clean_mcnemar_p,
        c.collisions.mean, c.collisions.lo,
        c.collisions.hi, c.travel_time_s.mean, c.travel_time_s.lo,
        c.travel_time_s.hi, Marks(c));
  }
  return out +
         "marks: s = success differs (McNemar p < 0.05), k = clean success "
         "differs (McNemar p < 0.05), c = the collision "
         "interval excludes 0, t = the time interval excludes 0\n";
}

}  // namespace aio
