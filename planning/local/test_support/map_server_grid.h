#pragma once
// Loads a ROS map_server map (YAML + 8-bit PNG) into an OccupancyGrid, for
// test inputs and benchmarks. Follows the map_server convention: occupancy
// p = (255 - pixel) / 255 (pixel / 255 when negate: 1); p > occupied_thresh
// is an obstacle; the image's top row is the largest y.
//
// Errors: NotFound when a file cannot be read, InvalidArgument naming the
// file and key when the YAML lacks a field or the PNG cannot be decoded.

#include <string>

#include "absl/status/statusor.h"
#include "core/occupancy_grid.h"

namespace aio {
namespace test_support {

// `yaml_path` is resolved with ResolveInputPath (runfiles, then the user's
// working directory); the image path inside is relative to the YAML.
absl::StatusOr<OccupancyGrid> LoadMapServerGrid(const std::string& yaml_path);

// Decodes `png_path` as 8-bit grey and thresholds it (no YAML).
absl::StatusOr<OccupancyGrid> LoadPngGrid(const std::string& png_path,
                                          double resolution_m,
                                          double origin_x_m, double origin_y_m,
                                          bool negate, double occupied_thresh);

}  // namespace test_support
}  // namespace aio
