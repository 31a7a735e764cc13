#include "learning/trainer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <fstream>
#include <memory>
#include <random>

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "core/file_io.h"
#include "core/progress_line.h"
#include "core/status_macros.h"
#include "learning/env/curriculum.h"
#include "learning/env/vec_env.h"
#include "learning/ppo/policy_model.h"
#include "learning/ppo/ppo_agent.h"
#include "proto/experiment_spec_validation.h"
#include "proto/planner_references.h"
#include "proto/text_spec.h"

namespace aio {
namespace {

constexpr uint64_t kEvalSalt = 0xe7a1;

double Now() {
  return std::chrono::duration<double>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

// Outcomes of the most recent finished training episodes.
struct EpisodeWindow {
  std::deque<EnvStepInfo> last;
  void Add(const EnvStepInfo& i) {
    last.push_back(i);
    if (last.size() > 100) last.pop_front();
  }
  double Rate(EpisodeOutcome o) const {
    if (last.empty()) return 0.0;
    int n = 0;
    for (const auto& i : last) n += i.outcome == o;
    return static_cast<double>(n) / last.size();
  }
  double MeanReturn() const {
    double s = 0;
    for (const auto& i : last) s += i.episode_return;
    return last.empty() ? 0.0 : s / last.size();
  }
  double MeanSteps() const {
    double s = 0;
    for (const auto& i : last) s += i.episode_steps;
    return last.empty() ? 0.0 : s / last.size();
  }
  // What the rates and means need of each episode, into / from a checkpoint.
  void SaveTo(learning::TrainerState* state) const {
    state->clear_window_outcomes();
    state->clear_window_returns();
    state->clear_window_steps();
    for (const EnvStepInfo& i : last) {
      state->add_window_outcomes(static_cast<int>(i.outcome));
      state->add_window_returns(i.episode_return);
      state->add_window_steps(i.episode_steps);
    }
  }
  void RestoreFrom(const learning::TrainerState& state) {
    last.clear();
    const int kept = std::min({state.window_outcomes_size(), state.window_returns_size(),
                               state.window_steps_size()});
    for (int k = 0; k < kept; ++k) {
      EnvStepInfo i;
      i.outcome = static_cast<EpisodeOutcome>(state.window_outcomes(k));
      i.episode_return = state.window_returns(k);
      i.episode_steps = state.window_steps(k);
      Add(i);
    }
  }
};

struct EvalResult {
  double success = 0, collision = 0, timeout = 0, mean_return = 0,
         mean_steps = 0;
};

std::string Duration(double s) {
  if (!(s >= 0) || s > 1e7) return "--";
  const int t = static_cast<int>(s);
  return t >= 3600 ? absl::StrFormat("%dh%02dm", t / 3600, t / 60 % 60)
                   : absl::StrFormat("%dm%02ds", t / 60, t % 60);
}

// Rewrites a CSV log keeping its header and the rows whose first column (an
// update or round number) is <= `last`, and of those whose first column is 0
// at most the first `max_zero_rows` (if >= 0); a missing file is fine.
absl::Status KeepRowsUpTo(const std::string& path, int64_t last,
                          int64_t max_zero_rows = -1) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return absl::OkStatus();
  ASSIGN_OR_RETURN(const std::string text, ReadFileToString(path));
  std::string kept;
  size_t start = 0;
  bool header = true;
  while (start < text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string::npos) break;  // a torn last line goes too
    const std::string line = text.substr(start, end - start + 1);
    int64_t first = 0;
    if (header || (absl::SimpleAtoi(line.substr(0, line.find(',')), &first) &&
                   first <= last &&
                   (first != 0 || max_zero_rows < 0 || max_zero_rows-- > 0))) {
      kept += line;
    }
    header = false;
    start = end + 1;
  }
  if (kept.size() == text.size()) return absl::OkStatus();
  return WriteFileAtomic(path, kept);
}

// Opens a CSV log for appending. A fresh run's log, or one that a killed
// run left missing or empty, first gets its header, written to disk at once:
// a header left in the stream's buffer is lost if the run is killed before
// its first row is flushed, and the resumed run would append rows with none.
absl::Status OpenLog(const std::string& path, absl::string_view header,
                     bool fresh, std::ofstream* out) {
  std::error_code ec;
  const bool empty = !std::filesystem::exists(path, ec) ||
                     std::filesystem::file_size(path, ec) == 0;
  if (fresh || empty) RETURN_IF_ERROR(WriteFileAtomic(path, std::string(header)));
  out->open(path, std::ios::out | std::ios::app);
  if (!*out) {
    return absl::PermissionDeniedError(
        absl::StrCat(path, ": cannot open for writing"));
  }
  return absl::OkStatus();
}

class TrainRun {
 public:
  TrainRun(const learning::TrainSpec& spec, const TrainOptions& options)
      : spec_(spec), opt_(options), curriculum_(spec.curriculum()) {}

