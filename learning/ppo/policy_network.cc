#include "learning/ppo/policy_network.h"

#include <cmath>

#include "absl/strings/str_cat.h"

namespace aio {
namespace {

namespace nn = torch::nn;

void InitLinear(nn::Linear& l, double gain) {
  nn::init::orthogonal_(l->weight, gain);
  nn::init::zeros_(l->bias);
}

nn::Sequential MakeMlp(int in, const std::vector<int>& hidden, int* out_size) {
  nn::Sequential seq;
  for (int h : hidden) {
    nn::Linear l(in, h);
    InitLinear(l, std::sqrt(2.0));
    seq->push_back(l);
    seq->push_back(nn::ReLU());
    in = h;
  }
  *out_size = in;
  return seq;
}

}  // namespace

int ObservationSize(const learning::ObservationLayout& layout) {
  int n = layout.feature_size();
  for (int s : layout.scan_sizes()) n += s;
  return n;
}

std::vector<int> HiddenSizes(
    const google::protobuf::RepeatedField<int32_t>& h) {
  if (h.empty()) return {128, 128};
  return std::vector<int>(h.begin(), h.end());
}

absl::Status ValidateNetwork(const learning::NetworkSpec& spec,
                             const learning::ObservationLayout& layout,
                             const learning::ActionSpace& action) {
  if (spec.scan_branches_size() != 0 &&
      spec.scan_branches_size() != layout.scan_sizes_size()) {
    return absl::InvalidArgumentError(
        absl::StrCat("network.scan_branches: ", spec.scan_branches_size(),
                     " branches for ", layout.scan_sizes_size(), " scans"));
  }
  for (int b = 0; b < spec.scan_branches_size(); ++b) {
    int len = layout.scan_sizes(b);
    for (const auto& c : spec.scan_branches(b).conv()) {
      if (c.channels() <= 0 || c.kernel() <= 0 || c.stride() <= 0 ||
          c.kernel() > len) {
        return absl::InvalidArgumentError(
            absl::StrCat("network.scan_branches[", b, "]: conv channels ",
                         c.channels(), " kernel ", c.kernel(), " stride ",
                         c.stride(), " does not fit input length ", len));
      }
      len = (len - c.kernel()) / c.stride() + 1;
    }
    if (spec.scan_branches(b).output_size() <= 0) {
      return absl::InvalidArgumentError(absl::StrCat(
          "network.scan_branches[", b, "].output_size must be > 0"));
    }
  }
  for (int h : HiddenSizes(spec.policy_hidden())) {
    if (h <= 0)
      return absl::InvalidArgumentError("network.policy_hidden: <= 0");
  }
  for (int h : HiddenSizes(spec.value_hidden())) {
    if (h <= 0) return absl::InvalidArgumentError("network.value_hidden: <= 0");
  }
  if (action.kind() == learning::ActionSpace::KIND_UNSPECIFIED ||
      action.size() <= 0) {
    return absl::InvalidArgumentError(absl::StrCat("action space kind ",
                                                   action.kind(), " size ",
                                                   action.size(), ": invalid"));
  }
  if (ObservationSize(layout) <= 0) {
    return absl::InvalidArgumentError("observation size must be > 0");
  }
  return absl::OkStatus();
}

PolicyNetImpl::PolicyNetImpl(const learning::NetworkSpec& spec,
                             const learning::ObservationLayout& layout,
                             const learning::ActionSpace& action,
                             double initial_log_std)
    : layout_(layout) {
  int features = layout.feature_size();
  for (int b = 0; b < spec.scan_branches_size(); ++b) {
    const auto& bs = spec.scan_branches(b);
    nn::Sequential seq;
    int channels = 1, len = layout.scan_sizes(b);
    for (const auto& c : bs.conv()) {
      nn::Conv1d conv(nn::Conv1dOptions(channels, c.channels(), c.kernel())
                          .stride(c.stride()));
      nn::init::orthogonal_(conv->weight, std::sqrt(2.0));
      nn::init::zeros_(conv->bias);
      seq->push_back(conv);
      seq->push_back(nn::ReLU());
      channels = c.channels();
      len = (len - c.kernel()) / c.stride() + 1;
    }
    seq->push_back(nn::Flatten());
    nn::Linear lin(channels * len, bs.output_size());
    InitLinear(lin, std::sqrt(2.0));
    seq->push_back(lin);
    seq->push_back(nn::ReLU());
    branches_.push_back(register_module(absl::StrCat("branch", b), seq));
    features += bs.output_size();
  }
  if (spec.scan_branches_size() == 0) {
    for (int s : layout.scan_sizes()) features += s;
  }
  int policy_in = 0, value_in = 0;
  policy_mlp_ = register_module(
      "policy_mlp",
      MakeMlp(features, HiddenSizes(spec.policy_hidden()), &policy_in));
  value_mlp_ = register_module(
      "value_mlp",
      MakeMlp(features, HiddenSizes(spec.value_hidden()), &value_in));
  policy_out_ =
      register_module("policy_out", nn::Linear(policy_in, action.size()));
  InitLinear(policy_out_, 0.01);
  value_out_ = register_module("value_out", nn::Linear(value_in, 1));
  InitLinear(value_out_, 1.0);
  if (action.kind() == learning::ActionSpace::GAUSSIAN) {
    log_std = register_parameter("log_std",
                                 torch::full({action.size()}, initial_log_std));
  }
}

torch::Tensor PolicyNetImpl::Features(const torch::Tensor& obs) {
  if (branches_.empty()) return obs;
  std::vector<torch::Tensor> parts;
  int64_t offset = 0;
  for (size_t b = 0; b < branches_.size(); ++b) {
    const int64_t len = layout_.scan_sizes(b);
    parts.push_back(
        branches_[b]->forward(obs.narrow(1, offset, len).unsqueeze(1)));
    offset += len;
  }
  if (layout_.feature_size() > 0) {
    parts.push_back(obs.narrow(1, offset, layout_.feature_size()));
  }
  return torch::cat(parts, 1);
}

PolicyOutput PolicyNetImpl::forward(const torch::Tensor& obs) {
  const torch::Tensor f = Features(obs);
  PolicyOutput out;
  out.head = policy_out_->forward(policy_mlp_->forward(f));
  out.value = value_out_->forward(value_mlp_->forward(f)).squeeze(1);
  return out;
}

torch::Tensor ActionLogProb(const learning::ActionSpace& action,
                            const PolicyOutput& out,
                            const torch::Tensor& log_std,
                            const torch::Tensor& actions) {
  if (action.kind() == learning::ActionSpace::CATEGORICAL) {
    const torch::Tensor logp = torch::log_softmax(out.head, 1);
    return logp.gather(1, actions.to(torch::kLong).view({-1, 1})).squeeze(1);
  }
  const torch::Tensor z = (actions - out.head) * torch::exp(-log_std);
  const double half_log_2pi = 0.5 * std::log(2.0 * M_PI);
  return (-0.5 * z * z - log_std - half_log_2pi).sum(1);
}

torch::Tensor ActionEntropy(const learning::ActionSpace& action,
                            const PolicyOutput& out,
                            const torch::Tensor& log_std) {
  if (action.kind() == learning::ActionSpace::CATEGORICAL) {
    const torch::Tensor logp = torch::log_softmax(out.head, 1);
    return -(logp.exp() * logp).sum(1);
  }
  const double c = 0.5 + 0.5 * std::log(2.0 * M_PI);
  return (log_std + c).sum().expand({out.head.size(0)});
}

torch::Tensor ClippedSurrogateLoss(const torch::Tensor& new_log_prob,
                                   const torch::Tensor& old_log_prob,
                                   const torch::Tensor& advantages,
                                   double clip_range) {
  const torch::Tensor ratio = torch::exp(new_log_prob - old_log_prob);
  const torch::Tensor unclipped = ratio * advantages;
  const torch::Tensor clipped =
      torch::clamp(ratio, 1.0 - clip_range, 1.0 + clip_range) * advantages;
  return -torch::min(unclipped, clipped).mean();
}

torch::Tensor ValueLoss(const torch::Tensor& values,
                        const torch::Tensor& returns) {
  return (values - returns).pow(2).mean();
}

}  // namespace aio
