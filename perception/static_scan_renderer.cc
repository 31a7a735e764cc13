#include "perception/static_scan_renderer.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "absl/strings/str_cat.h"

namespace aio {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Jumps stop this far (cells) short of the guaranteed free square's edge so
// that rounding never lands the ray inside a blocked cell it would miss.
constexpr double kJumpMargin = 1e-6;
// Jump only when it skips at least this many cells; shorter hops are
// cheaper as plain traversal steps (5 minimised instructions per beam on the
// arena eval map among 2..9).
constexpr int kMinJumpDistance = 5;

constexpr uint8_t kFree = 0;
constexpr uint8_t kOccupied = 1;
constexpr uint8_t kBorder = 2;

// Exact chessboard distance transform (two raster passes, 8 neighbours) of
// the blocked cells (jump == 0 on entry); values saturate at 255.
void ChessboardTransform(int w, int h, std::vector<uint8_t>* jump) {
  std::vector<int> d(jump->size());
  constexpr int kBig = 1 << 20;
  for (size_t i = 0; i < d.size(); ++i) d[i] = (*jump)[i] == 0 ? 0 : kBig;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      int& v = d[y * w + x];
      if (x > 0) v = std::min(v, d[y * w + x - 1] + 1);
      if (y > 0) {
        for (int nx = std::max(0, x - 1); nx <= std::min(w - 1, x + 1); ++nx) {
          v = std::min(v, d[(y - 1) * w + nx] + 1);
        }
      }
    }
  }
  for (int y = h - 1; y >= 0; --y) {
    for (int x = w - 1; x >= 0; --x) {
      int& v = d[y * w + x];
      if (x + 1 < w) v = std::min(v, d[y * w + x + 1] + 1);
      if (y + 1 < h) {
        for (int nx = std::max(0, x - 1); nx <= std::min(w - 1, x + 1); ++nx) {
          v = std::min(v, d[(y + 1) * w + nx] + 1);
        }
      }
    }
  }
  for (size_t i = 0; i < d.size(); ++i) {
    (*jump)[i] = static_cast<uint8_t>(std::min(d[i], 255));
  }
}