  absl::Status Run();

 private:
  absl::Status Setup();
  absl::Status Resume();
  absl::Status CollectRollout();
  absl::Status Imitation();
  // The pairs as of `rounds` imitation rounds: one file per round, so that a
  // kill between a round's pairs and its checkpoint resumes with the pairs
  // the checkpoint had.
  std::string PairsPath(int64_t rounds) const;
  absl::Status LoadPairs();
  absl::Status SavePairs() const;
  absl::Status Checkpoint();
  absl::StatusOr<EvalResult> Evaluate();
  void WriteMetrics(const UpdateStats& st);
  std::string ExportedPolicyBytes() const;
  void Progress(bool final_line);

  learning::TrainSpec spec_;
  TrainOptions opt_;
  Curriculum curriculum_;
  std::unique_ptr<VecEnv> vec_;
  std::unique_ptr<PpoAgent> agent_;
  learning::TrainerState state_;
  Rollout rollout_;
  ActOutput act_;
  EpisodeWindow window_;
  std::string ckpt_dir_;
  std::ofstream metrics_, eval_csv_;
  double start_time_ = 0, wall_offset_ = 0, rollout_s_ = 0, update_s_ = 0;
  // Where the rollout's time went: the policy's forward passes and the
  // environments' stepping (wall), and the planner calls inside the steps
  // (summed over environments: CPU-seconds across the worker threads).
  double act_s_ = 0, env_s_ = 0, planner_cpu_s_ = 0;
  int64_t steps_at_start_ = 0;
  // Imitation: the (raw observation, teacher label) pairs gathered so far.
  std::vector<float> pair_obs_;
  std::vector<int> pair_labels_;
  std::ofstream imitation_csv_;
  ProgressLine progress_;  // the [train] / [imitation] line
};

constexpr char kPairsMagic[8] = {'A', 'I', 'O', 'P', 'A', 'I', 'R', '1'};

absl::Status TrainRun::Setup() {
  RETURN_IF_ERROR(MakeDirs(opt_.out_dir));
  ckpt_dir_ = JoinPath(opt_.out_dir, "checkpoints");
  RETURN_IF_ERROR(MakeDirs(ckpt_dir_));
  RETURN_IF_ERROR(WriteTextSpecFileAtomic(
      JoinPath(opt_.out_dir, "train_spec.textproto"), spec_));
  ASSIGN_OR_RETURN(vec_,
                   VecEnv::Create(spec_, spec_.num_envs(), spec_.threads()));
  ASSIGN_OR_RETURN(
      agent_, PpoAgent::Create(spec_.ppo(), spec_.network(), vec_->layout(),
                               vec_->action_space(), spec_.seed(),
                               spec_.update_threads()));
  state_.set_curriculum_stage(curriculum_.stage());
  if (opt_.resume) RETURN_IF_ERROR(Resume());
  if (!spec_.init_policy_path().empty() && state_.updates() == 0 &&
      state_.imitation_rounds() == 0) {
    ASSIGN_OR_RETURN(const learning::ExportedPolicy init,
                     ReadExportedPolicy(spec_.init_policy_path()));
    const absl::Status loaded = agent_->LoadPolicyWeights(init);
    if (!loaded.ok()) {
      return absl::Status(loaded.code(),
                          absl::StrCat("init_policy_path ", spec_.init_policy_path(),
                                       ": ", loaded.message()));
    }
    std::fprintf(stderr, "[train] warm start from %s (%s)\n",
                 spec_.init_policy_path().c_str(), init.trained_by().c_str());
  }
  vec_->set_episode_counters(
      std::vector<int64_t>(state_.env_episode_counters().begin(),
                           state_.env_episode_counters().end()));
  if (state_.env_episode_counters_size() != vec_->num_envs()) {
    vec_->set_episode_counters(std::vector<int64_t>(vec_->num_envs(), 0));
  }
  RETURN_IF_ERROR(vec_->ResetAll(curriculum_.stage()));
  const bool fresh =
      !opt_.resume || (state_.updates() == 0 && state_.imitation_rounds() == 0);
  if (!fresh) {
    // Rows written after the checkpoint resumed from are redone: drop them,
    // so that every update (and round) appears once.
    RETURN_IF_ERROR(KeepRowsUpTo(JoinPath(opt_.out_dir, "metrics.csv"), state_.updates()));
    // The imitation rounds' evaluations are the rows of update 0, one per
    // round done.
    RETURN_IF_ERROR(KeepRowsUpTo(JoinPath(opt_.out_dir, "eval.csv"),
                                 state_.updates(), state_.imitation_rounds()));
    RETURN_IF_ERROR(
        KeepRowsUpTo(JoinPath(opt_.out_dir, "imitation.csv"), state_.imitation_rounds()));
  }
  RETURN_IF_ERROR(OpenLog(JoinPath(opt_.out_dir, "metrics.csv"),
                          "update,env_steps,episodes,wall_s,steps_per_s,"
                          "mean_return,success_rate,collision_rate,"
                          "timeout_rate,mean_episode_steps,stage,policy_loss,"
                          "value_loss,entropy,approx_kl,clip_fraction,"
                          "explained_variance,grad_norm,rollout_s,update_s,"
                          "act_s,env_s,planner_cpu_s\n",
                          fresh, &metrics_));
  RETURN_IF_ERROR(OpenLog(JoinPath(opt_.out_dir, "eval.csv"),
                          "update,env_steps,stage,episodes,success_rate,"
                          "collision_rate,timeout_rate,mean_return,"
                          "mean_episode_steps\n",
                          fresh, &eval_csv_));
  rollout_.Resize(spec_.ppo().rollout_steps_per_env(), vec_->num_envs(),
                  vec_->observation_size(), vec_->action_dim());
  return absl::OkStatus();
}

absl::Status TrainRun::Resume() {
  std::vector<std::string> files;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(ckpt_dir_, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("ckpt_", 0) == 0 && e.path().extension() == ".ckpt") {
      files.push_back(e.path().string());
    }
  }
  std::sort(files.rbegin(), files.rend());
  if (files.empty()) {
    std::fprintf(stderr,
                 "[train] --resume: no checkpoint in %s, starting fresh\n",
                 ckpt_dir_.c_str());
    return absl::OkStatus();
  }
  for (const std::string& f : files) {
    absl::StatusOr<learning::TrainerState> s = agent_->LoadCheckpoint(f);
    if (s.ok()) {
      state_ = *s;
      curriculum_.Restore(state_.curriculum_stage(),
                          std::vector<int>(state_.curriculum_window().begin(),
                                           state_.curriculum_window().end()));
      wall_offset_ = state_.wall_time_s();
      window_.RestoreFrom(state_);
      std::fprintf(stderr,
                   "[train] resumed from %s (update %lld, %lld steps)\n",
                   f.c_str(), static_cast<long long>(state_.updates()),
                   static_cast<long long>(state_.env_steps()));
      return absl::OkStatus();
    }
    if (s.status().code() == absl::StatusCode::kFailedPrecondition) {
      return s.status();  // another run's checkpoint: never silently skip
    }
    std::fprintf(stderr, "[train] skipping unreadable checkpoint: %s\n",
                 s.status().ToString().c_str());
  }
  return absl::DataLossError(
      absl::StrCat(ckpt_dir_, ": no readable checkpoint"));
}

