#pragma once
// Conversions from spec messages to the core value types modules consume.

#include "core/robot_model.h"
#include "proto/experiment_spec.pb.h"

namespace aio {

inline RobotModel RobotModelFromSpec(const proto::RobotSpec& r) {
  RobotModel m;
  m.radius_m = r.radius_m();
  m.v_min_mps = r.v_min_mps();
  m.v_max_mps = r.v_max_mps();
  m.w_max_radps = r.w_max_radps();
  m.acc_lin_mps2 = r.acc_lin_mps2();
  m.acc_ang_radps2 = r.acc_ang_radps2();
  return m;
}

// Fills choices an empty spec leaves open, so that the spec written next to
// results states them: A* when no global planner kind is set.
inline void ResolveSpecDefaults(proto::ExperimentSpec* spec) {
  if (spec->global_planner().kind_case() ==
      aio::planning::GlobalPlannerConfig::KIND_NOT_SET) {
    spec->mutable_global_planner()->mutable_astar();
  }
}

}  // namespace aio
