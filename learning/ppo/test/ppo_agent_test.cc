// PPO agent: learning on tiny tasks, checkpoints, export.
#include "learning/ppo/ppo_agent.h"

#include <cmath>
#include <cstdio>
#include <random>

#include "core/file_io.h"
#include "gtest/gtest.h"
#include "learning/ppo/policy_model.h"

namespace aio {
namespace {

learning::ActionSpace Space(learning::ActionSpace::Kind kind, int size) {
  learning::ActionSpace a;
  a.set_kind(kind);
  a.set_size(size);
  return a;
}

learning::ObservationLayout Features(int n) {
  learning::ObservationLayout l;
  l.set_feature_size(n);
  return l;
}

learning::NetworkSpec SmallMlp() {
  learning::NetworkSpec n;
  n.add_policy_hidden(32);
  n.add_value_hidden(32);
  return n;
}

// One-step episodes: observation x ~ U(-1, 1); `reward(x, action)`.
template <typename RewardFn>
double CollectAndUpdate(PpoAgent& agent, int envs, int steps,
                        std::mt19937& env_rng, RewardFn reward, bool update) {
  Rollout r;
  r.Resize(steps, envs, agent.observation_size(), agent.action_dim());
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  ActOutput out;
  double total = 0.0;
  for (int t = 0; t < steps; ++t) {
    std::vector<float> obs(envs);
    for (float& x : obs) x = u(env_rng);
    agent.Act(obs, envs, false, true, &out);
    for (int e = 0; e < envs; ++e) {
      const size_t i = static_cast<size_t>(t) * envs + e;
      r.observations[i] = out.normalized[e];
      for (int d = 0; d < agent.action_dim(); ++d)
        r.actions[i * agent.action_dim() + d] =
            out.actions[e * agent.action_dim() + d];
      r.log_probs[i] = out.log_probs[e];
      r.values[i] = out.values[e];
      r.rewards[i] = reward(obs[e], &out.actions[e * agent.action_dim()]);
      r.dones[i] = 1;
      total += r.rewards[i];
    }
  }
  if (update) agent.Update(r, std::vector<float>(envs, 0.0f));
  return total / (static_cast<double>(envs) * steps);
}

TEST(PpoAgentTest, LearnsThreeArmedBandit) {
  learning::PpoSpec ppo;
  ppo.set_minibatch_size(64);
  ppo.set_learning_rate(3e-3);
  auto agent =
      PpoAgent::Create(ppo, SmallMlp(), Features(1),
                       Space(learning::ActionSpace::CATEGORICAL, 3), 5, 1);
  ASSERT_TRUE(agent.ok()) << agent.status();
  std::mt19937 env_rng(1);
  auto reward = [](float, const float* a) {
    return a[0] == 2.0f ? 1.0f : 0.0f;
  };
  const double before =
      CollectAndUpdate(**agent, 8, 16, env_rng, reward, false);
  for (int u = 0; u < 40; ++u)
    CollectAndUpdate(**agent, 8, 16, env_rng, reward, true);
  const double after = CollectAndUpdate(**agent, 8, 16, env_rng, reward, false);
  EXPECT_LT(before, 0.5);
  EXPECT_GT(after, 0.9);
  ActOutput out;
  (*agent)->Act({0.3f}, 1, true, false, &out);
  EXPECT_EQ(out.actions[0], 2.0f);
}

TEST(PpoAgentTest, LearnsOneDimensionalTracking) {
  learning::PpoSpec ppo;
  ppo.set_minibatch_size(128);
  ppo.set_learning_rate(3e-3);
  ppo.set_entropy_coef(0.0);
  auto agent =
      PpoAgent::Create(ppo, SmallMlp(), Features(1),
                       Space(learning::ActionSpace::GAUSSIAN, 1), 3, 1);
  ASSERT_TRUE(agent.ok()) << agent.status();
  std::mt19937 env_rng(2);
  // Best action a = x: reward -(a - x)^2.
  auto reward = [](float x, const float* a) {
    return -(a[0] - x) * (a[0] - x);
  };
  const double before =
      CollectAndUpdate(**agent, 16, 32, env_rng, reward, false);
  for (int u = 0; u < 60; ++u)
    CollectAndUpdate(**agent, 16, 32, env_rng, reward, true);
  const double after =
      CollectAndUpdate(**agent, 16, 32, env_rng, reward, false);
  EXPECT_LT(before, -0.5);  // x^2 ~ 1/3 plus the noise variance ~ 0.37
  EXPECT_GT(after, -0.15);
  EXPECT_GT(after, before + 0.4);
  ActOutput out;
  (*agent)->Act({0.5f}, 1, true, false, &out);
  EXPECT_NEAR(out.actions[0], 0.5, 0.2);
}

TEST(PpoAgentTest, SameSeedSameResult) {
  auto run = [] {
    learning::PpoSpec ppo;
    ppo.set_minibatch_size(32);
    auto agent =
        *PpoAgent::Create(ppo, SmallMlp(), Features(1),
                          Space(learning::ActionSpace::GAUSSIAN, 1), 9, 1);
    std::mt19937 env_rng(4);
    auto reward = [](float x, const float* a) { return -std::abs(a[0] - x); };
    for (int u = 0; u < 3; ++u)
      CollectAndUpdate(*agent, 4, 16, env_rng, reward, true);
    return agent->ExportPolicy().SerializeAsString();
  };
  EXPECT_EQ(run(), run());
}

std::string TempPath(const std::string& name) {
  const char* dir = std::getenv("TEST_TMPDIR");
  return std::string(dir ? dir : "/tmp") + "/" + name;
}

TEST(PpoAgentTest, CheckpointRoundTripResumesIdentically) {
  learning::PpoSpec ppo;
  ppo.set_minibatch_size(32);
  const auto space = Space(learning::ActionSpace::GAUSSIAN, 2);
  auto a = *PpoAgent::Create(ppo, SmallMlp(), Features(3), space, 1, 1);
  auto b = *PpoAgent::Create(ppo, SmallMlp(), Features(3), space, 2, 1);
  std::mt19937 rng_a(3);
  auto reward = [](float x, const float* act) { return x * act[0] - act[1]; };
  // Features(3) but the helper writes one float per env: use 3-dim rows.
  Rollout r;
  r.Resize(8, 2, 3, 2);
  std::vector<float> raw(6);
  std::uniform_real_distribution<float> u(-1, 1);
  ActOutput out;
  for (int t = 0; t < 8; ++t) {
    for (float& x : raw) x = u(rng_a);
    a->Act(raw, 2, false, true, &out);
    for (int e = 0; e < 2; ++e) {
      const int i = t * 2 + e;
      std::copy(out.normalized.begin() + 3 * e,
                out.normalized.begin() + 3 * e + 3,
                r.observations.begin() + 3 * i);
      r.actions[2 * i] = out.actions[2 * e];
      r.actions[2 * i + 1] = out.actions[2 * e + 1];
      r.log_probs[i] = out.log_probs[e];
      r.values[i] = out.values[e];
      r.rewards[i] = reward(raw[3 * e], &out.actions[2 * e]);
      r.dones[i] = t % 3 == 2;
    }
  }
  a->Update(r, {0.0f, 0.0f});
  learning::TrainerState state;
  state.set_updates(7);
  state.set_env_steps(1234);
  state.set_curriculum_stage(2);
  state.add_curriculum_window(1);
  const std::string path = TempPath("round_trip.ckpt");
  ASSERT_TRUE(a->SaveCheckpoint(path, state).ok());
  absl::StatusOr<learning::TrainerState> loaded = b->LoadCheckpoint(path);
  ASSERT_TRUE(loaded.ok()) << loaded.status();
  EXPECT_EQ(loaded->updates(), 7);
  EXPECT_EQ(loaded->env_steps(), 1234);
  EXPECT_EQ(loaded->curriculum_stage(), 2);
  EXPECT_EQ(a->ExportPolicy().SerializeAsString(),
            b->ExportPolicy().SerializeAsString());
  // Optimizer moments and RNG restored: the next update and samples agree.
  a->Update(r, {0.5f, 0.5f});
  b->Update(r, {0.5f, 0.5f});
  EXPECT_EQ(a->ExportPolicy().SerializeAsString(),
            b->ExportPolicy().SerializeAsString());
  ActOutput oa, ob;
  a->Act(raw, 2, false, false, &oa);
  b->Act(raw, 2, false, false, &ob);
  EXPECT_EQ(oa.actions, ob.actions);
}

TEST(PpoAgentTest, MismatchedAndCorruptCheckpointsAreClearErrors) {
  learning::PpoSpec ppo;
  learning::ObservationLayout l362;
  l362.add_scan_sizes(360);
  l362.set_feature_size(2);
  learning::ObservationLayout l364 = l362;
  l364.set_feature_size(4);
  const auto space = Space(learning::ActionSpace::GAUSSIAN, 2);
  auto a = *PpoAgent::Create(ppo, SmallMlp(), l362, space, 1, 1);
  auto b = *PpoAgent::Create(ppo, SmallMlp(), l364, space, 1, 1);
  const std::string path = TempPath("mismatch.ckpt");
  ASSERT_TRUE(a->SaveCheckpoint(path, {}).ok());
  absl::StatusOr<learning::TrainerState> s = b->LoadCheckpoint(path);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.status().code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_NE(s.status().message().find("observation size 362 != 364"),
            std::string::npos)
      << s.status();

  auto c =
      *PpoAgent::Create(ppo, SmallMlp(), l362,
                        Space(learning::ActionSpace::CATEGORICAL, 3), 1, 1);
  s = c->LoadCheckpoint(path);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(
      s.status().message().find("action space GAUSSIAN(2) != CATEGORICAL(3)"),
      std::string::npos)
      << s.status();

  learning::NetworkSpec wider = SmallMlp();
  wider.set_policy_hidden(0, 64);
  auto d = *PpoAgent::Create(ppo, wider, l362, space, 1, 1);
  s = d->LoadCheckpoint(path);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.status().message().find("network shape differs"),
            std::string::npos)
      << s.status();

