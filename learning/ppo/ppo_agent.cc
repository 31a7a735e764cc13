#include "learning/ppo/ppo_agent.h"

#include <torch/torch.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <sstream>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "core/file_io.h"
#include "core/status_macros.h"
#include "google/protobuf/util/message_differencer.h"
#include "learning/ppo/gae.h"
#include "learning/ppo/policy_network.h"

namespace aio {
namespace {

constexpr int kCheckpointFormat = 1;
constexpr int kExportFormat = 1;

using learning::ActionSpace;

absl::Status ValidatePpo(const learning::PpoSpec& p) {
  auto bad = [](absl::string_view field, double v, absl::string_view rule) {
    return absl::InvalidArgumentError(
        absl::StrCat("ppo.", field, " = ", v, ": must be ", rule));
  };
  if (!(p.gamma() > 0 && p.gamma() <= 1))
    return bad("gamma", p.gamma(), "in (0, 1]");
  if (!(p.gae_lambda() >= 0 && p.gae_lambda() <= 1))
    return bad("gae_lambda", p.gae_lambda(), "in [0, 1]");
  if (!(p.learning_rate() > 0))
    return bad("learning_rate", p.learning_rate(), "> 0");
  if (!(p.clip_range() > 0)) return bad("clip_range", p.clip_range(), "> 0");
  if (!(p.max_grad_norm() > 0))
    return bad("max_grad_norm", p.max_grad_norm(), "> 0");
  if (p.epochs() < 1) return bad("epochs", p.epochs(), ">= 1");
  if (p.minibatch_size() < 1)
    return bad("minibatch_size", p.minibatch_size(), ">= 1");
  if (p.rollout_steps_per_env() < 1)
    return bad("rollout_steps_per_env", p.rollout_steps_per_env(), ">= 1");
  if (!(p.entropy_coef() >= 0))
    return bad("entropy_coef", p.entropy_coef(), ">= 0");
  if (!(p.value_coef() >= 0)) return bad("value_coef", p.value_coef(), ">= 0");
  if (!(p.observation_clip() >= 0))
    return bad("observation_clip", p.observation_clip(), ">= 0");
  return absl::OkStatus();
}

std::string ActionName(const ActionSpace& a) {
  return absl::StrCat(ActionSpace::Kind_Name(a.kind()), "(", a.size(), ")");
}

double Variance(const std::vector<float>& x) {
  if (x.empty()) return 0.0;
  double mean = std::accumulate(x.begin(), x.end(), 0.0) / x.size();
  double v = 0.0;
  for (float f : x) v += (f - mean) * (f - mean);
  return v / x.size();
}

}  // namespace

void Rollout::Resize(int steps, int envs, int obs_size, int action_dim) {
  num_steps = steps;
  num_envs = envs;
  const size_t n = static_cast<size_t>(steps) * envs;
  observations.assign(n * obs_size, 0.0f);
  actions.assign(n * action_dim, 0.0f);
  log_probs.assign(n, 0.0f);
  values.assign(n, 0.0f);
  rewards.assign(n, 0.0f);
  dones.assign(n, 0);
}

struct PpoAgent::Impl {
  learning::PpoSpec ppo;
  learning::NetworkSpec network;
  learning::ObservationLayout layout;
  ActionSpace action;
  int obs_size = 0;
  int action_dim = 0;
  int update_threads = 1;
  PolicyNet net{nullptr};
  std::unique_ptr<torch::optim::Adam> optim;
  RunningNormalizer normalizer{0, 0.0};
  std::mt19937_64 rng;

