#pragma once
// Generalized advantage estimation (Schulman et al. 2016) over a rollout of
// `num_steps` decisions of `num_envs` environments, stored step-major:
// element [t * num_envs + e].
//
// dones[t * num_envs + e] != 0 means the episode of env e ended with step t,
// so no value is bootstrapped across it. last_values[e] is V(s_T) of the
// observation after the final step. Returns advantages and returns
// (advantage + value), same layout. The caller guarantees the sizes
// (num_steps * num_envs, and num_envs for last_values).

#include <vector>

namespace aio {

struct GaeResult {
  std::vector<float> advantages;
  std::vector<float> returns;
};

GaeResult ComputeGae(const std::vector<float>& rewards,
                     const std::vector<float>& values,
                     const std::vector<unsigned char>& dones,
                     const std::vector<float>& last_values, int num_steps,
                     int num_envs, double gamma, double lambda);

}  // namespace aio
