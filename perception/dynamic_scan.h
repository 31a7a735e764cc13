#pragma once
// DynamicScan: the part of the sensor scan that the static map does not
// explain (moving obstacles, pedestrians, unmapped objects).
//
// Beam i of the result is sensor[i] when |sensor[i] - static[i]| > epsilon
// (dynamic_scan_epsilon_m), else range_max + dynamic_fill_offset_m (the
// "nothing dynamic here" reading, beyond any real range). Both scans must
// share one beam layout (count, angle_min, increment, range_max).

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "core/scan.h"
#include "perception/perception_config.pb.h"

namespace aio {

class DynamicScan {
 public:
  // InvalidArgument when epsilon or the fill offset is negative or not
  // finite.
  static absl::StatusOr<DynamicScan> Create(
      const perception::PerceptionConfig& config);

  double epsilon_m() const { return epsilon_m_; }
  double fill_offset_m() const { return fill_offset_m_; }

  // Writes the dynamic scan into `out` (reusing its storage).
  // InvalidArgument when the two layouts differ.
  absl::Status Compute(const Scan& sensor, const Scan& static_scan,
                       Scan* out) const;
  absl::StatusOr<Scan> Compute(const Scan& sensor,
                               const Scan& static_scan) const;

 private:
  DynamicScan(double epsilon_m, double fill_offset_m)
      : epsilon_m_(epsilon_m), fill_offset_m_(fill_offset_m) {}

  double epsilon_m_;
  double fill_offset_m_;
};

}  // namespace aio
