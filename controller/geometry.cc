#include "controller/geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace autonovi {

double WrapAngleOutside(double a) {
  if (a > -kPi && a <= kPi) return a;
  a = std::fmod(a + kPi, 2.0 * kPi);
  if (a <= 0.0) a += 2.0 * kPi;
  return a - kPi;
}

Polyline::Polyline(std::vector<Vec2> points) : points_(std::move(points)) {
  cumulative_.reserve(points_.size());
  double s = 0.0;
  for (size_t i = 0; i < points_.size(); ++i) {
    if (i > 0) s += (points_[i] - points_[i - 1]).norm();
    cumulative_.push_back(s);
  }
  if (points_.size() < 2) return;
  const size_t segs = points_.size() - 1;
  headings_.resize(segs);
  left_normals_.resize(segs);
  for (size_t k = segs; k-- > 0;) {
    // Zero-length segments take the heading of the next one (the last one its own).
    const Vec2 ab = points_[k + 1] - points_[k];
    if (ab.squaredNorm() == 0.0 && k + 1 < segs) {
      headings_[k] = headings_[k + 1];
    } else {
      headings_[k] = std::atan2(ab.y(), ab.x());
    }
    left_normals_[k] = Vec2(-std::sin(headings_[k]), std::cos(headings_[k]));
  }
}

PolylineProjection Polyline::Project(const Vec2& p) const {
  if (points_.size() < 2) {
    throw std::invalid_argument("Polyline::Project needs at least two points");
  }
  PolylineProjection best;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i + 1 < points_.size(); ++i) {
    const Vec2& a = points_[i];
    const Vec2 ab = points_[i + 1] - a;
    const double len2 = ab.squaredNorm();
    double t = len2 > 0.0 ? (p - a).dot(ab) / len2 : 0.0;
    t = std::clamp(t, 0.0, 1.0);
    const Vec2 q = a + t * ab;
    const double d2 = (p - q).squaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      best.point = q;
      best.s_m = cumulative_[i] + t * std::sqrt(len2);
      best.heading_rad = len2 > 0.0 ? std::atan2(ab.y(), ab.x()) : best.heading_rad;
      const double side = len2 > 0.0 ? Cross(ab, p - a) : 0.0;
      best.lateral_m = (side >= 0.0 ? 1.0 : -1.0) * std::sqrt(d2);
    }
  }
  best.distance_m = std::sqrt(best_d2);
  return best;
}

size_t Polyline::SegmentAt(double s_m) const {
  // Index i of the segment [i, i+1] holding s (clamped to valid segments).
  auto it = std::upper_bound(cumulative_.begin(), cumulative_.end(), s_m);
  size_t i = it == cumulative_.begin() ? 0 : static_cast<size_t>(it - cumulative_.begin()) - 1;
  return std::min(i, points_.size() - 2);
}

Vec2 Polyline::PointAt(double s_m, bool extrapolate) const {
  if (points_.empty()) return Vec2::Zero();
  if (points_.size() == 1) return points_[0];
  if (!extrapolate) s_m = std::clamp(s_m, 0.0, length());
  const size_t i = SegmentAt(s_m);
  const Vec2 ab = points_[i + 1] - points_[i];
  const double seg = cumulative_[i + 1] - cumulative_[i];
  if (seg <= 0.0) return points_[i];
  return points_[i] + ab * ((s_m - cumulative_[i]) / seg);
}

size_t Polyline::HeadingSegment(double s_m) const {
  return SegmentAt(std::clamp(s_m, 0.0, length()));
}

double Polyline::HeadingAt(double s_m) const {
  if (points_.size() < 2) return 0.0;
  return headings_[HeadingSegment(s_m)];
}

void Polyline::Sample(double s_m, Vec2* point, double* heading_rad, Vec2* left) const {
  const size_t hi = HeadingSegment(s_m);
  *heading_rad = headings_[hi];
  *left = left_normals_[hi];
  // PointAt with extrapolation: its segment is the same unless s is outside
  // [0, length()].
  const size_t i = s_m >= 0.0 && s_m <= length() ? hi : SegmentAt(s_m);
  const Vec2 ab = points_[i + 1] - points_[i];
  const double seg = cumulative_[i + 1] - cumulative_[i];
  *point = seg <= 0.0 ? points_[i] : Vec2(points_[i] + ab * ((s_m - cumulative_[i]) / seg));
}

Vec2 Polyline::LeftNormalAt(double s_m) const {
  if (points_.size() < 2) return Vec2(0.0, 1.0);
  return left_normals_[HeadingSegment(s_m)];
}

double Polyline::CurvatureAt(double s_m, double window_m) const {
  if (points_.size() < 3 || length() <= 0.0) return 0.0;
  const double s0 = std::max(0.0, s_m - window_m);
  const double s1 = std::min(length(), s_m + window_m);
  if (s1 - s0 <= 1e-6) return 0.0;
  return WrapAngle(HeadingAt(s1) - HeadingAt(s0)) / (s1 - s0);
}

std::array<Vec2, 4> OrientedBox::Corners() const {
  const Vec2 f = HeadingVector(heading_rad) * (0.5 * length_m);
  const Vec2 l = Vec2(-std::sin(heading_rad), std::cos(heading_rad)) * (0.5 * width_m);
  return {center + f - l, center + f + l, center - f + l, center - f - l};
}

namespace {
// Projects the corners onto an axis, returning [min, max].
std::pair<double, double> ProjectCorners(const std::array<Vec2, 4>& c, const Vec2& axis) {
  double lo = c[0].dot(axis), hi = lo;
  for (int i = 1; i < 4; ++i) {
    const double v = c[i].dot(axis);
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  return {lo, hi};
}
}  // namespace

bool BoxesOverlap(const OrientedBox& a, const OrientedBox& b) {
  const auto ca = a.Corners();
  const auto cb = b.Corners();
  const Vec2 axes[4] = {HeadingVector(a.heading_rad), HeadingVector(a.heading_rad + kPi / 2),
                        HeadingVector(b.heading_rad), HeadingVector(b.heading_rad + kPi / 2)};
  for (const Vec2& axis : axes) {
    const auto [a0, a1] = ProjectCorners(ca, axis);
    const auto [b0, b1] = ProjectCorners(cb, axis);
    if (a1 < b0 || b1 < a0) return false;
  }
  return true;
}

double PointSegmentDistance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

double BoxDistance(const OrientedBox& a, const OrientedBox& b) {
  if (BoxesOverlap(a, b)) return 0.0;
  const auto ca = a.Corners();
  const auto cb = b.Corners();
  double d = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      d = std::min(d, PointSegmentDistance(ca[i], cb[j], cb[(j + 1) % 4]));
      d = std::min(d, PointSegmentDistance(cb[j], ca[i], ca[(i + 1) % 4]));
    }
  }
  return d;
}

}  // namespace autonovi
