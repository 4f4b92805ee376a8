#include "controller/guiding_path.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

namespace autonovi {

namespace {

Vec2 Rot90(const Vec2& v) { return Vec2(-v.y(), v.x()); }

// Smallest coordinate along heading f (relative to arc.start) over the arc.
double MinForwardCoordinate(const GuidingArc& arc, double heading_rad) {
  const Vec2 f = HeadingVector(heading_rad);
  if (arc.straight) return std::min(0.0, (arc.end - arc.start).dot(f));
  // x(theta) = (center - start).f + r cos(theta - heading), theta over the sweep.
  const double a0 = std::atan2(arc.start.y() - arc.center.y(), arc.start.x() - arc.center.x());
  const double base = (arc.center - arc.start).dot(f);
  const double lo = std::min(a0, a0 + arc.sweep_rad), hi = std::max(a0, a0 + arc.sweep_rad);
  double m = std::min(base + arc.radius_m * std::cos(lo - heading_rad),
                      base + arc.radius_m * std::cos(hi - heading_rad));
  // cos reaches -1 at theta = heading + pi + 2 pi n: inside [lo, hi]?
  const double first = heading_rad + kPi + 2.0 * kPi * std::ceil((lo - heading_rad - kPi) / (2.0 * kPi));
  if (first <= hi) m = std::min(m, base - arc.radius_m);
  return m;
}

}  // namespace

Vec2 GuidingArc::StartTangent() const {
  if (straight) {
    const Vec2 d = end - start;
    const double n = d.norm();
    return n > 0.0 ? Vec2(d / n) : Vec2(1.0, 0.0);
  }
  const Vec2 radial = (start - center) / radius_m;
  return curvature_1pm > 0.0 ? Rot90(radial) : Vec2(-Rot90(radial));
}

Vec2 GuidingArc::PointAt(double s_m) const {
  if (straight) return start + s_m * StartTangent();
  const double a0 = std::atan2(start.y() - center.y(), start.x() - center.x());
  const double a = a0 + s_m * curvature_1pm;  // d(angle)/ds = +-1/r
  return center + radius_m * Vec2(std::cos(a), std::sin(a));
}

GuidingArc ArcThroughPoints(const Vec2& start, const Vec2& mid, const Vec2& end,
                            double straight_radius_m) {
  GuidingArc arc;
  arc.start = start;
  arc.mid = mid;
  arc.end = end;
  const Vec2 b = mid - start, c = end - start;
  const double d = 2.0 * Cross(b, c);
  const double b2 = b.squaredNorm(), c2 = c.squaredNorm();
  if (std::abs(d) > 1e-12 * (b2 + c2)) {
    // Circumcentre relative to start.
    const Vec2 u((c.y() * b2 - b.y() * c2) / d, (b.x() * c2 - c.x() * b2) / d);
    const double r = u.norm();
    if (r <= straight_radius_m) {
      arc.straight = false;
      arc.center = start + u;
      arc.radius_m = r;
      const double sign = d > 0.0 ? 1.0 : -1.0;  // start->mid->end counter-clockwise
      arc.curvature_1pm = sign / r;
      const double a0 = std::atan2(-u.y(), -u.x());
      const double a1 = std::atan2(end.y() - arc.center.y(), end.x() - arc.center.x());
      double sweep = std::fmod(sign * (a1 - a0), 2.0 * kPi);
      if (sweep < 0.0) sweep += 2.0 * kPi;
      arc.sweep_rad = sign * sweep;
      arc.length_m = sweep * r;
      return arc;
    }
  }
  arc.length_m = std::sqrt(c2);
  return arc;
}

bool ArcLeavesFrontHalf(const GuidingArc& arc, double heading_rad) {
  return MinForwardCoordinate(arc, heading_rad) < -1e-6;
}

Vec2 ReflectAboutLine(const Vec2& q, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double n2 = d.squaredNorm();
  if (n2 <= 0.0) return q;
  const Vec2 foot = a + d * ((q - a).dot(d) / n2);
  return 2.0 * foot - q;
}

GuidingArc GuidingArcFor(const Vec2& p, double heading_rad, const Vec2& mid, const Vec2& end,
                         double straight_radius_m) {
  GuidingArc arc = ArcThroughPoints(p, mid, end, straight_radius_m);
  const double back = MinForwardCoordinate(arc, heading_rad);
  if (back >= -1e-6) return arc;
  GuidingArc refl = ArcThroughPoints(p, ReflectAboutLine(mid, p, end), end, straight_radius_m);
  refl.reflected = true;
  // Keep the reflection only if it runs less far behind the vehicle.
  return MinForwardCoordinate(refl, heading_rad) > back ? refl : arc;
}

double TangentCircleCurvature(const Vec2& p, double heading_rad, const Vec2& q) {
  const Vec2 d = q - p;
  const double d2 = d.squaredNorm();
  if (d2 <= 1e-12) return 0.0;
  const double y = Cross(HeadingVector(heading_rad), d);  // left of the heading
  return 2.0 * y / d2;
}

double SteerForCurvature(double curvature_1pm, const dynamics::DynamicsProfile& profile) {
  const double phi = std::atan(profile.wheelbase_m * curvature_1pm);
  return std::clamp(phi, -profile.max_steer_rad, profile.max_steer_rad);
}

namespace {

// Lateral progress a_0 in [0, 1] from the departure towards the destination centre line.
double LaneChangeProgress(const RoadMap& map, const GuidingPathInput& in) {
  const PolylineProjection pd = map.lane(in.departure.lanes->front()).center.Project(in.position);
  const PolylineProjection pt = map.lane(in.destination.lanes->front()).center.Project(in.position);
  const double sum = pd.distance_m + pt.distance_m;
  return sum > 1e-9 ? std::clamp(pd.distance_m / sum, 0.0, 1.0) : 1.0;
}

void CheckTrack(const RoadMap& map, const LaneTrack& t, const char* what) {
  if (t.lanes == nullptr || t.lanes->empty()) {
    throw std::invalid_argument(
        fmt::format("controller/guiding_path.cc: the {} lane sequence is empty", what));
  }
  for (LaneId l : *t.lanes) {
    if (l < 0 || static_cast<size_t>(l) >= map.lanes().size() || map.lane(l).center.empty()) {
      throw std::invalid_argument(fmt::format(
          "controller/guiding_path.cc: the {} lane sequence holds an unknown lane {}", what, l));
    }
  }
}

// Signed curvature of the circle through a, b, c (0 when degenerate).
double ThreePointCurvature(const Vec2& a, const Vec2& b, const Vec2& c) {
  const double den = (b - a).norm() * (c - b).norm() * (c - a).norm();
  return den > 1e-9 ? 2.0 * Cross(b - a, c - a) / den : 0.0;
}

}  // namespace

namespace {

// How far ahead the previews look from speed v: the horizon at v, the braking
// distance v^2 / 2b and the margin, capped at preview_max_distance_m.
double PreviewReach(double speed_mps, const GuidingPathConfig& config, double horizon_s) {
  const double v = std::max(0.0, speed_mps);
  const double b = config.preview_decel_mps2;
  return std::min(config.preview_max_distance_m,
                  v * horizon_s + v * v / (2.0 * b) + config.preview_margin_m);
}

}  // namespace

double CurvePreviewSpeed(const RoadMap& map, const LaneTrack& track, double speed_mps,
                         const dynamics::DynamicsProfile& profile, const GuidingPathConfig& config,
                         double* min_radius_m, double horizon_s) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  if (min_radius_m != nullptr) *min_radius_m = kInf;
  const double b = config.preview_decel_mps2;
  const double step = config.preview_step_m;
  if (!config.curve_preview || !(b > 0.0) || !(step > 0.0)) return kInf;
  const double reach = PreviewReach(speed_mps, config, horizon_s);
  const int m = std::max(1, static_cast<int>(std::lround(config.preview_chord_m / step)));
  const int n = static_cast<int>(std::ceil(reach / step));
  double best = kInf, tightest = kInf;
  // Points P_j at j * step; curvature at P_j from P_{j-m}, P_j, P_{j+m}.
  Vec2 ring[64];
  const int ring_n = 2 * m + 1;
  if (ring_n > 64) return kInf;
  for (int j = 0; j <= n + 2 * m; ++j) {
    ring[j % ring_n] = map.PointAlong(*track.lanes, track.s0_m, j * step).point;
    if (j < 2 * m) continue;
    const int c = j - m;  // centre sample
    const double kappa = std::abs(ThreePointCurvature(ring[(j - 2 * m) % ring_n], ring[c % ring_n],
                                                      ring[j % ring_n]));
    if (kappa < 1e-6) continue;
    const double r = 1.0 / kappa;
    tightest = std::min(tightest, r);
    const double vc = profile.MaxSpeedForRadius(r);
    const double d = std::max(0.0, c * step - config.preview_reach_m);
    best = std::min(best, std::sqrt(vc * vc + 2.0 * b * d));
  }
  if (min_radius_m != nullptr) *min_radius_m = tightest;
  return best;
}