absl::Status TrainRun::CollectRollout() {
  const int n = vec_->num_envs(), d = vec_->observation_size(),
            a = vec_->action_dim();
  std::vector<EnvStepInfo> infos;
  act_s_ = env_s_ = planner_cpu_s_ = 0.0;
  for (int t = 0; t < rollout_.num_steps; ++t) {
    const double t0 = Now();
    agent_->Act(vec_->observations(), n, false, true, &act_);
    act_s_ += Now() - t0;
    const size_t base = static_cast<size_t>(t) * n;
    std::copy(act_.normalized.begin(), act_.normalized.end(),
              rollout_.observations.begin() + base * d);
    std::copy(act_.actions.begin(), act_.actions.end(),
              rollout_.actions.begin() + base * a);
    std::copy(act_.log_probs.begin(), act_.log_probs.end(),
              rollout_.log_probs.begin() + base);
    std::copy(act_.values.begin(), act_.values.end(),
              rollout_.values.begin() + base);
    const double t1 = Now();
    RETURN_IF_ERROR(vec_->Step(act_.actions, curriculum_.stage(), &infos));
    env_s_ += Now() - t1;
    for (int e = 0; e < n; ++e) {
      planner_cpu_s_ += infos[e].step_planner_ms * 1e-3;
      rollout_.rewards[base + e] = infos[e].reward;
      rollout_.dones[base + e] = infos[e].done;
      if (!infos[e].done) continue;
      window_.Add(infos[e]);
      state_.set_episodes(state_.episodes() + 1);
      if (curriculum_.Record(infos[e].outcome == EpisodeOutcome::kSuccess) !=
          0) {
        progress_.Done();
        std::fprintf(stderr, "[train] curriculum stage -> %d\n", curriculum_.stage());
      }
    }
  }
  state_.set_env_steps(state_.env_steps() +
                       static_cast<int64_t>(rollout_.num_steps) * n);
  return absl::OkStatus();
}

