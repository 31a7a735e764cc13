#pragma once
// Turns MuJoCo's global error/warning callbacks into absl::Status values.
//
// MuJoCo reports problems through two process-wide function pointers,
// mju_user_error (must not return) and mju_user_warning. InstallMujocoHandlers
// sets both once per process. Warnings are counted process-wide and recorded
// in the calling thread's active MujocoGuard. Errors longjmp back to the
// innermost active MujocoGuard on the calling thread: MuJoCo's engine is C and
// its frames hold no destructors, so the jump skips nothing; our own code
// between the guard and the MuJoCo call must not hold objects with
// non-trivial destructors either (keep the guarded region a plain call).
// Without an active guard an error aborts the process with the message
// (a programmer bug: MuJoCo was called outside a guard).

#include <csetjmp>
#include <cstdint>
#include <string>

#include "absl/status/status.h"

namespace aio {

// Idempotent and thread-safe.
void InstallMujocoHandlers();
// Sets the handlers again unconditionally (after MuJoCo's compiler, which
// swaps them while it runs).
void ReinstallMujocoHandlers();

// Warnings seen since process start (all threads). Tests assert this stays 0.
int64_t TotalMujocoWarnings();

// Scope that receives MuJoCo errors and warnings raised on this thread.
// Usage (the setjmp must be in the caller's frame, hence the macro):
//   MujocoGuard guard;
//   if (AIO_MUJOCO_SETJMP(guard)) return guard.status();
//   mj_step(m, d);
//   if (!guard.status().ok()) ...
class MujocoGuard {
 public:
  MujocoGuard();
  ~MujocoGuard();
  MujocoGuard(const MujocoGuard&) = delete;
  MujocoGuard& operator=(const MujocoGuard&) = delete;

  // OK, or Internal naming the first MuJoCo error or warning message.
  absl::Status status() const;
  bool has_error() const { return !message_.empty(); }

  std::jmp_buf* jump_buffer() { return &jump_buffer_; }

  // Called by the installed handlers.
  void RecordWarning(const char* msg);
  [[noreturn]] void RaiseError(const char* msg);

 private:
  std::jmp_buf jump_buffer_;
  MujocoGuard* previous_;
  std::string message_;
  bool error_ = false;
};

}  // namespace aio

// Non-zero when a MuJoCo error jumped back here.
#define AIO_MUJOCO_SETJMP(guard) setjmp(*(guard).jump_buffer())
