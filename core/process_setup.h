#pragma once
// Process set-up for every binary that runs planners or torch in a loop
// (TOOLCHAIN.md):
//  - glibc malloc keeps freed memory (M_MMAP_THRESHOLD 32 MB,
//    M_TRIM_THRESHOLD 1 GB, M_TOP_PAD 256 MB). TEB and MPC build and free a
//    Ceres problem at every call; by default glibc hands the freed heap top
//    back to the kernel and re-faults it at the next call (TEB closed loop:
//    44k page faults and 0.55 s of system time in a 2 s benchmark run
//    without it, 1.2k and 0.12 s with it); torch timings swing 3-4x.
//  - OPENBLAS_NUM_THREADS=1 (and OMP_NUM_THREADS=1 unless set): otherwise
//    OpenBLAS's pthread pool spins (sched_yield) on the other core after
//    every call. OpenBLAS reads it when the library loads, before main(), so
//    when it is unset the process re-executes itself once with it set.
// Call first thing in main(). Returns only in the configured process.

namespace aio {

void ConfigureProcess(int argc, char** argv);

}  // namespace aio
