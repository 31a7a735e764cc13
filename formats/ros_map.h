#pragma once
// Loads a ROS map_server map: a YAML file naming an image (PNG via libpng,
// PGM/PPM via stb_image; relative to the YAML's folder), `resolution`
// (m/pixel), `origin` [x, y, yaw] (yaw must be 0), `negate`,
// `occupied_thresh` and `free_thresh`.
//
// Occupancy p = (255 - pixel) / 255, or pixel / 255 with negate: 1; colour
// pixels use the mean of their R, G, B channels (alpha is ignored). A cell is
// free only when p < free_thresh; p > occupied_thresh is an obstacle and the
// unknown band in between counts as occupied too (the robot must not plan
// through it) unless RosMapOptions::unknown_is_occupied is false. The image's
// top row is the largest y: row 0 of the returned grid is the image's bottom
// row.
//
// Errors (InvalidArgument / NotFound) name the YAML file and the field, or
// the image file and what is wrong with it.

#include <cstdint>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "core/occupancy_grid.h"

namespace aio {

struct RosMapOptions {
  bool unknown_is_occupied = true;  // false: only p > occupied_thresh blocks
};

absl::StatusOr<OccupancyGrid> LoadRosMap(const std::string& yaml_path);
absl::StatusOr<OccupancyGrid> LoadRosMap(const std::string& yaml_path,
                                         const RosMapOptions& options);

// A decoded 8-bit image, row 0 at the top, `channels` bytes per pixel.
struct MapImage {
  int width = 0;
  int height = 0;
  int channels = 0;
  std::vector<uint8_t> pixels;
};

// PNG (by signature) through libpng, anything else through stb_image.
absl::StatusOr<MapImage> ReadMapImage(const std::string& path);

}  // namespace aio
