#include "proto/experiment_spec_validation.h"

#include <string>

#include "absl/strings/str_cat.h"

namespace aio {
namespace {

class Checker {
 public:
  explicit Checker(absl::string_view source) : source_(source) {}

  void Positive(const std::string& field, double value) {
    if (!(value > 0.0)) Fail(field, value, "must be > 0");
  }
  void NonNegative(const std::string& field, double value) {
    if (!(value >= 0.0)) Fail(field, value, "must be >= 0");
  }
  void InRange(const std::string& field, double value, double lo, double hi) {
    if (!(value >= lo && value <= hi)) {
      Fail(field, value, absl::StrCat("must be in [", lo, ", ", hi, "]"));
    }
  }
  void Fail(const std::string& field, double value, const std::string& why) {
    if (status_.ok()) {
      status_ = absl::InvalidArgumentError(
          absl::StrCat(source_, ": ", field, " = ", value, ": ", why));
    }
  }
  void FailText(const std::string& field, const std::string& why) {
    if (status_.ok()) {
      status_ = absl::InvalidArgumentError(
          absl::StrCat(source_, ": ", field, ": ", why));
    }
  }
  absl::Status status() const { return status_; }

 private:
  std::string source_;
  absl::Status status_;
};

void CheckWorld(const proto::WorldSpec& w, const std::string& p, Checker* c) {
  c->InRange(p + ".difficulty", w.difficulty(), 0.0, 1.0);
  switch (w.source_case()) {
    case proto::WorldSpec::kIndoor:
      c->Positive(p + ".indoor.width_m", w.indoor().width_m());
      c->Positive(p + ".indoor.height_m", w.indoor().height_m());
      c->Positive(p + ".indoor.resolution_m", w.indoor().resolution_m());
      c->Positive(p + ".indoor.corridor_width_hard_m",
                  w.indoor().corridor_width_hard_m());
      c->Positive(p + ".indoor.wall_thickness_m", w.indoor().wall_thickness_m());
      break;
    case proto::WorldSpec::kOutdoor:
      c->Positive(p + ".outdoor.width_m", w.outdoor().width_m());
      c->Positive(p + ".outdoor.height_m", w.outdoor().height_m());
      c->Positive(p + ".outdoor.resolution_m", w.outdoor().resolution_m());
      c->NonNegative(p + ".outdoor.obstacles_hard", w.outdoor().obstacles_hard());
      break;
    case proto::WorldSpec::kRosMap:
      if (w.ros_map().yaml_path().empty()) {
        c->FailText(p + ".ros_map.yaml_path", "must be set");
      }
      break;
    case proto::WorldSpec::kArenaScenario:
      if (w.arena_scenario().json_path().empty()) {
        c->FailText(p + ".arena_scenario.json_path", "must be set");
      }
      break;
    case proto::WorldSpec::SOURCE_NOT_SET:
      c->FailText(p, "needs one of indoor, outdoor, ros_map, arena_scenario");
      break;
  }
}

}  // namespace

absl::Status ValidateExperimentSpec(const proto::ExperimentSpec& spec,
                                    absl::string_view source_name) {
  Checker c(source_name);
  for (int i = 0; i < spec.worlds_size(); ++i) {
    CheckWorld(spec.worlds(i), absl::StrCat("worlds[", i, "]"), &c);
  }
  const auto& r = spec.robot();
  c.Positive("robot.radius_m", r.radius_m());
  c.Positive("robot.v_max_mps", r.v_max_mps());
  if (r.v_min_mps() > 0.0) c.Fail("robot.v_min_mps", r.v_min_mps(), "must be <= 0");
  c.Positive("robot.w_max_radps", r.w_max_radps());
  c.Positive("robot.acc_lin_mps2", r.acc_lin_mps2());
  c.Positive("robot.acc_ang_radps2", r.acc_ang_radps2());
  c.Positive("robot.actuator_gain", r.actuator_gain());
  c.Positive("robot.mass_kg", r.mass_kg());
  const auto& l = spec.lidar();
  c.InRange("lidar.num_beams", l.num_beams(), 1, 4096);
  c.Positive("lidar.range_max_m", l.range_max_m());
  c.InRange("lidar.angle_span_rad", l.angle_span_rad(), 1e-6, 2.0 * M_PI + 1e-9);
  c.NonNegative("lidar.noise_stddev_m", l.noise_stddev_m());
  c.InRange("lidar.dropout_prob", l.dropout_prob(), 0.0, 1.0);
  const auto& o = spec.obstacles();
  c.InRange("obstacles.count", o.count(), 0, 1000);
  c.Positive("obstacles.radius_min_m", o.radius_min_m());
  if (o.radius_max_m() < o.radius_min_m()) {
    c.Fail("obstacles.radius_max_m", o.radius_max_m(), "must be >= radius_min_m");
  }
  c.NonNegative("obstacles.speed_mps", o.speed_mps());
  c.InRange("obstacles.social_force.time_scale", o.social_force().time_scale(),
            1e-3, 100.0);
  const auto& t = spec.timing();
  c.InRange("timing.physics_dt_s", t.physics_dt_s(), 1e-4, 0.1);
  c.Positive("timing.control_period_s", t.control_period_s());
  if (t.control_period_s() < t.physics_dt_s()) {
    c.Fail("timing.control_period_s", t.control_period_s(),
           "must be >= timing.physics_dt_s");
  }
  c.Positive("timing.episode_time_limit_s", t.episode_time_limit_s());
  c.NonNegative("timing.time_limit_path_factor", t.time_limit_path_factor());
  c.NonNegative("timing.time_limit_floor_s", t.time_limit_floor_s());
  c.Positive("episode.goal_radius_m", spec.episode().goal_radius_m());
  c.InRange("episode.collision_scan_range_m",
            spec.episode().collision_scan_range_m(), 0.0, l.range_max_m());
  c.InRange("episodes", spec.episodes(), 1, 10000000);
  for (int p = 0; p < spec.planners_size(); ++p) {
    c.InRange(absl::StrCat("planners[", p, "].episodes"),
              spec.planners(p).episodes(), 0, 10000000);
  }
  c.InRange("threads", spec.threads(), 0, 1024);
  c.NonNegative("variation.pedestrian_start_jitter_m",
                spec.variation().pedestrian_start_jitter_m());
  c.InRange("variation.pedestrian_speed_jitter_frac",
            spec.variation().pedestrian_speed_jitter_frac(), 0.0, 0.9);
  return c.status();
}

}  // namespace aio