std::string TrainRun::PairsPath(int64_t rounds) const {
  return JoinPath(opt_.out_dir,
                  absl::StrFormat("imitation_pairs_%04d.bin", rounds));
}

// The pairs file: magic, pair count and observation size (int64, int32),
// the observations (float32, row-major), the labels (int32).
absl::Status TrainRun::SavePairs() const {
  const int64_t n = static_cast<int64_t>(pair_labels_.size());
  const int32_t d = vec_->observation_size();
  std::string bytes(kPairsMagic, sizeof(kPairsMagic));
  bytes.append(reinterpret_cast<const char*>(&n), sizeof(n));
  bytes.append(reinterpret_cast<const char*>(&d), sizeof(d));
  bytes.append(reinterpret_cast<const char*>(pair_obs_.data()), pair_obs_.size() * sizeof(float));
  bytes.append(reinterpret_cast<const char*>(pair_labels_.data()), n * sizeof(int32_t));
  return WriteFileAtomic(PairsPath(state_.imitation_rounds()), bytes);
}

absl::Status TrainRun::LoadPairs() {
  const std::string path = PairsPath(state_.imitation_rounds());
  ASSIGN_OR_RETURN(const std::string bytes, ReadFileToString(path));
  const size_t head = sizeof(kPairsMagic) + sizeof(int64_t) + sizeof(int32_t);
  int64_t n = 0;
  int32_t d = 0;
  if (bytes.size() >= head) {
    std::memcpy(&n, bytes.data() + sizeof(kPairsMagic), sizeof(n));
    std::memcpy(&d, bytes.data() + sizeof(kPairsMagic) + sizeof(n), sizeof(d));
  }
  if (bytes.size() < head || bytes.compare(0, sizeof(kPairsMagic), kPairsMagic, sizeof(kPairsMagic)) != 0 ||
      n < 0 || d != vec_->observation_size() ||
      bytes.size() != head + static_cast<size_t>(n) * (d * sizeof(float) + sizeof(int32_t))) {
    return absl::DataLossError(absl::StrCat(
        path, ": not a pairs file of this run (observation size ", d, " vs ",
        vec_->observation_size(), ", ", bytes.size(), " bytes)"));
  }
  pair_obs_.resize(static_cast<size_t>(n) * d);
  pair_labels_.resize(n);
  std::memcpy(pair_obs_.data(), bytes.data() + head, pair_obs_.size() * sizeof(float));
  std::memcpy(pair_labels_.data(), bytes.data() + head + pair_obs_.size() * sizeof(float),
              n * sizeof(int32_t));
  return absl::OkStatus();
}

