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
    // An exhausted polygon has no next edge (pa[na + 1] does not exist).
    const Vec2 ea = i < na ? Vec2(pa[static_cast<size_t>(i + 1)] - pa[static_cast<size_t>(i)]) : Vec2::Zero();
    const Vec2 eb = j < nb ? Vec2(pb[static_cast<size_t>(j + 1)] - pb[static_cast<size_t>(j)]) : Vec2::Zero();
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
constexpr double kSqrt2 = 1.4142135623730951;

void Grow(Aabb* b, double x, double y) {
  b->min_x = std::min(b->min_x, x);
  b->max_x = std::max(b->max_x, x);
  b->min_y = std::min(b->min_y, y);
  b->max_y = std::max(b->max_y, y);
}

}  // namespace


void EgoSweep::Compute(const EgoShape& shape, const dynamics::KinematicState* traj,
                       int num_samples, int first, double half_len_m, double half_wid_m,
                       double shift_m) {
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
  // A constant yaw rate repeats its heading step bit for bit while the
  // heading stays in one binade, and the step's rotation with it.
  double last_step = std::numeric_limits<double>::quiet_NaN(), cd = 1.0, sd = 0.0;
  for (int i = 0; i < num_samples; ++i) {
    const size_t k = static_cast<size_t>(i);
    const double step = i > 0 ? traj[i].heading_rad - traj[i - 1].heading_rad : kInf;
    if (std::fabs(step) <= kMaxSeriesStepRad) {
      if (!(step == last_step)) {
        last_step = step;
        SmallAngleCosSin(step, &cd, &sd);
      }
      c[k] = cd * c[k - 1] - sd * s[k - 1];
      s[k] = sd * c[k - 1] + cd * s[k - 1];
    } else {
      c[k] = std::cos(traj[i].heading_rad);
      s[k] = std::sin(traj[i].heading_rad);
    }
    x[k] = traj[i].x_m + shape.box_ahead_of_com_m * c[k];
    y[k] = traj[i].y_m + shape.box_ahead_of_com_m * s[k];
    if (i < first) continue;
    // Footprint of the bounded box: centre shift_m ahead, half extents
    // |c| L + |s| W along x and |s| L + |c| W along y.
    const double ac = std::fabs(c[k]), as = std::fabs(s[k]);
    const double bx = x[k] + shift_m * c[k], by = y[k] + shift_m * s[k];
    const double hx = ac * half_len_m + as * half_wid_m, hy = as * half_len_m + ac * half_wid_m;
    Aabb& cb = chunk_bounds[static_cast<size_t>(i / kChunk)];
    cb.min_x = std::min(cb.min_x, bx - hx);
    cb.max_x = std::max(cb.max_x, bx + hx);
    cb.min_y = std::min(cb.min_y, by - hy);
    cb.max_y = std::max(cb.max_y, by + hy);
  }
  for (int k = first / kChunk; k < chunks; ++k) {
    const Aabb& cb = chunk_bounds[static_cast<size_t>(k)];
    Grow(&bounds, cb.min_x, cb.min_y);
    Grow(&bounds, cb.max_x, cb.max_y);
  }
}

void CollisionChecker::Prepare(const NeighborPrediction* prediction, const EgoShape& ego,
                               const CollisionConfig& config) {
  pred_ = prediction;
  ego_ = ego;
  config_ = config;
  len_ = ego.length_m + 2.0 * config.safety_margin_m + config.front_margin_m;
  wid_ = ego.width_m + 2.0 * config.safety_margin_m;
  lateral_extra_m_ = 0.0;
  met_lateral_extra_m_ = 0.0;
  scale_.assign(static_cast<size_t>(prediction != nullptr ? prediction->num_neighbors() : 0), 1.0);
  met_.assign(scale_.size(), 0);
  standing_.assign(scale_.size(), 0);
  contact_d2_.assign(scale_.size(), -1.0);
  CachePairs();
}

