// Inline bodies of BoxesOverlap and BoxDistance (controller/control_obstacle.h):
// they run in the innermost loops of the collision check and the proximity
// cost, which inline them.
#pragma once

#include <algorithm>
#include <cmath>

namespace autonovi {
namespace box_detail {

// The pair in both boxes' frames: D = p_e - p_n in the neighbour frame, E = D
// in the ego frame, (C, S) = (cos, sin)(h_e - h_n); the ego axes in the
// neighbour frame are (C, S), (-S, C) and the neighbour axes in the ego frame
// (C, -S), (S, C).
struct PairFrames {
  double Dx, Dy, Ex, Ey, C, S;
  explicit PairFrames(const BoxPair& b, double dx, double dy)
      : Dx(b.nc * dx + b.ns * dy), Dy(-b.ns * dx + b.nc * dy),
        C(b.nc * b.ec + b.ns * b.es), S(b.nc * b.es - b.ns * b.ec) {
    Ex = C * Dx + S * Dy;
    Ey = -S * Dx + C * Dy;
  }
  // Separating-axis test: on each of the four axes |offset . axis| must not
  // exceed the sum of the two support radii along it.
  bool Overlap(const BoxPair& b) const {
    const double aC = std::fabs(C), aS = std::fabs(S);
    return std::fabs(Dx) <= b.n_half_len + b.e_half_len * aC + b.e_half_wid * aS &&
           std::fabs(Dy) <= b.n_half_wid + b.e_half_len * aS + b.e_half_wid * aC &&
           std::fabs(Ex) <= b.e_half_len + b.n_half_len * aC + b.n_half_wid * aS &&
           std::fabs(Ey) <= b.e_half_wid + b.n_half_len * aS + b.n_half_wid * aC;
  }
};

// Squared distance from the point (x, y) to the box [-bx, bx] x [-by, by].
[[gnu::always_inline]] inline double PointBox2(double x, double y, double bx, double by) {
  const double qx = std::max(std::fabs(x) - bx, 0.0), qy = std::max(std::fabs(y) - by, 0.0);
  return qx * qx + qy * qy;
}

// Smallest squared distance of the corners P +- u +- w to that box.
[[gnu::always_inline]] inline double CornerDist2(double px, double py, double ux, double uy, double wx, double wy,
                          double bx, double by) {
  const double ax = px + ux, ay = py + uy, cx = px - ux, cy = py - uy;
  return std::min(std::min(PointBox2(ax + wx, ay + wy, bx, by), PointBox2(ax - wx, ay - wy, bx, by)),
                  std::min(PointBox2(cx + wx, cy + wy, bx, by), PointBox2(cx - wx, cy - wy, bx, by)));
}

}  // namespace box_detail

inline bool BoxesOverlap(const BoxPair& b, double dx, double dy) {
  return box_detail::PairFrames(b, dx, dy).Overlap(b);
}

[[gnu::always_inline]] inline double BoxDistance(const BoxPair& b, double dx, double dy) {
  // Two disjoint convex polygons have a closest pair with a vertex of one of
  // them, so the distance is the smallest corner-to-box distance, the corners
  // of each box taken in the other's frame (where that box is axis-aligned).
  // The boxes are symmetric, so the neighbour corners p_n - p_e + ... = -E + ...
  // may be taken as E + ... .
  const box_detail::PairFrames f(b, dx, dy);
  if (f.Overlap(b)) return 0.0;
  const double d_e = box_detail::CornerDist2(f.Dx, f.Dy, b.e_half_len * f.C, b.e_half_len * f.S,
                                 -b.e_half_wid * f.S, b.e_half_wid * f.C, b.n_half_len, b.n_half_wid);
  const double d_n = box_detail::CornerDist2(f.Ex, f.Ey, b.n_half_len * f.C, -b.n_half_len * f.S,
                                 b.n_half_wid * f.S, b.n_half_wid * f.C, b.e_half_len, b.e_half_wid);
  return std::sqrt(std::min(d_e, d_n));
}

}  // namespace autonovi