// DAgger rounds (ImitationSpec): gather teacher-labelled decisions with the
// teacher driving a beta share of them, then clone the aggregate. One row
// per round in imitation.csv, a checkpoint and an evaluation after each.
absl::Status TrainRun::Imitation() {
  const learning::ImitationSpec& im = spec_.imitation();
  if (im.rounds() <= state_.imitation_rounds()) return absl::OkStatus();
  const bool fresh_csv = state_.imitation_rounds() == 0;
  RETURN_IF_ERROR(OpenLog(JoinPath(opt_.out_dir, "imitation.csv"),
                          "round,beta,env_steps,decisions,labelled,pairs,"
                          "agreement,episodes,success_rate,collision_rate,"
                          "stage,bc_loss,bc_accuracy,wall_s\n",
                          fresh_csv, &imitation_csv_));
  if (!fresh_csv) RETURN_IF_ERROR(LoadPairs());
  const int n = vec_->num_envs(), d = vec_->observation_size();
  std::uniform_real_distribution<double> coin(0.0, 1.0);
  std::vector<EnvStepInfo> infos;
  for (int r = state_.imitation_rounds(); r < im.rounds(); ++r) {
    const double beta = im.beta_initial() * std::pow(im.beta_decay(), r);
    int64_t decisions = 0, labelled = 0, agree = 0;
    int episodes = 0, successes = 0, collisions = 0;
    while (decisions < im.decisions_per_round()) {
      const std::vector<float> raw = vec_->observations();
      agent_->Act(raw, n, /*deterministic=*/true, /*update_normalizer=*/true, &act_);
      for (int e = 0; e < n; ++e) {
        vec_->env(e).SetImitation(true, coin(agent_->rng()) < beta);
      }
      RETURN_IF_ERROR(vec_->Step(act_.actions, curriculum_.stage(), &infos));
      for (int e = 0; e < n; ++e) {
        const int label = infos[e].teacher_label;
        if (label >= 0) {
          pair_obs_.insert(pair_obs_.end(), raw.begin() + static_cast<size_t>(e) * d,
                           raw.begin() + static_cast<size_t>(e + 1) * d);
          pair_labels_.push_back(label);
          ++labelled;
          agree += static_cast<int>(act_.actions[e]) == label;
        }
        if (!infos[e].done) continue;
        ++episodes;
        successes += infos[e].outcome == EpisodeOutcome::kSuccess;
        collisions += infos[e].outcome == EpisodeOutcome::kCollision;
        window_.Add(infos[e]);
        state_.set_episodes(state_.episodes() + 1);
        if (curriculum_.Record(infos[e].outcome == EpisodeOutcome::kSuccess) != 0) {
          progress_.Done();
          std::fprintf(stderr, "[imitation] curriculum stage -> %d\n", curriculum_.stage());
        }
      }
      decisions += n;
      if (!opt_.quiet) {
        progress_.Show(absl::StrFormat("[imitation] round %d/%d beta %.2f | %lld/%d decisions | %zu pairs",
                                       r + 1, im.rounds(), beta, static_cast<long long>(decisions),
                                       im.decisions_per_round(), pair_labels_.size()),
                       decisions >= im.decisions_per_round());
      }
    }
    state_.set_env_steps(state_.env_steps() + decisions);
    const int64_t extra = static_cast<int64_t>(pair_labels_.size()) - im.max_pairs();
    if (extra > 0) {  // the oldest go
      pair_labels_.erase(pair_labels_.begin(), pair_labels_.begin() + extra);
      pair_obs_.erase(pair_obs_.begin(), pair_obs_.begin() + extra * d);
    }
    const ImitationStats st = agent_->Imitate(pair_obs_, pair_labels_, im.epochs(),
                                              im.minibatch_size(), im.learning_rate());
    state_.set_imitation_rounds(r + 1);
    const double wall = wall_offset_ + Now() - start_time_;
    imitation_csv_ << absl::StrFormat(
        "%d,%.4f,%d,%d,%d,%d,%.4f,%d,%.4f,%.4f,%d,%.5f,%.4f,%.1f\n", r + 1, beta,
        state_.env_steps(), decisions, labelled, pair_labels_.size(),
        labelled > 0 ? static_cast<double>(agree) / labelled : 0.0, episodes,
        episodes > 0 ? static_cast<double>(successes) / episodes : 0.0,
        episodes > 0 ? static_cast<double>(collisions) / episodes : 0.0, curriculum_.stage(),
        st.loss, st.accuracy, wall);
    imitation_csv_.flush();
    if (!opt_.quiet) {
      progress_.Done();
      std::fprintf(stderr,
                   "[imitation] round %d: agent agreed with the teacher on %.2f of its "
                   "decisions; cloned %zu pairs: loss %.3f, accuracy %.2f\n",
                   r + 1, labelled > 0 ? static_cast<double>(agree) / labelled : 0.0,
                   pair_labels_.size(), st.loss, st.accuracy);
    }
    RETURN_IF_ERROR(SavePairs());
    // As after a PPO update: the evaluation first, so that the checkpoint
    // holds its outcome; a kill between the two redoes the round.
    if (spec_.eval_every_updates() > 0) RETURN_IF_ERROR(Evaluate().status());
    RETURN_IF_ERROR(Checkpoint());
    std::error_code ec;
    std::filesystem::remove(PairsPath(r), ec);  // the checkpoint has moved on
  }
  for (int e = 0; e < n; ++e) vec_->env(e).SetImitation(false, false);
  return absl::OkStatus();
}

