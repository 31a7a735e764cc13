#include "learning/ppo/gae.h"

#include <cstddef>

namespace aio {

GaeResult ComputeGae(const std::vector<float>& rewards,
                     const std::vector<float>& values,
                     const std::vector<unsigned char>& dones,
                     const std::vector<float>& last_values, int num_steps,
                     int num_envs, double gamma, double lambda) {
  GaeResult out;
  const size_t n = static_cast<size_t>(num_steps) * num_envs;
  out.advantages.assign(n, 0.0f);
  out.returns.assign(n, 0.0f);
  for (int e = 0; e < num_envs; ++e) {
    double gae = 0.0;
    for (int t = num_steps - 1; t >= 0; --t) {
      const size_t i = static_cast<size_t>(t) * num_envs + e;
      const double next_value =
          t == num_steps - 1 ? last_values[e] : values[i + num_envs];
      const double not_done = dones[i] ? 0.0 : 1.0;
      const double delta =
          rewards[i] + gamma * next_value * not_done - values[i];
      gae = delta + gamma * lambda * not_done * gae;
      out.advantages[i] = static_cast<float>(gae);
      out.returns[i] = static_cast<float>(gae + values[i]);
    }
  }
  return out;
}

}  // namespace aio