void CollisionChecker::CachePairs() {
  const int nn = pred_ != nullptr ? pred_->num_neighbors() : 0;
  pairs_.resize(static_cast<size_t>(nn));
  for (int n = 0; n < nn; ++n) {
    CachedPair& c = pairs_[static_cast<size_t>(n)];
    c.pair = PairFor(n, margin_scale(n));
    // The neighbour's inflated box grows its footprint bounds by at most
    // sqrt(2) times the inflation.
    c.grow_m = kSqrt2 * (c.pair.n_half_len - 0.5 * pred_->length_m(n));
    const double r = std::hypot(c.pair.e_half_len, c.pair.e_half_wid) +
                     std::hypot(c.pair.n_half_len, c.pair.n_half_wid);
    c.reach2 = r * r;
  }
  big_ = PairFor(-1, 1.0);
}

CollisionChecker::Pair CollisionChecker::PairFor(int n, double f) const {
  // n < 0: the ego box of full margins with the following gap, which contains
  // the ego box of every pair (a smaller f or no gap shrinks it about its rear).
  const NeighborType type = n >= 0 ? pred_->type(n) : NeighborType::kVehicle;
  const bool vulnerable = type == NeighborType::kPedestrian || type == NeighborType::kCyclist;
  const bool kerb = n >= 0 && static_cast<size_t>(n) < standing_.size() && standing_[static_cast<size_t>(n)] != 0;
  const double vm = vulnerable ? f * (kerb ? config_.standing_vulnerable_margin_m : config_.vulnerable_margin_m) : 0.0;
  // No following gap to a virtual obstruction (a stop line is a line, not a car).
  const bool obstruction = type == NeighborType::kObstruction;
  // The following gap is kept from what the ego follows, not from a vehicle it
  // meets (heading against the ego's direction: CollisionConfig).
  const bool met = n >= 0 && static_cast<size_t>(n) < met_.size() && met_[static_cast<size_t>(n)] != 0;
  const double m = f * config_.safety_margin_m, fm = obstruction || met ? 0.0 : f * config_.front_margin_m;
  const double n_len = n >= 0 ? pred_->length_m(n) : 0.0, n_wid = n >= 0 ? pred_->width_m(n) : 0.0;
  const double side = met || kerb ? met_lateral_extra_m_ : lateral_extra_m_;
  return Pair{0.5 * (ego_.length_m + fm) + m, 0.5 * ego_.width_m + m + f * side, 0.5 * fm,
              0.5 * n_len + vm, 0.5 * n_wid + vm};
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
  const double v0 = std::fabs(x0.speed_mps);
  const double floor = std::clamp(config_.min_lateral_extra_m, 0.0, max_extra);
  const double ramp = config_.lateral_floor_speed_mps > 0.0 ? std::min(1.0, v0 / config_.lateral_floor_speed_mps) : 1.0;
  lateral_extra_m_ = std::clamp(config_.lateral_margin_per_mps * v0, floor, max_extra);
  met_lateral_extra_m_ = std::clamp(config_.lateral_margin_per_mps * v0, floor * ramp, max_extra);
  const double ec = std::cos(x0.heading_rad), es = std::sin(x0.heading_rad);
  for (int n = 0; n < pred_->num_neighbors(); ++n) {
    const PredictedPose& q0 = pred_->pose(n, 0);
    const bool facing = ec * q0.cos_h + es * q0.sin_h < 0.0;
    const bool still = std::fabs(q0.speed_mps) < config_.met_standing_speed_mps;
    const NeighborType type = pred_->type(n);
    met_[static_cast<size_t>(n)] = type == NeighborType::kVehicle && facing && still;
    standing_[static_cast<size_t>(n)] = still && (pred_->on_footway(n) || (type == NeighborType::kCyclist && facing));
  }
  for (int n = 0; n < pred_->num_neighbors(); ++n) {
    double& f = scale_[static_cast<size_t>(n)];
    f = 1.0;
    contact_d2_[static_cast<size_t>(n)] = -1.0;
    if (!OverlapAt(x0, n, 0, 1.0)) continue;
    double lo = 0.0, hi = 1.0;  // free at lo (or overlapping even without margins)
    for (int k = 0; k < 10; ++k) {
      const double mid = 0.5 * (lo + hi);
      (OverlapAt(x0, n, 0, mid) ? hi : lo) = mid;
    }
    f = lo;
    if (f == 0.0 && OverlapAt(x0, n, 0, 0.0)) {  // in contact (see CollisionConfig)
      const PredictedPose& q0 = pred_->pose(n, 0);
      const double d = std::max(0.0, (ego_.BoxCenter(x0) - Vec2(q0.x_m, q0.y_m)).norm() - config_.contact_tolerance_m);
      contact_d2_[static_cast<size_t>(n)] = d * d;
    }
  }
  CachePairs();
}

