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

void EgoSweep::Compute(const EgoShape& shape, const dynamics::KinematicState* traj,
                       int num_samples, int first) {
  if (static_cast<int>(x.size()) < num_samples) {
    x.resize(static_cast<size_t>(num_samples));
    y.resize(static_cast<size_t>(num_samples));
    c.resize(static_cast<size_t>(num_samples));
    s.resize(static_cast<size_t>(num_samples));
  }
  n = num_samples;
  bounds = Aabb{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  for (int i = 0; i < num_samples; ++i) {
    const size_t k = static_cast<size_t>(i);
    c[k] = std::cos(traj[i].heading_rad);
    s[k] = std::sin(traj[i].heading_rad);
    x[k] = traj[i].x_m + shape.box_ahead_of_com_m * c[k];
    y[k] = traj[i].y_m + shape.box_ahead_of_com_m * s[k];
    if (i < first) continue;
    bounds.min_x = std::min(bounds.min_x, x[k]);
    bounds.max_x = std::max(bounds.max_x, x[k]);
    bounds.min_y = std::min(bounds.min_y, y[k]);
    bounds.max_y = std::max(bounds.max_y, y[k]);
  }
}

void CollisionChecker::Prepare(const NeighborPrediction* prediction, const EgoShape& ego,
                               const CollisionConfig& config) {
  pred_ = prediction;
  ego_ = ego;
  config_ = config;
  len_ = ego.length_m + 2.0 * config.safety_margin_m;
  wid_ = ego.width_m + 2.0 * config.safety_margin_m;
  radius_ = 0.5 * std::hypot(len_, wid_);
}

Aabb CollisionChecker::EgoBounds(const dynamics::KinematicState* traj, int num_samples) const {
  Aabb b{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
         -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  for (int i = 0; i < num_samples; ++i) {
    const Vec2 c = ego_.BoxCenter(traj[i]);
    b.min_x = std::min(b.min_x, c.x());
    b.max_x = std::max(b.max_x, c.x());
    b.min_y = std::min(b.min_y, c.y());
    b.max_y = std::max(b.max_y, c.y());
  }
  b.min_x -= radius_;
  b.min_y -= radius_;
  b.max_x += radius_;
  b.max_y += radius_;
  return b;
}

CollisionHit CollisionChecker::Check(const dynamics::KinematicState* traj, int num_samples) const {
  CollisionHit hit;
  if (pred_ == nullptr || pred_->num_neighbors() == 0) return hit;
  num_samples = std::min(num_samples, pred_->num_samples());
  const int first = config_.first_sample;
  if (num_samples <= first) return hit;
  sweep_.Compute(ego_, traj, num_samples, first);
  Aabb eb = sweep_.bounds;
  eb.min_x -= radius_;
  eb.min_y -= radius_;
  eb.max_x += radius_;
  eb.max_y += radius_;
  const double* ex = sweep_.x.data();
  const double* ey = sweep_.y.data();
  int limit = num_samples;  // only overlaps earlier than the best so far matter
  for (int n = 0; n < pred_->num_neighbors(); ++n) {
    if (!eb.Overlaps(pred_->swept_bounds(n))) continue;
    const PredictedPose* q = pred_->poses_of(n);
    const double r = radius_ + pred_->radius_m(n), r2 = r * r;
    for (int i = first; i < limit; ++i) {
      const double dx = ex[i] - q[i].x_m, dy = ey[i] - q[i].y_m;
      if (dx * dx + dy * dy > r2) continue;  // bounding circles apart
      const ConvexPolygon o =
          ControlObstacleShapeCS(q[i].cos_h, q[i].sin_h, pred_->length_m(n), pred_->width_m(n),
                                 sweep_.c[static_cast<size_t>(i)], sweep_.s[static_cast<size_t>(i)],
                                 len_, wid_);
      if (ContainsPoint(o, Vec2(dx, dy))) {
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
  const ConvexPolygon o = ControlObstacleShapeCS(q.cos_h, q.sin_h, pred_->length_m(n),
                                                 pred_->width_m(n), std::cos(st.heading_rad),
                                                 std::sin(st.heading_rad), len_, wid_);
  return ContainsPoint(o, rel);
}

}  // namespace autonovi
