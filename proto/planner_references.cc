#include "proto/planner_references.h"

#include <string>
#include <vector>

#include "absl/container/flat_hash_map.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"

namespace aio {
namespace {

enum State { kOpen, kResolving, kDone };

class Resolver {
 public:
  Resolver(proto::ExperimentSpec* spec, absl::string_view source, absl::string_view prefix)
      : spec_(spec), source_(source), prefix_(prefix), state_(spec->planners_size(), kOpen) {
    for (int i = 0; i < spec->planners_size(); ++i) {
      const std::string& name = spec->planners(i).name();
      if (!name.empty()) rows_.try_emplace(name, i);  // the first of a name
    }
  }

  absl::Status ResolveAll() {
    for (int i = 0; i < spec_->planners_size(); ++i) {
      if (absl::Status s = ResolveRow(i); !s.ok()) return s;
    }
    return absl::OkStatus();
  }

 private:
  absl::Status ResolveRow(int row) {
    if (state_[row] == kDone) return absl::OkStatus();
    state_[row] = kResolving;
    path_.push_back(spec_->planners(row).name());
    const absl::Status s =
        Resolve(absl::StrCat(prefix_, "planners[", row, "]"), spec_->mutable_planners(row));
    path_.pop_back();
    state_[row] = kDone;
    return s;
  }

  absl::Status Resolve(const std::string& field, proto::LocalPlannerConfig* config) {
    if (config->has_aio()) {
      auto* candidates = config->mutable_aio()->mutable_candidates();
      for (int i = 0; i < candidates->size(); ++i) {
        if (absl::Status s = Resolve(absl::StrCat(field, ".aio.candidates[", i, "]"),
                                     candidates->Mutable(i));
            !s.ok()) {
          return s;
        }
      }
      return absl::OkStatus();
    }
    if (config->kind_case() != proto::LocalPlannerConfig::kSameAs) return absl::OkStatus();
    const std::string target = config->same_as();
    const std::string at = absl::StrCat(source_, ": ", field, ".same_as = \"", target, "\"");
    if (config->has_safety()) {
      return absl::InvalidArgumentError(absl::StrCat(
          at, ": also sets `safety`; the row's own filter is the one taken (set it there, "
              "or write the config out)"));
    }
    auto it = rows_.find(target);
    if (it == rows_.end()) {
      std::vector<std::string> names;
      for (const auto& p : spec_->planners()) {
        if (!p.name().empty()) names.push_back(p.name());
      }
      return absl::InvalidArgumentError(absl::StrCat(
          at, ": no planner row has that name (named rows: ",
          names.empty() ? "none" : absl::StrJoin(names, ", "), ")"));
    }
    if (state_[it->second] == kResolving) {
      return absl::InvalidArgumentError(absl::StrCat(
          at, ": a cycle of same_as (", absl::StrJoin(path_, " -> "), " -> ", target, ")"));
    }
    if (absl::Status s = ResolveRow(it->second); !s.ok()) return s;
    proto::LocalPlannerConfig resolved = spec_->planners(it->second);
    if (config->has_name()) {
      resolved.set_name(config->name());
    } else {
      resolved.clear_name();
    }
    if (config->has_episodes()) {
      resolved.set_episodes(config->episodes());
    } else {
      resolved.clear_episodes();
    }
    *config = std::move(resolved);
    return absl::OkStatus();
  }

  proto::ExperimentSpec* spec_;
  std::string source_;
  std::string prefix_;
  absl::flat_hash_map<std::string, int> rows_;
  std::vector<State> state_;  // per row
  std::vector<std::string> path_;  // the rows being resolved, for a cycle's message
};

}  // namespace

absl::Status ResolvePlannerReferences(proto::ExperimentSpec* spec,
                                      absl::string_view source_name,
                                      absl::string_view field_prefix) {
  return Resolver(spec, source_name, field_prefix).ResolveAll();
}

}  // namespace aio
