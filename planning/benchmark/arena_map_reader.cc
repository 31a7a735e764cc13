#include "planning/benchmark/arena_map_reader.h"

#include <png.h>

#include <cmath>
#include <vector>

#include "absl/strings/str_cat.h"
#include "core/file_io.h"
#include "nlohmann/json.hpp"
#include "yaml-cpp/yaml.h"

namespace aio {
namespace {

// RGB pixels (row-major, top row first) of a PNG file.
absl::StatusOr<std::vector<uint8_t>> ReadPngRgb(const std::string& path,
                                                int* width, int* height) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, path.c_str())) {
    return absl::InvalidArgumentError(
        absl::StrCat(path, ": cannot read PNG: ", image.message));
  }
  image.format = PNG_FORMAT_RGB;
  std::vector<uint8_t> pixels(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, pixels.data(), 0, nullptr)) {
    png_image_free(&image);
    return absl::InvalidArgumentError(
        absl::StrCat(path, ": cannot decode PNG: ", image.message));
  }
  *width = static_cast<int>(image.width);
  *height = static_cast<int>(image.height);
  return pixels;
}

}  // namespace

absl::StatusOr<OccupancyGrid> ReadArenaMap(const std::string& yaml_path) {
  YAML::Node yaml;
  try {
    yaml = YAML::LoadFile(yaml_path);
  } catch (const std::exception& e) {
    return absl::NotFoundError(absl::StrCat(yaml_path, ": ", e.what()));
  }
  double resolution, occupied_thresh, free_thresh;
  std::string image_name;
  int negate = 0;
  std::vector<double> origin;
  try {
    image_name = yaml["image"].as<std::string>();
    resolution = yaml["resolution"].as<double>();
    origin = yaml["origin"].as<std::vector<double>>();
    negate = yaml["negate"] ? yaml["negate"].as<int>() : 0;
    occupied_thresh = yaml["occupied_thresh"].as<double>();
    free_thresh = yaml["free_thresh"].as<double>();
  } catch (const std::exception& e) {
    return absl::InvalidArgumentError(
        absl::StrCat(yaml_path, ": missing or bad field: ", e.what()));
  }
  if (!(resolution > 0.0) || origin.size() < 2 ||
      (origin.size() > 2 && origin[2] != 0.0)) {
    return absl::InvalidArgumentError(
        absl::StrCat(yaml_path, ": need resolution > 0 and origin [x, y, 0]"));
  }
  (void)occupied_thresh;  // unknown counts as occupied: free_thresh decides
  int w = 0, h = 0;
  const std::string image_path = JoinPath(DirName(yaml_path), image_name);
  auto pixels = ReadPngRgb(image_path, &w, &h);
  if (!pixels.ok()) return pixels.status();
  OccupancyGrid grid;
  grid.width = w;
  grid.height = h;
  grid.resolution_m = resolution;
  grid.origin_x_m = origin[0];
  grid.origin_y_m = origin[1];
  grid.occupied.assign(static_cast<size_t>(w) * h, 0);
  for (int row = 0; row < h; ++row) {
    for (int x = 0; x < w; ++x) {
      const uint8_t* px = &(*pixels)[3 * (static_cast<size_t>(row) * w + x)];
      const double mean = (px[0] + px[1] + px[2]) / 3.0;
      const double p = negate ? mean / 255.0 : (255.0 - mean) / 255.0;
      grid.occupied[grid.Index(x, h - 1 - row)] = p < free_thresh ? 0 : 1;
    }
  }
  return grid;
}

absl::StatusOr<ArenaStartGoal> ReadArenaStartGoal(
    const std::string& json_path) {
  auto text = ReadFileToString(json_path);
  if (!text.ok()) return text.status();
  try {
    const nlohmann::json j = nlohmann::json::parse(*text);
    ArenaStartGoal sg;
    sg.start = Pose2{j.at("robot_position").at(0).get<double>(),
                     j.at("robot_position").at(1).get<double>(), 0.0};
    sg.goal = Pose2{j.at("robot_goal").at(0).get<double>(),
                    j.at("robot_goal").at(1).get<double>(), 0.0};
    for (const auto& agent : j.at("pedsim_agents")) {
      sg.pedestrians.emplace_back(agent.at("pos").at(0).get<double>(),
                                  agent.at("pos").at(1).get<double>());
    }
    return sg;
  } catch (const std::exception& e) {
    return absl::InvalidArgumentError(absl::StrCat(json_path, ": ", e.what()));
  }
}

}  // namespace aio
