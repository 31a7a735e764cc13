#include "experiments/episode_runner.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <regex>

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "episode/episode_loop.h"
#include "planning/local/local_planner_registry.h"
#include "proto/spec_conversions.h"
#include "sim/episode.h"
#include "sim/world.h"

namespace aio {
namespace {

EpisodeRow ErrorRow(EpisodeRow row, const absl::Status& status) {
  row.outcome = "error";
  row.note = std::string(status.message());
  return row;
}

void FillTimings(const std::vector<double>& plan_ms,
                 const std::vector<double>& iteration_ms, EpisodeRow* row) {
  row->planner_calls = static_cast<int>(plan_ms.size());
  double sum_plan = 0.0, sum_iter = 0.0;
  for (double v : plan_ms) sum_plan += v;
  for (double v : iteration_ms) sum_iter += v;
  if (!plan_ms.empty()) {
    row->planner_ms_mean = sum_plan / plan_ms.size();
    row->iteration_ms_mean = sum_iter / iteration_ms.size();
  }
  row->planner_ms_p50 = Percentile(plan_ms, 50);
  row->planner_ms_p95 = Percentile(plan_ms, 95);
  row->iteration_ms_p50 = Percentile(iteration_ms, 50);
}

// What the navigation stack did with the local planner's input this step:
// "" (followed the global path), give_way, door_wait, door_clear or
// space_time.
const char* NavigationBehaviour(const NavigationStack& nav) {
  const NavigationFrame& f = nav.frame();
  if (f.giving_way) return "give_way";
  if (f.space_time) return "space_time";
  if (!f.waiting_at_door) return "";
  return nav.door_wait() != nullptr && nav.door_wait()->clearing() ? "door_clear" : "door_wait";
}

void AppendTrajectoryLine(const World& w, const LocalPlanResult& result,
                          int collisions, const char* navigation, std::string* out) {
  const Twist& command = result.command;
  const Pose2 pose = w.robot_pose();
  const Twist vel = w.robot_velocity();
  double min_range = w.scan().range_max_m;
  for (float r : w.scan().ranges) min_range = std::min<double>(min_range, r);
  absl::StrAppendFormat(out, "%.2f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%s,%s,%.4f,%d,%.3f,%s\n",
                        w.time_s(), pose.x, pose.y, pose.theta, vel.v, vel.w,
                        command.v, command.w, result.driven_by,
                        PlanTerminationName(result.termination),
                        result.solve_ms, collisions, min_range, navigation);
}

void AppendAgentLines(const World& w, std::string* out) {
  const std::vector<DynamicObstacle> agents = w.obstacles();
  for (size_t k = 0; k < agents.size(); ++k) {
    const DynamicObstacle& a = agents[k];
    absl::StrAppendFormat(out, "%.2f,%d,%.4f,%.4f,%.4f,%.4f,%.3f\n", w.time_s(),
                          static_cast<int>(k), a.position.x(), a.position.y(),
                          a.velocity.x(), a.velocity.y(), a.radius);
  }
}

}  // namespace

const std::string& AgentsCsvHeader() {
  static const std::string kHeader =
      "time_s,agent,x_m,y_m,vx_mps,vy_mps,radius_m\n";
  return kHeader;
}

const std::string& TrajectoryCsvHeader() {
  static const std::string kHeader =
      "time_s,x_m,y_m,yaw_rad,v_mps,w_radps,cmd_v_mps,cmd_w_radps,planner,"
      "termination,solve_ms,collisions,min_range_m,navigation\n";
  return kHeader;
}

int NominalAgents(const WorldMap& map, const proto::ExperimentSpec& spec) {
  if (map.scenario.has_value()) {
    static const std::regex kObs(".*_obs([0-9]+)$");
    std::smatch m;
    int n = 0;
    if (std::regex_match(map.scenario->name, m, kObs) &&
        absl::SimpleAtoi(m[1].str(), &n)) {
      return n;
    }
    return static_cast<int>(map.scenario->agents.size());
  }
  return spec.obstacles().count();
}

EpisodeRow RunEpisode(const EpisodeContext& ctx,
                      const proto::LocalPlannerConfig& planner_config,
                      int episode, uint64_t seed,
                      EpisodeRecording* recording) {
  const proto::ExperimentSpec& spec = *ctx.spec;
  EpisodeRow row;
  row.planner = LocalPlannerLabel(planner_config);
  row.map = ctx.map->name;
  row.agents = ctx.agents;
  row.world_index = ctx.world_index;
  row.episode = episode;
  row.seed = seed;

  auto loop = EpisodeLoop::Create(spec, ctx.map, ctx.costmap);
  if (!loop.ok()) return ErrorRow(row, loop.status());
  auto layout = (*loop)->SampleLayout(seed);
  if (!layout.ok()) return ErrorRow(row, layout.status());
  row.start_x_m = layout->robot_start.x;
  row.start_y_m = layout->robot_start.y;
  row.goal_x_m = layout->goal.x();
  row.goal_y_m = layout->goal.y();
  auto planner = CreateLocalPlanner(planner_config, RobotModelFromSpec(spec.robot()));
  if (!planner.ok()) return ErrorRow(row, planner.status());
  EpisodeLoop& l = **loop;
  if (absl::Status s = l.Reset(*layout, seed, {planner->get()}); !s.ok()) {
    return ErrorRow(row, s);
  }
  if (recording != nullptr) {
    recording->trajectory_csv = TrajectoryCsvHeader();
    recording->agents_csv = AgentsCsvHeader();
  }
  while (!l.done()) {
    absl::StatusOr<ControlStep> step = l.Step(**planner);
    if (!step.ok()) return ErrorRow(row, step.status());
    if (recording != nullptr) {
      AppendTrajectoryLine(l.world(), step->result, l.tracker().collisions(),
                           NavigationBehaviour(l.navigation()), &recording->trajectory_csv);
      AppendAgentLines(l.world(), &recording->agents_csv);
    }
  }
  const EpisodeTracker& tracker = l.tracker();
  row.outcome = EpisodeOutcomeName(tracker.outcome());
  row.collisions = tracker.collisions();
  row.static_collisions = l.world().static_collision_count();
  row.path_length_m = tracker.path_length_m();
  row.travel_time_s = tracker.time_s();
  row.planner_usage = l.UsageString();
  row.switches = l.switches();
  row.recoveries = l.navigation().num_recoveries();
  row.give_ways = l.navigation().num_give_ways();
  row.door_waits = l.navigation().num_door_waits();
  const EpisodeMetricValues m = l.metrics();
  row.curvature = m.curvature;
  row.roughness = m.roughness;
  row.angle_over_length_radpm = m.angle_over_length_radpm;
  row.mean_speed_mps = m.mean_speed_mps;
  row.jerk_mps3 = m.jerk_mps3;
  row.standstill_time_s = m.standstill_time_s;
  row.personal_space_time_s = m.personal_space_time_s;
  row.min_pedestrian_distance_m = std::isinf(m.min_pedestrian_distance_m)
                                      ? std::nan("")  // no pedestrians
                                      : m.min_pedestrian_distance_m;
  FillTimings(l.plan_ms(), l.iteration_ms(), &row);
  return row;
}

}  // namespace aio
