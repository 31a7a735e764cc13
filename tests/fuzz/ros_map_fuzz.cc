// ROS map_server maps, read from files as users give them: an input that
// starts like an image (PNG signature, or P1-P6) is the image named by a
// valid YAML; anything else is the YAML, beside a valid image under the
// names the shipped YAMLs use.
#include <cstring>
#include <string>

#include "formats/ros_map.h"
#include "tests/fuzz/fuzz_driver.h"

namespace {

// A valid 4x3 PGM (ReadMapImage picks the decoder by content, not name).
const char kPgm[] = "P5\n4 3\n255\n\xff\x00\xff\x00\xff\xff\x00\x00\xff\xff\xff\xff";
const char kYaml[] = "image: map.pgm\nresolution: 0.1\norigin: [0.0, 0.0, 0.0]\n"
                     "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";

bool LooksLikeImage(const uint8_t* d, size_t n) {
  if (n >= 4 && std::memcmp(d, "\x89PNG", 4) == 0) return true;
  return n >= 2 && d[0] == 'P' && d[1] >= '1' && d[1] <= '6';
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto* pgm = reinterpret_cast<const uint8_t*>(kPgm);
  if (LooksLikeImage(data, size)) {
    aio::WriteFuzzFile("map.pgm", data, size);
    const std::string yaml = aio::WriteFuzzFile(
        "map.yaml", reinterpret_cast<const uint8_t*>(kYaml), sizeof(kYaml) - 1);
    aio::LoadRosMap(yaml).IgnoreError();
  } else {
    for (const char* name : {"map.pgm", "eval_indoor.png", "eval_outdoor.png"}) {
      aio::WriteFuzzFile(name, pgm, sizeof(kPgm) - 1);
    }
    aio::LoadRosMap(aio::WriteFuzzFile("map.yaml", data, size)).IgnoreError();
  }
  return 0;
}
