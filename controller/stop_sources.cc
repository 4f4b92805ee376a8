#include "controller/stop_sources.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "controller/control_obstacle.h"

namespace autonovi {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// A crossing pedestrian relative to a lane: arc length, lateral offset and
// lateral speed (left positive), and the corridor half width it must leave.
struct PedestrianOnLane {
  double s_m = 0.0, lateral_m = 0.0, lateral_speed_mps = 0.0, corridor_m = 0.0, half_m = 0.0;
};

// Whether the pedestrian is in the corridor now or enters it within tau.
bool InCorridorWithin(const PedestrianOnLane& q, double tau_s) {
  if (std::fabs(q.lateral_m) < q.corridor_m) return true;
  const double toward = q.lateral_m > 0.0 ? -q.lateral_speed_mps : q.lateral_speed_mps;
  return toward > 1e-6 && (std::fabs(q.lateral_m) - q.corridor_m) / toward <= tau_s;
}

// The candidate stop of one pedestrian (distance from the ego front, lane, s).
struct PedestrianCandidate {
  double d = kInf;
  LaneId lane = kNone;
  double s = 0.0;
  bool yields = false;       // this pedestrian asks for a stop
  bool latched_seen = false;  // the latched pedestrian is still relevant
};

// Standing or walking on a sidewalk: its lane is closed to vehicles (SUMO's
// sidewalks, allow="pedestrian") and its centre lies within that lane's width
// (SUMO keeps a pedestrian moved onto the roadway mapped to the sidewalk).
bool OnSidewalk(const RoadMap& map, const Neighbor& nb) {
  if (nb.lane == kNone) return false;
  const Lane& l = map.lane(nb.lane);
  if (l.Allows("passenger") || l.Allows("bicycle") || !l.Allows("pedestrian")) return false;
  return std::fabs(map.Project(nb.lane, nb.box.center).lateral_m) <= 0.5 * l.width_m;
}

PedestrianCandidate EvaluatePedestrian(const StopSourceInput& in, const PedestrianStopConfig& cfg,
                                       const Neighbor& nb, const PedestrianYieldState& state) {
  const RoadMap& map = *in.map;
  PedestrianCandidate out;
  const bool latched = nb.id == state.id;
  const double v = nb.velocity.norm();
  const double min_sin = std::sin(cfg.crossing_min_angle_rad);
  // Along the lane sequence ahead: the first lane whose span holds it.
  double start = -in.front_s_m;
  for (LaneId l : *in.lanes) {
    const double len = map.lane_length(l);
    const LanePosition lp = map.Project(l, nb.box.center);
    if (lp.s_m <= 1e-6 || lp.s_m >= len - 1e-6) {
      start += len;
      continue;
    }
    const Vec2 t = HeadingVector(map.HeadingOnLane(l, lp.s_m));
    PedestrianOnLane q;
    q.s_m = lp.s_m;
    q.lateral_m = lp.lateral_m;
    q.lateral_speed_mps = Cross(t, nb.velocity);
    q.half_m = 0.5 * std::max(nb.box.length_m, nb.box.width_m);
    q.corridor_m = 0.5 * map.lane(l).width_m + q.half_m + cfg.clear_margin_m;
    const bool crossing = v >= cfg.min_speed_mps && std::fabs(q.lateral_speed_mps) >= min_sin * v;
    const bool inside = InCorridorWithin(q, in.horizon_s);
    // On a sidewalk the pedestrian is off the roadway, where it belongs: it
    // asks for a stop only while it walks across toward the lane, never by
    // the latch (walking along the sidewalk beside the lane is not crossing).
    const bool sidewalk = OnSidewalk(map, nb);
    // Latched and the ego not yet stopped: the stop stays even once it is out.
    const bool hold = latched && !sidewalk && !state.stopped && start + q.s_m > 0.0;
    out.latched_seen = latched && (inside || hold) && (!sidewalk || crossing);
    out.yields = ((inside && (crossing || (latched && !sidewalk))) || hold) && start + q.s_m > 0.0;
    out.d = start + q.s_m - q.half_m - cfg.gap_m;
    out.lane = l;
    out.s = q.s_m - q.half_m - cfg.gap_m;
    return out;
  }
  return out;
}

}  // namespace

