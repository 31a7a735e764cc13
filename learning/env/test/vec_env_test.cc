// The vectorized environment: determinism across thread counts, episode
// bookkeeping and rewards.
#include "learning/env/vec_env.h"

#include <random>

#include "gtest/gtest.h"
#include "proto/text_spec.h"

namespace aio {
namespace {

constexpr char kSpec[] = R"pb(
  seed: 3
  episodes_per_map: 2
  observation { scan_beams: 90 include_last_action: true }
  reward { goal_reached: 3 collision: -2 }
  curriculum {
    stages { dynamic_obstacles: 0 }
    stages { dynamic_obstacles: 3 }
  }
  world {
    worlds {
      outdoor { width_m: 10 height_m: 10 }
      difficulty: 0.2
    }
    worlds {
      indoor { width_m: 10 height_m: 10 }
      difficulty: 0.0
    }
    obstacles { count: 2 motion_model: RANDOM_WALK }
    episode { min_start_goal_distance_m: 3 collision_ends_episode: true }
    timing { episode_time_limit_s: 8 }
    global_planner {
      astar {}
      replan_period_s: 1.0
      subgoal_lookahead_m: 2.0
    }
  }
)pb";

learning::TrainSpec Spec() {
  learning::TrainSpec spec;
  const absl::Status s = ParseTextSpec(kSpec, "vec_env_test", &spec);
  EXPECT_TRUE(s.ok()) << s;
  return spec;
}

struct Trace {
  std::vector<float> obs;
  std::vector<float> rewards;
  std::vector<int> outcomes;
};

Trace RunEnvs(int threads, int steps) {
  auto vec = VecEnv::Create(Spec(), 4, threads);
  EXPECT_TRUE(vec.ok()) << vec.status();
  Trace t;
  EXPECT_TRUE((*vec)->ResetAll(0).ok());
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  std::vector<EnvStepInfo> infos;
  for (int k = 0; k < steps; ++k) {
    std::vector<float> actions(8);
    for (float& a : actions) a = u(rng);
    actions[0] = 1.0f;  // env 0 drives forward: collisions and goals happen
    const int stage = k < steps / 2 ? 0 : 1;
    const absl::Status s = (*vec)->Step(actions, stage, &infos);
    EXPECT_TRUE(s.ok()) << s;
    for (const auto& i : infos) {
      t.rewards.push_back(i.reward);
      t.outcomes.push_back(i.done ? static_cast<int>(i.outcome) : -1);
    }
    const auto& o = (*vec)->observations();
    t.obs.insert(t.obs.end(), o.begin(), o.end());
  }
  return t;
}

TEST(VecEnvTest, SameSeedSameTrajectoriesOnOneAndTwoThreads) {
  const Trace one = RunEnvs(1, 200);
  const Trace two = RunEnvs(2, 200);
  ASSERT_EQ(one.obs.size(), two.obs.size());
  EXPECT_TRUE(one.obs == two.obs);
  EXPECT_TRUE(one.rewards == two.rewards);
  EXPECT_TRUE(one.outcomes == two.outcomes);
  int finished = 0;
  for (int o : one.outcomes) finished += o >= 0;
  EXPECT_GT(finished, 0);  // 200 steps of 8 s episodes: some ended
}

TEST(VecEnvTest, ObservationLayoutAndEpisodeCounters) {
  auto vec = VecEnv::Create(Spec(), 2, 1);
  ASSERT_TRUE(vec.ok()) << vec.status();
  EXPECT_EQ((*vec)->observation_size(), 90 + 4);
  EXPECT_EQ((*vec)->action_dim(), 2);
  ASSERT_TRUE((*vec)->ResetAll(0).ok());
  std::vector<EnvStepInfo> infos;
  // Standing still until the 8 s limit: a timeout with approach reward 0.
  const std::vector<float> still(4, 0.0f);
  int done_at = -1;
  for (int k = 0; k < 100 && done_at < 0; ++k) {
    ASSERT_TRUE((*vec)->Step(still, 0, &infos).ok());
    if (infos[0].done) done_at = k;
  }
  EXPECT_EQ(done_at, 79);  // 80 control steps of 0.1 s
  EXPECT_EQ(infos[0].outcome, EpisodeOutcome::kTimeout);
  EXPECT_EQ(infos[0].episode_steps, 80);
  EXPECT_EQ((*vec)->episode_counters()[0], 1);
  // Scans in range, subgoal distance positive.
  const auto& o = (*vec)->observations();
  for (int b = 0; b < 90; ++b) {
    EXPECT_GE(o[b], 0.0f);
    EXPECT_LE(o[b], 3.5f);
  }
  EXPECT_GT(o[90], 0.0f);
}

// Idling in the open costs idle_penalty per control step; moving does not.
TEST(VecEnvTest, IdlePenaltyChargesStandingStillInTheOpen) {
  learning::TrainSpec spec = Spec();
  spec.mutable_reward()->set_safe_distance_penalty(0.0);
  spec.mutable_reward()->set_idle_penalty(-0.5);
  spec.mutable_reward()->set_idle_clearance_m(0.0);  // anything not touching
  auto vec = VecEnv::Create(spec, 2, 1);
  ASSERT_TRUE(vec.ok()) << vec.status();
  ASSERT_TRUE((*vec)->ResetAll(0).ok());
  std::vector<EnvStepInfo> infos;
  const std::vector<float> still(4, 0.0f);
  for (int k = 0; k < 10; ++k) {
    ASSERT_TRUE((*vec)->Step(still, 0, &infos).ok());
    EXPECT_FLOAT_EQ(infos[0].reward, -0.5f) << "step " << k;
    EXPECT_FLOAT_EQ(infos[1].reward, -0.5f) << "step " << k;
  }
  const std::vector<float> ahead = {1.0f, 0.0f, 1.0f, 0.0f};  // full speed
  ASSERT_TRUE((*vec)->Step(ahead, 0, &infos).ok());
  ASSERT_TRUE((*vec)->Step(ahead, 0, &infos).ok());
  EXPECT_NE(infos[0].reward, -0.5f);
  EXPECT_GT(infos[0].reward, -0.5f + 1e-3f);
  spec.mutable_reward()->set_idle_penalty(0.0);
  auto calm = VecEnv::Create(spec, 2, 1);
  ASSERT_TRUE(calm.ok()) << calm.status();
  ASSERT_TRUE((*calm)->ResetAll(0).ok());
  ASSERT_TRUE((*calm)->Step(still, 0, &infos).ok());
  EXPECT_FLOAT_EQ(infos[0].reward, 0.0f);
}

TEST(VecEnvTest, RejectsBadSpec) {
  learning::TrainSpec spec = Spec();
  spec.mutable_action()->set_control_steps_per_decision(0);
  auto vec = VecEnv::Create(spec, 2, 1);
  ASSERT_FALSE(vec.ok());
  EXPECT_NE(vec.status().message().find("control_steps_per_decision = 0"),
            std::string::npos);
}

}  // namespace
}  // namespace aio

