// Planar geometry shared by every stage: vectors, polylines, oriented boxes.
//
// Conventions (project-wide):
//   * world frame = SUMO's network frame, metres, x east, y north;
//   * headings in radians, counter-clockwise from +x (SUMO's angle is degrees
//     clockwise from north: heading = pi/2 - deg2rad(angle); the bridge converts);
//   * an actor's position is the centre of its footprint box.
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

namespace autonovi {

using Vec2 = Eigen::Vector2d;

constexpr double kPi = 3.14159265358979323846;
constexpr double kGravity = 9.81;  // m/s^2

// Wraps an angle to (-pi, pi]: inline where it is already (the common case).
double WrapAngleOutside(double a);  // the fmod path, for |a| beyond (-pi, pi]
inline double WrapAngle(double a) { return a > -kPi && a <= kPi ? a : WrapAngleOutside(a); }
// Unit vector of a heading.
inline Vec2 HeadingVector(double heading_rad) {
  return Vec2(std::cos(heading_rad), std::sin(heading_rad));
}
// z-component of the 2D cross product a x b.
inline double Cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// Result of projecting a point onto a polyline.
struct PolylineProjection {
  double s_m = 0.0;          // arc length of the closest point from the polyline start
  double lateral_m = 0.0;    // signed offset of the query point, left of travel positive
  double distance_m = 0.0;   // |query - point|
  Vec2 point = Vec2::Zero();  // closest point on the polyline
  double heading_rad = 0.0;  // heading of the segment holding the closest point
};

// An open polyline with cached cumulative arc lengths.
class Polyline {
 public:
  Polyline() = default;
  explicit Polyline(std::vector<Vec2> points);

  const std::vector<Vec2>& points() const { return points_; }
  bool empty() const { return points_.size() < 2; }
  double length() const { return cumulative_.empty() ? 0.0 : cumulative_.back(); }

  // Closest point; requires at least two points.
  PolylineProjection Project(const Vec2& p) const;
  // Point at arc length s, clamped to [0, length()]; beyond the ends the
  // first/last segment is extended linearly when extrapolate is true.
  Vec2 PointAt(double s_m, bool extrapolate = false) const;
  double HeadingAt(double s_m) const;
  // (-sin, cos) of HeadingAt(s_m): the left normal.
  Vec2 LeftNormalAt(double s_m) const;
  // PointAt(s_m, /*extrapolate=*/true), HeadingAt(s_m) and LeftNormalAt(s_m)
  // in one segment search (the same values). Requires at least two points.
  void Sample(double s_m, Vec2* point, double* heading_rad, Vec2* left) const;
  // Signed curvature (1/m, left turn positive) estimated around s over +-window.
  double CurvatureAt(double s_m, double window_m = 2.0) const;

 private:
  size_t SegmentAt(double s_m) const;
  size_t HeadingSegment(double s_m) const;
  std::vector<Vec2> points_;
  std::vector<double> cumulative_;
  // Per segment: heading of the first segment of non-zero length from it on,
  // and its left normal (computed once; the lookups are hot in prediction).
  std::vector<double> headings_;
  std::vector<Vec2> left_normals_;
};

// Oriented rectangle (the paper's tight bounding rectangle O_n).
struct OrientedBox {
  Vec2 center = Vec2::Zero();
  double heading_rad = 0.0;
  double length_m = 0.0;  // along heading
  double width_m = 0.0;   // across heading

  // Corners counter-clockwise, starting at front-right.
  std::array<Vec2, 4> Corners() const;
};

// Separating-axis test: true when the two boxes overlap (touching counts).
bool BoxesOverlap(const OrientedBox& a, const OrientedBox& b);
// Smallest Euclidean distance between the two boxes (0 when overlapping).
double BoxDistance(const OrientedBox& a, const OrientedBox& b);
// Distance from point to segment [a, b].
double PointSegmentDistance(const Vec2& p, const Vec2& a, const Vec2& b);

}  // namespace autonovi
