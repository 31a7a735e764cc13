#include "formats/arena_scenario.h"

#include <cctype>
#include <nlohmann/json.hpp>

#include "absl/strings/str_cat.h"
#include "core/file_io.h"
#include "core/status_macros.h"

namespace aio {
namespace {

using Json = nlohmann::json;

class FieldReader {
 public:
  explicit FieldReader(std::string file) : file_(std::move(file)) {}

  absl::Status Error(const std::string& field, const std::string& why) const {
    return absl::InvalidArgumentError(
        absl::StrCat(file_, ": field '", field, "': ", why));
  }

  absl::StatusOr<const Json*> Member(const Json& obj, const std::string& key,
                                     const std::string& path) const {
    if (!obj.is_object()) return Error(path, "expected an object");
    auto it = obj.find(key);
    if (it == obj.end()) return Error(path + key, "missing");
    return &*it;
  }

  absl::StatusOr<double> Number(const Json& obj, const std::string& key,
                                const std::string& path) const {
    ASSIGN_OR_RETURN(const Json* v, Member(obj, key, path));
    if (!v->is_number()) return Error(path + key, "expected a number");
    return v->get<double>();
  }

  absl::StatusOr<Vec2> Point(const Json& v, const std::string& field) const {
    if (!v.is_array() || v.size() < 2 || !v[0].is_number() ||
        !v[1].is_number()) {
      return Error(field, "expected [x, y] numbers");
    }
    return Vec2(v[0].get<double>(), v[1].get<double>());
  }

  absl::StatusOr<Vec2> PointMember(const Json& obj, const std::string& key,
                                   const std::string& path) const {
    ASSIGN_OR_RETURN(const Json* v, Member(obj, key, path));
    return Point(*v, path + key);
  }

 private:
  std::string file_;
};

absl::StatusOr<ArenaAgent> ParseAgent(const FieldReader& r, const Json& a,
                                      const std::string& path) {
  if (!a.is_object()) return r.Error(path, "expected an object");
  ArenaAgent agent;
  ASSIGN_OR_RETURN(agent.position, r.PointMember(a, "pos", path + "."));
  ASSIGN_OR_RETURN(agent.vmax_mps, r.Number(a, "vmax", path + "."));
  if (!(agent.vmax_mps >= 0.0)) return r.Error(path + ".vmax", "must be >= 0");
  ASSIGN_OR_RETURN(const double mode, r.Number(a, "waypoint_mode", path + "."));
  if (mode != 0.0 && mode != 1.0) {
    return r.Error(path + ".waypoint_mode", "must be 0 (cycle) or 1 (random)");
  }
  agent.waypoint_mode = static_cast<int>(mode);
  ASSIGN_OR_RETURN(agent.force_factor_desired,
                   r.Number(a, "force_factor_desired", path + "."));
  ASSIGN_OR_RETURN(agent.force_factor_obstacle,
                   r.Number(a, "force_factor_obstacle", path + "."));
  ASSIGN_OR_RETURN(agent.force_factor_social,
                   r.Number(a, "force_factor_social", path + "."));
  ASSIGN_OR_RETURN(agent.force_factor_robot,
                   r.Number(a, "force_factor_robot", path + "."));
  ASSIGN_OR_RETURN(const Json* wps, r.Member(a, "waypoints", path + "."));
  if (!wps->is_array()) {
    return r.Error(path + ".waypoints", "expected an array of [x, y]");
  }
  for (size_t i = 0; i < wps->size(); ++i) {
    ASSIGN_OR_RETURN(
        Vec2 p, r.Point((*wps)[i], absl::StrCat(path, ".waypoints[", i, "]")));
    agent.waypoints.push_back(p);
  }
  return agent;
}

// "eval_indoor_obs05" -> "eval_indoor".
std::string MapNameFromStem(const std::string& stem) {
  const size_t u = stem.rfind("_obs");
  if (u == std::string::npos || u + 4 >= stem.size()) return stem;
  for (size_t i = u + 4; i < stem.size(); ++i) {
    if (!std::isdigit(static_cast<unsigned char>(stem[i]))) return stem;
  }
  return stem.substr(0, u);
}

std::string FileStem(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
  const size_t dot = base.rfind('.');
  return dot == std::string::npos ? base : base.substr(0, dot);
}

}  // namespace

absl::StatusOr<ArenaScenario> LoadArenaScenario(const std::string& json_path,
                                                const std::string& maps_dir) {
  const std::string file = ResolveInputPath(json_path);
  ASSIGN_OR_RETURN(const std::string text, ReadFileToString(file));
  Json root;
  try {
    root = Json::parse(text);
  } catch (const Json::exception& e) {
    return absl::InvalidArgumentError(
        absl::StrCat(file, ": malformed JSON: ", e.what()));
  }
  const FieldReader r(file);
  if (!root.is_object()) return r.Error("", "top level must be an object");
  ArenaScenario s;
  s.name = FileStem(file);
  s.map_name = MapNameFromStem(s.name);
  const std::string dir = maps_dir.empty() ? JoinPath(DirName(file), "../maps")
                                           : ResolveInputPath(maps_dir);
  s.map_yaml_path = JoinPath(JoinPath(dir, s.map_name), "map.yaml");
  ASSIGN_OR_RETURN(s.robot_position, r.PointMember(root, "robot_position", ""));
  ASSIGN_OR_RETURN(s.robot_goal, r.PointMember(root, "robot_goal", ""));
  ASSIGN_OR_RETURN(const Json* agents, r.Member(root, "pedsim_agents", ""));
  if (!agents->is_array()) return r.Error("pedsim_agents", "expected an array");
  for (size_t i = 0; i < agents->size(); ++i) {
    ASSIGN_OR_RETURN(
        ArenaAgent a,
        ParseAgent(r, (*agents)[i], absl::StrCat("pedsim_agents[", i, "]")));
    s.agents.push_back(std::move(a));
  }
  auto statics = root.find("static_obstacles");
  if (statics != root.end() && !(statics->is_array() && statics->empty()) &&
      !statics->is_null()) {
    return r.Error("static_obstacles",
                   "non-empty static_obstacles unsupported");
  }
  return s;
}

}  // namespace aio
