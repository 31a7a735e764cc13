#include "sim/world.h"

#include <algorithm>
#include <cmath>

#include "absl/strings/str_cat.h"
#include "core/status_macros.h"
#include "sim/mjcf_builder.h"

namespace aio {
namespace {

constexpr uint64_t kWorldSalt = 0x776f726c64ULL;  // "world"

absl::Status ValidateSpec(const proto::ExperimentSpec& spec, int* substeps) {
  const proto::TimingSpec& t = spec.timing();
  if (!(t.physics_dt_s() > 0.0) || !(t.control_period_s() > 0.0)) {
    return absl::InvalidArgumentError(
        absl::StrCat("timing.physics_dt_s = ", t.physics_dt_s(),
                     " and timing.control_period_s = ", t.control_period_s(),
                     " must be > 0"));
  }
  const double ratio = t.control_period_s() / t.physics_dt_s();
  *substeps = static_cast<int>(std::lround(ratio));
  if (*substeps < 1 || std::abs(ratio - *substeps) > 1e-6) {
    return absl::InvalidArgumentError(
        absl::StrCat("timing.control_period_s = ", t.control_period_s(),
                     " must be a whole multiple of timing.physics_dt_s = ",
                     t.physics_dt_s()));
  }
  const proto::RobotSpec& r = spec.robot();
  if (!(r.radius_m() > 0.0) || !(r.mass_kg() > 0.0) ||
      !(r.actuator_gain() > 0.0) || !(r.v_max_mps() >= r.v_min_mps()) ||
      !(r.w_max_radps() >= 0.0)) {
    return absl::InvalidArgumentError(
        "robot: radius_m, mass_kg, actuator_gain must be > 0, v_max_mps >= "
        "v_min_mps, w_max_radps >= 0");
  }
  if (!(t.contact_search_margin_m() > 0.0)) {
    return absl::InvalidArgumentError(absl::StrCat(
        "timing.contact_search_margin_m = ", t.contact_search_margin_m(),
        " must be > 0"));
  }
  const proto::LidarSpec& l = spec.lidar();
  if (l.num_beams() < 1 || !(l.range_max_m() > 0.0) ||
      !(l.angle_span_rad() > 0.0) || l.angle_span_rad() > 2 * M_PI + 1e-9) {
    return absl::InvalidArgumentError(absl::StrCat(
        "lidar: num_beams = ", l.num_beams(),
        " must be >= 1, range_max_m = ", l.range_max_m(),
        " > 0, angle_span_rad = ", l.angle_span_rad(), " in (0, 2 pi]"));
  }
  return absl::OkStatus();
}

}  // namespace

World::World(const proto::ExperimentSpec& spec, const OccupancyGrid& map)
    : spec_(spec),
      field_(map),
      walls_(MergeOccupiedCells(map)),
      lidar_(spec.lidar(), walls_),
      motion_(&field_, spec.obstacles(), spec.robot().radius_m()),
      control_period_s_(spec.timing().control_period_s()),
      contact_reach_m_(spec.robot().radius_m() +
                       spec.timing().contact_search_margin_m()) {}

World::~World() {
  if (data_ != nullptr) mj_deleteData(data_);
  if (model_ != nullptr) mj_deleteModel(model_);
}

absl::StatusOr<std::unique_ptr<World>> World::Create(
    const proto::ExperimentSpec& spec, const OccupancyGrid& map,
    const EpisodeLayout& layout, uint64_t episode_seed) {
  int substeps = 1;
  RETURN_IF_ERROR(ValidateSpec(spec, &substeps));
  if (map.width <= 0 || map.height <= 0 || !(map.resolution_m > 0.0) ||
      map.occupied.size() != static_cast<size_t>(map.width) * map.height) {
    return absl::InvalidArgumentError("World::Create: malformed OccupancyGrid");
  }
  std::unique_ptr<World> world(new World(spec, map));
  world->substeps_ = substeps;
  RETURN_IF_ERROR(world->Init(layout, episode_seed));
  return world;
}

absl::Status World::Init(const EpisodeLayout& layout, uint64_t episode_seed) {
  const int n = static_cast<int>(layout.obstacles.size());
  const int slots =
      MaxBoxesWithinReach(field_.grid(), walls_, contact_reach_m_);
  ASSIGN_OR_RETURN(model_, CompileMjcf(BuildWorldMjcf(spec_, slots, n)));
  data_ = mj_makeData(model_);
  if (data_ == nullptr) return absl::InternalError("mj_makeData failed");
  const char* joints[3] = {"slide_x", "slide_y", "hinge_z"};
  const int body = mj_name2id(model_, mjOBJ_BODY, "robot");
  for (int k = 0; k < 3; ++k) {
    const int j = mj_name2id(model_, mjOBJ_JOINT, joints[k]);
    qpos_adr_[k] = model_->jnt_qposadr[j];
    dof_adr_[k] = model_->jnt_dofadr[j];
    const double inertia =
        (k < 2 ? model_->body_mass[body] : model_->body_inertia[3 * body + 2]) +
        model_->dof_armature[dof_adr_[k]];
    servo_gain_[k] = spec_.robot().actuator_gain() * inertia;
    model_->dof_damping[dof_adr_[k]] = servo_gain_[k];
  }
  for (int i = 0; i < slots; ++i) {
    const std::string name = absl::StrCat("wall_slot_", i);
    wall_slot_geom_.push_back(mj_name2id(model_, mjOBJ_GEOM, name.c_str()));
    model_->geom_sameframe[wall_slot_geom_.back()] = 0;
  }
  for (int k = 0; k < n; ++k) {
    const std::string name = absl::StrCat("obstacle_", k);
    obstacle_geom_.push_back(mj_name2id(model_, mjOBJ_GEOM, name.c_str()));
    model_->geom_sameframe[obstacle_geom_.back()] = 0;
  }
  return Reset(layout, episode_seed);
}

absl::Status World::Reset(const EpisodeLayout& layout, uint64_t episode_seed) {
  if (layout.obstacles.size() != obstacle_geom_.size()) {
    return absl::InvalidArgumentError(
        absl::StrCat("World::Reset: layout has ", layout.obstacles.size(),
                     " obstacles but the model was built for ",
                     obstacle_geom_.size(), "; create a new World"));
  }
  mj_resetData(model_, data_);
  for (size_t k = 0; k < obstacle_geom_.size(); ++k) {
    const double r = layout.obstacles[k].radius_m;
    if (!(r > 0.0)) {
      return absl::InvalidArgumentError(
          absl::StrCat("obstacle ", k, ": radius_m = ", r, " must be > 0"));
    }
    model_->geom_size[3 * obstacle_geom_[k]] = r;
    model_->geom_rbound[obstacle_geom_[k]] = r;
  }
  data_->qpos[qpos_adr_[0]] = layout.robot_start.x;
  data_->qpos[qpos_adr_[1]] = layout.robot_start.y;
  data_->qpos[qpos_adr_[2]] = layout.robot_start.theta;
  motion_.Reset(layout.obstacles);
  previous_velocities_ = motion_.velocities();
  for (size_t k = 0; k < obstacle_geom_.size(); ++k) {
    mjtNum* p = &model_->geom_pos[3 * obstacle_geom_[k]];
    p[0] = motion_.positions()[k].x();
    p[1] = motion_.positions()[k].y();
    p[2] = 0.0;
  }
  AssignWallSlots();
  rng_.seed(MixSeed(episode_seed, kWorldSalt));
  steps_ = 0;
  collision_count_ = 0;
  static_collision_count_ = 0;
  status_ = absl::OkStatus();
  MujocoGuard guard;
  if (AIO_MUJOCO_SETJMP(guard) == 0) mj_forward(model_, data_);
  status_ = guard.status();
  in_collision_ = status_.ok() && data_->ncon > 0;
  in_static_collision_ = status_.ok() && TouchesWall();
  if (status_.ok()) UpdateScan();
  if (status_.ok() && ScanWithinCollisionRange()) in_collision_ = true;
  return status_;
}

absl::Status World::CopyStateFrom(const World& other) {
  if (other.model_->ngeom != model_->ngeom ||
      other.obstacle_geom_.size() != obstacle_geom_.size() ||
      other.walls_.size() != walls_.size() || other.substeps_ != substeps_) {
    return absl::InvalidArgumentError(
        "World::CopyStateFrom: the worlds differ in map, obstacles or timing");
  }
  mj_copyData(data_, model_, other.data_);
  // The obstacle geoms and wall slots are moved in the model itself.
  const int n = 3 * model_->ngeom;
  std::copy(other.model_->geom_pos, other.model_->geom_pos + n, model_->geom_pos);
  std::copy(other.model_->geom_size, other.model_->geom_size + n,
            model_->geom_size);
  std::copy(other.model_->geom_rbound, other.model_->geom_rbound + model_->ngeom,
            model_->geom_rbound);
  motion_.CopyStateFrom(other.motion_);
  previous_positions_ = other.previous_positions_;
  previous_velocities_ = other.previous_velocities_;
  rng_ = other.rng_;
  scan_ = other.scan_;
  steps_ = other.steps_;
  in_collision_ = other.in_collision_;
  touched_ = other.touched_;
  touched_static_ = other.touched_static_;
  in_static_collision_ = other.in_static_collision_;
  static_collision_count_ = other.static_collision_count_;
  collision_count_ = other.collision_count_;
  status_ = other.status_;
  return absl::OkStatus();
}

void World::AssignWallSlots() {
  const double x = data_->qpos[qpos_adr_[0]], y = data_->qpos[qpos_adr_[1]];
  near_walls_.clear();
  for (int i = 0; i < static_cast<int>(walls_.size()); ++i) {
    const double d = DistanceToBox(walls_[i], x, y);
    if (d <= contact_reach_m_) near_walls_.emplace_back(d, i);
  }
  const size_t slots = wall_slot_geom_.size();
  if (near_walls_.size() > slots) {  // only off the grid; keep the nearest
    std::nth_element(near_walls_.begin(), near_walls_.begin() + slots,
                     near_walls_.end());
    near_walls_.resize(slots);
  }
  for (size_t s = 0; s < slots; ++s) {
    const int g = wall_slot_geom_[s];
    mjtNum* pos = &model_->geom_pos[3 * g];
    mjtNum* size = &model_->geom_size[3 * g];
    if (s < near_walls_.size()) {
      const WallBox& b = walls_[near_walls_[s].second];
      pos[0] = b.center_x_m;
      pos[1] = b.center_y_m;
      size[0] = b.half_x_m;
      size[1] = b.half_y_m;
    } else {
      pos[0] = pos[1] = kParkedSlotM;
      size[0] = size[1] = 0.01;
    }
    pos[2] = 0.0;
    size[2] = kWallHalfHeightM;
    model_->geom_rbound[g] =
        std::sqrt(size[0] * size[0] + size[1] * size[1] + size[2] * size[2]);
  }
}

bool World::TouchesWall() const {
  for (int c = 0; c < data_->ncon; ++c) {
    const mjContact& con = data_->contact[c];
    if (model_->geom_group[con.geom1] == 0 || model_->geom_group[con.geom2] == 0) {
      return true;  // group 0: wall slots (mjcf_builder)
    }
  }
  return false;
}

bool World::OverlapsPassThroughObstacle() const {
  if (spec_.obstacles().push_robot()) return false;  // MuJoCo contacts count
  const Vec2 robot(data_->qpos[qpos_adr_[0]], data_->qpos[qpos_adr_[1]]);
  const double r = spec_.robot().radius_m();
  for (size_t k = 0; k < obstacle_geom_.size(); ++k) {
    const mjtNum* p = &model_->geom_pos[3 * obstacle_geom_[k]];
    if ((Vec2(p[0], p[1]) - robot).norm() < r + motion_.radii()[k]) return true;
  }
  return false;
}

bool World::RunSubsteps(MujocoGuard* guard, double v, double w) {
  if (AIO_MUJOCO_SETJMP(*guard) != 0) return false;
  const std::vector<Vec2>& target = motion_.positions();
  for (int s = 0; s < substeps_; ++s) {
    const double f = static_cast<double>(s + 1) / substeps_;
    for (size_t k = 0; k < obstacle_geom_.size(); ++k) {
      const Vec2& a = previous_positions_[k];
      mjtNum* p = &model_->geom_pos[3 * obstacle_geom_[k]];
      p[0] = a.x() + f * (target[k].x() - a.x());
      p[1] = a.y() + f * (target[k].y() - a.y());
    }
    const double th = data_->qpos[qpos_adr_[2]];
    data_->ctrl[0] = servo_gain_[0] * v * std::cos(th);
    data_->ctrl[1] = servo_gain_[1] * v * std::sin(th);
    data_->ctrl[2] = servo_gain_[2] * w;
    mj_step(model_, data_);
    touched_ = touched_ || data_->ncon > 0 || OverlapsPassThroughObstacle();
    touched_static_ = touched_static_ || TouchesWall();
  }
  return true;
}

absl::Status World::CheckMujocoWarnings(const MujocoGuard& guard) const {
  if (!guard.status().ok()) return guard.status();
  for (int i = 0; i < mjNWARNING; ++i) {
    if (data_->warning[i].number > 0) {
      return absl::InternalError(absl::StrCat("MuJoCo warning ", i, " (info ",
                                              data_->warning[i].lastinfo,
                                              ") at t = ", time_s(), " s"));
    }
  }
  return absl::OkStatus();
}

void World::StepPhysicsOnly(const Twist& command) {
  if (!status_.ok()) return;
  const proto::RobotSpec& r = spec_.robot();
  const double v = std::clamp(command.v, r.v_min_mps(), r.v_max_mps());
  const double w = std::clamp(command.w, -r.w_max_radps(), r.w_max_radps());
  const Vec2 start = robot_pose().position();
  previous_positions_ = motion_.positions();
  previous_velocities_ = motion_.velocities();
  motion_.Advance(control_period_s_, time_s(), start, &rng_);
  AssignWallSlots();
  touched_ = false;
  touched_static_ = false;
  MujocoGuard guard;
  const bool ran = RunSubsteps(&guard, v, w);
  status_ = CheckMujocoWarnings(guard);
  if (!ran || !status_.ok()) return;
  const double moved = (robot_pose().position() - start).norm();
  if (moved > spec_.timing().contact_search_margin_m()) {
    status_ = absl::InternalError(
        absl::StrCat("robot moved ", moved,
                     " m in one control step, more than "
                     "timing.contact_search_margin_m = ",
                     spec_.timing().contact_search_margin_m()));
    return;
  }
  ++steps_;
  if (touched_ && !in_collision_) ++collision_count_;
  in_collision_ = touched_;
  if (touched_static_ && !in_static_collision_) ++static_collision_count_;
  in_static_collision_ = touched_static_;
}

void World::Step(const Twist& command) {
  const bool was_in_collision = in_collision_;
  StepPhysicsOnly(command);  // counts contacts
  if (!status_.ok()) return;
  UpdateScan();
  if (!in_collision_ && ScanWithinCollisionRange()) {
    in_collision_ = true;
    if (!was_in_collision) ++collision_count_;
  }
}

bool World::ScanWithinCollisionRange() const {
  const double range = spec_.episode().collision_scan_range_m();
  if (range <= 0.0) return false;
  for (const double r : scan_.ranges) {
    if (r <= range) return true;
  }
  return false;
}

void World::UpdateScan() {
  lidar_.Cast(robot_pose(), motion_.positions(), motion_.radii(), &scan_);
  lidar_.Corrupt(&rng_, &scan_);
}

Pose2 World::robot_pose() const {
  return Pose2{data_->qpos[qpos_adr_[0]], data_->qpos[qpos_adr_[1]],
               WrapAngle(data_->qpos[qpos_adr_[2]])};
}

Twist World::robot_velocity() const {
  const double th = data_->qpos[qpos_adr_[2]];
  const double vx = data_->qvel[dof_adr_[0]], vy = data_->qvel[dof_adr_[1]];
  return Twist{vx * std::cos(th) + vy * std::sin(th), data_->qvel[dof_adr_[2]]};
}

std::vector<DynamicObstacle> World::obstacles() const {
  std::vector<DynamicObstacle> out(motion_.size());
  for (int k = 0; k < motion_.size(); ++k) {
    out[k].position = motion_.positions()[k];
    out[k].velocity = motion_.velocities()[k];
    out[k].acceleration =
        (motion_.velocities()[k] - previous_velocities_[k]) / control_period_s_;
    out[k].radius = motion_.radii()[k];
  }
  return out;
}

}  // namespace aio
