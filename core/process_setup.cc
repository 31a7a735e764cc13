#include "core/process_setup.h"

#include <malloc.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>

namespace aio {

void ConfigureProcess(int argc, char** argv) {
  (void)argc;
  if (std::getenv("OPENBLAS_NUM_THREADS") == nullptr) {
    setenv("OPENBLAS_NUM_THREADS", "1", 1);
    if (std::getenv("OMP_NUM_THREADS") == nullptr)
      setenv("OMP_NUM_THREADS", "1", 1);
    execv("/proc/self/exe", argv);
    std::perror(
        "execv /proc/self/exe (continuing without OPENBLAS_NUM_THREADS)");
  }
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  mallopt(M_TOP_PAD, 256 << 20);
}

}  // namespace aio
