// RandomSwitch: a random candidate at every decision (the ablation that
// shows what choosing by chance gives). Config: RandomSwitchConfig. The
// stream is seeded at Reset from the episode seed and config.seed, so the
// same episode gives the same choices.

#include <cmath>
#include <memory>
#include <random>

#include "absl/strings/str_cat.h"
#include "planning/switch/planner_switch.h"

namespace aio {
namespace {

class RandomSwitch : public PlannerSwitch {
 public:
  static absl::StatusOr<std::unique_ptr<PlannerSwitch>> Create(
      const planning::PlannerSwitchConfig& config,
      const std::vector<std::string>& candidates) {
    const planning::RandomSwitchConfig& c = config.random();
    std::vector<double> weights(c.weights().begin(), c.weights().end());
    if (weights.empty()) weights.assign(candidates.size(), 1.0);
    if (weights.size() != candidates.size()) {
      return absl::InvalidArgumentError(
          absl::StrCat("random.weights: ", weights.size(), " weights for ",
                       candidates.size(), " candidates"));
    }
    double sum = 0.0;
    for (size_t i = 0; i < weights.size(); ++i) {
      if (!(weights[i] >= 0.0) || !std::isfinite(weights[i])) {
        return absl::InvalidArgumentError(absl::StrCat(
            "random.weights[", i, "] = ", weights[i], ": must be >= 0"));
      }
      sum += weights[i];
    }
    if (!(sum > 0.0)) {
      return absl::InvalidArgumentError("random.weights: all zero");
    }
    return std::unique_ptr<PlannerSwitch>(
        new RandomSwitch(candidates, weights, c.seed()));
  }

  void Reset(uint64_t episode_seed) override {
    rng_.seed(episode_seed ^ (seed_ * 0x9E3779B97F4A7C15ull + 0x72616e64ull));
  }
  std::unique_ptr<PlannerSwitch> Clone() const override {
    return std::make_unique<RandomSwitch>(*this);
  }

 private:
  RandomSwitch(const std::vector<std::string>& candidates,
               const std::vector<double>& weights, uint64_t seed)
      : PlannerSwitch("random", candidates),
        pick_(weights.begin(), weights.end()),
        seed_(seed) {
    Reset(0);
  }
  absl::StatusOr<int> DoChoose(const SwitchContext&) override {
    return pick_(rng_);
  }

  std::discrete_distribution<int> pick_;
  uint64_t seed_;
  std::mt19937_64 rng_;
};

AIO_REGISTER_PLANNER_SWITCH(kRandom, "random", &RandomSwitch::Create);

}  // namespace
}  // namespace aio
