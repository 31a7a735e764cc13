#pragma once
// SocialRollout: where the people in view will be, walked on together by a
// social-force model (Helbing & Molnar), each relaxing towards the velocity
// they wish, pushed apart from each other and from the walls. What a
// velocity held alone misses in a crowd: people who are about to meet step
// round each other, and people being pushed aside now walk back to their
// way once past.
//
// Each step of h seconds, for person i with wish u_i (TellWishes: their
// velocity now, or told from how they move):
//   dv_i/dt = (u_i - v_i) / relaxation_s
//           + wall_factor exp(-(d_wall - r_i) / wall_sigma_m) grad d_wall
//           + social_factor sum_j A exp((r_i + r_j - d_ij) / B) n_ji
// |v_i| held to at most |u_i|, and no step into a wall (within r_i of it).
// People standing (slower than stand_mps) stay where they are but push the
// others.

#include <vector>

#include "core/geometry.h"
#include "perception/costmap.h"

namespace aio {

struct SocialRolloutParams {
  double relaxation_s = 0.5;
  double social_factor = 5.0;
  double social_strength = 2.1;  // A, m/s^2
  double social_range_m = 0.3;   // B
  double wall_factor = 1.0;
  double wall_sigma_m = 0.8;
  double stand_mps = 0.25;
  double step_s = 0.1;
  // The wish from what the model says moved them over the last period:
  // u = v_before + relaxation_s (a - f), with a their acceleration over
  // that period, v_before = v - T a their velocity at its start and f the
  // pushes of the others and the walls where everyone was then (each a
  // period's walk back); held to at most max_wish_mps.
  // false: their velocity now.
  bool infer_wish = false;
  double max_wish_mps = 1.0;
  // The period their acceleration is measured over (the control period).
  double observed_period_s = 0.1;
};

// Each person's wish (their velocity now, or told from how they move:
// infer_wish); standing people's is their velocity.
std::vector<Vec2> TellWishes(const std::vector<DynamicObstacle>& people, const Costmap* map,
                             const SocialRolloutParams& params);

// positions[k][i]: person i at (k + 1) * params.step_s from now, k < steps.
// `map` may be null (no walls).
std::vector<std::vector<Vec2>> SocialRollout(const std::vector<DynamicObstacle>& people,
                                             const Costmap* map,
                                             const SocialRolloutParams& params, int steps);

}  // namespace aio
