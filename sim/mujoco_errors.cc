#include "sim/mujoco_errors.h"

#include <mujoco/mujoco.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <mutex>

#include "absl/strings/str_cat.h"

namespace aio {
namespace {

std::atomic<int64_t> g_warnings{0};
thread_local MujocoGuard* t_guard = nullptr;

void WarningHandler(const char* msg) {
  g_warnings.fetch_add(1, std::memory_order_relaxed);
  if (t_guard != nullptr) {
    t_guard->RecordWarning(msg);
  } else {
    std::fprintf(stderr, "MuJoCo warning (no guard): %s\n", msg);
  }
}

void ErrorHandler(const char* msg) {
  if (t_guard != nullptr) t_guard->RaiseError(msg);
  std::fprintf(stderr, "MuJoCo error outside a MujocoGuard: %s\n", msg);
  std::abort();
}

}  // namespace

void InstallMujocoHandlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_warning = &WarningHandler;
    mju_user_error = &ErrorHandler;
  });
}

void ReinstallMujocoHandlers() {
  mju_user_warning = &WarningHandler;
  mju_user_error = &ErrorHandler;
}

int64_t TotalMujocoWarnings() {
  return g_warnings.load(std::memory_order_relaxed);
}

MujocoGuard::MujocoGuard() : previous_(t_guard) {
  InstallMujocoHandlers();
  t_guard = this;
}

MujocoGuard::~MujocoGuard() { t_guard = previous_; }

absl::Status MujocoGuard::status() const {
  if (message_.empty()) return absl::OkStatus();
  return absl::InternalError(
      absl::StrCat(error_ ? "MuJoCo error: " : "MuJoCo warning: ", message_));
}

void MujocoGuard::RecordWarning(const char* msg) {
  if (message_.empty()) message_ = msg;
}

void MujocoGuard::RaiseError(const char* msg) {
  message_ = msg;
  error_ = true;
  std::longjmp(jump_buffer_, 1);
}

}  // namespace aio
