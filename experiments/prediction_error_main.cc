// bazel run -c opt //experiments:prediction_error -- --spec=SPEC [--episodes=N]
//     [--worlds=a,b] [--out=FILE.csv]
// How far the people's predicted walks (planning/local/common/
// people_prediction.h) are from where they then walk: every world of an
// experiment spec, N episodes each (the runner's seeds), the robot standing
// at its start, the people walking as the spec has them. Every
// --sample_every_s, each person's walk is predicted by each predictor and
// compared, --horizons seconds later, with where they are: the mean, median
// and 90th percentile of the distance, per world and over all, for
//   constant_velocity  their velocity held (PeoplePrediction without map,
//                      turns or replay)
//   cv_walls           + turning back at the walls their line meets
//   turns              + the places they were seen turning back
//   lattice            + replaying what they did before (the lattice's
//                      default prediction)
// and the lattice's split in two: the walks it foresaw (a replay, or one of
// their turning points ahead) and the others; and, a baseline of the field,
//   constant_turn      turning at the rate their acceleration shows (at most
//                      1.5 rad/s, for --turn_s), at constant speed
//   social             everyone walked on together by a social-force model,
//                      each keeping to their velocity now, pushed apart by
//                      each other and the walls (planning/local/common/
//                      social_rollout.h, the spec's social_force constants,
//                      or --model_scale times them); social_wish: each
//                      wishing the velocity told from how they move
// People standing (slower than PeoplePrediction::kWalkingMps) when the
// prediction is made are left out: their start delay says nothing of how
// well a walk is predicted. Prints a table; --out writes its rows as CSV.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "absl/flags/flag.h"
#include "absl/flags/parse.h"
#include "absl/flags/usage.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_split.h"
#include "core/file_io.h"
#include "core/process_setup.h"
#include "core/progress_line.h"
#include "core/status_macros.h"
#include "episode/episode_loop.h"
#include "experiments/experiment_runner.h"
#include "perception/costmap.h"
#include "planning/local/common/people_prediction.h"
#include "planning/local/common/social_rollout.h"
#include "proto/experiment_spec.pb.h"
#include "proto/spec_conversions.h"
#include "proto/text_spec.h"
#include "sim/world_map.h"

ABSL_FLAG(std::string, spec, "experiments/specs/arena_eval_aio_fast.textproto",
          "experiment spec whose worlds and people are predicted");
ABSL_FLAG(int, episodes, 10, "episodes per world (the runner's seeds)");
ABSL_FLAG(std::string, worlds, "", "only these worlds (names, comma-separated)");
ABSL_FLAG(std::string, horizons, "1,2,3,4", "seconds ahead, comma-separated");
ABSL_FLAG(double, sample_every_s, 0.5, "a prediction of everyone this often");
ABSL_FLAG(double, max_time_s, 120.0, "seconds of each episode watched");
ABSL_FLAG(double, hold_s, 6.0, "PeoplePrediction hold_s (lattice prediction_s)");
ABSL_FLAG(std::string, out, "", "CSV of the table's rows (optional)");
ABSL_FLAG(double, turn_s, 0.5, "constant_turn: seconds of turning");
ABSL_FLAG(double, model_scale, 1.0,
          "social, social_wish: the model's constants (people's push, its range, "
          "relaxation time, walls' push) this times the spec's: a model that is off");

