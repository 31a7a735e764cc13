#include "formats/ros_map.h"

#include <png.h>
#include <stb/stb_image.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>

#include "absl/strings/str_cat.h"
#include "core/file_io.h"
#include "core/status_macros.h"

namespace aio {
namespace {

struct MapYaml {
  std::string image;
  double resolution = 0.0;
  double origin_x = 0.0, origin_y = 0.0, origin_yaw = 0.0;
  bool negate = false;
  double occupied_thresh = 0.65;
  double free_thresh = 0.196;
};

absl::Status FieldError(const std::string& file, const std::string& field,
                        const std::string& why) {
  return absl::InvalidArgumentError(
      absl::StrCat(file, ": field '", field, "': ", why));
}

absl::StatusOr<double> RequiredNumber(const YAML::Node& root,
                                      const std::string& file,
                                      const std::string& field) {
  const YAML::Node node = root[field];
  if (!node) return FieldError(file, field, "missing");
  try {
    return node.as<double>();
  } catch (const YAML::Exception&) {
    return FieldError(file, field, "not a number");
  }
}

absl::StatusOr<MapYaml> ParseMapYaml(const std::string& file) {
  ASSIGN_OR_RETURN(const std::string text, ReadFileToString(file));
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    return absl::InvalidArgumentError(
        absl::StrCat(file, ": YAML syntax error: ", e.what()));
  }
  if (!root.IsMap()) {
    return absl::InvalidArgumentError(
        absl::StrCat(file, ": expected a YAML mapping at top level"));
  }
  MapYaml m;
  if (!root["image"] || !root["image"].IsScalar()) {
    return FieldError(file, "image", "missing or not a string");
  }
  m.image = root["image"].as<std::string>();
  ASSIGN_OR_RETURN(m.resolution, RequiredNumber(root, file, "resolution"));
  if (!(m.resolution > 0.0))
    return FieldError(file, "resolution", "must be > 0");
  ASSIGN_OR_RETURN(m.occupied_thresh,
                   RequiredNumber(root, file, "occupied_thresh"));
  ASSIGN_OR_RETURN(m.free_thresh, RequiredNumber(root, file, "free_thresh"));
  if (!(m.free_thresh >= 0.0 && m.free_thresh <= m.occupied_thresh &&
        m.occupied_thresh <= 1.0)) {
    return FieldError(file, "free_thresh",
                      "need 0 <= free_thresh <= occupied_thresh <= 1");
  }
  const YAML::Node origin = root["origin"];
  if (!origin || !origin.IsSequence() || origin.size() < 2 ||
      origin.size() > 3) {
    return FieldError(file, "origin", "missing or not [x, y, yaw]");
  }
  try {
    m.origin_x = origin[0].as<double>();
    m.origin_y = origin[1].as<double>();
    if (origin.size() == 3) m.origin_yaw = origin[2].as<double>();
    if (root["negate"]) m.negate = root["negate"].as<int>() != 0;
  } catch (const YAML::Exception&) {
    return FieldError(file, root["negate"] ? "origin/negate" : "origin",
                      "not a number");
  }
  if (std::abs(m.origin_yaw) > 1e-9) {
    return FieldError(file, "origin", "rotated maps (yaw != 0) unsupported");
  }
  return m;
}

bool HasPngSignature(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) return false;
  unsigned char sig[8] = {0};
  const size_t n = std::fread(sig, 1, 8, f);
  std::fclose(f);
  return n == 8 && png_sig_cmp(sig, 0, 8) == 0;
}

absl::StatusOr<MapImage> ReadPng(const std::string& path) {
  png_image image;
  std::memset(&image, 0, sizeof(image));
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, path.c_str())) {
    return absl::InvalidArgumentError(
        absl::StrCat(path, ": corrupt PNG: ", image.message));
  }
  // RGBA keeps colour values unassociated with alpha (no compositing).
  image.format = PNG_FORMAT_RGBA;
  MapImage out;
  out.width = static_cast<int>(image.width);
  out.height = static_cast<int>(image.height);
  out.channels = 4;
  out.pixels.resize(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, out.pixels.data(), 0, nullptr)) {
    const std::string msg = image.message;
    png_image_free(&image);
    return absl::InvalidArgumentError(
        absl::StrCat(path, ": corrupt PNG: ", msg));
  }
  return out;
}