namespace aio {
namespace {

// A heading controller on the observation's subgoal (rho, theta) must reach
// goals on an open field: checks the subgoal, goal detection and the
// success reward.
TEST(VecEnvTest, SubgoalSteeringReachesGoals) {
  learning::TrainSpec spec = Spec();
  spec.mutable_world()->mutable_worlds()->DeleteSubrange(1, 1);  // outdoor only
  spec.mutable_world()->mutable_timing()->set_episode_time_limit_s(60);
  spec.mutable_world()->mutable_obstacles()->set_count(0);
  spec.mutable_world()->mutable_worlds(0)->set_difficulty(0.0);
  spec.mutable_world()
      ->mutable_worlds(0)
      ->mutable_outdoor()
      ->set_obstacles_easy(0);
  auto vec = VecEnv::Create(spec, 4, 2);
  ASSERT_TRUE(vec.ok()) << vec.status();
  ASSERT_TRUE((*vec)->ResetAll(0).ok());
  std::vector<EnvStepInfo> infos;
  int success = 0, finished = 0;
  for (int k = 0; k < 3000 && finished < 12; ++k) {
    std::vector<float> actions(8);
    for (int e = 0; e < 4; ++e) {
      const float theta = (*vec)->observations()[e * 94 + 91];
      actions[2 * e] = std::abs(theta) < 0.4f ? 1.0f : 0.0f;
      actions[2 * e + 1] = std::max(-1.0f, std::min(1.0f, 2.0f * theta / 2.7f));
    }
    ASSERT_TRUE((*vec)->Step(actions, 0, &infos).ok());
    for (const auto& i : infos) {
      if (!i.done) continue;
      ++finished;
      if (i.outcome == EpisodeOutcome::kSuccess) {
        ++success;
        EXPECT_GT(i.episode_return, 3.0);  // goal_reached 3 + approach
      }
    }
  }
  EXPECT_GE(finished, 8);
  EXPECT_GE(success, finished - 1) << success << " of " << finished;
}

}  // namespace
}  // namespace aio
