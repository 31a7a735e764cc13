#pragma once
// ProgressLine: a long run's progress on stderr. On a terminal the line is
// rewritten in place ("\r"); into a log (stderr not a terminal) it is
// written as whole lines, at most one every log_every_s and the last one,
// so that a log reads line by line instead of as one line of thousands.

#include <chrono>
#include <string>

namespace aio {

class ProgressLine {
 public:
  explicit ProgressLine(double log_every_s = 10.0);
  // Shows `text` (no newline in it); `last`: the run's final state (always
  // written to a log).
  void Show(const std::string& text, bool last = false);
  // Ends the line on a terminal (after the last Show).
  void Done();

 private:
  bool terminal_;
  double log_every_s_;
  bool shown_ = false;
  bool pending_ = false;  // a terminal line not yet ended
  std::chrono::steady_clock::time_point last_log_;
};

}  // namespace aio
