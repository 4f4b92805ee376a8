// Guiding path (paper, section "Guiding Path", Fig. arcs).
//
// Waypoints w_1..w_k lie on the centre line of the current lane (following the
// route's lane sequence through junctions) at the positions the ego would reach
// at t_j = j * dt, j = 1..k, k = tau / dt, moving at
//     v_ref = max(current speed, min_lookahead_speed_mps),
// so the path has a useful look-ahead from standstill. The guiding arc is the
// circle through (p, w_{k/2}, w_k). The arc must stay within the first two
// quadrants of the ego frame (origin p, the ego's heading as the "up" axis), i.e.
// never run behind the vehicle; when it does (the ego far off the centre line,
// Fig. arcs (B)), w_{k/2} is reflected about the axis p -> w_k, which mirrors the
// arc's initial tangent about the chord.
//
// During a lane change (Fig. arcs (C)) each waypoint is the blend
//     w_j = (1 - a_j) w_j^dep + a_j w_j^dst,
//     a_j = a_0 + (1 - a_0) * min(1, j / (k * ramp_fraction)),
// a_0 being the ego's current lateral progress from the departure towards the
// destination centre line (so the blend starts where the ego is).
//
// Steering from eq. motion:firstorder with a circle of radius r:
//     thetadot = v tan(phi) / L = v / r  =>  tan(phi') = L / r,
// signed: positive (left) when the circle turns counter-clockwise.
// Which circle: the three-point arc's curvature has the right sign only when
// the ego's heading matches the arc's initial tangent. Off the centre line it
// does not (p = (0, 2), w = (15, 0), (30, 0) is a LEFT arc although the ego
// must steer right), so phi' uses the circle through p tangent to the ego's
// heading and through the arc's point w_{k/2}:
//     kappa_steer = 2 y / (x^2 + y^2),  (x, y) = w_{k/2} in the ego frame,
// which is the guiding arc itself whenever the ego is aligned with it (on the
// centre line, on a curve of constant radius) and steers back onto it otherwise.
// The steering look-ahead point q is the (blended) path point at
// steer_lookahead_s of travel at v_ref (at least min_steer_lookahead_m ahead),
// kappa_steer the tangent circle through it; the default (0.8 s) is shorter than
// w_{k/2}: a long look-ahead cuts the inside of tight curves (pure pursuit's
// corner cutting grows with the look-ahead squared over the radius) and, on
// S-bends, aims across the inflection. With steer_lookahead_s >= tau / 2 it is
// w_{k/2}, the paper's arc point.
// Speed: v' = min(lane speed limit, sqrt(mu r g) with r the smaller of the
// guiding-arc and steering radii (profile.MaxSpeedForRadius), the curve
// preview cap, traffic-rule cap).
// Curve preview (an extension of the paper's "current road curvature"): the
// arc through p, w_{k/2}, w_k averages the curvature over the horizon (flat
// across an S-bend's inflection, blind to a curve that starts beyond w_k), so
// the centre line ahead is also sampled every preview_step_m up to
// preview_distance_m = v tau + v^2 / (2 b) + preview_margin_m, its curvature
// kappa(d) taken from the circle through the centre-line points at d - h, d,
// d + h (h = preview_chord_m), and
//     v_preview = min_d sqrt(v_c(d)^2 + 2 b max(0, d - d_0)),
// v_c(d) = MaxSpeedForRadius(1 / |kappa(d)|) (each vehicle's own lateral limit),
// b = preview_decel_mps2 (comfortable braking), d_0 = preview_reach_m: so the ego
// brakes before a curve to reach it at the curve's safe speed and never exceeds
// it inside.
// Limit and road-end preview (the same braking rule for the lanes ahead): a
// lane's speed limit holds from its start, so the ego reaches it there,
//     v_limits = min_l sqrt(v_lim(l)^2 + 2 b max(0, d_l)),
// d_l the distance from p to lane l's start along the track (netconvert sets
// an internal lane's limit to its turn speed, so this is also SUMO's own
// driver's braking into a tight turn, e.g. a 3.65 m/s turnaround); and where
// the track ends in a lane with no outgoing connection (a dead end: no road
// goes on), the ego must be able to stop with its front before that end,
//     v_end = sqrt(2 b max(0, d_end - length / 2)),
// unless the run's goal lies at or before that end (goal_m: the run ends
// there, as SUMO's vehicles arrive, at speed). Both enter v_preview.
#pragma once

#include <array>
#include <limits>
#include <vector>

#include "controller/geometry.h"
#include "controller/planning_grid.h"
#include "controller/road_map.h"
#include "dynamics/profile.h"

