#include "controller/control_obstacle.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace autonovi {

namespace {

// Index of the bottom-most (then left-most) vertex: the start of the edge-angle order.
int LowestVertex(const Vec2* p, int n) {
  int best = 0;
  for (int i = 1; i < n; ++i) {
    if (p[i].y() < p[best].y() || (p[i].y() == p[best].y() && p[i].x() < p[best].x())) best = i;
  }
  return best;
}

}  // namespace

void MinkowskiSum(const Vec2* a, int na, const Vec2* b, int nb, ConvexPolygon* out) {
  // Edges of both polygons sorted by angle starting from the lowest vertex:
  // walk both edge sequences merging by the sign of the cross product.
  std::array<Vec2, 5> pa, pb;
  const int ia = LowestVertex(a, na), ib = LowestVertex(b, nb);
  for (int k = 0; k < na; ++k) pa[static_cast<size_t>(k)] = a[(ia + k) % na];
  for (int k = 0; k < nb; ++k) pb[static_cast<size_t>(k)] = b[(ib + k) % nb];
  pa[static_cast<size_t>(na)] = pa[0];
  pb[static_cast<size_t>(nb)] = pb[0];
  out->n = 0;
  int i = 0, j = 0;
  while (i < na || j < nb) {
    out->v[static_cast<size_t>(out->n++)] = pa[static_cast<size_t>(i)] + pb[static_cast<size_t>(j)];
    const Vec2 ea = pa[static_cast<size_t>(i + 1)] - pa[static_cast<size_t>(i)];
    const Vec2 eb = pb[static_cast<size_t>(j + 1)] - pb[static_cast<size_t>(j)];
    double c = Cross(ea, eb);
    if (i >= na) c = -1.0;  // only b's edges remain
    if (j >= nb) c = 1.0;   // only a's edges remain
    // Relative tolerance: parallel edges are merged into one.
    const double tol = 1e-12 * (ea.squaredNorm() + eb.squaredNorm());
    if (c >= -tol && i < na) ++i;
    if (c <= tol && j < nb) ++j;
  }
}

std::array<Vec2, 4> RectangleAtOrigin(double heading_rad, double length_m, double width_m) {
  const double c = std::cos(heading_rad), s = std::sin(heading_rad);
  const Vec2 f(0.5 * length_m * c, 0.5 * length_m * s);
  const Vec2 l(-0.5 * width_m * s, 0.5 * width_m * c);
  return {f - l, f + l, -f + l, -f - l};
}

ConvexPolygon ControlObstacleShape(double neighbor_heading_rad, double neighbor_length_m,
                                   double neighbor_width_m, double ego_heading_rad,
                                   double ego_length_m, double ego_width_m) {
  const auto on = RectangleAtOrigin(neighbor_heading_rad, neighbor_length_m, neighbor_width_m);
  auto oe = RectangleAtOrigin(ego_heading_rad, ego_length_m, ego_width_m);
  for (Vec2& c : oe) c = -c;  // -O_e (a point reflection keeps the CCW order)
  ConvexPolygon out;
  MinkowskiSum(on.data(), 4, oe.data(), 4, &out);
  return out;
}

bool ContainsPoint(const ConvexPolygon& poly, const Vec2& p) {
  for (int k = 0; k < poly.n; ++k) {
    const Vec2& a = poly.v[static_cast<size_t>(k)];
    const Vec2& b = poly.v[static_cast<size_t>((k + 1) % poly.n)];
    if (Cross(b - a, p - a) < 0.0) return false;  // strictly right of a CCW edge
  }
  return true;
}

double DistanceToPolygon(const ConvexPolygon& poly, const Vec2& p) {
  // The closest boundary point of a convex polygon to an outside point lies on
  // an edge that faces the point, so only those edges need a segment distance
  // (squared, one square root at the end).
  bool inside = true;
  double d2 = std::numeric_limits<double>::infinity();
  for (int k = 0; k < poly.n; ++k) {
    const Vec2& a = poly.v[static_cast<size_t>(k)];
    const Vec2& b = poly.v[static_cast<size_t>(k + 1 < poly.n ? k + 1 : 0)];
    const Vec2 e = b - a, ap = p - a;
    if (Cross(e, ap) >= 0.0) continue;
    inside = false;
    const double len2 = e.squaredNorm();
    const double t = len2 > 0.0 ? std::clamp(ap.dot(e) / len2, 0.0, 1.0) : 0.0;
    d2 = std::min(d2, (ap - t * e).squaredNorm());
  }
  return inside ? 0.0 : std::sqrt(d2);
}