double LimitPreviewSpeed(const RoadMap& map, const LaneTrack& track, double speed_mps,
                         const dynamics::DynamicsProfile& profile, const GuidingPathConfig& config,
                         double horizon_s) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double b = config.preview_decel_mps2;
  if (!config.curve_preview || !(b > 0.0) || track.lanes == nullptr || track.lanes->empty()) return kInf;
  const double reach = PreviewReach(speed_mps, config, horizon_s);
  double best = kInf;
  double d = -track.s0_m;  // from p to the start of the lane at i
  for (size_t i = 0; i < track.lanes->size() && d <= reach; ++i) {
    const LaneId l = (*track.lanes)[i];
    if (i > 0) {
      const double lim = map.lane(l).speed_limit_mps;
      best = std::min(best, std::sqrt(lim * lim + 2.0 * b * std::max(0.0, d)));
    }
    d += map.lane_length(l);
  }
  const Lane& last = map.lane(track.lanes->back());
  if (d <= reach && last.outgoing.empty() && d + config.goal_slack_m < track.goal_m) {
    best = std::min(best, std::sqrt(2.0 * b * std::max(0.0, d - 0.5 * profile.length_m)));
  }
  return best;
}

void ComputeGuidingPath(const RoadMap& map, const GuidingPathInput& in,
                        const dynamics::DynamicsProfile& profile,
                        const GuidingPathConfig& config, GuidingPath* out) {
  CheckTrack(map, in.departure, "departure");
  const bool changing = in.destination.lanes != nullptr;
  if (changing) CheckTrack(map, in.destination, "destination");
  if (!(in.grid.horizon_s > 0.0) || !(in.grid.dt_s > 0.0)) {
    throw std::invalid_argument("controller/guiding_path.cc: horizon and dt must be positive");
  }
  const int k = std::max(2, in.grid.intervals());
  const double v_ref = std::max(in.speed_mps, config.min_lookahead_speed_mps);
  const double a0 = changing ? LaneChangeProgress(map, in) : 0.0;
  const double ramp_k = std::max(1e-9, k * config.lane_change_ramp_fraction);
  out->waypoints.resize(static_cast<size_t>(k));
  for (int j = 1; j <= k; ++j) {
    const double ahead = v_ref * j * in.grid.dt_s;
    Vec2 w = map.PointAlong(*in.departure.lanes, in.departure.s0_m, ahead).point;
    if (changing) {
      const Vec2 wd = map.PointAlong(*in.destination.lanes, in.destination.s0_m, ahead).point;
      const double a = a0 + (1.0 - a0) * std::min(1.0, j / ramp_k);
      w = (1.0 - a) * w + a * wd;
    }
    out->waypoints[static_cast<size_t>(j - 1)] = w;
  }
  out->lane_change_progress = a0;
  out->arc = GuidingArcFor(in.position, in.heading_rad, out->waypoints[static_cast<size_t>(k / 2 - 1)],
                           out->waypoints.back(), config.straight_radius_m);
  out->speed_limit_mps = map.lane(in.departure.lanes->front()).speed_limit_mps;
  // Steering point q: the waypoint at steer_lookahead_s (>= min_steer_lookahead_m ahead).
  const double t_look = std::max(config.steer_lookahead_s, config.min_steer_lookahead_m / v_ref);
  const int jq = std::clamp(static_cast<int>(std::lround(t_look / in.grid.dt_s)), 1, k / 2);
  out->steer_curvature_1pm =
      TangentCircleCurvature(in.position, in.heading_rad, out->waypoints[static_cast<size_t>(jq - 1)]);
  const double kappa = std::abs(out->arc.curvature_1pm);
  out->curve_speed_mps =
      kappa > 1e-12 ? profile.MaxSpeedForRadius(1.0 / kappa) : profile.max_speed_mps;
  const LaneTrack& ahead = changing ? in.destination : in.departure;
  out->preview_speed_mps = CurvePreviewSpeed(map, ahead, in.speed_mps, profile, config,
                                             &out->preview_min_radius_m, in.grid.horizon_s);
  out->preview_speed_mps = std::min(
      out->preview_speed_mps, LimitPreviewSpeed(map, ahead, in.speed_mps, profile, config, in.grid.horizon_s));
  out->curve_speed_mps = std::min(out->curve_speed_mps, out->preview_speed_mps);
  out->rule_speed_cap_mps = in.rule_speed_cap_mps;
  out->target_speed_mps =
      std::max(0.0, std::min({out->speed_limit_mps, out->curve_speed_mps, in.rule_speed_cap_mps,
                              profile.max_speed_mps}));
  out->target_steer_rad = SteerForCurvature(out->steer_curvature_1pm, profile);
}

}  // namespace autonovi
