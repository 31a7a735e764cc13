#pragma once
// DoorWait: waiting beside a door, off their way, for the people about to
// come through it or go through it (DoorWaitConfig).
//
// A door is a short stretch of the global path ahead whose free passage
// (the shortest chord through the point, wall to wall, over eight
// directions) is below door_width_m -- at most max_door_length_m long; a
// longer one is a corridor, give_way's case. A door fits one person: the
// robot's way through it runs along the line of anyone who walks through
// it, so they must not meet there. Every update finds the first door within
// lookahead_m and the people in the robot's way through it (door_wait's
// proto comment says who counts). While there are any and the robot is
// more than commit_m short of the door, it is led to a spot on its side of
// the door off their lines of walk, and waits; when nobody is in the way
// it goes on; before that door only someone catching it up stops it again.
// A person going the robot's way through the door stops being in the way
// once they are follow_gap_m ahead of it: the robot follows them through,
// the one time a door is sure to be free of them. Once through
// (kSpotBeforeDoorM past its middle), if it stands in the way of anyone
// walking through the door, it is led to a spot past the door off their
// lines (nearest the goal counting the way there) -- a door's mouth is
// where its users walk.
//
// The people are the navigation stack's obstacle list.

#include <optional>
#include <vector>

#include "absl/status/statusor.h"
#include "core/geometry.h"
#include "perception/costmap.h"
#include "planning/global/global_planner_config.pb.h"

namespace aio {

// Checks a DoorWaitConfig; InvalidArgument names the field and value.
absl::Status CheckDoorWaitConfig(const planning::DoorWaitConfig& config);

class DoorWait {
 public:
  // `costmap` (the known map) is borrowed and must outlive this object.
  static absl::StatusOr<DoorWait> Create(const planning::DoorWaitConfig& config,
                                         const Costmap* costmap);

  // New episode.
  void Reset();

  // One update: `path` is the global path (robot to goal, may be empty).
  // Returns the way from the robot to the waiting spot while waiting, null
  // otherwise. The pointer stays valid until the next Update() or Reset().
  const Path2* Update(double time_s, const Pose2& robot, const Path2& path,
                      const std::vector<DynamicObstacle>& people);

  bool waiting() const { return state_ == State::kWaiting; }
  // Where the robot waits (meaningful while waiting()).
  const Vec2& spot() const { return spot_; }
  // Times this episode the robot stopped to wait at a door.
  int num_waits() const { return num_waits_; }
  // Times it was led off the way of a door's users once through.
  int num_clears() const { return num_clears_; }
  bool clearing() const { return state_ == State::kClearing; }

  struct Door {
    Vec2 middle = Vec2::Zero();  // the narrowest point on the path
    Vec2 along = Vec2::UnitX();  // the path's direction there
    double ahead_m = 0.0;        // path length from the robot to the door's start
  };
  // The first door within lookahead_m of path ahead of the robot (ahead_m
  // 0 when the robot is in it), if any.
  std::optional<Door> FindDoor(const Pose2& robot, const Path2& path) const;
  // The narrowest chord through `point` over eight directions, capped at
  // door_width_m.
  double Passage(const Vec2& point) const;
  // The people in the robot's way through `door`; with catching_up_only
  // only those going its way who would catch it up in it.
  std::vector<DynamicObstacle> InTheWay(const Door& door, const Vec2& robot,
                                        const std::vector<DynamicObstacle>& people,
                                        bool catching_up_only = false) const;
  // The people walking through the door whose middle is `middle` (either
  // way, any time within lane_reach_m of it).
  std::vector<DynamicObstacle> Users(const Vec2& middle,
                                     const std::vector<DynamicObstacle>& people) const;

 private:
  // kGoing: released from a wait, on the way through that door; only
  // someone catching it up stops it again (turning back for someone who
  // comes is what loses the chance the wait was for). kClearing: through
  // a door, led off the way of the people who use it.
  enum class State { kWatching, kWaiting, kGoing, kClearing, kGaveUp };

  DoorWait(const planning::DoorWaitConfig& config, const Costmap* costmap)
      : config_(config), costmap_(costmap) {}

  // Whether `p` walks (min_speed_mps or more) on a line that passes within
  // lane_width_m of `middle`, lane_reach_m along it; fills their heading and
  // their way (m) to `middle` along it.
  bool WalksThrough(const Vec2& middle, const DynamicObstacle& p, Vec2* heading,
                    double* ahead) const;
  // Whether `p` keeps clear_offset_m from the lines of walk of `in_the_way`.
  bool OffTheirWay(const Vec2& p, const std::vector<DynamicObstacle>& in_the_way) const;
  // Fills way_ and spot_ with a spot off the way of `in_the_way`: on the
  // robot's side of `door`, nearest the door counting the way there; with
  // `goal`, past the door, nearest the goal counting the way. False when
  // there is none.
  bool FindSpot(const Pose2& robot, const Door& door,
                const std::vector<DynamicObstacle>& in_the_way,
                const std::vector<DynamicObstacle>& people, const Vec2* goal = nullptr);

  planning::DoorWaitConfig config_;
  const Costmap* costmap_;
  State state_ = State::kWatching;
  double since_s_ = 0.0;
  Vec2 spot_ = Vec2::Zero();
  Vec2 door_ = Vec2::Zero();  // the door waited at or cleared
  std::optional<Door> passing_;  // the door being passed, until through
  int num_clears_ = 0;
  Path2 way_;
  int num_waits_ = 0;
};

}  // namespace aio