ConvexPolygon ControlObstacleShapeCS(double nc, double ns, double nl, double nw, double ec,
                                     double es, double el, double ew) {
  // Two rectangles centred at the origin are zonotopes sum_i [-g_i, g_i] with
  // generators their half-axes; so is their sum (and -O_e = O_e). Its CCW edges
  // are 2 g_1..2 g_4, -2 g_1..-2 g_4 with the generators turned into the upper
  // half-plane and sorted by angle: the linear edge-angle merge of the generic
  // MinkowskiSum, specialised to two rectangles (no modulo, no copies).
  std::array<Vec2, 4> g{Vec2(0.5 * nl * nc, 0.5 * nl * ns), Vec2(-0.5 * nw * ns, 0.5 * nw * nc),
                        Vec2(0.5 * el * ec, 0.5 * el * es), Vec2(-0.5 * ew * es, 0.5 * ew * ec)};
  for (Vec2& v : g) {
    if (v.y() < 0.0 || (v.y() == 0.0 && v.x() < 0.0)) v = -v;
  }
  // Insertion sort by angle in [0, pi): a before b iff a x b > 0.
  for (size_t i = 1; i < 4; ++i) {
    for (size_t j = i; j > 0 && Cross(g[j], g[j - 1]) > 0.0; --j) std::swap(g[j], g[j - 1]);
  }
  ConvexPolygon out;
  out.n = 8;
  Vec2 v = -(g[0] + g[1] + g[2] + g[3]);
  for (size_t k = 0; k < 4; ++k) {
    out.v[k] = v;
    v += 2.0 * g[k];
  }
  for (size_t k = 0; k < 4; ++k) {
    out.v[4 + k] = v;
    v -= 2.0 * g[k];
  }
  return out;
}

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr Aabb kEmptyBounds{kInf, kInf, -kInf, -kInf};

void Grow(Aabb* b, double x, double y) {
  b->min_x = std::min(b->min_x, x);
  b->max_x = std::max(b->max_x, x);
  b->min_y = std::min(b->min_y, y);
  b->max_y = std::max(b->max_y, y);
}

Aabb Inflated(Aabb b, double r) {
  b.min_x -= r;
  b.min_y -= r;
  b.max_x += r;
  b.max_y += r;
  return b;
}

}  // namespace

namespace {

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
inline double PointBox2(double x, double y, double bx, double by) {
  const double qx = std::max(std::fabs(x) - bx, 0.0), qy = std::max(std::fabs(y) - by, 0.0);
  return qx * qx + qy * qy;
}

// Smallest squared distance of the corners P +- u +- w to that box.
inline double CornerDist2(double px, double py, double ux, double uy, double wx, double wy,
                          double bx, double by) {
  const double ax = px + ux, ay = py + uy, cx = px - ux, cy = py - uy;
  return std::min(std::min(PointBox2(ax + wx, ay + wy, bx, by), PointBox2(ax - wx, ay - wy, bx, by)),
                  std::min(PointBox2(cx + wx, cy + wy, bx, by), PointBox2(cx - wx, cy - wy, bx, by)));
}

}  // namespace

bool BoxesOverlap(const BoxPair& b, double dx, double dy) { return PairFrames(b, dx, dy).Overlap(b); }

double BoxDistance(const BoxPair& b, double dx, double dy) {
  // Two disjoint convex polygons have a closest pair with a vertex of one of
  // them, so the distance is the smallest corner-to-box distance, the corners
  // of each box taken in the other's frame (where that box is axis-aligned).
  // The boxes are symmetric, so the neighbour corners p_n - p_e + ... = -E + ...
  // may be taken as E + ... .
  const PairFrames f(b, dx, dy);
  if (f.Overlap(b)) return 0.0;
  const double d_e = CornerDist2(f.Dx, f.Dy, b.e_half_len * f.C, b.e_half_len * f.S,
                                 -b.e_half_wid * f.S, b.e_half_wid * f.C, b.n_half_len, b.n_half_wid);
  const double d_n = CornerDist2(f.Ex, f.Ey, b.n_half_len * f.C, -b.n_half_len * f.S,
                                 b.n_half_wid * f.S, b.n_half_wid * f.C, b.e_half_len, b.e_half_wid);
  return std::sqrt(std::min(d_e, d_n));
}