CollisionHit CollisionChecker::Check(const dynamics::KinematicState* traj, int num_samples,
                                     int neighbor_end) const {
  CollisionHit hit;
  if (pred_ == nullptr || pred_->num_neighbors() == 0) return hit;
  num_samples = std::min(num_samples, pred_->num_samples());
  const int first = config_.first_sample;
  if (num_samples <= first) return hit;
  // The ego's bounds are those of the largest box any pair uses (full margins,
  // following gap): every pair's ego box lies inside it (PairFor).
  sweep_.Compute(ego_, traj, num_samples, first, big_.e_half_len, big_.e_half_wid, big_.shift);
  const double* ex = sweep_.x.data();
  const double* ey = sweep_.y.data();
  const double* ec = sweep_.c.data();
  const double* es = sweep_.s.data();
  int limit = num_samples;  // only overlaps earlier than the best so far matter
  const int n_end = std::min(pred_->num_neighbors(), neighbor_end);
  for (int n = 0; n < n_end; ++n) {
    const CachedPair& cp = pairs_[static_cast<size_t>(n)];
    const Pair& pp = cp.pair;
    const double grow = cp.grow_m, r2 = cp.reach2;
    if (!sweep_.bounds.OverlapsWithin(pred_->swept_bounds(n), grow)) continue;
    const PredictedPose* q = pred_->poses_of(n);
    const Aabb* nbc = pred_->chunk_bounds(n);
    BoxPair bp{1.0, 0.0, pp.n_half_len, pp.n_half_wid, 1.0, 0.0, pp.e_half_len, pp.e_half_wid};
    for (int i = first; i < limit; ++i) {
      if (i % EgoSweep::kChunk == 0 || i == first) {
        // Skip the rest of this chunk when its bounds do not meet the neighbour's.
        const int k = i / EgoSweep::kChunk;
        if (!sweep_.chunk_bounds[static_cast<size_t>(k)].OverlapsWithin(nbc[k], grow)) {
          i = (k + 1) * EgoSweep::kChunk - 1;
          continue;
        }
      }
      const double dx = ex[i] + pp.shift * ec[i] - q[i].x_m, dy = ey[i] + pp.shift * es[i] - q[i].y_m;
      if (dx * dx + dy * dy > r2) continue;  // bounding circles apart
      bp.nc = q[i].cos_h;
      bp.ns = q[i].sin_h;
      bp.ec = ec[i];
      bp.es = es[i];
      if (BoxesOverlap(bp, dx, dy) && Deepens(n, dx, dy)) {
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
  if (!OverlapAt(st, n, i, margin_scale(n))) return false;
  if (n < 0 || static_cast<size_t>(n) >= contact_d2_.size()) return true;
  const PredictedPose& q = pred_->pose(n, i);
  const Vec2 rel = ego_.BoxCenter(st) - Vec2(q.x_m, q.y_m);  // no following gap at scale 0
  return Deepens(n, rel.x(), rel.y());
}

}  // namespace autonovi
