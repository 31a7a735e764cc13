// bazel run //experiments:compare -- DIR [DIR ...] --baseline=PLANNER [--out=DIR]
// Paired comparison of every planner against a baseline over the trials both
// faced (same world and episode = same seed), per cell: success by the exact
// McNemar test, collisions and (both-successful) travel time by a paired
// bootstrap. Reads DIR/episodes.csv (or episodes.partial.csv of a run still
// going). With several runs, planners are named "<planner>@<run folder>" so
// one run's planner can be the baseline of another's (e.g. an ablation).
// Prints the table and writes compare.csv into --out (default: the first
// DIR).

#include <cstdio>
#include <string>
#include <vector>

#include "absl/flags/flag.h"
#include "absl/flags/parse.h"
#include "absl/strings/str_cat.h"
#include "core/file_io.h"
#include "experiments/paired_comparison.h"
#include "experiments/results_table.h"

ABSL_FLAG(std::string, baseline, "teb", "planner every other one is compared with");
ABSL_FLAG(std::string, out, "", "folder for compare.csv (default: the first run)");
ABSL_FLAG(uint64_t, seed, 1, "bootstrap seed");

namespace {

int Fail(const std::string& message) {
  std::fprintf(stderr, "error: %s\n", message.c_str());
  return 1;
}

std::string Basename(std::string dir) {
  while (dir.size() > 1 && dir.back() == '/') dir.pop_back();
  const size_t slash = dir.find_last_of('/');
  return slash == std::string::npos ? dir : dir.substr(slash + 1);
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<char*> args = absl::ParseCommandLine(argc, argv);
  if (args.size() < 2) return Fail("usage: compare DIR [DIR ...] --baseline=PLANNER");
  std::vector<aio::EpisodeRow> rows;
  for (size_t i = 1; i < args.size(); ++i) {
    auto parsed = aio::ReadRunEpisodes(aio::ResolveInputPath(args[i]));
    if (!parsed.ok()) return Fail(std::string(parsed.status().message()));
    for (aio::EpisodeRow& r : *parsed) {
      if (args.size() > 2) r.planner = absl::StrCat(r.planner, "@", Basename(args[i]));
      rows.push_back(std::move(r));
    }
  }
  const std::string baseline = absl::GetFlag(FLAGS_baseline);
  const auto comparison = aio::CompareToBaseline(rows, baseline, absl::GetFlag(FLAGS_seed));
  if (comparison.empty()) {
    return Fail(absl::StrCat("no episodes of baseline '", baseline,
                             "' paired with another planner's"));
  }
  std::printf("%s", aio::FormatComparisonTable(comparison).c_str());
  std::string out = absl::GetFlag(FLAGS_out);
  out = aio::ResolveOutputPath(out.empty() ? std::string(args[1]) : out);
  if (auto s = aio::MakeDirs(out); !s.ok()) return Fail(std::string(s.message()));
  const std::string csv = aio::JoinPath(out, "compare.csv");
  if (auto s = aio::WriteFileAtomic(csv, aio::ComparisonToCsv(comparison)); !s.ok()) {
    return Fail(std::string(s.message()));
  }
  std::printf("wrote %s\n", csv.c_str());
  return 0;
}
