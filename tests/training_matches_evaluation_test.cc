// The training environment and the evaluation runner step the same episode
// loop: for the same spec, seed and planner they drive the identical
// trajectory (pose at every control step, outcome, path length). For the
// learned switch: the env driven by the shipped switch model's choices
// (through the CommandedSwitch, as in training) and the runner with
// `switch { learned {} }` (as deployed) drive the identical trajectory.

#include <algorithm>
#include <optional>
#include <string>
#include <vector>

#include "absl/strings/numbers.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_split.h"
#include "experiments/episode_runner.h"
#include "gtest/gtest.h"
#include "core/file_io.h"
#include "learning/env/nav_env.h"
#include "learning/ppo/policy_model.h"
#include "perception/costmap.h"
#include "proto/text_spec.h"

namespace aio {
namespace {

// A short arena episode (sampled start and goal, 5 pedestrians on the
// original's clock) driven by one planner, one control step per decision.
learning::TrainSpec Spec(const std::string& planner, int steps_per_decision,
                         const std::string& observation) {
  learning::TrainSpec spec;
  const std::string text = absl::StrFormat(R"pb(
    seed: 7
    episodes_per_map: 1
    action { kind: DISCRETE_PLANNER control_steps_per_decision: %d }
    observation { %s }
    world {
      worlds {
        arena_scenario {
          json_path: "data/arena_eval/scenarios/eval_indoor_obs05.json"
          sample_start_goal: true
        }
      }
      obstacles { social_force { time_scale: 0.2 } }
      episode { collision_scan_range_m: 0.355 min_start_goal_distance_m: 4 }
      timing { episode_time_limit_s: 25 }
      global_planner { astar {} replan_period_s: 1.0 subgoal_lookahead_m: 3.5 }
      planners { %s }
    }
  )pb", steps_per_decision, observation, planner);
  const absl::Status s = ParseTextSpec(text, "identity_test", &spec);
  EXPECT_TRUE(s.ok()) << s;
  return spec;
}

// "x,y,theta" after every decision, from the training environment; the
// action is 0 or, with a model, its choice on the env's observation.
std::vector<std::string> EnvTrajectory(NavEnv& env, PolicyModel* model,
                                       std::string* outcome) {
  std::vector<std::string> poses;
  float action[1] = {0.0f};
  std::vector<float> obs(env.observation_size());
  for (int k = 0; k < 10000; ++k) {
    if (model != nullptr) {
      env.Observe(obs.data());
      model->Act(obs.data(), action);
    }
    const EnvStepInfo info = env.Step(action);
    const Pose2 p = env.world().robot_pose();
    poses.push_back(absl::StrFormat("%.4f,%.4f,%.4f", p.x, p.y, p.theta));
    if (info.done) {
      *outcome = EpisodeOutcomeName(info.outcome);
      break;
    }
  }
  return poses;
}

// The same columns from the runner's trajectory CSV.
std::vector<std::string> RunnerTrajectory(const std::string& csv) {
  std::vector<std::string> poses;
  bool header = true;
  for (absl::string_view line : absl::StrSplit(csv, '\n', absl::SkipEmpty())) {
    if (header) {
      header = false;
      continue;
    }
    const std::vector<std::string> f = absl::StrSplit(line, ',');
    poses.push_back(absl::StrCat(f[1], ",", f[2], ",", f[3]));
  }
  return poses;
}

void ExpectSameEpisode(const std::string& planner, int steps_per_decision = 1,
                       const std::string& observation = "kind: SWITCH",
                       const std::string& model_path = "",
                       bool expect_filtered = false) {
  const learning::TrainSpec spec =
      Spec(planner, steps_per_decision, observation);
  auto env = NavEnv::Create(spec, 0);
  ASSERT_TRUE(env.ok()) << env.status();
  ASSERT_TRUE((*env)->Reset(0, 0).ok());
  std::optional<PolicyModel> model;
  if (!model_path.empty()) {
    auto loaded = PolicyModel::Load(ResolveInputPath(model_path));
    ASSERT_TRUE(loaded.ok()) << loaded.status();
    model.emplace(std::move(*loaded));
  }
  std::string env_outcome;
  const std::vector<std::string> trained =
      EnvTrajectory(**env, model ? &*model : nullptr, &env_outcome);
  const double env_path = (*env)->loop().tracker().path_length_m();

  auto costmap = Costmap::Create((*env)->map().grid, spec.world().perception());
  ASSERT_TRUE(costmap.ok());
  EpisodeContext ctx{&spec.world(), &(*env)->map(), &*costmap, 0, 5};
  EpisodeRecording recording;
  const EpisodeRow row = RunEpisode(ctx, spec.world().planners(0), 0,
                                    (*env)->episode_seed(), &recording);
  ASSERT_NE(row.outcome, "error") << row.note;
  const std::vector<std::string> evaluated =
      RunnerTrajectory(recording.trajectory_csv);

  ASSERT_GT(trained.size() * steps_per_decision, 20u);
  // The env reports the pose after each decision's last control step.
  ASSERT_EQ(trained.size(),
            (evaluated.size() + steps_per_decision - 1) / steps_per_decision);
  for (size_t k = 0; k < trained.size(); ++k) {
    const size_t step =
        std::min(evaluated.size() - 1, (k + 1) * steps_per_decision - 1);
    ASSERT_EQ(trained[k], evaluated[step]) << "control step " << step;
  }
  EXPECT_EQ(env_outcome, row.outcome);
  EXPECT_DOUBLE_EQ(env_path, row.path_length_m);
  if (expect_filtered) {
    // The filter changed commands in this episode, so a training that
    // skipped it would have driven elsewhere.
    EXPECT_NE(recording.trajectory_csv.find(",filtered,"), std::string::npos);
  }
}

TEST(TrainingMatchesEvaluation, TebTrajectoryIsIdentical) {
  ExpectSameEpisode("teb {}");
}

TEST(TrainingMatchesEvaluation, RuleSwitchTrajectoryIsIdentical) {
  ExpectSameEpisode(
      "aio { switch { rule {} } candidates { teb {} } candidates { drl {} } }");
}

TEST(TrainingMatchesEvaluation, LearnedSwitchTrajectoryIsIdentical) {
  ExpectSameEpisode(
      "name: \"aio_learned\" aio { switch { learned {} } candidates { teb { "
      "evasion { horizon_s: 5 } } } candidates { drl {} } }",
      5, "kind: SWITCH scan_beams: 90 include_velocity: true",
      "learning/models/aio/teb_drl/switch_policy.pb");
}

// With the safety filter behind the switching planner, training steps the
// filter too: a switch trained so learns the world it is evaluated in.
// (Wide margins, so that the filter acts in this short episode.)
TEST(TrainingMatchesEvaluation, LearnedSwitchBehindTheSafetyFilterIsIdentical) {
  ExpectSameEpisode(
      "name: \"aio_learned_safe\" safety { min_clearance_m: 1.5 min_static_clearance_m: 1.0 } "
      "aio { switch { learned {} } candidates { teb { "
      "evasion { horizon_s: 5 } } } candidates { drl {} } }",
      5, "kind: SWITCH scan_beams: 90 include_velocity: true",
      "learning/models/aio/teb_drl/switch_policy.pb", /*expect_filtered=*/true);
}

// The switch shipped trained behind the filter, deployed as the evaluation
// runs it (the filter's defaults).
TEST(TrainingMatchesEvaluation, SwitchTrainedBehindTheFilterIsIdentical) {
  ExpectSameEpisode(
      "name: \"aio_learned_safe\" safety {} aio { switch { learned { model_path: "
      "\"learning/models/aio/teb_drl_safe/switch_policy.pb\" } } candidates { teb { "
      "evasion { horizon_s: 5 } } } candidates { drl {} } }",
      5, "kind: SWITCH scan_beams: 90 include_velocity: true",
      "learning/models/aio/teb_drl_safe/switch_policy.pb");
}

// The wider list (TEB, MPC, DWA, DRL, RLCA), shipped trained behind the
// filter, deployed as the evaluation runs it.
TEST(TrainingMatchesEvaluation, WideSwitchTrainedBehindTheFilterIsIdentical) {
  ExpectSameEpisode(
      "name: \"aio_learned_wide_safe\" safety {} aio { switch { learned { model_path: "
      "\"learning/models/aio/wide_safe/switch_policy.pb\" } } "
      "candidates { teb { evasion { horizon_s: 5 } } } "
      "candidates { mpc { evasion { horizon_s: 5 } } } candidates { dwa {} } "
      "candidates { drl {} } candidates { rlca {} } }",
      5, "kind: SWITCH scan_beams: 90 include_velocity: true",
      "learning/models/aio/wide_safe/switch_policy.pb");
}

// The pair trained with the DRL fine-tuned in crowds as its DRL candidate,
// without any filter, deployed as the evaluation runs it.
TEST(TrainingMatchesEvaluation, SwitchOverTheCrowdDrlIsIdentical) {
  ExpectSameEpisode(
      "name: \"aio_learned_teb_drl_crowd\" aio { switch { learned { model_path: "
      "\"learning/models/aio/teb_drl_crowd/switch_policy.pb\" } } "
      "candidates { teb { evasion { horizon_s: 5 } } } candidates { drl { "
      "model_path: \"learning/models/drl/drl_crowd_policy.pb\" } } }",
      5, "kind: SWITCH scan_beams: 90 include_velocity: true",
      "learning/models/aio/teb_drl_crowd/switch_policy.pb");
}

// The stress switch (the 4x space-time lattice and MPC, cloned from the
// goal4 rule), deployed as stress.textproto's aio_learned_stress row.
TEST(TrainingMatchesEvaluation, StressSwitchOverTheLatticeIsIdentical) {
  ExpectSameEpisode(
      "name: \"aio_learned_stress\" aio { switch { learned { model_path: "
      "\"learning/models/aio/stress_goal4/switch_policy.pb\" } } "
      "candidates { lattice { max_expansions: 24000 unforeseen_turn_weight: 1.0 "
      "nudge_after_s: 5.0 } } candidates { mpc {} } }",
      5, "kind: SWITCH scan_beams: 90 include_velocity: true",
      "learning/models/aio/stress_goal4/switch_policy.pb");
}

TEST(TrainingMatchesEvaluation, StressSwitchOverTheSocialPairIsIdentical) {
  ExpectSameEpisode(
      "name: \"aio_learned_stress_social\" aio { switch { learned { model_path: "
      "\"learning/models/aio/stress_social/switch_policy.pb\" } } "
      "candidates { lattice { max_expansions: 24000 unforeseen_turn_weight: 1.0 "
      "nudge_after_s: 5.0 social_prediction {} } } "
      "candidates { mpc { evasion { social_prediction {} } } } }",
      5, "kind: SWITCH scan_beams: 90 include_velocity: true",
      "learning/models/aio/stress_social/switch_policy.pb");
}

}  // namespace
}  // namespace aio
