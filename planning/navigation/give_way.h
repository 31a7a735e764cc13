#pragma once
// GiveWay: waiting in a niche or a side room for people who come head-on
// through a passage too narrow to pass them in (GiveWayConfig).
//
// Every navigation update looks for *oncoming* people: on the global path
// ahead of the robot (within path_distance_m of it, at most lookahead_m of
// path ahead), walking towards the robot along it at min_approach_mps or
// more, with a stretch of path between robot and person whose free
// cross-section (across the path, wall to wall on the known map) is below
// pass_width_m for min_narrow_length_m on end (a corridor; in front of a
// door the local planner waits anyway, and the people's walk beyond it is
// not the robot's path). When there are any, it searches (Dijkstra on the known map
// within search_radius_m of path, keeping traverse_clearance_m from walls
// and from the people) for a *refuge*: a cell refuge_clearance_m from the
// walls and refuge_offset_m from every oncoming person's line of walk,
// which the robot reaches at speed_mps margin_s before any of them comes
// within refuge_offset_m of it. Of those it takes the one with the least
// way there plus straight-line distance on to the goal (so a niche ahead
// beats the room behind); when none is in time, the one with the most time
// to spare if it is short by at most margin_s; else none. While it holds a
// refuge the local planner is led there (Update() returns the way), and
// the robot waits there until nobody comes on along the path ahead any more
// (narrow stretch or not: beside the refuge the passage is wider by it);
// then the global path leads again. A person's walk is taken to be the path from them back
// to the robot, and straight on past it for search_radius_m. After max_wait_s it gives up until nobody is oncoming.
//
// The people are the navigation stack's obstacle list (what the local
// planners that assume known agents get).

#include <vector>

#include "absl/status/statusor.h"
#include "core/geometry.h"
#include "perception/costmap.h"
#include "planning/global/global_planner_config.pb.h"

namespace aio {

// Checks a GiveWayConfig; InvalidArgument names the field and value.
absl::Status CheckGiveWayConfig(const planning::GiveWayConfig& config);

class GiveWay {
 public:
  // `costmap` (the known map) is borrowed and must outlive this object.
  static absl::StatusOr<GiveWay> Create(const planning::GiveWayConfig& config,
                                        const Costmap* costmap);

  // New episode.
  void Reset();

  // One update: `path` is the global path (robot to goal, may be empty).
  // Returns the way from the robot to the refuge while giving way, null
  // otherwise. The pointer stays valid until the next Update() or Reset().
  const Path2* Update(double time_s, const Pose2& robot, const Path2& path,
                      const std::vector<DynamicObstacle>& people);

  bool giving_way() const { return state_ == State::kGivingWay; }
  // Where the robot waits (meaningful while giving_way()).
  const Vec2& refuge() const { return refuge_; }
  // Times this episode a refuge was taken.
  int num_give_ways() const { return num_give_ways_; }

  // A person coming towards the robot down a narrow stretch of the path.
  // They are taken to walk the path back to the robot and on past it, as
  // the path ran there (their own heading, extrapolated, strays from a
  // corridor within metres).
  struct Oncoming {
    std::vector<Vec2> walk;  // from the person, through the robot's place
    double speed = 0.0;
  };
  // The oncoming people; with require_narrow false also those whose way
  // to the robot is wide enough to pass them in.
  std::vector<Oncoming> FindOncoming(const Pose2& robot, const Path2& path,
                                     const std::vector<DynamicObstacle>& people,
                                     bool require_narrow = true) const;
  // Free width across direction `along` at `point`, wall to wall on the
  // known map, capped at pass_width_m (the off-map counts as wall).
  double CrossSection(const Vec2& point, const Vec2& along) const;

 private:
  enum class State { kWatching, kGivingWay, kGaveUp };

  GiveWay(const planning::GiveWayConfig& config, const Costmap* costmap)
      : config_(config), costmap_(costmap) {}

  // Fills way_ and refuge_; false when there is no refuge.
  bool FindRefuge(const Pose2& robot, const Vec2& goal,
                  const std::vector<Oncoming>& oncoming,
                  const std::vector<DynamicObstacle>& people);
  // Distance from `p` to `o`'s walk, and how far along the walk (m) its
  // nearest point is.
  static double OffsetFrom(const Oncoming& o, const Vec2& p, double* along = nullptr);

  planning::GiveWayConfig config_;
  const Costmap* costmap_;
  State state_ = State::kWatching;
  double since_s_ = 0.0;
  Vec2 refuge_ = Vec2::Zero();
  Path2 way_;
  int num_give_ways_ = 0;
};

}  // namespace aio
