#include "controller/right_of_way.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace autonovi {


namespace {

// The polyline a connection drives through the junction: its via lanes, or
// the straight segment from the stop line to the destination lane's start.
std::vector<Vec2> ConnectionPath(const RoadMap& map, ConnectionId c, std::vector<LaneId>* via) {
  const Connection& con = map.connection(c);
  *via = map.ViaChain(c);
  std::vector<Vec2> pts;
  for (LaneId l : *via) {
    for (const Vec2& p : map.lane(l).center.points()) {
      if (pts.empty() || (pts.back() - p).norm() > 1e-9) pts.push_back(p);
    }
  }
  if (pts.size() < 2) {
    pts = {map.PointOnLane(con.from_lane, map.lane_length(con.from_lane)), map.PointOnLane(con.to_lane, 0.0)};
  }
  return pts;
}

// First crossing of two polylines (in a's order): arc lengths on both and the point.
bool FirstCrossing(const std::vector<Vec2>& a, const std::vector<Vec2>& b, double* sa, double* sb, Vec2* pt) {
  double acc_a = 0.0;
  for (size_t i = 0; i + 1 < a.size(); ++i) {
    const Vec2 p = a[i], r = a[i + 1] - a[i];
    double best_t = 2.0, best_sb = 0.0;
    double acc_b = 0.0;
    for (size_t j = 0; j + 1 < b.size(); ++j) {
      const Vec2 q = b[j], s = b[j + 1] - b[j];
      const double den = Cross(r, s);
      if (std::abs(den) > 1e-12) {
        const double t = Cross(q - p, s) / den;
        const double u = Cross(q - p, r) / den;
        if (t >= 0.0 && t <= 1.0 && u >= 0.0 && u <= 1.0 && t < best_t) {
          best_t = t;
          best_sb = acc_b + u * s.norm();
        }
      }
      acc_b += s.norm();
    }
    if (best_t <= 1.0) {
      *sa = acc_a + best_t * r.norm();
      *sb = best_sb;
      *pt = p + best_t * r;
      return true;
    }
    acc_a += r.norm();
  }
  return false;
}

double PathLength(const std::vector<Vec2>& pts) {
  double len = 0.0;
  for (size_t i = 0; i + 1 < pts.size(); ++i) len += (pts[i + 1] - pts[i]).norm();
  return len;
}

std::vector<LaneId> IncomingLanes(const RoadMap& map, JunctionId j) {
  std::vector<LaneId> lanes = map.junction(j).incoming_lanes;
  if (lanes.empty()) {
    for (size_t i = 0; i < map.lanes().size(); ++i) {
      const Lane& l = map.lanes()[i];
      if (!l.internal && map.edge(l.edge).to == j) lanes.push_back(static_cast<LaneId>(i));
    }
  }
  return lanes;
}

}  // namespace

std::vector<FoePath> FindFoePaths(const RoadMap& map, ConnectionId ego_connection) {
  std::vector<FoePath> foes;
  const Connection& ec = map.connection(ego_connection);
  const EdgeId ego_from = map.lane(ec.from_lane).edge;
  const JunctionId j = map.edge(ego_from).to;
  if (j == kNone) return foes;
  std::vector<LaneId> ego_via;
  const std::vector<Vec2> ego_path = ConnectionPath(map, ego_connection, &ego_via);
  for (LaneId l : IncomingLanes(map, j)) {
    const Lane& ln = map.lane(l);
    // Foes are vehicles and cyclists; sidewalks (pedestrian-only) are not approaches.
    if (ln.edge == ego_from || ln.internal || !(ln.Allows("passenger") || ln.Allows("bicycle"))) continue;
    for (ConnectionId c : ln.outgoing) {
      if (map.edge(map.lane(map.connection(c).to_lane).edge).function != EdgeFunction::kNormal) continue;
      FoePath f;
      f.connection = c;
      f.approach_lane = l;
      const std::vector<Vec2> path = ConnectionPath(map, c, &f.via);
      f.merge = map.connection(c).to_lane == ec.to_lane;
      if (f.merge) {
        f.conflict_point = path.back();
        f.conflict_s_m = PathLength(path);
        f.ego_conflict_s_m = PathLength(ego_path);
      } else if (!FirstCrossing(ego_path, path, &f.ego_conflict_s_m, &f.conflict_s_m, &f.conflict_point)) {
        continue;
      }
      foes.push_back(std::move(f));
    }
  }
  return foes;
}

