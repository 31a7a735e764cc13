#pragma once
// The simulated world of one navigation episode, backed by MuJoCo 2.2.2.
//
// The robot is a planar MuJoCo body (slide-x, slide-y, hinge-z) driven by
// velocity servos: each physics substep the commanded body twist, clamped
// to the RobotSpec limits, becomes world-frame joint velocity targets
// (v cos th, v sin th, w). A servo is a motor force k c plus joint damping k
// with k = actuator_gain * (joint inertia); MuJoCo's Euler integrator treats
// joint damping implicitly, so the servo is stable for any gain and
// timestep (an explicit <velocity> actuator diverges once gain * dt > 2).
// The robot really moves by MuJoCo dynamics and contacts; no teleporting.
// Walls are merged boxes; each control step the boxes within robot radius +
// timing.contact_search_margin_m of the robot are written into the model's
// wall slots (a control-rate broadphase; the slot count is an upper bound
// for the map, see MaxBoxesWithinReach). Obstacles/pedestrians are
// kinematic MuJoCo spheres (see mjcf_builder.h) moved by ObstacleMotion once
// per control period and interpolated per substep. The lidar casts against all
// boxes and obstacles.
//
// Step(): one control period = obstacle motion, control_period_s /
// physics_dt_s physics substeps, collision bookkeeping, one lidar scan.
// in_collision(): the robot touched a wall or obstacle during the last
// control step, or (episode.collision_scan_range_m > 0) the scan after it
// read a range within that distance; collision_count(): rising edges of
// that. StepPhysicsOnly counts contacts only.
//
// MuJoCo errors and warnings (e.g. instability) make status() non-OK; from
// then on Step() does nothing until Reset(). Deterministic: the same spec,
// map, layout and seed replay bit-exactly. Not thread-safe; one World per
// thread.

#include <mujoco/mujoco.h>

#include <cstdint>
#include <memory>
#include <random>
#include <utility>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "core/geometry.h"
#include "core/occupancy_grid.h"
#include "core/scan.h"
#include "proto/experiment_spec.pb.h"
#include "sim/distance_field.h"
#include "sim/episode_layout.h"
#include "sim/lidar.h"
#include "sim/mujoco_errors.h"
#include "sim/obstacle_motion.h"
#include "sim/wall_boxes.h"

namespace aio {

class World {
 public:
  // InvalidArgument for inconsistent timing / robot / lidar fields, Internal
  // for MuJoCo compiler errors; then places everything as Reset() does.
  static absl::StatusOr<std::unique_ptr<World>> Create(
      const proto::ExperimentSpec& spec, const OccupancyGrid& map,
      const EpisodeLayout& layout, uint64_t episode_seed);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  // Re-places robot and obstacles without recompiling the model. The
  // obstacle count must equal the one given to Create (else InvalidArgument:
  // create a new World).
  absl::Status Reset(const EpisodeLayout& layout, uint64_t episode_seed);

  // Makes this world an exact copy of `other`'s current state (MuJoCo
  // state, pedestrians and their RNG, scan, counters), so that stepping
  // both with the same commands gives bit-identical results: the oracle
  // switch rolls candidates out in such a copy. Both must have been
  // created from the same spec and map with the same obstacle count
  // (else InvalidArgument).
  absl::Status CopyStateFrom(const World& other);

  // One control period, then a new scan.
  void Step(const Twist& command);
  // One control period without the scan (call UpdateScan when needed).
  void StepPhysicsOnly(const Twist& command);
  void UpdateScan();

  const Scan& scan() const { return scan_; }
  Pose2 robot_pose() const;
  Twist robot_velocity() const;  // body frame
  std::vector<DynamicObstacle> obstacles() const;
  double time_s() const { return steps_ * control_period_s_; }
  bool in_collision() const { return in_collision_; }
  int collision_count() const { return collision_count_; }
  // Rising edges of touching a wall (static map) only; the rest of
  // collision_count() are dynamic obstacles and pedestrians (or both at
  // once).
  int static_collision_count() const { return static_collision_count_; }
  const OccupancyGrid& map() const { return field_.grid(); }
  const absl::Status& status() const { return status_; }

  // For tests and benchmarks.
  const mjModel* mj_model() const { return model_; }
  mjData* mj_data() { return data_; }
  int substeps_per_control() const { return substeps_; }
  int num_wall_boxes() const { return static_cast<int>(walls_.size()); }
  int num_wall_slots() const {
    return static_cast<int>(wall_slot_geom_.size());
  }
  const DistanceField& distance_field() const { return field_; }

 private:
  World(const proto::ExperimentSpec& spec, const OccupancyGrid& map);
  absl::Status Init(const EpisodeLayout& layout, uint64_t episode_seed);
  // Runs the substeps; false if a MuJoCo error jumped back.
  bool RunSubsteps(MujocoGuard* guard, double v, double w);
  absl::Status CheckMujocoWarnings(const MujocoGuard& guard) const;
  // Some beam of the current scan reads <= episode.collision_scan_range_m.
  bool ScanWithinCollisionRange() const;
  // Fills the wall slots with the boxes near the robot's current position.
  void AssignWallSlots();

  proto::ExperimentSpec spec_;
  DistanceField field_;
  std::vector<WallBox> walls_;
  LidarCaster lidar_;
  ObstacleMotion motion_;
  mjModel* model_ = nullptr;
  mjData* data_ = nullptr;
  int substeps_ = 1;
  double control_period_s_ = 0.1;
  int qpos_adr_[3] = {0, 0, 0};  // x, y, yaw
  int dof_adr_[3] = {0, 0, 0};
  double servo_gain_[3] = {0, 0, 0};  // N s/m, N s/m, N m s/rad
  std::vector<int> obstacle_geom_;
  std::vector<int> wall_slot_geom_;
  double contact_reach_m_ = 0.0;
  std::vector<std::pair<double, int>> near_walls_;  // scratch
  std::vector<Vec2> previous_positions_;
  std::vector<Vec2> previous_velocities_;  // for obstacles()' acceleration
  std::mt19937_64 rng_;
  Scan scan_;
  int64_t steps_ = 0;
  bool in_collision_ = false;
  bool touched_ = false;
  // spec.obstacles.push_robot false: does the robot's footprint overlap an
  // obstacle (at the current substep)?
  bool OverlapsPassThroughObstacle() const;
  bool TouchesWall() const;  // a MuJoCo contact with a wall slot now
  bool touched_static_ = false;
  bool in_static_collision_ = false;
  int static_collision_count_ = 0;
  int collision_count_ = 0;
  absl::Status status_;
};

}  // namespace aio
