#pragma once
// Kinematic limits of the differential-drive robot, resolved from the spec's
// RobotSpec. Planners receive this at construction.

namespace aio {

struct RobotModel {
  double radius_m = 0.3;
  double v_min_mps = -0.15;  // negative: backwards allowed
  double v_max_mps = 0.3;
  double w_max_radps = 2.7;  // symmetric
  double acc_lin_mps2 = 2.5;
  double acc_ang_radps2 = 3.2;
};

}  // namespace aio
