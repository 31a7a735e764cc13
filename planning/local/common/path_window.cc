#include "planning/local/common/path_window.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace aio {
namespace {

// Nearest point of segment [a, b] to p and its parameter in [0, 1].
Vec2 ProjectOnSegment(const Vec2& p, const Vec2& a, const Vec2& b, double* t) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  *t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return a + *t * ab;
}

// Index of the segment of `path` nearest to p, searching from `first`.
int NearestSegment(const Path2& path, const Vec2& p, int first) {
  int best = first;
  double best_d = std::numeric_limits<double>::infinity();
  for (int i = first; i + 1 < static_cast<int>(path.size()); ++i) {
    double t;
    const Vec2 q =
        ProjectOnSegment(p, path[i].position(), path[i + 1].position(), &t);
    const double d = (q - p).squaredNorm();
    if (d < best_d) best_d = d, best = i;
  }
  return best;
}

}  // namespace

PathWindow::PathWindow(const Pose2& robot, const Path2& path,
                       const Pose2& subgoal, double max_length_m)
    : start_(robot.position()) {
  if (path.size() >= 2) {
    const int seg = NearestSegment(path, start_, 0);
    const int sub_seg = NearestSegment(path, subgoal.position(), seg);
    for (int i = seg + 1; i <= sub_seg; ++i) {
      polyline_.push_back(path[i].position());
    }
  }
  polyline_.push_back(subgoal.position());
  // Cut at max_length_m along the polyline.
  cumulative_ = {0.0};
  Vec2 prev = start_;
  for (size_t i = 0; i < polyline_.size(); ++i) {
    const double len = (polyline_[i] - prev).norm();
    if (cumulative_.back() + len > max_length_m) {
      const double keep = max_length_m - cumulative_.back();
      polyline_[i] = prev + keep / len * (polyline_[i] - prev);
      polyline_.resize(i + 1);
      cumulative_.push_back(max_length_m);
      return;
    }
    cumulative_.push_back(cumulative_.back() + len);
    prev = polyline_[i];
  }
}

double PathWindow::EndHeading(double fallback) const {
  const Vec2& e = end();
  Vec2 prev = start_;
  for (int i = static_cast<int>(polyline_.size()) - 2; i >= 0; --i) {
    if ((polyline_[i] - e).norm() > 1e-3) {
      prev = polyline_[i];
      break;
    }
  }
  const Vec2 d = e - prev;
  return d.norm() > 1e-6 ? std::atan2(d.y(), d.x()) : fallback;
}

Vec2 PathWindow::PointAt(double s) const {
  s = std::clamp(s, 0.0, length());
  Vec2 a = start_;
  for (size_t i = 0; i < polyline_.size(); ++i) {
    const double s0 = cumulative_[i], s1 = cumulative_[i + 1];
    if (s <= s1 || i + 1 == polyline_.size()) {
      const double f = s1 > s0 ? (s - s0) / (s1 - s0) : 1.0;
      return a + f * (polyline_[i] - a);
    }
    a = polyline_[i];
  }
  return end();
}

Vec2 PathWindow::Closest(const Vec2& p, Vec2* tangent, double* s) const {
  double best = std::numeric_limits<double>::infinity();
  Vec2 out = start_;
  Vec2 a = start_;
  for (size_t i = 0; i < polyline_.size(); ++i) {
    const Vec2& b = polyline_[i];
    double t;
    const Vec2 q = ProjectOnSegment(p, a, b, &t);
    const double d = (q - p).squaredNorm();
    const double len = (b - a).norm();
    if (d < best && (len > 1e-9 || i + 1 == polyline_.size())) {
      best = d;
      out = q;
      *tangent = len > 1e-9 ? Vec2((b - a) / len) : Vec2(1.0, 0.0);
      *s = cumulative_[i] + t * len;
    }
    a = b;
  }
  return out;
}

}  // namespace aio
