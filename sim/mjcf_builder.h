#pragma once
// Builds the MJCF text of a navigation world and compiles it in memory
// through MuJoCo's virtual file system (2.2.2 has no load-from-string).
//
// Model: gravity off, Euler integrator at timing.physics_dt_s,
// collision="predefined" with explicit robot-wall and robot-obstacle <pair>s
// only (condim 1: frictionless, so the robot slides along walls instead of
// jamming). Walls: `num_wall_slots` box geoms "wall_slot_<i>" (group 0,
// parked far away) that World fills each control step with the merged wall
// boxes near the robot; MuJoCo's per-step cost then does not grow with the
// map (every geom is transformed and every pair tested each substep). Robot:
// body "robot" with joints slide_x, slide_y, hinge_z and a sphere geom
// "robot" (group 2) of robot.radius_m and robot.mass_kg; one motor per joint
// (gear 1). Obstacles: sphere geoms "obstacle_<k>" (group 1) of the world
// body that World moves kinematically by writing geom_pos each substep; radii
// are set per episode by World::Reset. In MuJoCo 2.2.2 this is the same
// contact model as mocap bodies (kinematic, zero velocity for the solver)
// but skips the per-body pipeline: 20 pedestrians as mocap bodies cost
// 2.1 us per mj_step, as geoms about a third of that.
// Everything is centred on the scan plane z = 0.
// Errors: Internal with MuJoCo's compiler message.

#include <mujoco/mujoco.h>

#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "proto/experiment_spec.pb.h"
#include "sim/wall_boxes.h"

namespace aio {

std::string BuildWorldMjcf(const proto::ExperimentSpec& spec,
                           int num_wall_slots, int num_obstacles);

// Where unused wall slots are parked (far outside any map).
constexpr double kParkedSlotM = 1e6;
// Walls are 1 m tall; only their footprint matters (scan plane z = 0).
constexpr double kWallHalfHeightM = 0.5;

// Compiles `xml`; the caller owns the model (mj_deleteModel).
absl::StatusOr<mjModel*> CompileMjcf(const std::string& xml);

}  // namespace aio
