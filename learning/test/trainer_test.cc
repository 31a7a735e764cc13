// The training loop end to end on a tiny world: outputs, checkpoints,
// resume, and a mismatched resume.
#include "learning/trainer.h"

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"
#include "core/file_io.h"
#include "gtest/gtest.h"
#include "learning/ppo/policy_model.h"
#include "learning/ppo/ppo_agent.h"
#include "proto/text_spec.h"

namespace aio {
namespace {

constexpr char kSpec[] = R"pb(
  seed: 5
  num_envs: 4
  threads: 2
  total_env_steps: 100000
  checkpoint_every_updates: 1
  eval_every_updates: 2
  eval_episodes: 2
  keep_checkpoints: 2
  ppo { rollout_steps_per_env: 32 minibatch_size: 64 }
  network {
    scan_branches {
      conv { channels: 4 kernel: 8 stride: 4 }
      output_size: 16
    }
    policy_hidden: [ 16 ]
    value_hidden: [ 16 ]
  }
  observation { scan_beams: 90 }
  world {
    worlds { outdoor { width_m: 8 height_m: 8 } }
    episode { min_start_goal_distance_m: 2 collision_ends_episode: true }
    timing { episode_time_limit_s: 3 }
    global_planner {
      astar {}
      subgoal_lookahead_m: 2.0
    }
  }
)pb";

// Options for a quiet run of at most `max_updates` updates into `out_dir`.
TrainOptions QuietRun(const std::string& out_dir, int max_updates) {
  TrainOptions opt;
  opt.out_dir = out_dir;
  opt.max_updates = max_updates;
  opt.quiet = true;
  return opt;
}

int CountLines(const std::string& path) {
  std::ifstream in(path);
  int n = 0;
  for (std::string line; std::getline(in, line);) ++n;
  return n;
}

// The first column (update) of every data row of a CSV log.
std::vector<int> FirstColumn(const std::string& path) {
  std::ifstream in(path);
  std::vector<int> out;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) out.push_back(std::stoi(line.substr(0, line.find(','))));
  return out;
}

TEST(TrainerTest, ResumeDropsTheRowsOfUpdatesItRedoes) {
  learning::TrainSpec spec;
  ASSERT_TRUE(ParseTextSpec(kSpec, "trainer_test", &spec).ok());
  const std::string out = std::string(std::getenv("TEST_TMPDIR")) + "/redo";
  TrainOptions opt;
  opt.out_dir = out;
  opt.max_updates = 3;
  opt.quiet = true;
  ASSERT_TRUE(Train(spec, opt).ok());
  // Killed after writing update 4's row (and half of 5's) but before its
  // checkpoint: the resumed run redoes update 4.
  {
    std::ofstream m(out + "/metrics.csv", std::ios::app);
    m << "4,512,9,1.0,100,0.1\n5,64";
  }
  opt.resume = true;
  opt.max_updates = 2;
  ASSERT_TRUE(Train(spec, opt).ok());
  EXPECT_EQ(FirstColumn(out + "/metrics.csv"), (std::vector<int>{1, 2, 3, 4, 5}));
}