void EgoSweep::Compute(const EgoShape& shape, const dynamics::KinematicState* traj,
                       int num_samples, int first) {
  if (static_cast<int>(x.size()) < num_samples) {
    x.resize(static_cast<size_t>(num_samples));
    y.resize(static_cast<size_t>(num_samples));
    c.resize(static_cast<size_t>(num_samples));
    s.resize(static_cast<size_t>(num_samples));
  }
  const int chunks = (num_samples + kChunk - 1) / kChunk;
  if (static_cast<int>(chunk_bounds.size()) < chunks) chunk_bounds.resize(static_cast<size_t>(chunks));
  std::fill(chunk_bounds.begin(), chunk_bounds.begin() + chunks, kEmptyBounds);
  n = num_samples;
  bounds = kEmptyBounds;
  for (int i = 0; i < num_samples; ++i) {
    const size_t k = static_cast<size_t>(i);
    const double step = i > 0 ? traj[i].heading_rad - traj[i - 1].heading_rad : kInf;
    if (std::fabs(step) <= kMaxSeriesStepRad) {
      double cd, sd;
      SmallAngleCosSin(step, &cd, &sd);
      c[k] = cd * c[k - 1] - sd * s[k - 1];
      s[k] = sd * c[k - 1] + cd * s[k - 1];
    } else {
      c[k] = std::cos(traj[i].heading_rad);
      s[k] = std::sin(traj[i].heading_rad);
    }
    x[k] = traj[i].x_m + shape.box_ahead_of_com_m * c[k];
    y[k] = traj[i].y_m + shape.box_ahead_of_com_m * s[k];
    if (i < first) continue;
    Grow(&bounds, x[k], y[k]);
    Grow(&chunk_bounds[static_cast<size_t>(i / kChunk)], x[k], y[k]);
  }
}

void CollisionChecker::Prepare(const NeighborPrediction* prediction, const EgoShape& ego,
                               const CollisionConfig& config) {
  pred_ = prediction;
  ego_ = ego;
  config_ = config;
  len_ = ego.length_m + 2.0 * config.safety_margin_m + config.front_margin_m;
  wid_ = ego.width_m + 2.0 * config.safety_margin_m;
  // The extended box is centred front_margin / 2 ahead of the footprint centre:
  // the circle around the footprint centre must reach its far corners.
  radius_ = 0.5 * std::hypot(len_, wid_) + 0.5 * config.front_margin_m +
            std::max(0.0, config.vulnerable_margin_m) * std::sqrt(2.0) +
            std::max(0.0, config.max_lateral_extra_m);
  lateral_extra_m_ = 0.0;
  scale_.assign(static_cast<size_t>(prediction != nullptr ? prediction->num_neighbors() : 0), 1.0);
}

CollisionChecker::Pair CollisionChecker::PairFor(int n, double f) const {
  const bool vulnerable = pred_->type(n) == NeighborType::kPedestrian ||
                          pred_->type(n) == NeighborType::kCyclist;
  const double vm = vulnerable ? f * config_.vulnerable_margin_m : 0.0;
  // No following gap to a virtual obstruction (a stop line is a line, not a car).
  const bool obstruction = pred_->type(n) == NeighborType::kObstruction;
  const double m = f * config_.safety_margin_m, fm = obstruction ? 0.0 : f * config_.front_margin_m;
  return Pair{0.5 * (ego_.length_m + fm) + m, 0.5 * ego_.width_m + m + f * lateral_extra_m_, 0.5 * fm,
              0.5 * pred_->length_m(n) + vm, 0.5 * pred_->width_m(n) + vm};
}

bool CollisionChecker::OverlapAt(const dynamics::KinematicState& st, int n, int i, double f) const {
  const PredictedPose& q = pred_->pose(n, i);
  const Pair pp = PairFor(n, f);
  const double c = std::cos(st.heading_rad), sn = std::sin(st.heading_rad);
  const Vec2 rel = ego_.BoxCenter(st) + pp.shift * Vec2(c, sn) - Vec2(q.x_m, q.y_m);
  const BoxPair bp{q.cos_h, q.sin_h, pp.n_half_len, pp.n_half_wid, c, sn, pp.e_half_len, pp.e_half_wid};
  return BoxesOverlap(bp, rel.x(), rel.y());
}

