#include "planning/local/common/social_rollout.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "absl/strings/str_cat.h"
#include "planning/local/common/people_prediction.h"
#include "planning/local/config_check.h"

namespace aio {
namespace {

// The others' and the walls' push on person i, everyone at `x`.
Vec2 Push(size_t i, const std::vector<DynamicObstacle>& people, const std::vector<Vec2>& x,
          const Costmap* map, const planning::SocialPrediction& params) {
  const double a = params.social_strength(), b = params.social_range_m();
  const double reach = b * std::log(1000.0);  // terms below 1e-3 A left out
  constexpr double kGradStep = 0.05;          // m, the wall distance's slope
  Vec2 f = Vec2::Zero();
  for (size_t j = 0; j < x.size(); ++j) {
    if (j == i) continue;
    const Vec2 d = x[i] - x[j];
    const double rs = people[i].radius + people[j].radius;
    const double dist2 = d.squaredNorm();
    if (dist2 > (rs + reach) * (rs + reach) || dist2 < 1e-18) continue;
    const double dist = std::sqrt(dist2);
    f += params.social_factor() * a * std::exp((rs - dist) / b) / dist * d;
  }
  if (map != nullptr && params.wall_factor() != 0.0) {
    const double wall = map->DistanceAt(x[i].x(), x[i].y());
    const double near = std::exp(-(wall - people[i].radius) / params.wall_sigma_m());
    if (near > 1e-3) {
      const Vec2 grad(map->DistanceAt(x[i].x() + kGradStep, x[i].y()) -
                          map->DistanceAt(x[i].x() - kGradStep, x[i].y()),
                      map->DistanceAt(x[i].x(), x[i].y() + kGradStep) -
                          map->DistanceAt(x[i].x(), x[i].y() - kGradStep));
      const double g = grad.norm();
      if (g > 1e-9) f += params.wall_factor() * near / g * grad;
    }
  }
  return f;
}

}  // namespace

absl::Status CheckSocialPrediction(absl::string_view section,
                                   const planning::SocialPrediction& sp) {
  const std::string name = absl::StrCat(section, ".social_prediction");
  const absl::Status checks[] = {
      CheckConfigField(name, sp.relaxation_s() > 0.0, "relaxation_s", sp.relaxation_s(), "> 0"),
      CheckConfigField(name, sp.social_factor() >= 0.0, "social_factor", sp.social_factor(),
                       ">= 0"),
      CheckConfigField(name, sp.social_strength() >= 0.0, "social_strength",
                       sp.social_strength(), ">= 0"),
      CheckConfigField(name, sp.social_range_m() > 0.0, "social_range_m", sp.social_range_m(),
                       "> 0"),
      CheckConfigField(name, sp.wall_factor() >= 0.0, "wall_factor", sp.wall_factor(), ">= 0"),
      CheckConfigField(name, sp.wall_sigma_m() > 0.0, "wall_sigma_m", sp.wall_sigma_m(), "> 0"),
      CheckConfigField(name, sp.max_wish_mps() > 0.0, "max_wish_mps", sp.max_wish_mps(), "> 0"),
      CheckConfigField(name, sp.observed_period_s() > 0.0, "observed_period_s",
                       sp.observed_period_s(), "> 0"),
  };
  return FirstError(checks);
}

std::vector<Vec2> TellWishes(const std::vector<DynamicObstacle>& people, const Costmap* map,
                             const planning::SocialPrediction& params) {
  const size_t n = people.size();
  std::vector<Vec2> wish(n);
  for (size_t i = 0; i < n; ++i) wish[i] = people[i].velocity;
  if (!params.infer_wish()) return wish;
  // The model's last step, undone: it went from v - T a at x - T v (T the
  // period the acceleration is measured over) by (u - v_before) / tau +
  // pushes there, so u = v_before + tau (a - pushes).
  const double period = params.observed_period_s();
  std::vector<Vec2> before(n);
  for (size_t i = 0; i < n; ++i) before[i] = people[i].position - period * people[i].velocity;
  for (size_t i = 0; i < n; ++i) {
    if (!PeoplePrediction::Walking(people[i])) continue;
    const Vec2 v_before = people[i].velocity - period * people[i].acceleration;
    const Vec2 u = v_before + params.relaxation_s() *
                                  (people[i].acceleration - Push(i, people, before, map, params));
    const double speed = u.norm();
    if (speed < 1e-9) continue;
    // At least as fast as they walk now, at most max_wish_mps.
    const double keep = std::max(people[i].velocity.norm(), std::min(speed, params.max_wish_mps()));
    wish[i] = keep / speed * u;
  }
  return wish;
}

std::vector<std::vector<Vec2>> SocialRollout(const std::vector<DynamicObstacle>& people,
                                             const Costmap* map,
                                             const planning::SocialPrediction& params,
                                             double step_s, int steps) {
  const size_t n = people.size();
  const std::vector<Vec2> wish = TellWishes(people, map, params);
  std::vector<Vec2> x(n), v(n), acc(n);
  std::vector<double> cap(n);
  for (size_t i = 0; i < n; ++i) {
    x[i] = people[i].position;
    v[i] = people[i].velocity;
    cap[i] = wish[i].norm();
  }
  const double h = step_s;
  std::vector<std::vector<Vec2>> out(steps, std::vector<Vec2>(n));
  for (int k = 0; k < steps; ++k) {
    for (size_t i = 0; i < n; ++i) {
      acc[i] = PeoplePrediction::Walking(people[i])
                   ? Vec2((wish[i] - v[i]) / params.relaxation_s() + Push(i, people, x, map, params))
                   : Vec2::Zero();
    }
    for (size_t i = 0; i < n; ++i) {
      if (PeoplePrediction::Walking(people[i])) {
        v[i] += h * acc[i];
        const double speed = v[i].norm();
        if (speed > cap[i]) v[i] *= cap[i] / speed;
        const Vec2 next = x[i] + h * v[i];
        if (map == nullptr || map->DistanceAt(next.x(), next.y()) >= people[i].radius) {
          x[i] = next;
        }
      }
      out[k][i] = x[i];
    }
  }
  return out;
}

}  // namespace aio