TEST(TrainerTest, TrainsCheckpointsAndResumes) {
  learning::TrainSpec spec;
  ASSERT_TRUE(ParseTextSpec(kSpec, "trainer_test", &spec).ok());
  const std::string out = std::string(std::getenv("TEST_TMPDIR")) + "/run";
  TrainOptions opt;
  opt.out_dir = out;
  opt.max_updates = 3;
  opt.quiet = true;
  absl::Status s = Train(spec, opt);
  ASSERT_TRUE(s.ok()) << s;
  EXPECT_EQ(CountLines(out + "/metrics.csv"), 1 + 3);
  EXPECT_EQ(CountLines(out + "/eval.csv"), 1 + 2);  // update 2 and the end
  EXPECT_TRUE(std::filesystem::exists(out + "/train_spec.textproto"));
  EXPECT_TRUE(std::filesystem::exists(out + "/checkpoints/ckpt_00000003.ckpt"));
  EXPECT_FALSE(
      std::filesystem::exists(out + "/checkpoints/ckpt_00000001.ckpt"));
  absl::StatusOr<PolicyModel> model = PolicyModel::Load(out + "/policy.pb");
  ASSERT_TRUE(model.ok()) << model.status();
  EXPECT_EQ(model->observation_size(), 92);
  EXPECT_EQ(model->observation_spec().scan_beams(), 90);

  // Resume: continues at update 4, appends to metrics.csv.
  opt.resume = true;
  opt.max_updates = 1;
  s = Train(spec, opt);
  ASSERT_TRUE(s.ok()) << s;
  EXPECT_EQ(CountLines(out + "/metrics.csv"), 1 + 4);
  absl::StatusOr<learning::CheckpointHeader> h =
      ReadCheckpointHeader(out + "/checkpoints/ckpt_00000004.ckpt");
  ASSERT_TRUE(h.ok()) << h.status();
  EXPECT_EQ(h->trainer().updates(), 4);
  EXPECT_EQ(h->trainer().env_steps(), 4 * 4 * 32);
  EXPECT_EQ(h->trainer().env_episode_counters_size(), 4);

  // A corrupt newest checkpoint is skipped in favour of the previous one.
  ASSERT_TRUE(
      WriteFileAtomic(out + "/checkpoints/ckpt_00000005.ckpt", "junk").ok());
  opt.max_updates = 1;
  s = Train(spec, opt);
  ASSERT_TRUE(s.ok()) << s;
  h = ReadCheckpointHeader(out + "/checkpoints/ckpt_00000005.ckpt");
  ASSERT_TRUE(h.ok()) << h.status();
  EXPECT_EQ(h->trainer().updates(), 5);

  // Resuming with another network is an error naming the difference.
  learning::TrainSpec other = spec;
  other.mutable_network()->set_policy_hidden(0, 32);
  s = Train(other, opt);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_NE(s.message().find("network shape differs"), std::string::npos) << s;
}

// The rows of a metrics.csv without its wall-clock columns.
std::vector<std::string> MetricsWithoutTiming(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names = absl::StrSplit(line, ',');
  std::vector<std::string> rows;
  while (std::getline(in, line)) {
    const std::vector<std::string> f = absl::StrSplit(line, ',');
    std::string kept;
    for (size_t k = 0; k < f.size() && k < names.size(); ++k) {
      const std::string& n = names[k];
      if (n == "wall_s" || n == "steps_per_s" || absl::EndsWith(n, "_s")) continue;
      absl::StrAppend(&kept, n, "=", f[k], " ");
    }
    rows.push_back(kept);
  }
  return rows;
}

TEST(TrainerTest, KilledAndResumedRunWritesTheSameMetricsAsAnUninterruptedOne) {
  learning::TrainSpec spec;
  ASSERT_TRUE(ParseTextSpec(kSpec, "trainer_test", &spec).ok());
  spec.set_threads(1);
  spec.set_update_threads(1);
  spec.set_checkpoint_every_updates(2);
  spec.set_eval_every_updates(0);
  // Episodes (3 s limit, 2 Hz decisions, 32 decisions per rollout) run
  // across rollouts and checkpoints.
  spec.mutable_world()->mutable_timing()->set_episode_time_limit_s(20);
  const std::string tmp = std::getenv("TEST_TMPDIR");
  TrainOptions whole = QuietRun(tmp + "/whole", 6);
  ASSERT_TRUE(Train(spec, whole).ok());

  TrainOptions killed = whole;
  killed.out_dir = tmp + "/killed";
  killed.max_updates = 4;
  ASSERT_TRUE(Train(spec, killed).ok());
  {
    // Killed during update 5: its row written, half of 6's, no checkpoint.
    std::ofstream m(killed.out_dir + "/metrics.csv", std::ios::app);
    m << "5,640,9,1.0,100,0.1,0.2\n6,7";
  }
  std::filesystem::remove(killed.out_dir + "/checkpoints/ckpt_00000005.ckpt");
  killed.resume = true;
  killed.max_updates = 2;
  ASSERT_TRUE(Train(spec, killed).ok());

  const std::vector<std::string> a = MetricsWithoutTiming(whole.out_dir + "/metrics.csv");
  const std::vector<std::string> b = MetricsWithoutTiming(killed.out_dir + "/metrics.csv");
  ASSERT_EQ(a.size(), 6u);
  ASSERT_EQ(b.size(), 6u);
  for (size_t k = 0; k < a.size(); ++k) EXPECT_EQ(a[k], b[k]) << "update " << k + 1;
  // The resumed run's final model is the uninterrupted one's.
  absl::StatusOr<learning::CheckpointHeader> ha =
      ReadCheckpointHeader(whole.out_dir + "/checkpoints/ckpt_00000006.ckpt");
  absl::StatusOr<learning::CheckpointHeader> hb =
      ReadCheckpointHeader(killed.out_dir + "/checkpoints/ckpt_00000006.ckpt");
  ASSERT_TRUE(ha.ok() && hb.ok());
  EXPECT_EQ(ha->model(), hb->model());
  EXPECT_EQ(ha->trainer().episodes(), hb->trainer().episodes());
  EXPECT_EQ(ha->trainer().window_returns_size(), hb->trainer().window_returns_size());
}

