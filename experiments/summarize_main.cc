// bazel run //experiments:summarize -- FILE.csv|DIR [FILE.csv|DIR ...] [--out=DIR]
// Merges episodes.csv files (shards of one run, or the episodes.partial.csv
// of a run still going or interrupted; a run's folder stands for its
// episodes.csv, else its episodes.partial.csv) and prints the summary table; with
// --out writes DIR/episodes.csv and DIR/summary.csv. A torn last line (a
// run killed mid-row) is dropped.

#include <cstdio>
#include <string>
#include <vector>

#include "absl/flags/flag.h"
#include "absl/flags/parse.h"
#include "core/file_io.h"
#include "experiments/results_table.h"

ABSL_FLAG(std::string, out, "", "folder for the merged episodes.csv and summary.csv");

int main(int argc, char** argv) {
  std::vector<char*> files = absl::ParseCommandLine(argc, argv);
  std::vector<aio::EpisodeRow> rows;
  for (size_t i = 1; i < files.size(); ++i) {
    const std::string path = aio::ResolveInputPath(files[i]);
    auto parsed = aio::ReadRunEpisodes(path);
    if (!parsed.ok()) {
      std::fprintf(stderr, "error: %s\n", std::string(parsed.status().message()).c_str());
      return 1;
    }
    rows.insert(rows.end(), parsed->begin(), parsed->end());
  }
  const std::vector<aio::SummaryRow> summary = aio::SummarizeEpisodes(rows);
  auto reference = aio::ReadFileToString(
      aio::ResolveInputPath("data/arena_eval/reference_results.csv"));
  std::printf("%s", aio::FormatSummaryTable(summary, reference.ok() ? *reference : "").c_str());
  const std::string out = absl::GetFlag(FLAGS_out);
  if (!out.empty()) {
    const std::string dir = aio::ResolveOutputPath(out);
    for (const auto& [name, text] :
         {std::pair<std::string, std::string>{"episodes.csv", aio::EpisodesToCsv(rows)},
          {"summary.csv", aio::SummaryToCsv(summary)}}) {
      if (auto s = aio::MakeDirs(dir); !s.ok()) return 1;
      if (auto s = aio::WriteFileAtomic(aio::JoinPath(dir, name), text); !s.ok()) {
        std::fprintf(stderr, "error: %s\n", std::string(s.message()).c_str());
        return 1;
      }
    }
    std::printf("wrote %s/{episodes,summary}.csv\n", dir.c_str());
  }
  return 0;
}