absl::StatusOr<EvalResult> TrainRun::Evaluate() {
  const int n = std::min(spec_.eval_episodes(), spec_.num_envs());
  ASSIGN_OR_RETURN(std::unique_ptr<VecEnv> ev,
                   VecEnv::Create(spec_, n, spec_.threads(), kEvalSalt));
  const int stage = curriculum_.stage();
  RETURN_IF_ERROR(ev->ResetAll(stage));
  // Env i runs eval episodes i, i + n, ...; all counted episodes come from
  // fixed seeds, so evaluations of different models are comparable.
  std::vector<int> todo(n, 0);
  for (int k = 0; k < spec_.eval_episodes(); ++k) ++todo[k % n];
  EvalResult r;
  int done_total = 0;
  std::vector<EnvStepInfo> infos;
  ActOutput out;
  while (done_total < spec_.eval_episodes()) {
    agent_->Act(ev->observations(), n, true, false, &out);
    RETURN_IF_ERROR(ev->Step(out.actions, stage, &infos));
    for (int e = 0; e < n; ++e) {
      if (!infos[e].done || todo[e] == 0) continue;
      --todo[e];
      ++done_total;
      r.success += infos[e].outcome == EpisodeOutcome::kSuccess;
      r.collision += infos[e].outcome == EpisodeOutcome::kCollision;
      r.timeout += infos[e].outcome == EpisodeOutcome::kTimeout;
      r.mean_return += infos[e].episode_return;
      r.mean_steps += infos[e].episode_steps;
    }
  }
  const double k = spec_.eval_episodes();
  r.success /= k, r.collision /= k, r.timeout /= k, r.mean_return /= k,
      r.mean_steps /= k;
  eval_csv_ << absl::StrFormat("%d,%d,%d,%d,%.4f,%.4f,%.4f,%.4f,%.1f\n",
                               state_.updates(), state_.env_steps(), stage,
                               spec_.eval_episodes(), r.success, r.collision,
                               r.timeout, r.mean_return, r.mean_steps);
  eval_csv_.flush();
  state_.set_last_eval_update(state_.updates());
  if (stage > state_.best_eval_stage() ||
      (stage == state_.best_eval_stage() &&
       r.success > state_.best_eval_success())) {
    state_.set_best_eval_stage(stage);
    state_.set_best_eval_success(r.success);
    RETURN_IF_ERROR(WriteFileAtomic(JoinPath(opt_.out_dir, "best_policy.pb"),
                                    ExportedPolicyBytes()));
  }
  if (!opt_.quiet) {
    progress_.Done();
    std::fprintf(stderr,
                 "[eval] update %lld stage %d: success %.2f collision %.2f "
                 "timeout %.2f return %.2f\n",
                 static_cast<long long>(state_.updates()), stage, r.success,
                 r.collision, r.timeout, r.mean_return);
  }
  return r;
}

