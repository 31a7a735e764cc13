// arena-tools scenario JSON, read from a file as users give it.
#include "formats/arena_scenario.h"
#include "tests/fuzz/fuzz_driver.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = aio::WriteFuzzFile("eval_indoor_obs05.json", data, size);
  aio::LoadArenaScenario(path, aio::FuzzScratchDir()).IgnoreError();
  return 0;
}