  const std::string bytes = *ReadFileToString(path);
  const std::string truncated = TempPath("truncated.ckpt");
  ASSERT_TRUE(
      WriteFileAtomic(truncated, bytes.substr(0, bytes.size() / 2)).ok());
  s = a->LoadCheckpoint(truncated);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.status().code(), absl::StatusCode::kDataLoss) << s.status();
  // Header intact but the torch archive garbled: c10::Error caught.
  learning::CheckpointHeader h = *ReadCheckpointHeader(path);
  h.set_model("not a zip archive");
  const std::string garbled = TempPath("garbled.ckpt");
  ASSERT_TRUE(WriteFileAtomic(garbled, h.SerializeAsString()).ok());
  s = a->LoadCheckpoint(garbled);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.status().code(), absl::StatusCode::kDataLoss) << s.status();
  EXPECT_FALSE(a->LoadCheckpoint(TempPath("missing.ckpt")).ok());
}

TEST(PolicyModelTest, ExportedPolicyMatchesTorch) {
  learning::NetworkSpec net;
  auto* br = net.add_scan_branches();
  for (auto [ch, k, s] : {std::tuple{16, 8, 4}, {32, 4, 2}, {32, 3, 1}}) {
    auto* c = br->add_conv();
    c->set_channels(ch), c->set_kernel(k), c->set_stride(s);
  }
  learning::ObservationLayout layout;
  layout.add_scan_sizes(360);
  layout.set_feature_size(2);
  for (auto space : {Space(learning::ActionSpace::GAUSSIAN, 2),
                     Space(learning::ActionSpace::CATEGORICAL, 4)}) {
    learning::PpoSpec ppo;
    auto agent = *PpoAgent::Create(ppo, net, layout, space, 11, 1);
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> u(0.2f, 3.5f);
    std::vector<float> raw(362 * 4);
    for (float& x : raw) x = u(rng);
    ActOutput out;
    agent->Act(raw, 4, true, true, &out);  // also moves the normalizer
    agent->Act(raw, 4, true, false, &out);
    // A non-trivial policy: perturb by one update on a fake rollout is not
    // needed; orthogonal init already gives non-zero heads.
    absl::StatusOr<PolicyModel> model =
        PolicyModel::FromProto(agent->ExportPolicy());
    ASSERT_TRUE(model.ok()) << model.status();
    for (int b = 0; b < 4; ++b) {
      float act[4];
      const int n = model->Act(raw.data() + 362 * b, act);
      ASSERT_EQ(n, agent->action_dim());
      for (int j = 0; j < n; ++j)
        EXPECT_NEAR(act[j], out.actions[b * n + j], 1e-5);
    }
  }
}

