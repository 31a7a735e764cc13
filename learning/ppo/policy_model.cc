#include "learning/ppo/policy_model.h"

#include <algorithm>
#include <map>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "core/file_io.h"
#include "core/status_macros.h"

namespace aio {
namespace {

using TensorMap = std::map<std::string, const learning::ExportedTensor*>;

// y[o] = b[o] + sum_i x[i] * wt[i * out + o]. Outputs are taken in blocks
// of 32 and 8 whose accumulators stay in (AVX2) registers while x streams.
__attribute__((target_clones("arch=haswell", "default"))) void MatVec(
    const float* __restrict x, int in, const float* __restrict wt,
    const float* __restrict b, int out, float* __restrict y) {
  int o0 = 0;
  for (; o0 + 32 <= out; o0 += 32) {
    float acc[32];
    for (int o = 0; o < 32; ++o) acc[o] = b[o0 + o];
    for (int i = 0; i < in; ++i) {
      const float xi = x[i];
      const float* w = wt + static_cast<size_t>(i) * out + o0;
      for (int o = 0; o < 32; ++o) acc[o] += xi * w[o];
    }
    for (int o = 0; o < 32; ++o) y[o0 + o] = acc[o];
  }
  for (; o0 + 8 <= out; o0 += 8) {
    float acc[8];
    for (int o = 0; o < 8; ++o) acc[o] = b[o0 + o];
    for (int i = 0; i < in; ++i) {
      const float xi = x[i];
      const float* w = wt + static_cast<size_t>(i) * out + o0;
      for (int o = 0; o < 8; ++o) acc[o] += xi * w[o];
    }
    for (int o = 0; o < 8; ++o) y[o0 + o] = acc[o];
  }
  for (; o0 < out; ++o0) {
    float acc = b[o0];
    for (int i = 0; i < in; ++i)
      acc += x[i] * wt[static_cast<size_t>(i) * out + o0];
    y[o0] = acc;
  }
}

absl::StatusOr<const learning::ExportedTensor*> Find(
    const TensorMap& m, const std::string& name, std::vector<int64_t> shape) {
  auto it = m.find(name);
  if (it == m.end()) {
    return absl::InvalidArgumentError(
        absl::StrCat("exported policy: parameter ", name, " missing"));
  }
  const auto& t = *it->second;
  if (std::vector<int64_t>(t.shape().begin(), t.shape().end()) != shape) {
    return absl::InvalidArgumentError(
        absl::StrCat("exported policy: parameter ", name, " shape [",
                     absl::StrJoin(t.shape(), ","), "] != expected [",
                     absl::StrJoin(shape, ","), "]"));
  }
  int64_t n = 1;
  for (int64_t d : shape) n *= d;
  if (t.values_size() != n) {
    return absl::InvalidArgumentError(
        absl::StrCat("exported policy: parameter ", name, " has ",
                     t.values_size(), " values, shape needs ", n));
  }
  return &t;
}

std::vector<float> Values(const learning::ExportedTensor& t) {
  return std::vector<float>(t.values().begin(), t.values().end());
}

// Torch Linear weight [out][in] -> transposed [in][out]; `perm` maps our
// input index to torch's column (identity when empty).
std::vector<float> Transpose(const learning::ExportedTensor& w, int out, int in,
                             const std::vector<int>& perm) {
  std::vector<float> wt(static_cast<size_t>(in) * out);
  for (int i = 0; i < in; ++i) {
    const int col = perm.empty() ? i : perm[i];
    for (int o = 0; o < out; ++o)
      wt[static_cast<size_t>(i) * out + o] = w.values(o * in + col);
  }
  return wt;
}

}  // namespace

absl::StatusOr<learning::ExportedPolicy> ReadExportedPolicy(
    const std::string& path) {
  ASSIGN_OR_RETURN(const std::string bytes, ReadFileToString(path));
  learning::ExportedPolicy p;
  if (!p.ParseFromString(bytes)) {
    return absl::DataLossError(absl::StrCat(
        path, ": not a valid exported policy (corrupt or truncated)"));
  }
  return p;
}

absl::StatusOr<PolicyModel> PolicyModel::Load(const std::string& path) {
  ASSIGN_OR_RETURN(const learning::ExportedPolicy p, ReadExportedPolicy(path));
  absl::StatusOr<PolicyModel> m = FromProto(p);
  if (!m.ok()) {
    return absl::Status(m.status().code(),
                        absl::StrCat(path, ": ", m.status().message()));
  }
  return m;
}

absl::StatusOr<PolicyModel> PolicyModel::FromProto(
    const learning::ExportedPolicy& p) {
  if (p.format_version() != 1) {
    return absl::InvalidArgumentError(
        absl::StrCat("exported policy format ", p.format_version(), " != 1"));
  }
  PolicyModel m;
  m.layout_ = p.observation();
  m.action_ = p.action();
  m.obs_spec_ = p.observation_spec();
  m.trained_by_ = p.trained_by();
  m.candidates_.assign(p.candidates().begin(), p.candidates().end());
  if (!m.candidates_.empty() &&
      (m.action_.kind() != learning::ActionSpace::CATEGORICAL ||
       m.action_.size() != static_cast<int>(m.candidates_.size()))) {
    return absl::InvalidArgumentError(absl::StrCat(
        "candidates: ", m.candidates_.size(),
        " names for an action space of kind ", m.action_.kind(), " and size ",
        m.action_.size(), " (need a categorical action, one per candidate)"));
  }
  m.obs_size_ = m.layout_.feature_size();
  for (int s : m.layout_.scan_sizes()) m.obs_size_ += s;
  ASSIGN_OR_RETURN(m.normalizer_,
                   RunningNormalizer::FromProto(p.normalizer(), m.obs_size_));
  TensorMap tensors;
  for (const auto& t : p.parameters()) tensors[t.name()] = &t;
  const auto& net = p.network();
  if (net.scan_branches_size() != 0 &&
      net.scan_branches_size() != m.layout_.scan_sizes_size()) {
    return absl::InvalidArgumentError(
        "exported policy: branch count != scan count");
  }
  int features = m.layout_.feature_size();
  for (int b = 0; b < net.scan_branches_size(); ++b) {
    const auto& bs = net.scan_branches(b);
    Branch br;
    int ch = 1, len = m.layout_.scan_sizes(b);
    for (int i = 0; i < bs.conv_size(); ++i) {
      const auto& cs = bs.conv(i);
      if (cs.kernel() > len || cs.stride() <= 0) {
        return absl::InvalidArgumentError(
            "exported policy: conv does not fit scan");
      }
      Conv c;
      c.in_ch = ch, c.out_ch = cs.channels(), c.kernel = cs.kernel();
      c.stride = cs.stride(), c.in_len = len;
      c.out_len = (len - cs.kernel()) / cs.stride() + 1;
      const std::string prefix = absl::StrCat("branch", b, ".", 2 * i);
      ASSIGN_OR_RETURN(const auto* w, Find(tensors, prefix + ".weight",
                                           {c.out_ch, c.in_ch, c.kernel}));
      ASSIGN_OR_RETURN(const auto* bias,
                       Find(tensors, prefix + ".bias", {c.out_ch}));
      c.wt.resize(static_cast<size_t>(c.kernel) * c.in_ch * c.out_ch);
      for (int o = 0; o < c.out_ch; ++o)
        for (int cc = 0; cc < c.in_ch; ++cc)
          for (int k = 0; k < c.kernel; ++k)
            c.wt[(static_cast<size_t>(k) * c.in_ch + cc) * c.out_ch + o] =
                w->values((o * c.in_ch + cc) * c.kernel + k);
      c.b = Values(*bias);
      br.convs.push_back(std::move(c));
      ch = cs.channels();
      len = br.convs.back().out_len;
    }
    // Torch flattens [C][L]; we hold [L][C]: our index t*C+c is column c*L+t.
    std::vector<int> perm(static_cast<size_t>(ch) * len);
    for (int t = 0; t < len; ++t)
      for (int c = 0; c < ch; ++c) perm[t * ch + c] = c * len + t;
    const std::string prefix =
        absl::StrCat("branch", b, ".", 2 * bs.conv_size() + 1);
    const int out = bs.output_size();
    ASSIGN_OR_RETURN(const auto* w,
                     Find(tensors, prefix + ".weight", {out, ch * len}));
    ASSIGN_OR_RETURN(const auto* bias, Find(tensors, prefix + ".bias", {out}));
    br.linear.in = ch * len, br.linear.out = out;
    br.linear.wt = Transpose(*w, out, ch * len, perm);
    br.linear.b = Values(*bias);
    m.branches_.push_back(std::move(br));
    features += out;
  }
  if (net.scan_branches_size() == 0) {
    for (int s : m.layout_.scan_sizes()) features += s;
  }
  std::vector<int> hidden(net.policy_hidden().begin(),
                          net.policy_hidden().end());
  if (hidden.empty()) hidden = {128, 128};
  int in = features;
  for (size_t j = 0; j <= hidden.size(); ++j) {
    const bool head = j == hidden.size();
    const int out = head ? m.action_.size() : hidden[j];
    const std::string prefix =
        head ? std::string("policy_out") : absl::StrCat("policy_mlp.", 2 * j);
    ASSIGN_OR_RETURN(const auto* w,
                     Find(tensors, prefix + ".weight", {out, in}));
    ASSIGN_OR_RETURN(const auto* bias, Find(tensors, prefix + ".bias", {out}));
    Dense d;
    d.in = in, d.out = out, d.relu = !head;
    d.wt = Transpose(*w, out, in, {});
    d.b = Values(*bias);
    m.mlp_.push_back(std::move(d));
    in = out;
  }
  m.norm_.resize(m.obs_size_);
  m.feat_.resize(features);
  m.head_.resize(m.action_.size());
  return m;
}

void PolicyModel::RunBranch(const Branch& br, const float* scan, float* out) {
  const float* x = scan;
  for (const Conv& c : br.convs) {
    std::vector<float>& y = (x == buf_a_.data()) ? buf_b_ : buf_a_;
    y.resize(static_cast<size_t>(c.out_len) * c.out_ch);
    const int patch = c.kernel * c.in_ch;
    for (int t = 0; t < c.out_len; ++t) {
      float* yt = y.data() + static_cast<size_t>(t) * c.out_ch;
      MatVec(x + static_cast<size_t>(t) * c.stride * c.in_ch, patch,
             c.wt.data(), c.b.data(), c.out_ch, yt);
      for (int o = 0; o < c.out_ch; ++o) yt[o] = std::max(0.0f, yt[o]);
    }
    x = y.data();
  }
  MatVec(x, br.linear.in, br.linear.wt.data(), br.linear.b.data(),
         br.linear.out, out);
  for (int o = 0; o < br.linear.out; ++o) out[o] = std::max(0.0f, out[o]);
}

const std::vector<float>& PolicyModel::Head(const float* raw) {
  normalizer_.Normalize(raw, norm_.data());
  float* f = feat_.data();
  const float* src = norm_.data();
  if (branches_.empty()) {
    std::copy(src, src + obs_size_, f);
  } else {
    for (size_t b = 0; b < branches_.size(); ++b) {
      RunBranch(branches_[b], src, f);
      src += layout_.scan_sizes(b);
      f += branches_[b].linear.out;
    }
    std::copy(src, src + layout_.feature_size(), f);
  }
  const float* in = feat_.data();
  for (size_t j = 0; j < mlp_.size(); ++j) {
    const Dense& d = mlp_[j];
    std::vector<float>& out =
        j + 1 == mlp_.size() ? head_ : (j % 2 ? buf_b_ : buf_a_);
    out.resize(d.out);
    MatVec(in, d.in, d.wt.data(), d.b.data(), d.out, out.data());
    if (d.relu)
      for (float& v : out) v = std::max(0.0f, v);
    in = out.data();
  }
  return head_;
}

int PolicyModel::Act(const float* raw, float* action) {
  const std::vector<float>& h = Head(raw);
  if (action_.kind() == learning::ActionSpace::CATEGORICAL) {
    action[0] =
        static_cast<float>(std::max_element(h.begin(), h.end()) - h.begin());
    return 1;
  }
  std::copy(h.begin(), h.end(), action);
  return static_cast<int>(h.size());
}

}  // namespace aio
