// Training checkpoints: the header check that --resume runs before it loads
// a file (DataLoss for a corrupt or truncated one).
#include "learning/ppo/ppo_agent.h"
#include "tests/fuzz/fuzz_driver.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = aio::WriteFuzzFile("ckpt_00000001.ckpt", data, size);
  aio::ReadCheckpointHeader(path).IgnoreError();
  return 0;
}
