#pragma once
// The fuzz targets (tests/fuzz/*_fuzz.cc) define the libFuzzer entry point
//   extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);
// and build two ways: with clang's libFuzzer (bazel build --config=fuzz:
// coverage-guided, libFuzzer's own main and flags), or, with the default
// toolchain, linked to fuzz_driver.cc: a seeded mutation harness over a
// corpus of the shipped files (see its usage line). Either way a crash,
// an escaped exception or a sanitizer report is a failure; the input that
// caused it is written to --crash_dir.

#include <cstddef>
#include <cstdint>
#include <string>

namespace aio {

// A scratch folder for targets whose parser reads files (created once).
const std::string& FuzzScratchDir();

// Writes `size` bytes to FuzzScratchDir()/name and returns the path.
std::string WriteFuzzFile(const std::string& name, const uint8_t* data, size_t size);

}  // namespace aio

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);