// init_policy_path starts the run from an exported policy: with the critic
// warming up alone, the policy after the first update is the one loaded.
TEST(TrainerTest, WarmStartsFromAnExportedPolicy) {
  learning::TrainSpec spec;
  ASSERT_TRUE(ParseTextSpec(kSpec, "trainer_test", &spec).ok());
  const std::string tmp = std::getenv("TEST_TMPDIR");
  TrainOptions opt = QuietRun(tmp + "/first", 2);
  ASSERT_TRUE(Train(spec, opt).ok());
  absl::StatusOr<learning::ExportedPolicy> first = ReadExportedPolicy(tmp + "/first/policy.pb");
  ASSERT_TRUE(first.ok()) << first.status();

  learning::TrainSpec warm = spec;
  warm.set_seed(99);
  warm.set_init_policy_path(tmp + "/first/policy.pb");
  warm.set_init_value_warmup_updates(1);
  opt.out_dir = tmp + "/warm";
  opt.max_updates = 1;
  absl::Status s = Train(warm, opt);
  ASSERT_TRUE(s.ok()) << s;
  absl::StatusOr<learning::ExportedPolicy> after = ReadExportedPolicy(tmp + "/warm/policy.pb");
  ASSERT_TRUE(after.ok()) << after.status();
  ASSERT_EQ(after->parameters_size(), first->parameters_size());
  for (int i = 0; i < first->parameters_size(); ++i) {
    EXPECT_EQ(after->parameters(i).SerializeAsString(), first->parameters(i).SerializeAsString())
        << first->parameters(i).name();
  }

  // A missing file and a warm-up with nothing to warm up (no policy to
  // load, no imitation rounds) are named.
  warm.set_init_policy_path(tmp + "/nowhere.pb");
  opt.out_dir = tmp + "/missing";
  s = Train(warm, opt);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("nowhere.pb"), std::string::npos) << s;
  warm.clear_init_policy_path();
  s = Train(warm, opt);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("init_value_warmup_updates"), std::string::npos) << s;
}

TEST(TrainerTest, RejectsBadSpec) {
  learning::TrainSpec spec;
  ASSERT_TRUE(ParseTextSpec(kSpec, "trainer_test", &spec).ok());
  spec.set_num_envs(0);
  TrainOptions opt;
  opt.out_dir = std::string(std::getenv("TEST_TMPDIR")) + "/bad";
  const absl::Status s = Train(spec, opt);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("num_envs = 0"), std::string::npos) << s;
}

// A train spec's world may name its rows (same_as) like any experiment
// spec; the trainer resolves them, a bad name is refused with its path.
TEST(TrainerTest, RefusesAPlannerReferenceToNoRow) {
  learning::TrainSpec spec;
  ASSERT_TRUE(ParseTextSpec(kSpec, "trainer_test", &spec).ok());
  proto::ExperimentSpec rows;
  ASSERT_TRUE(ParseTextSpec(R"pb(
    planners { name: "line" straight_line { heading_gain: 2 } }
    planners { aio { candidates { same_as: "lin" } } }
  )pb", "rows", &rows).ok());
  spec.mutable_world()->MergeFrom(rows);
  TrainOptions opt = QuietRun(std::string(std::getenv("TEST_TMPDIR")) + "/refs", 1);
  const absl::Status s = Train(spec, opt);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("world.planners[1].aio.candidates[0].same_as = \"lin\": no "
                             "planner row has that name (named rows: line)"),
            std::string::npos)
      << s;
}

}  // namespace
}  // namespace aio
