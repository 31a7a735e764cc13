#pragma once
// RETURN_IF_ERROR / ASSIGN_OR_RETURN: abseil 20220623 has neither.
// Use only with absl::Status / absl::StatusOr<T> expressions.

#include "absl/status/status.h"
#include "absl/status/statusor.h"

#define AIO_STATUS_CONCAT_INNER_(a, b) a##b
#define AIO_STATUS_CONCAT_(a, b) AIO_STATUS_CONCAT_INNER_(a, b)

#define RETURN_IF_ERROR(expr)                              \
  do {                                                     \
    const ::absl::Status aio_status_ = (expr);             \
    if (!aio_status_.ok()) return aio_status_;             \
  } while (false)

#define ASSIGN_OR_RETURN(lhs, expr) \
  AIO_ASSIGN_OR_RETURN_IMPL_(AIO_STATUS_CONCAT_(aio_statusor_, __LINE__), lhs, expr)

#define AIO_ASSIGN_OR_RETURN_IMPL_(statusor, lhs, expr) \
  auto statusor = (expr);                               \
  if (!statusor.ok()) return statusor.status();         \
  lhs = std::move(statusor).value()
