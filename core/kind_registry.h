#pragma once
// A registry of factories keyed by a proto oneof case (an int), filled by
// static initializers in each implementation's own .cc (alwayslink
// libraries): the local-planner registry and the planner-switch registry
// share it. Registering a kind twice is a programmer bug and aborts.

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

namespace aio {

template <typename Factory>
class KindRegistry {
 public:
  struct Entry {
    std::string name;
    Factory factory;
  };

  // One registry per Factory type, never destroyed (static init order).
  static KindRegistry& Get() {
    static auto* registry = new KindRegistry();
    return *registry;
  }

  // `what` names the registry in the abort message ("local planner").
  bool Register(int kind, const std::string& name, Factory factory,
                const char* what) {
    if (!entries_.emplace(kind, Entry{name, std::move(factory)}).second) {
      std::fprintf(stderr, "%s '%s' registered twice\n", what, name.c_str());
      std::abort();
    }
    return true;
  }

  // Null when `kind` is not linked in.
  const Entry* Find(int kind) const {
    auto it = entries_.find(kind);
    return it == entries_.end() ? nullptr : &it->second;
  }

  // Names of all registered kinds, sorted.
  std::vector<std::string> Names() const {
    std::vector<std::string> names;
    for (const auto& [kind, entry] : entries_) names.push_back(entry.name);
    std::sort(names.begin(), names.end());
    return names;
  }

 private:
  KindRegistry() = default;
  std::map<int, Entry> entries_;
};

}  // namespace aio