bool FoeArrivesWithin(const RoadMap& map, const YieldRequest& yield, const std::vector<Neighbor>& neighbors,
                      double time_gap_s) {
  constexpr double kInsideZoneM = 3.0;
  for (const FoePath& f : yield.foes) {
    for (const Neighbor& n : neighbors) {
      if (n.lane == kNone) continue;
      const double front = n.lane_s_m + 0.5 * n.box.length_m;
      double dist = 0.0;
      if (n.lane == f.approach_lane) {
        dist = map.lane_length(n.lane) - front + f.conflict_s_m;
      } else {
        auto it = std::find(f.via.begin(), f.via.end(), n.lane);
        if (it == f.via.end()) continue;
        double before = 0.0;
        for (auto k = f.via.begin(); k != it; ++k) before += map.lane_length(*k);
        dist = f.conflict_s_m - (before + front);
        if (dist <= 0.0) {
          if (dist >= -(kInsideZoneM + n.box.length_m)) return true;  // in the conflict area now
          continue;                                                   // already past it
        }
      }
      if (dist / std::max(n.speed_mps, 0.1) <= time_gap_s) return true;
    }
  }
  return false;
}


// ------------------------------------------------------- junction logic ---

namespace {

// The ego's path through the junction and its via lanes.
struct EgoPath {
  std::vector<LaneId> via;
  std::vector<Vec2> pts;
};

bool FoeFromConnection(const RoadMap& map, const EgoPath& ego, ConnectionId ego_c, ConnectionId c,
                       FoePath* f) {
  f->connection = c;
  f->approach_lane = map.connection(c).from_lane;
  const std::vector<Vec2> path = ConnectionPath(map, c, &f->via);
  f->merge = map.connection(c).to_lane == map.connection(ego_c).to_lane;
  if (!f->merge && FirstCrossing(ego.pts, path, &f->ego_conflict_s_m, &f->conflict_s_m, &f->conflict_point))
    return true;
  // A merge, or a conflict the logic names without a crossing of the centre
  // lines (paths that touch, merge into neighbouring lanes): the conflict
  // area is where the two paths end.
  f->merge = true;
  f->conflict_point = path.back();
  f->conflict_s_m = PathLength(path);
  f->ego_conflict_s_m = PathLength(ego.pts);
  return true;
}

bool FoeFromCrossing(const RoadMap& map, const EgoPath& ego, LaneId crossing, FoePath* f) {
  const std::vector<Vec2>& pts = map.lane(crossing).center.points();
  f->crossing = true;
  f->via = {crossing};
  return FirstCrossing(ego.pts, pts, &f->ego_conflict_s_m, &f->conflict_s_m, &f->conflict_point);
}

}  // namespace

bool HasJunctionLogic(const RoadMap& map, ConnectionId c) {
  return c != kNone && map.LinkJunction(c) != kNone;
}

std::vector<FoePath> YieldFoes(const RoadMap& map, ConnectionId ego_c) {
  std::vector<FoePath> foes;
  const JunctionId j = map.LinkJunction(ego_c);
  if (j == kNone) return foes;
  const Junction& jn = map.junction(j);
  EgoPath ego;
  ego.pts = ConnectionPath(map, ego_c, &ego.via);
  for (int link : map.MustYieldTo(ego_c)) {
    const size_t k = static_cast<size_t>(link);
    FoePath f;
    const ConnectionId c = k < jn.link_connections.size() ? jn.link_connections[k] : kNone;
    bool ok = false;
    if (c != kNone) {
      ok = FoeFromConnection(map, ego, ego_c, c, &f);
    } else if (k < jn.internal_lanes.size() &&
               map.edge(map.lane(jn.internal_lanes[k]).edge).function == EdgeFunction::kCrossing) {
      ok = FoeFromCrossing(map, ego, jn.internal_lanes[k], &f);
    }
    if (ok) foes.push_back(std::move(f));
  }
  return foes;
}

double ClosedFor(const RoadMap& map, ConnectionId c, const SignalAhead& signal) {
  if (c == kNone) return 0.0;
  const Connection& con = map.connection(c);
  if (con.tl_id != signal.tls_id || con.link_index < 0 ||
      static_cast<size_t>(con.link_index) >= signal.program_state.size()) {
    return 0.0;
  }
  const char state = signal.program_state[static_cast<size_t>(con.link_index)];
  return state == 'r' || state == 'u' ? std::max(0.0, signal.time_to_switch_s) : 0.0;
}

double ThroughSpeed(const RoadMap& map, ConnectionId c, double lateral_accel_mps2) {
  constexpr double kChordM = 4.0, kStepM = 1.0;  // the guiding path's curve preview (guiding_path.h)
  const std::vector<LaneId> via = map.ViaChain(c);
  if (via.empty()) return map.lane(map.connection(c).to_lane).speed_limit_mps;
  double v = std::numeric_limits<double>::infinity();
  for (LaneId l : via) {
    const Lane& lane = map.lane(l);
    v = std::min(v, lane.speed_limit_mps);
    for (double s = 0.0; s <= lane.center.length(); s += kStepM) {
      const double kappa = std::abs(lane.center.CurvatureAt(s, 0.5 * kChordM));
      if (kappa > 1e-9) v = std::min(v, std::sqrt(lateral_accel_mps2 / kappa));
    }
  }
  return v;
}

