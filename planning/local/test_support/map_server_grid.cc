#include "planning/local/test_support/map_server_grid.h"

#include <png.h>
#include <yaml-cpp/yaml.h>

#include <cstring>
#include <vector>

#include "absl/strings/str_cat.h"
#include "core/file_io.h"

namespace aio {
namespace test_support {

absl::StatusOr<OccupancyGrid> LoadPngGrid(const std::string& png_path,
                                          double resolution_m,
                                          double origin_x_m, double origin_y_m,
                                          bool negate, double occupied_thresh) {
  if (!(resolution_m > 0.0)) {
    return absl::InvalidArgumentError(absl::StrCat(
        png_path, ": resolution = ", resolution_m, ": must be > 0"));
  }
  png_image image;
  std::memset(&image, 0, sizeof(image));
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, png_path.c_str())) {
    return absl::NotFoundError(
        absl::StrCat(png_path, ": cannot decode PNG: ", image.message));
  }
  image.format = PNG_FORMAT_GRAY;
  std::vector<uint8_t> pixels(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, pixels.data(), 0, nullptr)) {
    png_image_free(&image);
    return absl::InvalidArgumentError(
        absl::StrCat(png_path, ": cannot decode PNG: ", image.message));
  }
  OccupancyGrid grid;
  grid.width = static_cast<int>(image.width);
  grid.height = static_cast<int>(image.height);
  grid.resolution_m = resolution_m;
  grid.origin_x_m = origin_x_m;
  grid.origin_y_m = origin_y_m;
  grid.occupied.assign(static_cast<size_t>(grid.width) * grid.height, 0);
  for (int row = 0; row < grid.height; ++row) {
    const int cy = grid.height - 1 - row;  // top row is the largest y
    for (int cx = 0; cx < grid.width; ++cx) {
      const double pixel = pixels[static_cast<size_t>(row) * grid.width + cx];
      const double p = negate ? pixel / 255.0 : (255.0 - pixel) / 255.0;
      grid.occupied[grid.Index(cx, cy)] = p > occupied_thresh ? 1 : 0;
    }
  }
  return grid;
}

absl::StatusOr<OccupancyGrid> LoadMapServerGrid(const std::string& yaml_path) {
  const std::string path = ResolveInputPath(yaml_path);
  YAML::Node node;
  try {
    node = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    return absl::NotFoundError(absl::StrCat(path, ": ", e.what()));
  }
  for (const char* key : {"image", "resolution", "origin"}) {
    if (!node[key]) {
      return absl::InvalidArgumentError(
          absl::StrCat(path, ": missing key '", key, "'"));
    }
  }
  try {
    const std::string dir = DirName(path);
    std::string image = node["image"].as<std::string>();
    if (!image.empty() && image[0] != '/') image = JoinPath(dir, image);
    const YAML::Node origin = node["origin"];
    if (!origin.IsSequence() || origin.size() < 2) {
      return absl::InvalidArgumentError(
          absl::StrCat(path, ": 'origin' must be [x, y, yaw]"));
    }
    const bool negate = node["negate"] && node["negate"].as<int>() != 0;
    const double thresh =
        node["occupied_thresh"] ? node["occupied_thresh"].as<double>() : 0.65;
    return LoadPngGrid(image, node["resolution"].as<double>(),
                       origin[0].as<double>(), origin[1].as<double>(), negate,
                       thresh);
  } catch (const YAML::Exception& e) {
    return absl::InvalidArgumentError(absl::StrCat(path, ": ", e.what()));
  }
}

}  // namespace test_support
}  // namespace aio