// stb_image accepts PNM files whose pixel data is cut short (it leaves the
// missing pixels undefined): reject files smaller than their declared pixel
// payload plus the shortest possible header ("P5 1 1 255" = 11 bytes).
absl::Status CheckNotTruncated(const std::string& path) {
  int w = 0, h = 0, n = 0;
  if (!stbi_info(path.c_str(), &w, &h, &n)) return absl::OkStatus();
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) return absl::NotFoundError(path + ": cannot open image");
  std::fseek(f, 0, SEEK_END);
  const long size = std::ftell(f);
  std::fclose(f);
  const long bytes_per_channel = stbi_is_16_bit(path.c_str()) ? 2 : 1;
  const long payload = static_cast<long>(w) * h * n * bytes_per_channel;
  if (size < payload + 11) {
    return absl::InvalidArgumentError(
        absl::StrCat(path, ": image truncated: ", size, " bytes for ", w, " x ",
                     h, " x ", n, " pixels"));
  }
  return absl::OkStatus();
}

absl::StatusOr<MapImage> ReadWithStb(const std::string& path) {
  const absl::Status whole = CheckNotTruncated(path);
  if (!whole.ok()) return whole;
  int w = 0, h = 0, n = 0;
  std::unique_ptr<unsigned char, void (*)(void*)> data(
      stbi_load(path.c_str(), &w, &h, &n, 0), &stbi_image_free);
  if (data == nullptr) {
    return absl::InvalidArgumentError(
        absl::StrCat(path, ": cannot decode image: ", stbi_failure_reason()));
  }
  MapImage out;
  out.width = w;
  out.height = h;
  out.channels = n;
  out.pixels.assign(data.get(), data.get() + static_cast<size_t>(w) * h * n);
  return out;
}

}  // namespace

absl::StatusOr<MapImage> ReadMapImage(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) {
    return absl::NotFoundError(absl::StrCat(path, ": cannot open image"));
  }
  std::fclose(f);
  ASSIGN_OR_RETURN(MapImage image,
                   HasPngSignature(path) ? ReadPng(path) : ReadWithStb(path));
  if (image.width <= 0 || image.height <= 0) {
    return absl::InvalidArgumentError(absl::StrCat(path, ": empty image"));
  }
  return image;
}

absl::StatusOr<OccupancyGrid> LoadRosMap(const std::string& yaml_path) {
  return LoadRosMap(yaml_path, RosMapOptions());
}

absl::StatusOr<OccupancyGrid> LoadRosMap(const std::string& yaml_path,
                                         const RosMapOptions& options) {
  const std::string file = ResolveInputPath(yaml_path);
  ASSIGN_OR_RETURN(const MapYaml m, ParseMapYaml(file));
  const std::string image_path = m.image.empty() || m.image[0] == '/'
                                     ? m.image
                                     : JoinPath(DirName(file), m.image);
  auto image = ReadMapImage(image_path);
  if (!image.ok()) {
    return absl::Status(
        image.status().code(),
        absl::StrCat(file, ": field 'image': ", image.status().message()));
  }
  OccupancyGrid grid;
  grid.width = image->width;
  grid.height = image->height;
  grid.resolution_m = m.resolution;
  grid.origin_x_m = m.origin_x;
  grid.origin_y_m = m.origin_y;
  grid.occupied.assign(static_cast<size_t>(grid.width) * grid.height, 0);
  // Alpha (2 or 4 channels) is ignored: average the colour channels only.
  const int colour = image->channels >= 3 ? 3 : 1;
  for (int row = 0; row < image->height; ++row) {
    const int cy = image->height - 1 - row;
    for (int cx = 0; cx < image->width; ++cx) {
      const uint8_t* px =
          &image->pixels[(static_cast<size_t>(row) * image->width + cx) *
                         image->channels];
      int sum = 0;
      for (int c = 0; c < colour; ++c) sum += px[c];
      const double value = static_cast<double>(sum) / colour;
      const double p = m.negate ? value / 255.0 : (255.0 - value) / 255.0;
      const bool occupied = options.unknown_is_occupied ? !(p < m.free_thresh)
                                                        : p > m.occupied_thresh;
      grid.occupied[grid.Index(cx, cy)] = occupied ? 1 : 0;
    }
  }
  return grid;
}

}  // namespace aio
