#pragma once
// Grid queries shared by the global planners. Cells are linear indices
// (Costmap::grid().Index(cx, cy)); neighbours are 8-connected.

#include <vector>

#include "perception/costmap.h"

namespace aio {

// The shortest (metric) chain of cells from `cell` through lethal but
// non-occupied cells to the nearest non-lethal cell, both ends included;
// {cell} when `cell` is not lethal; empty when `cell` is occupied, out of
// the map, or no non-lethal cell can be reached that way.
std::vector<int> EscapeLethalBand(const Costmap& costmap, int cell);

// Whether cell `to` can be reached from cell `from` through non-lethal
// cells (8-connected, corners may be cut). Every continuous path through
// non-lethal space moves between edge- or corner-adjacent cells, so false
// proves that no collision-free path exists.
bool NonLethalConnected(const Costmap& costmap, int from, int to);

}  // namespace aio