double TimeToClear(const GapAcceptanceConfig& cfg, const EgoAtJunction& ego, double ego_conflict_s_m,
                   double conflict_width_m) {
  const double d = std::max(0.0, ego.line_distance_m + ego_conflict_s_m + ego.length_m + 0.5 * conflict_width_m);
  const double a = cfg.ego_accel_mps2;
  const double vj = std::max(ego.through_speed_mps, cfg.min_foe_speed_mps);
  const double v0 = std::min(std::max(0.0, ego.speed_mps), vj);
  const double d_up = (vj * vj - v0 * v0) / (2.0 * a);  // road taken to reach v_j
  if (d <= d_up) return (std::sqrt(v0 * v0 + 2.0 * a * d) - v0) / a;
  return (vj - v0) / a + (d - d_up) / vj;
}

namespace {

// Arrival time of neighbour n at foe f's conflict area (< 0: in it now; +inf: not a foe of f).
double ArrivalTime(const RoadMap& map, const GapAcceptanceConfig& cfg, const FoePath& f, const Neighbor& n) {
  constexpr double kNever = std::numeric_limits<double>::infinity();
  if (n.lane == kNone) return kNever;
  const double v = std::max(n.speed_mps, cfg.min_foe_speed_mps);
  if (f.crossing) {  // a pedestrian on the crossing, walking either way
    if (n.lane != f.via.front()) return kNever;
    const double tangent_speed = n.velocity.dot(HeadingVector(map.HeadingOnLane(n.lane, n.lane_s_m)));
    const double ahead = f.conflict_s_m - n.lane_s_m;  // > 0: the point is ahead along the lane
    const double half = 0.5 * std::max(n.box.length_m, n.box.width_m) + cfg.inside_zone_m;
    if (std::fabs(ahead) <= half) return -1.0;
    if (ahead * tangent_speed <= 0.0) return kNever;  // walking away from it
    return (std::fabs(ahead) - half) / std::max(std::fabs(tangent_speed), cfg.min_foe_speed_mps);
  }
  const double front = n.lane_s_m + 0.5 * n.box.length_m;
  if (n.lane == f.approach_lane) return (map.lane_length(n.lane) - front + f.conflict_s_m) / v;
  auto it = std::find(f.via.begin(), f.via.end(), n.lane);
  if (it == f.via.end()) return kNever;
  double before = 0.0;
  for (auto k = f.via.begin(); k != it; ++k) before += map.lane_length(*k);
  const double dist = f.conflict_s_m - (before + front);
  if (dist > 0.0) return dist / v;
  return dist >= -(cfg.inside_zone_m + n.box.length_m) ? -1.0 : kNever;  // in it, or past it
}

// A foe facing red that stops before its line (see the header).
bool StopsForRed(const RoadMap& map, const GapAcceptanceConfig& cfg, const FoePath& f, const Neighbor& n,
                 double gap_s) {
  if (f.closed_for_s < gap_s || n.lane != f.approach_lane) return false;
  const double to_line = map.lane_length(n.lane) - (n.lane_s_m + 0.5 * n.box.length_m);
  const double v = std::max(0.0, n.speed_mps);
  return to_line >= 0.0 && v * v <= 2.0 * cfg.foe_stop_decel_mps2 * to_line;
}

}  // namespace

bool GapAccepted(const RoadMap& map, const GapAcceptanceConfig& cfg, const YieldRequest& yield,
                 const std::vector<Neighbor>& neighbors, const EgoAtJunction& ego, GapRefusal* why) {
  for (const FoePath& f : yield.foes) {
    const double width = f.via.empty() ? 3.2 : map.lane(f.via.front()).width_m;
    const double t_clear = TimeToClear(cfg, ego, f.ego_conflict_s_m, width) + cfg.reaction_time_s;
    for (const Neighbor& n : neighbors) {
      const bool pedestrian = n.type == NeighborType::kPedestrian;
      if (pedestrian != f.crossing || n.type == NeighborType::kObstruction) continue;
      if (StopsForRed(map, cfg, f, n, t_clear)) continue;
      const double t = ArrivalTime(map, cfg, f, n);
      if (t > t_clear) continue;
      if (why != nullptr) *why = GapRefusal{n.id, f.via.empty() ? kNone : f.via.front(), t, t_clear};
      return false;
    }
  }
  return true;
}

}  // namespace autonovi