std::string TrainRun::ExportedPolicyBytes() const {
  learning::ExportedPolicy p = agent_->ExportPolicy();
  *p.mutable_observation_spec() = spec_.observation();
  for (const std::string& c : vec_->candidate_names()) p.add_candidates(c);
  p.set_trained_by(
      absl::StrFormat("%s: %d env steps, %d updates, stage %d, %.0f s",
                      spec_.name(), state_.env_steps(), state_.updates(),
                      curriculum_.stage(), wall_offset_ + Now() - start_time_));
  return p.SerializeAsString();
}

absl::Status TrainRun::Checkpoint() {
  state_.set_curriculum_stage(curriculum_.stage());
  state_.clear_curriculum_window();
  for (int w : curriculum_.window()) state_.add_curriculum_window(w);
  state_.clear_env_episode_counters();
  for (int64_t c : vec_->episode_counters()) state_.add_env_episode_counters(c);
  window_.SaveTo(&state_);
  state_.set_wall_time_s(wall_offset_ + Now() - start_time_);
  const std::string path =
      JoinPath(ckpt_dir_, absl::StrFormat("ckpt_%08d.ckpt", state_.updates()));
  RETURN_IF_ERROR(agent_->SaveCheckpoint(path, state_));
  if (spec_.export_policy()) {
    RETURN_IF_ERROR(WriteFileAtomic(JoinPath(opt_.out_dir, "policy.pb"),
                                    ExportedPolicyBytes()));
  }
  std::vector<std::string> files;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(ckpt_dir_, ec)) {
    if (e.path().extension() == ".ckpt") files.push_back(e.path().string());
  }
  std::sort(files.begin(), files.end());
  for (size_t i = 0; i + spec_.keep_checkpoints() < files.size(); ++i) {
    std::filesystem::remove(files[i], ec);
  }
  return absl::OkStatus();
}

void TrainRun::WriteMetrics(const UpdateStats& st) {
  const double wall = wall_offset_ + Now() - start_time_;
  const double sps = (state_.env_steps() - steps_at_start_) /
                     std::max(1e-9, Now() - start_time_);
  metrics_ << absl::StrFormat(
      "%d,%d,%d,%.1f,%.0f,%.4f,%.4f,%.4f,%.4f,%.1f,%d,%.5f,%.5f,%.5f,%.5f,%.4f,"
      "%.4f,%.4f,%.3f,%.3f,%.3f,%.3f,%.3f\n",
      state_.updates(), state_.env_steps(), state_.episodes(), wall, sps,
      window_.MeanReturn(), window_.Rate(EpisodeOutcome::kSuccess),
      window_.Rate(EpisodeOutcome::kCollision),
      window_.Rate(EpisodeOutcome::kTimeout), window_.MeanSteps(),
      curriculum_.stage(), st.policy_loss, st.value_loss, st.entropy,
      st.approx_kl, st.clip_fraction, st.explained_variance, st.grad_norm,
      rollout_s_, update_s_, act_s_, env_s_, planner_cpu_s_);
  metrics_.flush();
}

void TrainRun::Progress(bool final_line) {
  if (opt_.quiet) return;
  const double elapsed = Now() - start_time_;
  const double sps =
      (state_.env_steps() - steps_at_start_) / std::max(1e-9, elapsed);
  const double remaining =
      (spec_.total_env_steps() - state_.env_steps()) / std::max(1.0, sps);
  progress_.Show(
      absl::StrFormat("[train] upd %lld | steps %lld/%lld (%.1f%%) | %.0f steps/s | "
                      "ret %.2f | succ %.2f | coll %.2f | stage %d/%d | ETA %s",
                      static_cast<long long>(state_.updates()),
                      static_cast<long long>(state_.env_steps()),
                      static_cast<long long>(spec_.total_env_steps()),
                      100.0 * state_.env_steps() / spec_.total_env_steps(), sps,
                      window_.MeanReturn(), window_.Rate(EpisodeOutcome::kSuccess),
                      window_.Rate(EpisodeOutcome::kCollision), curriculum_.stage(),
                      curriculum_.num_stages() - 1, Duration(remaining)),
      final_line);
  if (final_line) progress_.Done();
}

