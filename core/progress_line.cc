#include "core/progress_line.h"

#include <unistd.h>

#include <cstdio>

namespace aio {

ProgressLine::ProgressLine(double log_every_s)
    : terminal_(isatty(2) != 0), log_every_s_(log_every_s) {}

void ProgressLine::Show(const std::string& text, bool last) {
  const auto now = std::chrono::steady_clock::now();
  if (terminal_) {
    std::fprintf(stderr, "\r%s     ", text.c_str());  // blanks over a longer last line
    pending_ = true;
    return;
  }
  if (!last && shown_ &&
      std::chrono::duration<double>(now - last_log_).count() < log_every_s_) {
    return;
  }
  std::fprintf(stderr, "%s\n", text.c_str());
  shown_ = true;
  last_log_ = now;
}

void ProgressLine::Done() {
  if (pending_) std::fprintf(stderr, "\n");
  pending_ = false;
}

}  // namespace aio