void CollisionChecker::StartFrom(const dynamics::KinematicState& x0) {
  const double max_extra = std::max(0.0, config_.max_lateral_extra_m);
  lateral_extra_m_ = std::clamp(config_.lateral_margin_per_mps * std::fabs(x0.speed_mps),
                                std::clamp(config_.min_lateral_extra_m, 0.0, max_extra), max_extra);
  for (int n = 0; n < pred_->num_neighbors(); ++n) {
    double& f = scale_[static_cast<size_t>(n)];
    f = 1.0;
    if (!OverlapAt(x0, n, 0, 1.0)) continue;
    double lo = 0.0, hi = 1.0;  // free at lo (or overlapping even without margins)
    for (int k = 0; k < 10; ++k) {
      const double mid = 0.5 * (lo + hi);
      (OverlapAt(x0, n, 0, mid) ? hi : lo) = mid;
    }
    f = lo;
  }
}

Aabb CollisionChecker::EgoBounds(const dynamics::KinematicState* traj, int num_samples) const {
  Aabb b = kEmptyBounds;
  for (int i = 0; i < num_samples; ++i) {
    const Vec2 c = ego_.BoxCenter(traj[i]);
    Grow(&b, c.x(), c.y());
  }
  return Inflated(b, radius_);
}

CollisionHit CollisionChecker::Check(const dynamics::KinematicState* traj, int num_samples) const {
  CollisionHit hit;
  if (pred_ == nullptr || pred_->num_neighbors() == 0) return hit;
  num_samples = std::min(num_samples, pred_->num_samples());
  const int first = config_.first_sample;
  if (num_samples <= first) return hit;
  sweep_.Compute(ego_, traj, num_samples, first);
  const Aabb eb = Inflated(sweep_.bounds, radius_);
  const double* ex = sweep_.x.data();
  const double* ey = sweep_.y.data();
  const double* ec = sweep_.c.data();
  const double* es = sweep_.s.data();
  int limit = num_samples;  // only overlaps earlier than the best so far matter
  for (int n = 0; n < pred_->num_neighbors(); ++n) {
    if (!eb.Overlaps(pred_->swept_bounds(n))) continue;
    const PredictedPose* q = pred_->poses_of(n);
    const Aabb* nbc = pred_->chunk_bounds(n);
    const double r = radius_ + pred_->radius_m(n), r2 = r * r;
    const Pair pp = PairFor(n, margin_scale(n));
    BoxPair bp{1.0, 0.0, pp.n_half_len, pp.n_half_wid, 1.0, 0.0, pp.e_half_len, pp.e_half_wid};
    for (int i = first; i < limit; ++i) {
      if (i % EgoSweep::kChunk == 0 || i == first) {
        // Skip the rest of this chunk when its bounds do not meet the neighbour's.
        const int k = i / EgoSweep::kChunk;
        if (!sweep_.chunk_bounds[static_cast<size_t>(k)].OverlapsWithin(nbc[k], r)) {
          i = (k + 1) * EgoSweep::kChunk - 1;
          continue;
        }
      }
      const double dx = ex[i] - q[i].x_m, dy = ey[i] - q[i].y_m;
      if (dx * dx + dy * dy > r2) continue;  // bounding circles apart
      bp.nc = q[i].cos_h;
      bp.ns = q[i].sin_h;
      bp.ec = ec[i];
      bp.es = es[i];
      if (BoxesOverlap(bp, dx + pp.shift * ec[i], dy + pp.shift * es[i])) {
        hit.neighbor = n;
        hit.sample = i;
        limit = i;
        break;
      }
    }
  }
  return hit;
}

bool CollisionChecker::Overlaps(const dynamics::KinematicState& st, int n, int i) const {
  const PredictedPose& q = pred_->pose(n, i);
  const Vec2 rel = ego_.BoxCenter(st) - Vec2(q.x_m, q.y_m);
  const double r = radius_ + pred_->radius_m(n);
  if (rel.squaredNorm() > r * r) return false;  // bounding circles apart
  return OverlapAt(st, n, i, margin_scale(n));
}

}  // namespace autonovi
