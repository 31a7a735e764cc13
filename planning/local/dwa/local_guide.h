#pragma once
// LocalGuide: a coarse route from the robot towards the subgoal around the
// obstacles of this moment, for DWA's heading and progress costs.
//
// Grid: guide_resolution_m cells covering the robot and the target (the
// subgoal, or the point guide_range_m towards it) plus guide_margin_m. A
// cell is blocked when its centre is closer than the robot radius to the
// static map (Costmap::DistanceAt) or to a scan hit point. 8-connected A*
// (octile heuristic, no corner cutting) from the robot's cell (never
// blocked) to the target's cell, skipped when the straight segment to the
// target crosses no blocked cell. Carrot() is the first route cell centre
// at least guide_carrot_m along the route, the target when the route is
// shorter, and nullopt when the target is blocked or unreachable.
// Buffers are reused between calls.

#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "core/geometry.h"
#include "core/scan.h"
#include "perception/costmap.h"
#include "planning/local/dwa/dwa_config.pb.h"

namespace aio {

class LocalGuide {
 public:
  explicit LocalGuide(const planning::DwaConfig& config) : config_(config) {}

  // `scan` may be null (static map only).
  std::optional<Vec2> Carrot(const Costmap& costmap, const Scan* scan,
                             const Pose2& robot, const Vec2& subgoal,
                             double inflation_m, double no_hit_margin_m);

  // Whether the last route bends around obstacles (no line of sight).
  bool detour() const { return route_.size() > 2; }

  // The last route's cell centres (robot first), for tests and plots.
  const std::vector<Vec2>& route() const { return route_; }

 private:
  void MarkBlocked(const Costmap& costmap, const Scan* scan, const Pose2& robot,
                   double inflation_m, double no_hit_margin_m);
  bool Search(int from, int to);
  // Whether the segment a-b crosses no blocked cell (sampled every half
  // cell; the robot's own cell counts as free).
  bool LineOfSight(const Vec2& a, const Vec2& b) const;

  planning::DwaConfig config_;
  // Grid geometry of the current call.
  double x0_ = 0.0, y0_ = 0.0, res_ = 0.15;
  int w_ = 0, h_ = 0;
  std::vector<uint8_t> blocked_;
  std::vector<float> g_;
  std::vector<int> parent_;
  std::vector<uint8_t> closed_;
  std::vector<std::pair<float, int>> heap_;
  std::vector<Vec2> route_;
};

}  // namespace aio
