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
// People standing (slower than PeoplePrediction::kWalkingMps) stay where
// they are but push the others. The constants: planning::SocialPrediction.

#include <vector>

#include "absl/status/status.h"
#include "absl/strings/string_view.h"
#include "core/geometry.h"
#include "perception/costmap.h"
#include "planning/local/common/social_prediction.pb.h"

namespace aio {

// OK, or the first field of `model` out of range, named
// "<section>.social_prediction.<field> = <value>: must be <rule>".
absl::Status CheckSocialPrediction(absl::string_view section,
                                   const planning::SocialPrediction& model);

// Each person's wish: their velocity now, or (model.infer_wish) told from
// how they moved over the last model.observed_period_s, undoing the model's
// step: u = v_before + relaxation_s (a - f), with a their acceleration,
// v_before = v - T a and f the others' and the walls' pushes where everyone
// was a period ago; at least as fast as they walk now, at most
// max_wish_mps. Standing people's is their velocity.
std::vector<Vec2> TellWishes(const std::vector<DynamicObstacle>& people, const Costmap* map,
                             const planning::SocialPrediction& model);

// positions[k][i]: person i at (k + 1) * step_s from now, k < steps.
// `map` may be null (no walls).
std::vector<std::vector<Vec2>> SocialRollout(const std::vector<DynamicObstacle>& people,
                                             const Costmap* map,
                                             const planning::SocialPrediction& model,
                                             double step_s, int steps);

}  // namespace aio