TEST(PolicyModelTest, RejectsWrongShapes) {
  learning::PpoSpec ppo;
  auto agent =
      *PpoAgent::Create(ppo, SmallMlp(), Features(3),
                        Space(learning::ActionSpace::GAUSSIAN, 2), 1, 1);
  learning::ExportedPolicy p = agent->ExportPolicy();
  p.mutable_network()->set_policy_hidden(0, 16);
  absl::StatusOr<PolicyModel> m = PolicyModel::FromProto(p);
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.status().message().find(
                "policy_mlp.0.weight shape [32,3] != expected [16,3]"),
            std::string::npos)
      << m.status();
}

// A warm start copies the policy path and the normalizer (the deployed
// actions are the exported policy's exactly) but not the critic; updates
// with value_only leave the policy, shared scan branch included, as it was,
// while the critic learns; a full update then moves the policy.
TEST(PpoAgentTest, WarmStartCopiesThePolicyAndTheValueWarmUpKeepsIt) {
  learning::NetworkSpec net = SmallMlp();
  auto* br = net.add_scan_branches();
  auto* c = br->add_conv();
  c->set_channels(4), c->set_kernel(4), c->set_stride(2);
  br->set_output_size(8);
  learning::ObservationLayout layout;
  layout.add_scan_sizes(16);
  layout.set_feature_size(2);
  const int obs = 18;
  learning::PpoSpec ppo;
  ppo.set_minibatch_size(16);
  const auto space = Space(learning::ActionSpace::GAUSSIAN, 2);
  auto teacher = *PpoAgent::Create(ppo, net, layout, space, 1, 1);
  auto student = *PpoAgent::Create(ppo, net, layout, space, 2, 1);
  std::mt19937 rng(4);
  std::uniform_real_distribution<float> u(0.0f, 2.0f);
  std::vector<float> raw(obs * 8);
  for (float& x : raw) x = u(rng);
  ActOutput out;
  teacher->Act(raw, 8, false, true, &out);  // moves the teacher's normalizer
  const learning::ExportedPolicy exported = teacher->ExportPolicy();
  ASSERT_NE(exported.SerializeAsString(), student->ExportPolicy().SerializeAsString());
  ASSERT_TRUE(student->LoadPolicyWeights(exported).ok());
  EXPECT_EQ(student->ExportPolicy().SerializeAsString(), exported.SerializeAsString());
  EXPECT_NE(student->Values(raw, 8), teacher->Values(raw, 8));  // the critic is its own

  // A rollout with rewards the fresh critic does not predict.
  Rollout r;
  r.Resize(8, 2, obs, 2);
  for (int t = 0; t < 8; ++t) {
    std::vector<float> two(raw.begin() + obs * (t % 4) * 2, raw.begin() + obs * ((t % 4) * 2 + 2));
    student->Act(two, 2, false, false, &out);
    for (int e = 0; e < 2; ++e) {
      const int i = t * 2 + e;
      std::copy(out.normalized.begin() + obs * e, out.normalized.begin() + obs * (e + 1),
                r.observations.begin() + obs * i);
      r.actions[2 * i] = out.actions[2 * e];
      r.actions[2 * i + 1] = out.actions[2 * e + 1];
      r.log_probs[i] = out.log_probs[e];
      r.values[i] = out.values[e];
      r.rewards[i] = 5.0f + out.actions[2 * e];
      r.dones[i] = t % 4 == 3;
    }
  }
  const std::vector<float> values_before = student->Values(raw, 8);
  for (int k = 0; k < 3; ++k) student->Update(r, {0.0f, 0.0f}, /*value_only=*/true);
  EXPECT_EQ(student->ExportPolicy().SerializeAsString(), exported.SerializeAsString());
  EXPECT_NE(student->Values(raw, 8), values_before);
  student->Update(r, {0.0f, 0.0f});
  EXPECT_NE(student->ExportPolicy().SerializeAsString(), exported.SerializeAsString());

  // Another network is refused, naming the difference, and changes nothing.
  learning::NetworkSpec wider = net;
  wider.set_policy_hidden(0, 64);
  auto other = *PpoAgent::Create(ppo, wider, layout, space, 3, 1);
  const std::string before = other->ExportPolicy().SerializeAsString();
  const absl::Status refused = other->LoadPolicyWeights(exported);
  ASSERT_EQ(refused.code(), absl::StatusCode::kFailedPrecondition) << refused;
  EXPECT_NE(refused.message().find("policy_hidden"), std::string::npos) << refused;
  EXPECT_EQ(other->ExportPolicy().SerializeAsString(), before);
}

}  // namespace
}  // namespace aio
