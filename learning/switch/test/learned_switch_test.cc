// The learned switch end to end: PPO over a switching planner's candidates
// learns to avoid a candidate that always collides; the run checkpoints
// and resumes; the exported model loads as `switch { learned {} }`,
// decides deterministically (the argmax of the exported network on the
// observation the training env built), and a model for other candidates or
// a local planner's model is refused with a message naming both.
#include "learning/switch/learned_switch.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "core/file_io.h"
#include "gtest/gtest.h"
#include "learning/env/nav_env.h"
#include "learning/ppo/policy_model.h"
#include "learning/ppo/ppo_agent.h"
#include "learning/trainer.h"
#include "planning/local/local_planner_registry.h"
#include "planning/switch/switching_planner.h"
#include "proto/text_spec.h"

namespace aio {
namespace {

// Candidate 0 ("blind") drives straight ahead at full speed whatever the
// subgoal (heading gain ~0): in a walled map it hits a wall within seconds.
// Candidate 1 ("sighted") turns to the subgoal on the A* path. Decisions
// are 2 s apart, so that one blind choice is a costly one.
constexpr char kSpec[] = R"pb(
  seed: 21
  num_envs: 4
  threads: 2
  update_threads: 1
  total_env_steps: 100000
  checkpoint_every_updates: 1
  eval_every_updates: 0
  episodes_per_map: 4
  ppo {
    rollout_steps_per_env: 32
    minibatch_size: 64
    learning_rate: 1e-3
    epochs: 4
  }
  network {
    scan_branches {
      conv { channels: 4 kernel: 8 stride: 4 }
      output_size: 8
    }
    scan_branches {
      conv { channels: 4 kernel: 8 stride: 4 }
      output_size: 8
    }
    policy_hidden: [ 16 ]
    value_hidden: [ 16 ]
  }
  observation { kind: SWITCH scan_beams: 90 include_velocity: true }
  action { kind: DISCRETE_PLANNER control_steps_per_decision: 20 }
  reward { goal_reached: 3 collision: -2 approach_reward_factor: 0.25 }
  world {
    worlds { indoor { width_m: 8 height_m: 8 } }
    episode { min_start_goal_distance_m: 2 collision_ends_episode: true }
    timing { episode_time_limit_s: 20 }
    global_planner {
      astar {}
      subgoal_lookahead_m: 1.5
    }
    planners {
      name: "aio"
      aio {
        switch { learned {} }
        decision_period_s: 2
        candidates {
          name: "blind"
          straight_line { heading_gain: 0.001 max_heading_error_rad: 4 }
        }
        candidates { name: "sighted" straight_line {} }
      }
    }
  }
)pb";

learning::TrainSpec Spec() {
  learning::TrainSpec spec;
  const absl::Status s = ParseTextSpec(kSpec, "learned_switch_test", &spec);
  EXPECT_TRUE(s.ok()) << s;
  return spec;
}

std::string Dir(const std::string& name) {
  return std::string(std::getenv("TEST_TMPDIR")) + "/" + name;
}

// The first observation of `episodes` episodes of a fresh env.
std::vector<std::vector<float>> FirstObservations(int episodes) {
  auto env = NavEnv::Create(Spec(), 0, 99);
  EXPECT_TRUE(env.ok()) << env.status();
  std::vector<std::vector<float>> out;
  for (int e = 0; e < episodes; ++e) {
    EXPECT_TRUE((*env)->Reset(e, 0).ok());
    std::vector<float> obs((*env)->observation_size());
    (*env)->Observe(obs.data());
    out.push_back(std::move(obs));
  }
  return out;
}

// Mean softmax probability of candidate 1 over the observations.
double MeanSightedProbability(const std::string& model_path,
                              const std::vector<std::vector<float>>& obs) {
  absl::StatusOr<PolicyModel> model = PolicyModel::Load(model_path);
  EXPECT_TRUE(model.ok()) << model.status();
  double sum = 0.0;
  for (const auto& o : obs) {
    const std::vector<float> logits = model->Head(o.data());
    sum += 1.0 / (1.0 + std::exp(logits[0] - logits[1]));
  }
  return sum / obs.size();
}

proto::LocalPlannerConfig SwitchConfig(const std::string& model_path) {
  proto::LocalPlannerConfig c = Spec().world().planners(0);
  c.mutable_aio()->mutable_switch_()->mutable_learned()->set_model_path(
      model_path);
  return c;
}

class LearnedSwitchTest : public ::testing::Test {
 protected:
  // One training run shared by the tests: 1 update, then resumed to 80.
  static void SetUpTestSuite() {
    out_ = new std::string(Dir("run"));
    TrainOptions opt;
    opt.out_dir = *out_;
    opt.quiet = true;
    opt.max_updates = 1;
    absl::Status s = Train(Spec(), opt);
    ASSERT_TRUE(s.ok()) << s;
    std::filesystem::copy_file(*out_ + "/policy.pb", *out_ + "/initial.pb");
    opt.resume = true;
    opt.max_updates = 79;
    s = Train(Spec(), opt);
    ASSERT_TRUE(s.ok()) << s;
  }
  static void TearDownTestSuite() { delete out_; }
  static std::string* out_;
};
std::string* LearnedSwitchTest::out_ = nullptr;

TEST_F(LearnedSwitchTest, TrainingMovesAwayFromTheCandidateThatCollides) {
  const auto obs = FirstObservations(24);
  const double before = MeanSightedProbability(*out_ + "/initial.pb", obs);
  const double after = MeanSightedProbability(*out_ + "/policy.pb", obs);
  EXPECT_GT(after, before + 0.15) << "before " << before << " after " << after;
  std::cout << "P(sighted) before " << before << " after " << after << "\n";
  EXPECT_GT(after, 0.7);
}

TEST_F(LearnedSwitchTest, ResumedRunContinuesItsCounters) {
  absl::StatusOr<learning::CheckpointHeader> h =
      ReadCheckpointHeader(*out_ + "/checkpoints/ckpt_00000080.ckpt");
  ASSERT_TRUE(h.ok()) << h.status();
  EXPECT_EQ(h->trainer().updates(), 80);
  EXPECT_EQ(h->trainer().env_steps(), 80 * 4 * 32);
}

TEST_F(LearnedSwitchTest, ExportedModelNamesItsCandidates) {
  absl::StatusOr<PolicyModel> model = PolicyModel::Load(*out_ + "/policy.pb");
  ASSERT_TRUE(model.ok()) << model.status();
  EXPECT_EQ(model->candidates(),
            (std::vector<std::string>{"blind", "sighted"}));
  EXPECT_EQ(model->action_space().kind(), learning::ActionSpace::CATEGORICAL);
  EXPECT_EQ(model->observation_spec().kind(), learning::ObservationSpec::SWITCH);
}

TEST_F(LearnedSwitchTest, DecidesAsTheExportedNetworkOnTheTrainingObservation) {
  auto env = NavEnv::Create(Spec(), 0, 7);
  ASSERT_TRUE(env.ok()) << env.status();
  absl::StatusOr<PolicyModel> model = PolicyModel::Load(*out_ + "/policy.pb");
  ASSERT_TRUE(model.ok()) << model.status();
  auto created = CreatePlannerSwitch(SwitchConfig(*out_ + "/policy.pb").aio().switch_(),
                                     {"blind", "sighted"});
  ASSERT_TRUE(created.ok()) << created.status();
  PlannerSwitch& sw = **created;
  EXPECT_EQ(sw.kind(), "learned");
  const RobotModel robot = RobotFromSpec(Spec().world());
  int agreed = 0, decisions = 0;
  for (int e = 0; e < 6; ++e) {
    ASSERT_TRUE((*env)->Reset(e, 0).ok());
    for (int step = 0; step < 4; ++step) {
      const NavigationFrame& frame = (*env)->frame();
      const SwitchObservation observation = MakeSwitchObservation(
          frame.input, frame.static_scan, frame.dynamic_scan);
      SwitchContext context;
      context.observation = &observation;
      context.input = &frame.input;
      context.robot = &robot;
      absl::StatusOr<int> a = sw.Choose(context);
      absl::StatusOr<int> b = sw.Choose(context);
      ASSERT_TRUE(a.ok() && b.ok());
      EXPECT_EQ(*a, *b);
      std::vector<float> obs((*env)->observation_size());
      (*env)->Observe(obs.data());
      float action = -1;
      model->Act(obs.data(), &action);
      agreed += static_cast<int>(action) == *a;
      ++decisions;
      const float act[1] = {static_cast<float>(*a)};
      if ((*env)->Step(act).done) break;
    }
  }
  // Every decision agrees: the same observation code on both sides.
  EXPECT_GT(decisions, 6);
  EXPECT_EQ(agreed, decisions);
}

TEST_F(LearnedSwitchTest, RefusesAModelForOtherCandidatesOrAPlannerModel) {
  const RobotModel robot = RobotFromSpec(Spec().world());
  proto::LocalPlannerConfig other = SwitchConfig(*out_ + "/policy.pb");
  other.mutable_aio()->mutable_candidates(1)->set_name("teb_like");
  auto planner = CreateLocalPlanner(other, robot);
  ASSERT_FALSE(planner.ok());
  const std::string msg(planner.status().message());
  EXPECT_NE(msg.find("blind, sighted"), std::string::npos) << msg;
  EXPECT_NE(msg.find("blind, teb_like"), std::string::npos) << msg;
  EXPECT_NE(msg.find("policy.pb"), std::string::npos) << msg;

  auto drl = CreateLocalPlanner(
      SwitchConfig("learning/models/drl/drl_policy.pb"), robot);
  ASSERT_FALSE(drl.ok());
  EXPECT_NE(drl.status().message().find("not a switch policy"),
            std::string::npos)
      << drl.status();

  auto missing = CreateLocalPlanner(SwitchConfig(Dir("none.pb")), robot);
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.status().message().find("learned.model_path"),
            std::string::npos)
      << missing.status();