  std::unique_ptr<torch::optim::Adam> MakeOptimizer(PolicyNet& n) const {
    return std::make_unique<torch::optim::Adam>(
        n->parameters(),
        torch::optim::AdamOptions(ppo.learning_rate()).eps(ppo.adam_epsilon()));
  }
  void SampleActions(const PolicyOutput& po, int batch, bool deterministic,
                     ActOutput* out);
  std::vector<double> UpdateMinibatch(const torch::Tensor& obs,
                                      const torch::Tensor& act,
                                      const torch::Tensor& old_logp,
                                      torch::Tensor adv,
                                      const torch::Tensor& ret,
                                      bool value_only);
};

PpoAgent::PpoAgent(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
PpoAgent::~PpoAgent() = default;

absl::StatusOr<std::unique_ptr<PpoAgent>> PpoAgent::Create(
    const learning::PpoSpec& ppo, const learning::NetworkSpec& network,
    const learning::ObservationLayout& layout, const ActionSpace& action,
    uint64_t seed, int update_threads) {
  RETURN_IF_ERROR(ValidatePpo(ppo));
  RETURN_IF_ERROR(ValidateNetwork(network, layout, action));
  auto impl = std::make_unique<Impl>();
  impl->ppo = ppo;
  impl->network = network;
  impl->layout = layout;
  impl->action = action;
  impl->obs_size = ObservationSize(layout);
  impl->action_dim = action.kind() == ActionSpace::GAUSSIAN ? action.size() : 1;
  impl->update_threads = std::max(1, update_threads);
  impl->normalizer = RunningNormalizer(impl->obs_size, ppo.observation_clip());
  impl->rng.seed(seed * 0x9E3779B97F4A7C15ULL + 0x5851F42D4C957F2DULL);
  try {
    torch::manual_seed(seed);
    impl->net = PolicyNet(network, layout, action, ppo.initial_log_std());
    impl->optim = impl->MakeOptimizer(impl->net);
  } catch (const std::exception& e) {
    return absl::InternalError(
        absl::StrCat("building the network: ", e.what()));
  }
  return std::unique_ptr<PpoAgent>(new PpoAgent(std::move(impl)));
}

int PpoAgent::observation_size() const { return impl_->obs_size; }
int PpoAgent::action_dim() const { return impl_->action_dim; }
const learning::ObservationLayout& PpoAgent::layout() const {
  return impl_->layout;
}
const ActionSpace& PpoAgent::action_space() const { return impl_->action; }
const RunningNormalizer& PpoAgent::normalizer() const {
  return impl_->normalizer;
}
std::mt19937_64& PpoAgent::rng() { return impl_->rng; }

void PpoAgent::Impl::SampleActions(const PolicyOutput& po, int batch,
                                   bool deterministic, ActOutput* out) {
  const torch::Tensor head = po.head.contiguous();
  const float* h = head.data_ptr<float>();
  const int n = action.size();
  out->actions.resize(static_cast<size_t>(batch) * action_dim);
  out->log_probs.resize(batch);
  if (action.kind() == ActionSpace::GAUSSIAN) {
    const torch::Tensor ls = net->log_std.detach().contiguous();
    const float* log_std = ls.data_ptr<float>();
    std::normal_distribution<double> normal(0.0, 1.0);
    const double half_log_2pi = 0.5 * std::log(2.0 * M_PI);
    for (int b = 0; b < batch; ++b) {
      double logp = 0.0;
      for (int j = 0; j < n; ++j) {
        const double z = deterministic ? 0.0 : normal(rng);
        out->actions[b * n + j] =
            static_cast<float>(h[b * n + j] + std::exp(log_std[j]) * z);
        logp += -0.5 * z * z - log_std[j] - half_log_2pi;
      }
      out->log_probs[b] = static_cast<float>(logp);
    }
    return;
  }
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::vector<double> p(n);
  for (int b = 0; b < batch; ++b) {
    const float* l = h + static_cast<size_t>(b) * n;
    const double mx = *std::max_element(l, l + n);
    double sum = 0.0;
    for (int j = 0; j < n; ++j) sum += (p[j] = std::exp(l[j] - mx));
    int choice = static_cast<int>(std::max_element(l, l + n) - l);
    if (!deterministic) {
      double u = uniform(rng) * sum;
      choice = n - 1;
      for (int j = 0; j < n; ++j) {
        if ((u -= p[j]) < 0.0) {
          choice = j;
          break;
        }
      }
    }
    out->actions[b] = static_cast<float>(choice);
    out->log_probs[b] = static_cast<float>(std::log(p[choice] / sum));
  }
}

void PpoAgent::Act(const std::vector<float>& raw, int batch, bool deterministic,
                   bool update_normalizer, ActOutput* out) {
  Impl& m = *impl_;
  if (update_normalizer) m.normalizer.Update(raw.data(), batch);
  out->normalized.resize(static_cast<size_t>(batch) * m.obs_size);
  for (int b = 0; b < batch; ++b) {
    m.normalizer.Normalize(
        raw.data() + static_cast<size_t>(b) * m.obs_size,
        out->normalized.data() + static_cast<size_t>(b) * m.obs_size);
  }
  torch::set_num_threads(1);
  torch::InferenceMode guard;
  const torch::Tensor obs = torch::from_blob(
      out->normalized.data(), {batch, m.obs_size}, torch::kFloat);
  const PolicyOutput po = m.net->forward(obs);
  const torch::Tensor v = po.value.contiguous();
  out->values.assign(v.data_ptr<float>(), v.data_ptr<float>() + batch);
  m.SampleActions(po, batch, deterministic, out);
}

std::vector<float> PpoAgent::Values(const std::vector<float>& raw, int batch) {
  Impl& m = *impl_;
  std::vector<float> norm(static_cast<size_t>(batch) * m.obs_size);
  for (int b = 0; b < batch; ++b) {
    m.normalizer.Normalize(raw.data() + static_cast<size_t>(b) * m.obs_size,
                           norm.data() + static_cast<size_t>(b) * m.obs_size);
  }
  torch::set_num_threads(1);
  torch::InferenceMode guard;
  const torch::Tensor obs =
      torch::from_blob(norm.data(), {batch, m.obs_size}, torch::kFloat);
  const torch::Tensor v = m.net->forward(obs).value.contiguous();
  return std::vector<float>(v.data_ptr<float>(), v.data_ptr<float>() + batch);
}

// Returns {policy loss, value loss, entropy, approx kl, clip fraction,
// grad norm} of one minibatch step.
std::vector<double> PpoAgent::Impl::UpdateMinibatch(
    const torch::Tensor& obs, const torch::Tensor& act,
    const torch::Tensor& old_logp, torch::Tensor adv,
    const torch::Tensor& ret, bool value_only) {
  if (ppo.normalize_advantages() && adv.size(0) > 1) {
    adv = (adv - adv.mean()) / (adv.std() + 1e-8);
  }
  const PolicyOutput po = net->forward(obs);
  const torch::Tensor logp = ActionLogProb(action, po, net->log_std, act);
  const torch::Tensor entropy = ActionEntropy(action, po, net->log_std).mean();
  const torch::Tensor pl =
      ClippedSurrogateLoss(logp, old_logp, adv, ppo.clip_range());
  const torch::Tensor vl = ValueLoss(po.value, ret);
  const torch::Tensor loss =
      value_only ? ppo.value_coef() * vl
                 : pl + ppo.value_coef() * vl - ppo.entropy_coef() * entropy;
  optim->zero_grad();
  loss.backward();
  if (value_only) {
    // The value loss reaches the shared scan branches too: keep them (and
    // so the policy) as they are. Adam moves a parameter whose gradients
    // have all been zero by nothing.
    for (auto& item : net->named_parameters()) {
      if (item.key().rfind("value_", 0) != 0 && item.value().grad().defined()) {
        item.value().mutable_grad().zero_();
      }
    }
  }
  const double grad_norm =
      torch::nn::utils::clip_grad_norm_(net->parameters(), ppo.max_grad_norm());
  optim->step();
  torch::NoGradGuard no_grad;
  const torch::Tensor log_ratio = logp.detach() - old_logp;
  const torch::Tensor ratio = log_ratio.exp();
  const double kl = ((ratio - 1.0) - log_ratio).mean().item<double>();
  const double clip_frac = ((ratio - 1.0).abs() > ppo.clip_range())
                               .to(torch::kFloat)
                               .mean()
                               .item<double>();
  return {pl.item<double>(), vl.item<double>(), entropy.item<double>(), kl,
          clip_frac,         grad_norm};
}

UpdateStats PpoAgent::Update(const Rollout& r,
                             const std::vector<float>& last_values,
                             bool value_only) {
  Impl& m = *impl_;
  const GaeResult gae =
      ComputeGae(r.rewards, r.values, r.dones, last_values, r.num_steps,
                 r.num_envs, m.ppo.gamma(), m.ppo.gae_lambda());
  const int64_t total = static_cast<int64_t>(r.num_steps) * r.num_envs;
  auto blob = [](const std::vector<float>& v, std::vector<int64_t> shape) {
    return torch::from_blob(const_cast<float*>(v.data()), shape, torch::kFloat);
  };
  const torch::Tensor obs = blob(r.observations, {total, m.obs_size});
  const torch::Tensor act = m.action.kind() == ActionSpace::GAUSSIAN
                                ? blob(r.actions, {total, m.action_dim})
                                : blob(r.actions, {total});
  const torch::Tensor old_logp = blob(r.log_probs, {total});
  const torch::Tensor adv = blob(gae.advantages, {total});
  const torch::Tensor ret = blob(gae.returns, {total});
  torch::set_num_threads(m.update_threads);
  const int64_t mb = std::min<int64_t>(m.ppo.minibatch_size(), total);
  std::vector<int64_t> perm(total);
  std::vector<double> sums(6, 0.0);
  int steps = 0;
  for (int epoch = 0; epoch < m.ppo.epochs(); ++epoch) {
    std::iota(perm.begin(), perm.end(), 0);
    std::shuffle(perm.begin(), perm.end(), m.rng);
    for (int64_t start = 0; start + mb <= total; start += mb) {
      const torch::Tensor idx =
          torch::from_blob(perm.data() + start, {mb}, torch::kLong);
      const std::vector<double> s =
          m.UpdateMinibatch(obs.index_select(0, idx), act.index_select(0, idx),
                            old_logp.index_select(0, idx),
                            adv.index_select(0, idx), ret.index_select(0, idx),
                            value_only);
      for (int i = 0; i < 6; ++i) sums[i] += s[i];
      ++steps;
    }
  }
  UpdateStats st;
  const double k = std::max(1, steps);
  st.policy_loss = sums[0] / k;
  st.value_loss = sums[1] / k;
  st.entropy = sums[2] / k;
  st.approx_kl = sums[3] / k;
  st.clip_fraction = sums[4] / k;
  st.grad_norm = sums[5] / k;
  std::vector<float> resid(total);
  for (int64_t i = 0; i < total; ++i) resid[i] = gae.returns[i] - r.values[i];
  const double var_ret = Variance(gae.returns);
  st.explained_variance = var_ret > 0 ? 1.0 - Variance(resid) / var_ret : 0.0;
  return st;
}

ImitationStats PpoAgent::Imitate(const std::vector<float>& raw,
                                 const std::vector<int>& labels, int epochs,
                                 int minibatch_size, double learning_rate) {
  Impl& m = *impl_;
  ImitationStats st;
  const int64_t total = static_cast<int64_t>(labels.size());
  if (total == 0) return st;
  std::vector<float> norm(static_cast<size_t>(total) * m.obs_size);
  for (int64_t b = 0; b < total; ++b) {
    m.normalizer.Normalize(raw.data() + b * m.obs_size, norm.data() + b * m.obs_size);
  }
  std::vector<float> act(labels.begin(), labels.end());
  const torch::Tensor obs = torch::from_blob(norm.data(), {total, m.obs_size}, torch::kFloat);
  const torch::Tensor target = torch::from_blob(act.data(), {total}, torch::kFloat);
  torch::set_num_threads(m.update_threads);
  torch::optim::Adam adam(m.net->parameters(),
                          torch::optim::AdamOptions(learning_rate).eps(m.ppo.adam_epsilon()));
  const int64_t mb = std::min<int64_t>(std::max(1, minibatch_size), total);
  std::vector<int64_t> perm(total);
  for (int epoch = 0; epoch < epochs; ++epoch) {
    std::iota(perm.begin(), perm.end(), 0);
    std::shuffle(perm.begin(), perm.end(), m.rng);
    double sum = 0.0;
    int steps = 0;
    for (int64_t start = 0; start + mb <= total; start += mb) {
      const torch::Tensor idx = torch::from_blob(perm.data() + start, {mb}, torch::kLong);
      const PolicyOutput po = m.net->forward(obs.index_select(0, idx));
      const torch::Tensor loss =
          -ActionLogProb(m.action, po, m.net->log_std, target.index_select(0, idx)).mean();
      adam.zero_grad();
      loss.backward();
      torch::nn::utils::clip_grad_norm_(m.net->parameters(), m.ppo.max_grad_norm());
      adam.step();
      sum += loss.item<double>();
      ++steps;
    }
    st.loss = sum / std::max(1, steps);
  }
  torch::InferenceMode guard;
  const torch::Tensor predicted = m.net->forward(obs).head.argmax(1).to(torch::kFloat);
  st.accuracy = predicted.eq(target).to(torch::kFloat).mean().item<double>();
  return st;
}

absl::Status PpoAgent::SaveCheckpoint(
    const std::string& path, const learning::TrainerState& state) const {
  const Impl& m = *impl_;
  learning::CheckpointHeader h;
  h.set_format_version(kCheckpointFormat);
  *h.mutable_observation() = m.layout;
  *h.mutable_action() = m.action;
  *h.mutable_network() = m.network;
  *h.mutable_normalizer() = m.normalizer.ToProto();
  *h.mutable_trainer() = state;
  std::ostringstream rng_text;
  rng_text << m.rng;
  h.set_rng_state(rng_text.str());
  try {
    torch::serialize::OutputArchive model_ar;
    m.net->save(model_ar);
    std::ostringstream model_os;
    model_ar.save_to(model_os);
    h.set_model(model_os.str());
    torch::serialize::OutputArchive opt_ar;
    m.optim->save(opt_ar);
    std::ostringstream opt_os;
    opt_ar.save_to(opt_os);
    h.set_optimizer(opt_os.str());
  } catch (const std::exception& e) {
    return absl::InternalError(absl::StrCat(path, ": serializing: ", e.what()));
  }
  std::string bytes;
  if (!h.SerializeToString(&bytes)) {
    return absl::InternalError(
        absl::StrCat(path, ": serializing header failed"));
  }
  return WriteFileAtomic(path, bytes);
}

absl::StatusOr<learning::CheckpointHeader> ReadCheckpointHeader(
    const std::string& path) {
  ASSIGN_OR_RETURN(const std::string bytes, ReadFileToString(path));
  learning::CheckpointHeader h;
  if (!h.ParseFromString(bytes) || !h.has_format_version()) {
    return absl::DataLossError(
        absl::StrCat(path, ": not a valid checkpoint (corrupt or truncated, ",
                     bytes.size(), " bytes)"));
  }
  if (h.format_version() != kCheckpointFormat) {
    return absl::FailedPreconditionError(
        absl::StrCat(path, ": checkpoint format ", h.format_version(),
                     " != ", kCheckpointFormat));
  }
  return h;
}

absl::Status CheckCompatible(const learning::ObservationLayout& have_layout,
                             const ActionSpace& have_action,
                             const learning::NetworkSpec& have_network,
                             const learning::ObservationLayout& want_layout,
                             const ActionSpace& want_action,
                             const learning::NetworkSpec& want_network) {
  const int have = ObservationSize(have_layout),
            want = ObservationSize(want_layout);
  if (have != want) {
    return absl::FailedPreconditionError(
        absl::StrCat("observation size ", have, " != ", want));
  }
  if (!google::protobuf::util::MessageDifferencer::Equals(have_layout,
                                                          want_layout)) {
    return absl::FailedPreconditionError(
        absl::StrCat("observation layout: scans [",
                     absl::StrJoin(have_layout.scan_sizes(), ", "), "] + ",
                     have_layout.feature_size(), " features != scans [",
                     absl::StrJoin(want_layout.scan_sizes(), ", "), "] + ",
                     want_layout.feature_size(), " features"));
  }
  if (!google::protobuf::util::MessageDifferencer::Equals(have_action,
                                                          want_action)) {
    return absl::FailedPreconditionError(
        absl::StrCat("action space ", ActionName(have_action),
                     " != ", ActionName(want_action)));
  }
  google::protobuf::util::MessageDifferencer diff;
  std::string report;
  diff.ReportDifferencesToString(&report);
  if (!diff.Compare(have_network, want_network)) {
    return absl::FailedPreconditionError(
        absl::StrCat("network shape differs (checkpoint vs spec): ", report));
  }
  return absl::OkStatus();
}

absl::StatusOr<learning::TrainerState> PpoAgent::LoadCheckpoint(
    const std::string& path) {
  Impl& m = *impl_;
  ASSIGN_OR_RETURN(const learning::CheckpointHeader h,
                   ReadCheckpointHeader(path));
  absl::Status compat = CheckCompatible(
      h.observation(), h.action(), h.network(), m.layout, m.action, m.network);
  if (!compat.ok()) {
    return absl::FailedPreconditionError(
        absl::StrCat(path, ": ", compat.message()));
  }
  absl::StatusOr<RunningNormalizer> norm =
      RunningNormalizer::FromProto(h.normalizer(), m.obs_size);
  if (!norm.ok())
    return absl::DataLossError(
        absl::StrCat(path, ": ", norm.status().message()));
  std::mt19937_64 rng;
  std::istringstream rng_text(h.rng_state());
  rng_text >> rng;
  if (rng_text.fail())
    return absl::DataLossError(absl::StrCat(path, ": bad rng_state"));
  PolicyNet net(m.network, m.layout, m.action, m.ppo.initial_log_std());
  std::unique_ptr<torch::optim::Adam> optim = m.MakeOptimizer(net);
  try {
    std::istringstream model_is(h.model());
    torch::serialize::InputArchive model_ar;
    model_ar.load_from(model_is);
    net->load(model_ar);
    std::istringstream opt_is(h.optimizer());
    torch::serialize::InputArchive opt_ar;
    opt_ar.load_from(opt_is);
    optim->load(opt_ar);
  } catch (const std::exception& e) {  // c10::Error derives from it
    return absl::DataLossError(absl::StrCat(
        path, ": model or optimizer archive unreadable: ", e.what()));
  }
  m.net = net;
  m.optim = std::move(optim);
  m.normalizer = *std::move(norm);
  m.rng = rng;
  return h.trainer();
}

learning::ExportedPolicy PpoAgent::ExportPolicy() const {
  const Impl& m = *impl_;
  learning::ExportedPolicy e;
  e.set_format_version(kExportFormat);
  *e.mutable_observation() = m.layout;
  *e.mutable_action() = m.action;
  *e.mutable_network() = m.network;
  *e.mutable_normalizer() = m.normalizer.ToProto();
  for (const auto& item : m.net->named_parameters()) {
    const std::string& name = item.key();
    if (name.rfind("value_", 0) == 0) continue;
    const torch::Tensor t = item.value().detach().contiguous();
    learning::ExportedTensor* out = e.add_parameters();
    out->set_name(name);
    for (int64_t d : t.sizes()) out->add_shape(d);
    const float* p = t.data_ptr<float>();
    out->mutable_values()->Add(p, p + t.numel());
  }
  return e;
}

absl::Status PpoAgent::LoadPolicyWeights(const learning::ExportedPolicy& p) {
  Impl& m = *impl_;
  RETURN_IF_ERROR(CheckCompatible(p.observation(), p.action(), p.network(),
                                  m.layout, m.action, m.network));
  absl::StatusOr<RunningNormalizer> normalizer =
      RunningNormalizer::FromProto(p.normalizer(), m.obs_size);
  if (!normalizer.ok()) {
    return absl::FailedPreconditionError(
        absl::StrCat("the policy's normalizer: ", normalizer.status().message()));
  }
  std::map<std::string, const learning::ExportedTensor*> by_name;
  for (const learning::ExportedTensor& t : p.parameters()) by_name[t.name()] = &t;
  // Every tensor checked before any is copied: a refused policy leaves the
  // agent as it was.
  std::vector<std::pair<torch::Tensor, const learning::ExportedTensor*>> copies;
  for (const auto& item : m.net->named_parameters()) {
    const std::string& name = item.key();
    if (name.rfind("value_", 0) == 0) continue;
    const auto it = by_name.find(name);
    if (it == by_name.end()) {
      return absl::FailedPreconditionError(
          absl::StrCat("the policy has no parameter ", name));
    }
    const std::vector<int64_t> want(item.value().sizes().begin(), item.value().sizes().end());
    const std::vector<int64_t> have(it->second->shape().begin(), it->second->shape().end());
    if (want != have || it->second->values_size() != item.value().numel()) {
      return absl::FailedPreconditionError(
          absl::StrCat("parameter ", name, ": shape [", absl::StrJoin(have, ","),
                       "] != [", absl::StrJoin(want, ","), "]"));
    }
    copies.emplace_back(item.value(), it->second);
  }
  {
    torch::NoGradGuard no_grad;
    for (auto& [param, t] : copies) {
      const torch::Tensor src =
          torch::from_blob(const_cast<float*>(t->values().data()), param.sizes(), torch::kFloat);
      param.copy_(src);
    }
  }
  m.normalizer = *std::move(normalizer);
  m.optim = m.MakeOptimizer(m.net);
  return absl::OkStatus();
}

}  // namespace aio
