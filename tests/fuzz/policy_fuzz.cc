// Exported policies (the shipped learned planners' and switches' files):
// PolicyModel::Load checks the layout; a model it accepts must also run a
// forward pass on an observation of its size.
#include <vector>

#include "learning/ppo/policy_model.h"
#include "tests/fuzz/fuzz_driver.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = aio::WriteFuzzFile("policy.pb", data, size);
  auto model = aio::PolicyModel::Load(path);
  if (model.ok() && model->observation_size() > 0 && model->observation_size() < (1 << 20)) {
    const std::vector<float> obs(model->observation_size(), 0.5f);
    model->Head(obs.data());
  }
  return 0;
}