  auto ok = CreateLocalPlanner(SwitchConfig(*out_ + "/policy.pb"), robot);
  EXPECT_TRUE(ok.ok()) << ok.status();
}

// DAgger from the oracle (ImitationSpec): the oracle rolls both candidates
// out and labels "sighted" where "blind" would hit a wall; after cloning its
// labels the policy prefers "sighted", and a run stopped after one round
// resumes with its pairs for the second -- also when killed after the
// second round's pairs and evaluation were written but before its
// checkpoint (emulated), which the resumed run redoes.
TEST(LearnedSwitchImitationTest, CloningTheOracleLearnsTheCandidateThatDoesNotCollide) {
  learning::TrainSpec spec = Spec();
  learning::ImitationSpec* im = spec.mutable_imitation();
  im->set_rounds(1);
  im->set_decisions_per_round(256);
  im->set_epochs(20);
  im->set_minibatch_size(64);
  spec.set_total_env_steps(256);  // the round's decisions: no PPO after
  spec.set_eval_every_updates(1);  // an evaluation after each round
  spec.set_eval_episodes(2);
  const auto obs = FirstObservations(24);
  TrainOptions opt;
  opt.out_dir = Dir("imitation");
  opt.quiet = true;
  absl::Status s = Train(spec, opt);
  ASSERT_TRUE(s.ok()) << s;
  std::filesystem::copy_file(opt.out_dir + "/policy.pb", opt.out_dir + "/round1.pb");
  ASSERT_TRUE(WriteFileAtomic(opt.out_dir + "/imitation_pairs_0002.bin", "torn").ok());
  {
    std::ofstream e(opt.out_dir + "/eval.csv", std::ios::app);
    e << "0,512,0,2,0.1234,0,0,0,1\n";
    std::ofstream i(opt.out_dir + "/imitation.csv", std::ios::app);
    i << "2,0.5000,512,256,256,999,\n";
  }
  im->set_rounds(2);
  spec.set_total_env_steps(512);
  opt.resume = true;
  s = Train(spec, opt);
  ASSERT_TRUE(s.ok()) << s;

  auto csv = ReadFileToString(opt.out_dir + "/imitation.csv");
  ASSERT_TRUE(csv.ok());
  std::vector<std::string> rows;
  for (size_t a = 0, b; (b = csv->find('\n', a)) != std::string::npos; a = b + 1) {
    rows.push_back(csv->substr(a, b - a));
  }
  ASSERT_EQ(rows.size(), 3u) << *csv;  // header + 2 rounds
  EXPECT_EQ(rows[1].rfind("1,1.0000,256,256,256,256,", 0), 0u) << rows[1];
  EXPECT_EQ(rows[2].rfind("2,0.5000,512,256,256,512,", 0), 0u) << rows[2];
  std::cout << *csv;
  auto eval = ReadFileToString(opt.out_dir + "/eval.csv");
  ASSERT_TRUE(eval.ok());
  EXPECT_EQ(std::count(eval->begin(), eval->end(), '\n'), 3) << *eval;
  EXPECT_EQ(eval->find("0.1234"), std::string::npos) << *eval;
  EXPECT_FALSE(std::filesystem::exists(opt.out_dir + "/imitation_pairs_0001.bin"));
  EXPECT_TRUE(std::filesystem::exists(opt.out_dir + "/imitation_pairs_0002.bin"));
  const double after = MeanSightedProbability(opt.out_dir + "/policy.pb", obs);
  EXPECT_GT(after, 0.8) << after;
  absl::StatusOr<learning::CheckpointHeader> h =
      ReadCheckpointHeader(opt.out_dir + "/checkpoints/ckpt_00000000.ckpt");
  ASSERT_TRUE(h.ok()) << h.status();
  EXPECT_EQ(h->trainer().imitation_rounds(), 2);
  EXPECT_EQ(h->trainer().updates(), 0);

  // PPO after the rounds, its critic warming up alone first
  // (init_value_warmup_updates, allowed without init_policy_path when there
  // are imitation rounds): the policy after that update is the clone.
  absl::StatusOr<learning::ExportedPolicy> cloned =
      ReadExportedPolicy(opt.out_dir + "/policy.pb");
  ASSERT_TRUE(cloned.ok()) << cloned.status();
  spec.set_init_value_warmup_updates(1);
  spec.set_total_env_steps(512 + 4 * 32);  // one rollout of the 4 envs
  s = Train(spec, opt);
  ASSERT_TRUE(s.ok()) << s;
  h = ReadCheckpointHeader(opt.out_dir + "/checkpoints/ckpt_00000001.ckpt");
  ASSERT_TRUE(h.ok()) << h.status();
  EXPECT_EQ(h->trainer().updates(), 1);
  absl::StatusOr<learning::ExportedPolicy> warmed =
      ReadExportedPolicy(opt.out_dir + "/policy.pb");
  ASSERT_TRUE(warmed.ok()) << warmed.status();
  ASSERT_EQ(warmed->parameters_size(), cloned->parameters_size());
  for (int i = 0; i < cloned->parameters_size(); ++i) {
    EXPECT_EQ(warmed->parameters(i).SerializeAsString(), cloned->parameters(i).SerializeAsString())
        << cloned->parameters(i).name();
  }
}

}  // namespace
}  // namespace aio