absl::Status TrainRun::Run() {
  RETURN_IF_ERROR(Setup());
  start_time_ = Now();
  RETURN_IF_ERROR(Imitation());
  steps_at_start_ = state_.env_steps();
  int this_run = 0;
  while (state_.env_steps() < spec_.total_env_steps() &&
         (opt_.max_updates == 0 || this_run < opt_.max_updates)) {
    const double t0 = Now();
    RETURN_IF_ERROR(CollectRollout());
    const std::vector<float> last =
        agent_->Values(vec_->observations(), vec_->num_envs());
    const double t1 = Now();
    const bool value_only = state_.updates() < spec_.init_value_warmup_updates();
    const UpdateStats st = agent_->Update(rollout_, last, value_only);
    rollout_s_ = t1 - t0, update_s_ = Now() - t1;
    state_.set_updates(state_.updates() + 1);
    ++this_run;
    WriteMetrics(st);
    Progress(false);
    // The evaluation before the checkpoint, so that the checkpoint holds
    // its outcome (best_policy.pb) and its eval.csv row is on disk.
    if (spec_.eval_every_updates() > 0 &&
        state_.updates() % spec_.eval_every_updates() == 0) {
      RETURN_IF_ERROR(Evaluate().status());
    }
    if (state_.updates() % spec_.checkpoint_every_updates() == 0) {
      RETURN_IF_ERROR(Checkpoint());
      if (spec_.restart_episodes_at_checkpoint()) {
        RETURN_IF_ERROR(vec_->ResetAll(curriculum_.stage()));
      }
    }
  }
  // The final model's evaluation, unless this update has one already (its
  // eval_every_updates turn, or a finished run resumed).
  if (spec_.eval_every_updates() > 0 && state_.last_eval_update() != state_.updates()) {
    RETURN_IF_ERROR(Evaluate().status());
  }
  RETURN_IF_ERROR(Checkpoint());
  Progress(true);
  return absl::OkStatus();
}

}  // namespace

absl::Status ValidateTrainSpec(const learning::TrainSpec& spec) {
  auto positive = [](absl::string_view field, int64_t v) -> absl::Status {
    if (v >= 1) return absl::OkStatus();
    return absl::InvalidArgumentError(
        absl::StrCat(field, " = ", v, ": must be >= 1"));
  };
  RETURN_IF_ERROR(positive("num_envs", spec.num_envs()));
  RETURN_IF_ERROR(positive("total_env_steps", spec.total_env_steps()));
  RETURN_IF_ERROR(
      positive("checkpoint_every_updates", spec.checkpoint_every_updates()));
  RETURN_IF_ERROR(positive("keep_checkpoints", spec.keep_checkpoints()));
  RETURN_IF_ERROR(positive("update_threads", spec.update_threads()));
  if (spec.eval_every_updates() > 0) {
    RETURN_IF_ERROR(positive("eval_episodes", spec.eval_episodes()));
  }
  if (spec.threads() < 0) {
    return absl::InvalidArgumentError(
        absl::StrCat("threads = ", spec.threads(), ": must be >= 0"));
  }
  if (spec.init_value_warmup_updates() < 0) {
    return absl::InvalidArgumentError(absl::StrCat(
        "init_value_warmup_updates = ", spec.init_value_warmup_updates(),
        ": must be >= 0"));
  }
  if (spec.init_value_warmup_updates() > 0 && spec.init_policy_path().empty() &&
      spec.imitation().rounds() == 0) {
    return absl::InvalidArgumentError(
        "init_value_warmup_updates is set but neither init_policy_path nor "
        "imitation.rounds is: there is no warm-started policy to keep while "
        "the critic warms up");
  }
  return ValidateExperimentSpec(spec.world(), "world");
}

absl::Status Train(const learning::TrainSpec& given,
                   const TrainOptions& options) {
  learning::TrainSpec spec = given;
  RETURN_IF_ERROR(ResolvePlannerReferences(spec.mutable_world(), "train spec", "world."));
  RETURN_IF_ERROR(ValidateTrainSpec(spec));
  if (options.out_dir.empty())
    return absl::InvalidArgumentError("--out is required");
  TrainRun run(spec, options);
  return run.Run();
}

}  // namespace aio
