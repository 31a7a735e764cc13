#pragma once
// Helpers the navigation behaviours share (give_way.h, door_wait.h): where
// the robot is on its global path, how wide the free passage is across the
// path at a point, and the ways a robot can drive from a cell to its
// neighbourhood on the known map.

#include <vector>

#include "core/geometry.h"
#include "perception/costmap.h"

namespace aio {

// Arclength (m) of the path at each of its vertices.
std::vector<double> Arclengths(const Path2& path);

// The point of segment a-b nearest to p, as the fraction along it.
double ProjectOnSegment(const Vec2& a, const Vec2& b, const Vec2& p);

// The point of `path` nearest `p`: its segment, arclength and distance.
struct PathPlace {
  int segment = 0;
  double s = 0.0;
  double distance = 0.0;
};
// `path` has at least two vertices; `s` are its Arclengths().
PathPlace NearestPlace(const Path2& path, const std::vector<double>& s, const Vec2& p);

// Free width across direction `along` at `point`, wall to wall on `grid`,
// capped at `cap_m` (off the map counts as wall).
double PassageWidth(const OccupancyGrid& grid, const Vec2& point, const Vec2& along,
                    double cap_m);

// Dijkstra over the known map from the cell of `from`, 8-connected, through
// cells that keep `clearance_m` from the map's obstacles and from the
// people's edges, up to `radius_m` of way. The cells come out in the order
// Dijkstra settles them (the start first), each with its way length.
class WayTree {
 public:
  struct Cell {
    int key = 0;
    Vec2 centre = Vec2::Zero();
    double way_m = 0.0;
    double wall_m = 0.0;  // to the nearest known obstacle; -1 off the map
  };

  WayTree(const Costmap& costmap, const Vec2& from, double radius_m, double clearance_m,
          const std::vector<DynamicObstacle>& people);

  const std::vector<Cell>& cells() const { return settled_; }
  // The way from `from` to the cell `key`: `from` first, each vertex facing
  // the way it came.
  Path2 WayTo(const Pose2& from, int key) const;

 private:
  Vec2 Centre(int key) const;

  const OccupancyGrid* grid_;
  int x0_ = 0, y0_ = 0, side_ = 1;
  std::vector<int> parent_;
  std::vector<Cell> settled_;
};

}  // namespace aio