// Entry parameter of the ray (gx, gy) + t (dx, dy) into [0, w] x [0, h];
// kInf when it misses.
double EnterRectangle(double gx, double gy, double dx, double dy, int w,
                      int h) {
  double t0 = 0.0, t1 = kInf;
  const double o[2] = {gx, gy}, d[2] = {dx, dy}, hi[2] = {double(w), double(h)};
  for (int a = 0; a < 2; ++a) {
    if (d[a] == 0.0) {
      if (o[a] < 0.0 || o[a] >= hi[a]) return kInf;
      continue;
    }
    double ta = (0.0 - o[a]) / d[a], tb = (hi[a] - o[a]) / d[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  return t0 < t1 ? t0 : kInf;
}

}  // namespace

BeamLayout BeamLayout::FromScan(const Scan& scan) {
  BeamLayout layout;
  layout.angle_min_rad = scan.angle_min_rad;
  layout.angle_increment_rad = scan.angle_increment_rad;
  layout.num_beams = scan.size();
  layout.range_max_m = scan.range_max_m;
  return layout;
}

BeamLayout BeamLayout::FromSpan(int num_beams, double angle_min_rad,
                                double angle_span_rad, double range_max_m) {
  BeamLayout layout;
  layout.angle_min_rad = angle_min_rad;
  // The simulator's lidar convention: a full circle has no duplicate beam
  // at its end; a partial span includes both ends.
  const bool full_circle = std::abs(angle_span_rad - 2.0 * M_PI) < 1e-9;
  const int gaps = full_circle ? num_beams : num_beams - 1;
  layout.angle_increment_rad = gaps > 0 ? angle_span_rad / gaps : 0.0;
  layout.num_beams = num_beams;
  layout.range_max_m = range_max_m;
  return layout;
}

absl::StatusOr<StaticScanRenderer> StaticScanRenderer::Create(
    const OccupancyGrid& grid, const BeamLayout& layout,
    const perception::PerceptionConfig& config) {
  if (grid.width <= 0 || grid.height <= 0 || !(grid.resolution_m > 0.0) ||
      grid.occupied.size() != static_cast<size_t>(grid.width) * grid.height) {
    return absl::InvalidArgumentError(absl::StrCat(
        "static scan: inconsistent grid ", grid.width, "x", grid.height, " at ",
        grid.resolution_m, " m with ", grid.occupied.size(), " cells"));
  }
  if (layout.num_beams <= 0 || !std::isfinite(layout.angle_min_rad) ||
      !std::isfinite(layout.angle_increment_rad) ||
      !(layout.range_max_m > 0.0) || !std::isfinite(layout.range_max_m)) {
    return absl::InvalidArgumentError(absl::StrCat(
        "static scan: bad beam layout (num_beams = ", layout.num_beams,
        ", angle_min_rad = ", layout.angle_min_rad,
        ", angle_increment_rad = ", layout.angle_increment_rad,
        ", range_max_m = ", layout.range_max_m, ")"));
  }
  StaticScanRenderer r;
  r.layout_ = layout;
  r.outside_occupied_ = config.static_scan_outside_map_occupied();
  r.width_ = grid.width;
  r.height_ = grid.height;
  r.stride_ = grid.width + 2;
  r.resolution_m_ = grid.resolution_m;
  r.origin_x_m_ = grid.origin_x_m;
  r.origin_y_m_ = grid.origin_y_m;
  r.range_cells_ = layout.range_max_m / grid.resolution_m;
  const int padded_h = grid.height + 2;
  r.kind_.assign(static_cast<size_t>(r.stride_) * padded_h, kBorder);
  for (int y = 0; y < grid.height; ++y) {
    for (int x = 0; x < grid.width; ++x) {
      r.kind_[(y + 1) * r.stride_ + x + 1] =
          grid.occupied[grid.Index(x, y)] ? kOccupied : kFree;
    }
  }
  r.jump_.resize(r.kind_.size());
  for (size_t i = 0; i < r.kind_.size(); ++i) {
    r.jump_[i] = r.kind_[i] == kFree ? 1 : 0;
  }
  ChessboardTransform(r.stride_, padded_h, &r.jump_);
  r.beam_cos_.resize(layout.num_beams);
  r.beam_sin_.resize(layout.num_beams);
  for (int i = 0; i < layout.num_beams; ++i) {
    const double a = layout.angle_min_rad + i * layout.angle_increment_rad;
    r.beam_cos_[i] = std::cos(a);
    r.beam_sin_[i] = std::sin(a);
  }
  return r;
}

// (gx, gy): origin in map-cell units; (dx, dy): unit direction. Returns the
// range in cell units, clipped to range_cells_.
double StaticScanRenderer::Cast(double gx, double gy, double dx,
                                double dy) const {
  const double range = range_cells_;
  double t = 0.0;
  if (gx < 0.0 || gy < 0.0 || gx >= width_ || gy >= height_) {
    if (outside_occupied_) return 0.0;
    t = EnterRectangle(gx, gy, dx, dy, width_, height_);
    if (t >= range) return range;
  }
  const double inv_x = dx != 0.0 ? 1.0 / std::abs(dx) : kInf;
  const double inv_y = dy != 0.0 ? 1.0 / std::abs(dy) : kInf;
  const int step_x = dx > 0.0 ? 1 : -1;
  const int step_y = dy > 0.0 ? stride_ : -stride_;
  while (true) {
    // (Re)start the traversal at parameter t.
    const double px = gx + t * dx, py = gy + t * dy;
    // px, py >= 0 up to rounding here, so truncation is floor; the clamp
    // absorbs rounding at the map's edges.
    const int cx = std::clamp(static_cast<int>(px), 0, width_ - 1);
    const int cy = std::clamp(static_cast<int>(py), 0, height_ - 1);
    int idx = (cy + 1) * stride_ + cx + 1;
    double t_max_x = dx == 0.0  ? kInf
                     : dx > 0.0 ? t + (cx + 1 - px) * inv_x
                                : t + (px - cx) * inv_x;
    double t_max_y = dy == 0.0  ? kInf
                     : dy > 0.0 ? t + (cy + 1 - py) * inv_y
                                : t + (py - cy) * inv_y;
    while (true) {
      const int k = jump_[idx];
      if (k == 0) {
        if (kind_[idx] == kOccupied) return t;
        return outside_occupied_ ? t : range;
      }
      if (k >= kMinJumpDistance) {
        t += (k - 1) - kJumpMargin;
        if (t >= range) return range;
        break;  // restart the traversal from the new point
      }
      if (t_max_x < t_max_y) {
        t = t_max_x;
        t_max_x += inv_x;
        idx += step_x;
      } else {
        t = t_max_y;
        t_max_y += inv_y;
        idx += step_y;
      }
      if (t >= range) return range;
    }
  }
}

double StaticScanRenderer::CastRay(const Vec2& origin, double angle_rad) const {
  const double gx = (origin.x() - origin_x_m_) / resolution_m_;
  const double gy = (origin.y() - origin_y_m_) / resolution_m_;
  const double r =
      Cast(gx, gy, std::cos(angle_rad), std::sin(angle_rad)) * resolution_m_;
  return std::min(r, layout_.range_max_m);
}

void StaticScanRenderer::Render(const Pose2& pose, Scan* scan) const {
  scan->angle_min_rad = layout_.angle_min_rad;
  scan->angle_increment_rad = layout_.angle_increment_rad;
  scan->range_max_m = layout_.range_max_m;
  scan->ranges.resize(layout_.num_beams);
  const double gx = (pose.x - origin_x_m_) / resolution_m_;
  const double gy = (pose.y - origin_y_m_) / resolution_m_;
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  const float range_max = static_cast<float>(layout_.range_max_m);
  for (int i = 0; i < layout_.num_beams; ++i) {
    const double dx = beam_cos_[i] * c - beam_sin_[i] * s;
    const double dy = beam_sin_[i] * c + beam_cos_[i] * s;
    const float r = static_cast<float>(Cast(gx, gy, dx, dy) * resolution_m_);
    scan->ranges[i] = std::min(r, range_max);
  }
}

Scan StaticScanRenderer::Render(const Pose2& pose) const {
  Scan scan;
  Render(pose, &scan);
  return scan;
}

}  // namespace aio