namespace autonovi {

struct GuidingPathConfig {
  double min_lookahead_speed_mps = 4.0;  // v_ref floor (look-ahead >= 12 m at tau = 3 s)
  double lane_change_ramp_fraction = 1.0;  // a_j reaches 1 at j = k * this
  double straight_radius_m = 1e5;       // radius above which the arc is a straight line
  double steer_lookahead_s = 0.8;       // steering point q (see above)
  double min_steer_lookahead_m = 4.0;
  bool curve_preview = true;            // the curve preview cap (see above)
  double preview_decel_mps2 = 2.5;      // b
  double preview_step_m = 1.0;
  double preview_chord_m = 4.0;         // h
  double preview_margin_m = 10.0;
  double preview_max_distance_m = 250.0;
  double preview_reach_m = 0.0;         // d_0: curvature this close already counts fully
  // A dead end within this of the goal is the goal's end (RouteConfig's
  // goal_reached_tolerance_m: the ego has arrived that close to it).
  double goal_slack_m = 2.0;
};

// Circle arc from `start` through `mid` to `end` (the guiding arc).
struct GuidingArc {
  Vec2 start = Vec2::Zero(), mid = Vec2::Zero(), end = Vec2::Zero();
  Vec2 center = Vec2::Zero();
  double radius_m = std::numeric_limits<double>::infinity();  // inf: straight
  double curvature_1pm = 0.0;  // signed, > 0 turns left (CCW)
  double sweep_rad = 0.0;      // signed angle swept from start to end about center
  double length_m = 0.0;       // arc length start -> end
  bool straight = true;
  bool reflected = false;      // mid was reflected about start -> end
  // Unit tangent at the start (direction of travel along the arc).
  Vec2 StartTangent() const;
  // Point at arc length s from the start (continues on the circle / line past the end).
  Vec2 PointAt(double s_m) const;
};

// Circle through three points traversed start -> mid -> end. Collinear (or
// nearly: radius > straight_radius_m) points give a straight segment.
GuidingArc ArcThroughPoints(const Vec2& start, const Vec2& mid, const Vec2& end,
                            double straight_radius_m = 1e5);
// True if some point of the arc lies behind the ego (negative coordinate along
// heading_rad measured from arc.start): the arc leaves the first two quadrants.
bool ArcLeavesFrontHalf(const GuidingArc& arc, double heading_rad);
// The guiding arc with the paper's correction: reflect mid about start->end when
// the plain arc leaves the first two quadrants.
GuidingArc GuidingArcFor(const Vec2& p, double heading_rad, const Vec2& mid, const Vec2& end,
                         double straight_radius_m = 1e5);
// Reflection of q about the line through a and b.
Vec2 ReflectAboutLine(const Vec2& q, const Vec2& a, const Vec2& b);

// A lane sequence and the ego's arc length on its first lane.
struct LaneTrack {
  const std::vector<LaneId>* lanes = nullptr;  // consecutive lanes incl. internal ones
  double s0_m = 0.0;
  // Distance from s0_m along the track to the run's goal (+inf: no goal on it).
  double goal_m = std::numeric_limits<double>::infinity();
};

struct GuidingPathInput {
  Vec2 position = Vec2::Zero();  // p (centre of mass)
  double heading_rad = 0.0;
  double speed_mps = 0.0;
  LaneTrack departure;           // the current lane and its continuation
  LaneTrack destination;         // lanes != nullptr: lane change towards them
  double rule_speed_cap_mps = std::numeric_limits<double>::infinity();  // traffic rules
  PlanningGrid grid;             // tau and the waypoint spacing dt (w_j at j dt, j = 1..k)
};

struct GuidingPath {
  std::vector<Vec2> waypoints;  // w_1..w_k
  GuidingArc arc;
  double lane_change_progress = 0.0;  // a_0 (0 when not changing lanes)
  double speed_limit_mps = 0.0;       // of the current lane
  double steer_curvature_1pm = 0.0;   // kappa_steer (see above)
  double curve_speed_mps = 0.0;       // sqrt(mu r g) from the profile (arc, steering, preview)
  double preview_speed_mps = 0.0;     // v_preview (+inf when disabled or straight ahead)
  double preview_min_radius_m = 0.0;  // tightest centre-line radius in the preview (+inf: none)
  double rule_speed_cap_mps = 0.0;
  double target_speed_mps = 0.0;      // v'
  double target_steer_rad = 0.0;      // phi'
};

// Computes the guiding path into `out` (reusing its buffers). Throws
// std::invalid_argument when the departure track is missing or empty.
void ComputeGuidingPath(const RoadMap& map, const GuidingPathInput& in,
                        const dynamics::DynamicsProfile& profile,
                        const GuidingPathConfig& config, GuidingPath* out);

// v_preview of the header along `track` (the centre line ahead of s0_m) for a
// vehicle at speed_mps; `min_radius_m` (optional) receives the tightest radius.
// The preview reaches v tau + v^2 / (2 b) + margin ahead (tau: horizon_s).
double CurvePreviewSpeed(const RoadMap& map, const LaneTrack& track, double speed_mps,
                         const dynamics::DynamicsProfile& profile, const GuidingPathConfig& config,
                         double* min_radius_m = nullptr, double horizon_s = 3.0);

// min(v_limits, v_end) of the header along `track` for a vehicle at speed_mps
// (+inf when nothing ahead within the preview's reach binds).
double LimitPreviewSpeed(const RoadMap& map, const LaneTrack& track, double speed_mps,
                         const dynamics::DynamicsProfile& profile, const GuidingPathConfig& config,
                         double horizon_s = 3.0);

// Curvature of the circle through p tangent to heading_rad and through q
// (2 y / (x^2 + y^2) in the frame of p; 0 when q == p).
double TangentCircleCurvature(const Vec2& p, double heading_rad, const Vec2& q);
// Steering of a circle of signed curvature kappa: atan(L kappa), clamped to
// +-profile.max_steer_rad.
double SteerForCurvature(double curvature_1pm, const dynamics::DynamicsProfile& profile);

}  // namespace autonovi
