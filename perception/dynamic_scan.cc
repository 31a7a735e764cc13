#include "perception/dynamic_scan.h"

#include <cmath>

#include "absl/strings/str_cat.h"

namespace aio {
namespace {

// Layouts agree when the counts match exactly and the angles and range agree
// to well below a beam's width.
bool SameLayout(const Scan& a, const Scan& b) {
  constexpr double kTol = 1e-9;
  return a.size() == b.size() &&
         std::abs(a.angle_min_rad - b.angle_min_rad) < kTol &&
         std::abs(a.angle_increment_rad - b.angle_increment_rad) < kTol &&
         std::abs(a.range_max_m - b.range_max_m) < kTol;
}

}  // namespace

absl::StatusOr<DynamicScan> DynamicScan::Create(
    const perception::PerceptionConfig& config) {
  const double eps = config.dynamic_scan_epsilon_m();
  const double fill = config.dynamic_fill_offset_m();
  if (!(eps >= 0.0) || !std::isfinite(eps)) {
    return absl::InvalidArgumentError(absl::StrCat(
        "perception.dynamic_scan_epsilon_m = ", eps, ": must be >= 0"));
  }
  if (!(fill >= 0.0) || !std::isfinite(fill)) {
    return absl::InvalidArgumentError(absl::StrCat(
        "perception.dynamic_fill_offset_m = ", fill, ": must be >= 0"));
  }
  return DynamicScan(eps, fill);
}

absl::Status DynamicScan::Compute(const Scan& sensor, const Scan& static_scan,
                                  Scan* out) const {
  if (!SameLayout(sensor, static_scan)) {
    return absl::InvalidArgumentError(absl::StrCat(
        "dynamic scan: sensor scan (", sensor.size(), " beams from ",
        sensor.angle_min_rad, " rad step ", sensor.angle_increment_rad,
        ", range ", sensor.range_max_m, " m) and static scan (",
        static_scan.size(), " beams from ", static_scan.angle_min_rad,
        " rad step ", static_scan.angle_increment_rad, ", range ",
        static_scan.range_max_m, " m) differ in layout"));
  }
  out->angle_min_rad = sensor.angle_min_rad;
  out->angle_increment_rad = sensor.angle_increment_rad;
  out->range_max_m = sensor.range_max_m;
  out->ranges.resize(sensor.ranges.size());
  const float eps = static_cast<float>(epsilon_m_);
  const float fill = static_cast<float>(sensor.range_max_m + fill_offset_m_);
  for (size_t i = 0; i < sensor.ranges.size(); ++i) {
    const float s = sensor.ranges[i];
    out->ranges[i] = std::abs(s - static_scan.ranges[i]) > eps ? s : fill;
  }
  return absl::OkStatus();
}

absl::StatusOr<Scan> DynamicScan::Compute(const Scan& sensor,
                                          const Scan& static_scan) const {
  Scan out;
  absl::Status status = Compute(sensor, static_scan, &out);
  if (!status.ok()) return status;
  return out;
}

}  // namespace aio