void ProposePedestrianStop(const StopSourceInput& in, const PedestrianStopConfig& cfg,
                           const std::vector<Neighbor>& neighbors, PedestrianYieldState& state,
                           StopList* stops) {
  if (!cfg.enabled || in.lanes == nullptr || in.lanes->empty()) {
    state.id.clear();
    return;
  }
  const RoadMap& map = *in.map;
  PedestrianCandidate best;
  bool latched_seen = false;
  for (const Neighbor& nb : neighbors) {
    if (nb.type != NeighborType::kPedestrian) continue;
    // On a crossing or walking area the junction's right of way applies.
    if (nb.lane != kNone && map.edge(map.lane(nb.lane).edge).function != EdgeFunction::kNormal) continue;
    const PedestrianCandidate c = EvaluatePedestrian(in, cfg, nb, state);
    latched_seen = latched_seen || c.latched_seen;
    if (!c.yields || !(c.d < best.d) || !(c.d < cfg.range_m)) continue;
    best = c;
    if (nb.id != state.id && state.id.empty()) {
      state.id = nb.id;
      state.stopped = false;
      latched_seen = true;
    }
  }
  if (std::fabs(in.ego_speed_mps) < cfg.stopped_speed_mps) state.stopped = true;
  // The latched yield ends once that pedestrian is out of the corridor after
  // the ego stopped, or no longer ahead on the lane sequence.
  if (!latched_seen) state.id.clear();
  if (best.lane == kNone) return;
  stops->push_back(MakeStop(map, best.lane, std::max(0.0, best.s), best.d, in.braking,
                            RuleReason::kPedestrian));
}

namespace {

// Where a vehicle's box at `center` first spans the corridor of the lane
// sequence ahead, heading across it: the stop's distance along the sequence
// from the ego front and its lane / arc length; false if it does not.
bool BlocksAt(const StopSourceInput& in, const BlockerStopConfig& cfg, const Neighbor& nb,
              const Vec2& center, double* d_out, LaneId* lane_out, double* s_out) {
  const RoadMap& map = *in.map;
  const auto corners = RectangleAtOrigin(nb.box.heading_rad, nb.box.length_m, nb.box.width_m);
  double start = -in.front_s_m;
  for (LaneId l : *in.lanes) {
    const double len = map.lane_length(l), half = 0.5 * map.lane(l).width_m;
    // Its box spans part of this lane's corridor (corner offsets straddle it)
    // within the lane's length: s_min the nearest corner's arc length.
    double s_min = kInf, lo = kInf, hi = -kInf;
    bool on_lane = false;
    for (const Vec2& c : corners) {
      const LanePosition lp = map.Project(l, center + c);
      lo = std::min(lo, lp.lateral_m);
      hi = std::max(hi, lp.lateral_m);
      s_min = std::min(s_min, lp.s_m);
      on_lane = on_lane || (lp.s_m > 1e-6 && lp.s_m < len - 1e-6);
    }
    if (!on_lane || lo >= half || hi <= -half) s_min = kInf;
    // Across the lane only (a car queued along it is the collision check's).
    const double rel = nb.box.heading_rad - map.HeadingOnLane(l, std::min(s_min, len));
    if (std::isfinite(s_min) && std::fabs(std::sin(rel)) < std::sin(cfg.crossing_min_angle_rad)) return false;
    if (std::isfinite(s_min)) {
      if (!(start + s_min > 0.0)) return false;
      *d_out = start + s_min - cfg.standoff_m;
      *lane_out = l;
      *s_out = s_min - cfg.standoff_m;
      return true;
    }
    start += len;
  }
  return false;
}

}  // namespace

void ProposeBlockerStop(const StopSourceInput& in, const BlockerStopConfig& cfg,
                        const PredictionConfig& prediction, const std::vector<Neighbor>& neighbors,
                        StopList* stops) {
  if (!(cfg.standoff_m > 0.0) || in.lanes == nullptr || in.lanes->empty()) return;
  double best_d = kInf, best_s = 0.0;
  LaneId best_lane = kNone;
  for (const Neighbor& nb : neighbors) {
    if (nb.type != NeighborType::kVehicle) continue;
    const bool standing = nb.velocity.norm() <= cfg.max_speed_mps;
    // A vehicle moving across the road off any lane may stop anywhere on its path.
    if (!standing && (!cfg.anticipate_crossing || FollowsLane(*in.map, nb, prediction))) continue;
    const double step = cfg.path_step_s;
    const int n_t = standing ? 1 : std::max(1, static_cast<int>(in.horizon_s / step) + 1);
    for (int k = 0; k < n_t; ++k) {
      double d = 0.0, s_stop = 0.0;
      LaneId lane = kNone;
      if (!BlocksAt(in, cfg, nb, nb.box.center + (k * step) * nb.velocity, &d, &lane, &s_stop)) continue;
      if (d < best_d && d < cfg.range_m) {
        best_d = d;
        best_lane = lane;
        best_s = s_stop;
      }
      break;
    }
  }
  if (best_lane == kNone) return;
  StopPoint p = MakeStop(*in.map, best_lane, std::max(0.0, best_s), best_d, in.braking,
                         RuleReason::kBlocked);
  p.occupant = StopOccupant::kObject;
  stops->push_back(p);
}

}  // namespace autonovi
