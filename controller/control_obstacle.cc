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
  if (ContainsPoint(poly, p)) return 0.0;
  double d = std::numeric_limits<double>::infinity();
  for (int k = 0; k < poly.n; ++k) {
    d = std::min(d, PointSegmentDistance(p, poly.v[static_cast<size_t>(k)],
                                         poly.v[static_cast<size_t>((k + 1) % poly.n)]));
  }
  return d;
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

bool CollisionChecker::Overlaps(const dynamics::KinematicState& s, int n, int i) const {
  const PredictedPose& q = pred_->pose(n, i);
  const Vec2 rel = ego_.BoxCenter(s) - Vec2(q.x_m, q.y_m);
  const double r = radius_ + pred_->radius_m(n);
  if (rel.squaredNorm() > r * r) return false;  // bounding circles apart
  const ConvexPolygon o = ControlObstacleShape(q.heading_rad, pred_->length_m(n),
                                               pred_->width_m(n), s.heading_rad, len_, wid_);
  return ContainsPoint(o, rel);
}

CollisionHit CollisionChecker::Check(const dynamics::KinematicState* traj, int num_samples) const {
  CollisionHit hit;
  if (pred_ == nullptr || pred_->num_neighbors() == 0) return hit;
  num_samples = std::min(num_samples, pred_->num_samples());
  const Aabb eb = EgoBounds(traj + config_.first_sample, num_samples - config_.first_sample);
  int limit = num_samples;  // only overlaps earlier than the best so far matter
  for (int n = 0; n < pred_->num_neighbors(); ++n) {
    if (!eb.Overlaps(pred_->swept_bounds(n))) continue;
    for (int i = config_.first_sample; i < limit; ++i) {
      if (Overlaps(traj[i], n, i)) {
        hit.neighbor = n;
        hit.sample = i;
        limit = i;
        break;
      }
    }
  }
  return hit;
}

}  // namespace autonovi
