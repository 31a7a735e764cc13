#include "formats/ros_map.h"

#include <gtest/gtest.h>
#include <png.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

namespace aio {
namespace {

std::string TmpDir() {
  const char* d = std::getenv("TEST_TMPDIR");
  return d != nullptr ? d : "/tmp";
}

std::string WriteText(const std::string& name, const std::string& text) {
  const std::string path = TmpDir() + "/" + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

// Binary PGM (P5), rows top first.
void WritePgm(const std::string& path, int w, int h,
              const std::vector<uint8_t>& px) {
  std::ofstream f(path, std::ios::binary);
  f << "P5\n" << w << " " << h << "\n255\n";
  f.write(reinterpret_cast<const char*>(px.data()), px.size());
}

void WritePng(const std::string& path, int w, int h, int channels,
              const std::vector<uint8_t>& px) {
  png_image image;
  std::memset(&image, 0, sizeof(image));
  image.version = PNG_IMAGE_VERSION;
  image.width = w;
  image.height = h;
  image.format = channels == 3 ? PNG_FORMAT_RGB : PNG_FORMAT_GRAY;
  ASSERT_TRUE(
      png_image_write_to_file(&image, path.c_str(), 0, px.data(), 0, nullptr))
      << image.message;
}

std::string Yaml(const std::string& image, const std::string& extra = "") {
  return "image: " + image +
         "\nresolution: 0.5\norigin: [-1.0, 2.0, 0.0]\nnegate: 0\n"
         "occupied_thresh: 0.65\nfree_thresh: 0.196\n" +
         extra;
}

TEST(RosMapLoaderTest, PgmHonoursResolutionOriginThresholdsAndFlip) {
  // 3 x 2 image, rows top first: black (occupied), white (free), grey
  // 140 -> p = 0.45 (unknown: occupied), 230 -> p = 0.098 (free).
  WritePgm(TmpDir() + "/a.pgm", 3, 2, {0, 255, 140, 230, 255, 0});
  const std::string yaml = WriteText("a.yaml", Yaml("a.pgm"));
  auto grid = LoadRosMap(yaml);
  ASSERT_TRUE(grid.ok()) << grid.status();
  EXPECT_EQ(grid->width, 3);
  EXPECT_EQ(grid->height, 2);
  EXPECT_DOUBLE_EQ(grid->resolution_m, 0.5);
  EXPECT_DOUBLE_EQ(grid->origin_x_m, -1.0);
  EXPECT_DOUBLE_EQ(grid->origin_y_m, 2.0);
  // Row 0 of the grid is the image's bottom row: 230, 255, 0.
  EXPECT_FALSE(grid->Occupied(0, 0));
  EXPECT_FALSE(grid->Occupied(1, 0));
  EXPECT_TRUE(grid->Occupied(2, 0));
  EXPECT_TRUE(grid->Occupied(0, 1));
  EXPECT_FALSE(grid->Occupied(1, 1));
  EXPECT_TRUE(grid->Occupied(2, 1));  // unknown band counts as occupied
  // World coordinates: cell (0, 1) spans x [-1, -0.5], y [2.5, 3].
  EXPECT_TRUE(grid->OccupiedAt(-0.75, 2.75));
  EXPECT_FALSE(grid->OccupiedAt(-0.25, 2.75));
  // With unknown treated as free only p > occupied_thresh blocks.
  auto lenient = LoadRosMap(yaml, RosMapOptions{false});
  ASSERT_TRUE(lenient.ok());
  EXPECT_FALSE(lenient->Occupied(2, 1));
  EXPECT_TRUE(lenient->Occupied(0, 1));
}

TEST(RosMapLoaderTest, NegateAndThresholdsChangeTheResult) {
  WritePgm(TmpDir() + "/n.pgm", 2, 1, {0, 255});
  auto neg = LoadRosMap(WriteText("n.yaml",
                                  "image: n.pgm\nresolution: 1\n"
                                  "origin: [0, 0, 0]\nnegate: 1\n"
                                  "occupied_thresh: 0.65\n"
                                  "free_thresh: 0.196\n"));
  ASSERT_TRUE(neg.ok()) << neg.status();
  EXPECT_FALSE(neg->Occupied(0, 0));  // black is free when negated
  EXPECT_TRUE(neg->Occupied(1, 0));
  WritePgm(TmpDir() + "/t.pgm", 1, 1, {140});  // p = 0.45
  auto loose = LoadRosMap(WriteText("t.yaml",
                                    "image: t.pgm\nresolution: 1\n"
                                    "origin: [0, 0, 0]\nnegate: 0\n"
                                    "occupied_thresh: 0.9\n"
                                    "free_thresh: 0.5\n"));
  ASSERT_TRUE(loose.ok());
  EXPECT_FALSE(loose->Occupied(0, 0));  // 0.45 < free_thresh 0.5
}

TEST(RosMapLoaderTest, RgbPngAveragesChannels) {
  // (255, 255, 0) averages to 170 -> p = 0.33: unknown -> occupied;
  // (255, 255, 200) -> 236.7 -> p = 0.07: free.
  WritePng(TmpDir() + "/c.png", 2, 1, 3, {255, 255, 0, 255, 255, 200});
  auto grid = LoadRosMap(WriteText("c.yaml", Yaml("c.png")));
  ASSERT_TRUE(grid.ok()) << grid.status();
  EXPECT_TRUE(grid->Occupied(0, 0));
  EXPECT_FALSE(grid->Occupied(1, 0));
  WritePng(TmpDir() + "/g.png", 2, 2, 1, {0, 255, 255, 255});
  auto gray = LoadRosMap(WriteText("g.yaml", Yaml("g.png")));
  ASSERT_TRUE(gray.ok()) << gray.status();
  EXPECT_TRUE(gray->Occupied(0, 1));  // top-left pixel is row 1
  EXPECT_FALSE(gray->Occupied(0, 0));
}

TEST(RosMapLoaderTest, ArenaMapsLoad) {
  for (const char* name : {"eval_indoor", "eval_outdoor"}) {
    auto grid =
        LoadRosMap(std::string("data/arena_eval/maps/") + name + "/map.yaml");
    ASSERT_TRUE(grid.ok()) << grid.status();
    EXPECT_EQ(grid->width, 101);
    EXPECT_EQ(grid->height, 101);
    EXPECT_DOUBLE_EQ(grid->resolution_m, 0.3);
    int occupied = 0;
    for (uint8_t c : grid->occupied) occupied += c;
    EXPECT_GT(occupied, 300) << name;
    EXPECT_LT(occupied, 101 * 101 / 2) << name;
  }
}

void ExpectError(const absl::StatusOr<OccupancyGrid>& r,
                 const std::vector<std::string>& fragments) {
  ASSERT_FALSE(r.ok()) << "expected an error mentioning " << fragments[0];
  for (const std::string& f : fragments) {
    EXPECT_NE(r.status().message().find(f), std::string::npos)
        << "'" << f << "' not in: " << r.status();
  }
}

TEST(RosMapLoaderTest, MalformedInputsGiveClearErrors) {
  WritePgm(TmpDir() + "/ok.pgm", 1, 1, {255});
  ExpectError(
      LoadRosMap(WriteText("nores.yaml",
                           "image: ok.pgm\norigin: [0, 0, 0]\n"
                           "occupied_thresh: 0.65\nfree_thresh: 0.2\n")),
      {"nores.yaml", "resolution", "missing"});
  ExpectError(LoadRosMap(WriteText("badres.yaml",
                                   Yaml("ok.pgm").replace(
                                       Yaml("ok.pgm").find("0.5"), 3, "abc"))),
              {"badres.yaml", "resolution", "not a number"});
  ExpectError(LoadRosMap(WriteText("noimg.yaml", Yaml("missing.png"))),
              {"noimg.yaml", "image", "missing.png", "cannot open"});
  ExpectError(LoadRosMap(WriteText("syntax.yaml", "image: [unclosed\n")),
              {"syntax.yaml", "YAML"});
  ExpectError(
      LoadRosMap(WriteText("origin.yaml",
                           "image: ok.pgm\nresolution: 1\norigin: 3\n"
                           "occupied_thresh: 0.65\nfree_thresh: 0.2\n")),
      {"origin.yaml", "origin"});
  ExpectError(LoadRosMap(TmpDir() + "/does_not_exist.yaml"),
              {"does_not_exist.yaml"});
  // A file with a PNG signature and garbage after it.
  WriteText("corrupt.png", std::string("\x89PNG\r\n\x1a\n", 8) + "garbage!!");
  ExpectError(LoadRosMap(WriteText("corrupt.yaml", Yaml("corrupt.png"))),
              {"corrupt.yaml", "corrupt.png", "corrupt PNG"});
  WriteText("junk.pgm", "P5\n4 4\n255\nxy");  // truncated pixel data
  ExpectError(LoadRosMap(WriteText("junk.yaml", Yaml("junk.pgm"))),
              {"junk.yaml", "junk.pgm"});
}

}  // namespace
}  // namespace aio
