// The episodes CSV that --resume and //experiments:summarize read back
// (a partial log may be torn or edited); parsed rows are summarized too.
#include <string>

#include "experiments/results_table.h"
#include "tests/fuzz/fuzz_driver.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  auto rows = aio::ParseEpisodesCsv(text, "fuzz.csv");
  if (rows.ok()) aio::SummaryToCsv(aio::SummarizeEpisodes(*rows));
  return 0;
}
