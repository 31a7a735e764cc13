#pragma once
// Learning of persistent blockages for the global planner: the navigation
// stack feeds every dynamic scan (the returns the known map does not
// explain); a cell (BlockageConfig.cell_m) that keeps returns for
// persist_s (no break longer than gap_s) becomes blocked and is added to
// the costmap the global planner plans on, until nothing has been seen in
// it for forget_s. A person standing in a corridor thus turns the plan
// round them (or out of the dead end they close), while people walking by
// never stay long enough in one cell to count. Cells within
// goal_keep_clear_m of the goal are never blocked (the goal stays
// plannable); returns within min_wall_distance_m of a known obstacle are
// ignored.
//
// Besides the learned cells it holds discs closed by the stuck recovery
// (RecoveryConfig): each stays in the costmap until its expiry time.
//
// The blocked costmap is shared (immutable once made), so that copies of
// the memory (look-ahead rollouts) are cheap.

#include <cstdint>
#include <memory>
#include <unordered_map>
#include <vector>

#include "absl/status/statusor.h"
#include "core/geometry.h"
#include "core/scan.h"
#include "perception/costmap.h"
#include "perception/perception_config.pb.h"
#include "planning/global/global_planner_config.pb.h"

namespace aio {

// Checks a BlockageConfig; InvalidArgument names the field and value.
absl::Status CheckBlockageConfig(const planning::BlockageConfig& config);

class BlockageMemory {
 public:
  // `base` is borrowed and must outlive the memory; `config` must have
  // passed CheckBlockageConfig. With learn false the scans are not learned
  // from (only the recovery's discs block).
  BlockageMemory(const planning::BlockageConfig& config, const Costmap* base,
                 const perception::PerceptionConfig& perception, bool learn = true);

  // New episode.
  void Reset(const Vec2& goal);

  // Feeds one dynamic scan (robot frame, beams beyond range_max mean "no
  // dynamic return") taken from `pose`. Returns true when the set of
  // blocked cells changed (the costmap was remade).
  // Also expires the discs whose time has come.
  bool Update(double time_s, const Pose2& pose, const Scan& dynamic_scan);

  // Closes a disc of `radius_m` round `centre` until sim time `until_s`.
  void AddDisc(const Vec2& centre, double radius_m, double until_s);
  // Opens the disc added last (no-op when there is none).
  void DropNewestDisc();
  int num_discs() const { return static_cast<int>(discs_.size()); }

  // The base costmap with the blocked cells occupied (the base itself while
  // none is blocked).
  const Costmap& costmap() const { return blocked_ ? *blocked_ : *base_; }
  int num_blocked() const { return num_blocked_; }

 private:
  struct Cell {
    double first_seen_s = 0.0;  // start of the current unbroken presence
    double last_seen_s = 0.0;
    bool blocked = false;
  };
  // A cell's (cx, cy) packed into one key, and back.
  static int64_t Key(int cx, int cy) {
    return (static_cast<int64_t>(cx) << 32) | static_cast<uint32_t>(cy);
  }
  static void Unpack(int64_t key, int* cx, int* cy) {
    *cx = static_cast<int>(key >> 32);
    *cy = static_cast<int>(static_cast<int32_t>(key & 0xffffffff));
  }
  void Rebuild();

  struct Disc {
    Vec2 centre;
    double radius_m;
    double until_s;
  };

  planning::BlockageConfig config_;
  const Costmap* base_;
  perception::PerceptionConfig perception_;
  bool learn_;
  std::vector<Disc> discs_;  // oldest first
  Vec2 goal_ = Vec2::Zero();
  std::unordered_map<int64_t, Cell> cells_;
  int num_blocked_ = 0;
  std::shared_ptr<const Costmap> blocked_;
};

}  // namespace aio
