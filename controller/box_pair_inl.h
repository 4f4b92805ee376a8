// Inline bodies of BoxesOverlap and BoxDistance (controller/control_obstacle.h):
// they run in the innermost loops of the collision check and the proximity
// cost, which inline them.
#pragma once

#include <algorithm>
#include <cmath>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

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

#if defined(__SSE2__)
// CornerDist2 of two corner sets at once, one per SSE2 lane: every lane runs
// the scalar operations in their order (IEEE per lane), fabs clears the sign
// bit, and std::max(v, 0.0) = (0 > v ? 0 : v) = _mm_max_pd(0, v), std::min(a, b)
// = (b < a ? b : a) = _mm_min_pd(b, a), so each lane equals CornerDist2 bit
// for bit. Returns {lane 0, lane 1}.
struct CornerPair {
  double d0, d1;
};
[[gnu::always_inline]] inline CornerPair CornerDist2x2(__m128d px, __m128d py, __m128d ux, __m128d uy,
                                                       __m128d wx, __m128d wy, __m128d bx, __m128d by) {
  const __m128d sign = _mm_set1_pd(-0.0), zero = _mm_setzero_pd();
  auto point_box2 = [&](__m128d x, __m128d y) {
    const __m128d qx = _mm_max_pd(zero, _mm_sub_pd(_mm_andnot_pd(sign, x), bx));
    const __m128d qy = _mm_max_pd(zero, _mm_sub_pd(_mm_andnot_pd(sign, y), by));
    return _mm_add_pd(_mm_mul_pd(qx, qx), _mm_mul_pd(qy, qy));
  };
  const __m128d ax = _mm_add_pd(px, ux), ay = _mm_add_pd(py, uy);
  const __m128d cx = _mm_sub_pd(px, ux), cy = _mm_sub_pd(py, uy);
  const __m128d r0 = point_box2(_mm_add_pd(ax, wx), _mm_add_pd(ay, wy));
  const __m128d r1 = point_box2(_mm_sub_pd(ax, wx), _mm_sub_pd(ay, wy));
  const __m128d r2 = point_box2(_mm_add_pd(cx, wx), _mm_add_pd(cy, wy));
  const __m128d r3 = point_box2(_mm_sub_pd(cx, wx), _mm_sub_pd(cy, wy));
  const __m128d m = _mm_min_pd(_mm_min_pd(r3, r2), _mm_min_pd(r1, r0));
  return CornerPair{_mm_cvtsd_f64(m), _mm_cvtsd_f64(_mm_unpackhi_pd(m, m))};
}
#endif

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
#if defined(__SSE2__)
  // Lane 0 the ego corners (d_e below), lane 1 the neighbour corners (d_n).
  const __m128d el_nl = _mm_set_pd(b.n_half_len, b.e_half_len);
  const __m128d ew_nw = _mm_set_pd(b.n_half_wid, b.e_half_wid);
  const __m128d cc = _mm_set1_pd(f.C), ss = _mm_set1_pd(f.S);
  const box_detail::CornerPair d = box_detail::CornerDist2x2(
      _mm_set_pd(f.Ex, f.Dx), _mm_set_pd(f.Ey, f.Dy), _mm_mul_pd(el_nl, cc),
      _mm_mul_pd(_mm_set_pd(-b.n_half_len, b.e_half_len), ss),
      _mm_mul_pd(_mm_set_pd(b.n_half_wid, -b.e_half_wid), ss), _mm_mul_pd(ew_nw, cc),
      _mm_set_pd(b.e_half_len, b.n_half_len), _mm_set_pd(b.e_half_wid, b.n_half_wid));
  return std::sqrt(std::min(d.d0, d.d1));
#else
  const double d_e = box_detail::CornerDist2(f.Dx, f.Dy, b.e_half_len * f.C, b.e_half_len * f.S,
                                 -b.e_half_wid * f.S, b.e_half_wid * f.C, b.n_half_len, b.n_half_wid);
  const double d_n = box_detail::CornerDist2(f.Ex, f.Ey, b.n_half_len * f.C, -b.n_half_len * f.S,
                                 b.n_half_wid * f.S, b.n_half_wid * f.C, b.e_half_len, b.e_half_wid);
  return std::sqrt(std::min(d_e, d_n));
#endif
}

}  // namespace autonovi