namespace aio {
namespace {

struct Predictor {
  const char* name;
  bool map, turns, replay;
};
const Predictor kPredictors[] = {
    {"constant_velocity", false, false, false},
    {"cv_walls", true, false, false},
    {"turns", true, true, false},
    {"lattice", true, true, true},
};
constexpr int kNumPredictors = static_cast<int>(std::size(kPredictors));
// The table's rows: the predictors, then the lattice's split, then the
// constant turn rate.
constexpr int kLattice = 3;
constexpr int kLatticeForeseen = kNumPredictors, kLatticeUnforeseen = kNumPredictors + 1,
              kConstantTurn = kNumPredictors + 2, kSocial = kNumPredictors + 3,
              kSocialWish = kNumPredictors + 4, kRows = kNumPredictors + 5;
const char* RowName(int row) {
  if (row < kNumPredictors) return kPredictors[row].name;
  if (row == kLatticeForeseen) return "lattice_foreseen";
  if (row == kSocial) return "social";
  if (row == kSocialWish) return "social_wish";
  return row == kLatticeUnforeseen ? "lattice_unforeseen" : "constant_turn";
}

// Experimental: turning at the rate their acceleration shows (at most
// 1.5 rad/s, for at most turn_s), at constant speed, then straight on.
Vec2 ConstantTurn(const DynamicObstacle& p, double t, double turn_s) {
  const Vec2 v = p.velocity;
  const double speed = v.norm();
  double w = (v.x() * p.acceleration.y() - v.y() * p.acceleration.x()) / (speed * speed);
  w = std::clamp(w, -1.5, 1.5);
  Vec2 at = p.position;
  double heading = std::atan2(v.y(), v.x());
  const double h = 0.05;
  for (double s = 0; s < t - 1e-9; s += h) {
    if (s < turn_s) heading += w * h;
    at += speed * h * Vec2(std::cos(heading), std::sin(heading));
  }
  return at;
}

// A prediction waiting for its horizon: table row, horizon index, person,
// where they were predicted to be.
struct Pending {
  int row, horizon, person;
  Vec2 at;
};

// Errors (m) per world name ("all" too), predictor and horizon.
using Errors = std::map<std::string, std::vector<std::vector<std::vector<double>>>>;

double Quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  const size_t k = std::min(v.size() - 1, static_cast<size_t>(q * v.size()));
  std::nth_element(v.begin(), v.begin() + k, v.end());
  return v[k];
}

absl::Status Run() {
  const std::string spec_path = ResolveInputPath(absl::GetFlag(FLAGS_spec));
  proto::ExperimentSpec spec;
  RETURN_IF_ERROR(ReadTextSpecFile(spec_path, &spec));
  ResolveSpecDefaults(&spec);
  // The robot stands: collisions (people walking into it) do not end the
  // episode, which runs its whole time.
  spec.mutable_episode()->set_collision_ends_episode(false);
  std::vector<double> horizons;
  for (absl::string_view h : absl::StrSplit(absl::GetFlag(FLAGS_horizons), ',')) {
    double s = 0;
    if (!absl::SimpleAtod(h, &s) || s <= 0) {
      return absl::InvalidArgumentError(absl::StrCat("--horizons: bad value '", h, "'"));
    }
    horizons.push_back(s);
  }
  std::vector<std::string> only;
  if (!absl::GetFlag(FLAGS_worlds).empty()) {
    only = absl::StrSplit(absl::GetFlag(FLAGS_worlds), ',');
  }
  const double period = spec.timing().control_period_s();
  const int sample_every =
      std::max(1, static_cast<int>(std::lround(absl::GetFlag(FLAGS_sample_every_s) / period)));
  const int max_steps = static_cast<int>(absl::GetFlag(FLAGS_max_time_s) / period);
  const proto::SocialForceSpec& sf = spec.obstacles().social_force();
  const double scale = absl::GetFlag(FLAGS_model_scale);
  if (!(scale > 0.0)) {
    return absl::InvalidArgumentError(absl::StrCat("--model_scale: ", scale, ": must be > 0"));
  }
  // The social rows' model: the spec's own constants (or scaled), the wish
  // = the velocity now (`social`) or told (`social_wish`).
  planning::SocialPrediction social;
  social.set_relaxation_s(scale * sf.relaxation_time_s());
  social.set_social_factor(scale * sf.force_factor_social());
  social.set_social_strength(sf.social_strength());
  social.set_social_range_m(scale * sf.social_range_m());
  social.set_wall_factor(scale * sf.force_factor_obstacle());
  social.set_wall_sigma_m(sf.obstacle_sigma_m());
  social.set_observed_period_s(period);
  social.set_infer_wish(false);
  planning::SocialPrediction inferred = social;
  inferred.set_infer_wish(true);
  const int social_steps = static_cast<int>(
      std::lround(*std::max_element(horizons.begin(), horizons.end()) / period));
  Errors errors;
  std::vector<std::string> order;
  auto slot = [&](const std::string& world) -> std::vector<std::vector<std::vector<double>>>& {
    auto [it, added] = errors.try_emplace(world);
    if (added) {
      it->second.assign(kRows, std::vector<std::vector<double>>(horizons.size()));
      order.push_back(world);
    }
    return it->second;
  };
  for (int w = 0; w < spec.worlds_size(); ++w) {
    const std::string& name = spec.worlds(w).name();
    if (!only.empty() && std::find(only.begin(), only.end(), name) == only.end()) continue;
    ASSIGN_OR_RETURN(const WorldMap map,
                     BuildWorldMap(spec.worlds(w), spec, WorldMapSeed(spec.seed(), w)));
    ASSIGN_OR_RETURN(const Costmap costmap, Costmap::Create(map.grid, spec.perception()));
    ASSIGN_OR_RETURN(std::unique_ptr<EpisodeLoop> loop,
                     EpisodeLoop::Create(spec, &map, &costmap));
    const std::string label = absl::StrCat(name, " ", w);
    auto& mine = slot(label);
    auto& all = slot("all");
    ProgressLine progress;
    for (int e = 0; e < absl::GetFlag(FLAGS_episodes); ++e) {
      const uint64_t seed = EpisodeSeed(spec.seed(), w, e);
      ASSIGN_OR_RETURN(const EpisodeLayout layout, loop->SampleLayout(seed));
      RETURN_IF_ERROR(loop->Reset(layout, seed));
      std::vector<PeoplePrediction> predictions;
      for (const Predictor& p : kPredictors) {
        predictions.emplace_back(absl::GetFlag(FLAGS_hold_s), p.turns, p.replay);
        predictions.back().SetMap(p.map ? &costmap : nullptr);
      }
      // By the control step they are checked at.
      std::map<int, std::vector<Pending>> pending;
      for (int k = 0; k <= max_steps && !loop->done(); ++k) {
        const std::vector<DynamicObstacle> people = loop->world().obstacles();
        const double t = loop->world().time_s();
        for (PeoplePrediction& p : predictions) p.Remember(people, t);
        if (auto due = pending.find(k); due != pending.end()) {
          for (const Pending& q : due->second) {
            const double d = (people[q.person].position - q.at).norm();
            mine[q.row][q.horizon].push_back(d);
            all[q.row][q.horizon].push_back(d);
          }
          pending.erase(due);
        }
        std::vector<std::vector<Vec2>> rolled, wished;
        if (k % sample_every == 0) {
          rolled = SocialRollout(people, &costmap, social, period, social_steps);
          wished = SocialRollout(people, &costmap, inferred, period, social_steps);
        }
        for (size_t i = 0; k % sample_every == 0 && i < people.size(); ++i) {
          if (!PeoplePrediction::Walking(people[i])) continue;
          const int person = static_cast<int>(i);
          for (size_t h = 0; h < horizons.size(); ++h) {
            std::vector<Pending>& at = pending[k + static_cast<int>(std::lround(horizons[h] / period))];
            const int horizon = static_cast<int>(h);
            for (int p = 0; p < kNumPredictors; ++p) {
              bool foreseen = false;
              const Vec2 place =
                  PeoplePrediction::At(predictions[p].Predict(people, i, &foreseen), horizons[h]);
              at.push_back({p, horizon, person, place});
              if (p == kLattice) {
                at.push_back({foreseen ? kLatticeForeseen : kLatticeUnforeseen, horizon, person,
                              place});
              }
            }
            at.push_back({kConstantTurn, horizon, person,
                          ConstantTurn(people[i], horizons[h], absl::GetFlag(FLAGS_turn_s))});
            const int step = std::clamp(static_cast<int>(std::lround(horizons[h] / period)) - 1,
                                        0, social_steps - 1);
            at.push_back({kSocial, horizon, person, rolled[step][i]});
            at.push_back({kSocialWish, horizon, person, wished[step][i]});
          }
        }
        loop->Act(Twist{0.0, 0.0});
        RETURN_IF_ERROR(loop->world().status());
      }
      progress.Show(absl::StrFormat("%s: episode %d of %d", label, e + 1,
                                    absl::GetFlag(FLAGS_episodes)),
                    e + 1 == absl::GetFlag(FLAGS_episodes));
    }
    progress.Done();
  }
  std::string csv = "world,predictor,horizon_s,samples,mean_m,p50_m,p90_m\n";
  std::printf("%-20s %-18s", "world", "predictor");
  for (double h : horizons) std::printf("   %4.1f s mean / p90", h);
  std::printf("\n");
  // The worlds in spec order, "all" last.
  std::stable_partition(order.begin(), order.end(),
                        [](const std::string& w) { return w != "all"; });
  for (const std::string& world : order) {
    for (int p = 0; p < kRows; ++p) {
      std::printf("%-20s %-18s", world.c_str(), RowName(p));
      for (size_t h = 0; h < horizons.size(); ++h) {
        const std::vector<double>& v = errors[world][p][h];
        double mean = 0;
        for (double d : v) mean += d;
        mean /= std::max<size_t>(1, v.size());
        const double p90 = Quantile(v, 0.9);
        std::printf("   %6.3f / %6.3f (%6zu)", mean, p90, v.size());
        csv += absl::StrFormat("%s,%s,%.2f,%d,%.4f,%.4f,%.4f\n", world, RowName(p),
                               horizons[h], v.size(), mean, Quantile(v, 0.5), p90);
      }
      std::printf("\n");
    }
  }
  if (!absl::GetFlag(FLAGS_out).empty()) {
    RETURN_IF_ERROR(WriteFileAtomic(absl::GetFlag(FLAGS_out), csv));
    std::printf("rows: %s\n", absl::GetFlag(FLAGS_out).c_str());
  }
  return absl::OkStatus();
}

}  // namespace
}  // namespace aio

int main(int argc, char** argv) {
  aio::ConfigureProcess(argc, argv);
  absl::SetProgramUsageMessage(
      "How far predicted walks of people are from where they walk.\n"
      "  bazel run -c opt //experiments:prediction_error -- "
      "--spec=experiments/specs/arena_eval_aio_fast.textproto --episodes=10");
  absl::ParseCommandLine(argc, argv);
  if (absl::Status s = aio::Run(); !s.ok()) {
    std::fprintf(stderr, "prediction_error: %s\n", std::string(s.message()).c_str());
    return 1;
  }
  return 0;
}
