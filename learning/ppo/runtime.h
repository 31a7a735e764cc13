#pragma once
// Process set-up for torch binaries (TOOLCHAIN.md, libtorch section):
//  - glibc malloc keeps freed memory (M_MMAP_THRESHOLD 32 MB, M_TRIM_THRESHOLD
//    1 GB, M_TOP_PAD 256 MB); without it torch timings swing 3-4x;
//  - OPENBLAS_NUM_THREADS=1 (and OMP_NUM_THREADS=1 unless set): OpenBLAS
//    reads it when the library loads, before main(), so when it is unset the
//    process re-executes itself once with it set.
// Call first thing in main(). Returns only in the configured process.

namespace aio {

void ConfigureTorchProcess(int argc, char** argv);

}  // namespace aio
