#include "controller/traffic_rules.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace autonovi {

double RequiredDecel(double speed_mps, double distance_m) {
  if (speed_mps <= 0.0) return 0.0;
  if (distance_m <= 0.0) return kNoSpeedCap;
  return speed_mps * speed_mps / (2.0 * distance_m);
}

double YellowArrival(double v0, double d, double vj, double b) {
  if (d <= 0.0) return 0.0;
  v0 = std::max(0.0, v0);
  if (v0 <= vj) return v0 > 0.0 ? d / v0 : std::numeric_limits<double>::infinity();
  vj = std::max(0.0, vj);
  const double d_brake = (v0 * v0 - vj * vj) / (2.0 * b);
  if (d_brake <= d) return (d - d_brake) / v0 + (v0 - vj) / b;
  return 2.0 * d / (v0 + vj);
}

namespace {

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

int LanesToCross(const RoadMap& map, LaneId lane, ConnectionId connection) {
  if (lane == kNone || connection == kNone || map.lane(lane).internal) return 0;
  const Connection& con = map.connection(connection);
  const EdgeId edge = map.lane(lane).edge;
  if (map.lane(con.from_lane).edge != edge) return 0;
  const EdgeId to_edge = map.lane(con.to_lane).edge;
  int best = -1;
  for (LaneId l : map.edge(edge).lanes) {
    for (ConnectionId o : map.lane(l).outgoing) {
      if (map.lane(map.connection(o).to_lane).edge != to_edge) continue;
      const int d = std::abs(map.lane(l).index - map.lane(lane).index);
      if (best < 0 || d < best) best = d;
    }
  }
  return std::max(best, 0);
}

bool WrongLaneWaitExhausted(const TrafficRuleConfig& config, const TrafficRuleState& state, double now_s) {
  return state.wrong_lane_standing_since_s >= 0.0 &&
         now_s - state.wrong_lane_standing_since_s >= config.wrong_lane_patience_s - 1e-9;
}

double LeastRoomToLeaveWrongLane(const TrafficRuleConfig& config, int lanes_to_cross) {
  return config.wrong_lane_min_room_m + std::max(0, lanes_to_cross - 1) * config.wrong_lane_merge_room_m;
}

// ---------------------------------------------------------------- rules ---

namespace {

// What the ego approaches this step: junction, approach lane, distance from
// its front bumper to the stop line, and the connection it takes.
struct Approach {
  JunctionId junction = kNone;
  LaneId lane = kNone;
  double distance_m = kNoSpeedCap;
  ConnectionId connection = kNone;
  JunctionType type = JunctionType::kOther;
  bool ego_has_priority = true;
};

ConnectionId DefaultConnection(const RoadMap& map, LaneId lane) {
  if (lane == kNone) return kNone;
  ConnectionId first = kNone;
  for (ConnectionId c : map.lane(lane).outgoing) {
    if (first == kNone) first = c;
    if (map.connection(c).dir == TurnDirection::kStraight) return c;
  }
  return first;
}

Approach FindApproach(const RoadMap& map, const WorldSnapshot& snap, const TrafficRuleInputs& in) {
  Approach a;
  if (snap.junction) {
    a.junction = snap.junction->junction;
    a.lane = snap.junction->approach_lane;
    a.distance_m = snap.junction->distance_m;
    a.connection = snap.junction->connection;
    a.type = snap.junction->type;
    a.ego_has_priority = snap.junction->ego_has_priority;
  } else if (snap.signal && snap.signal->lane != kNone) {
    a.lane = snap.signal->lane;
    a.junction = map.JunctionAtEnd(a.lane);
    a.distance_m = snap.signal->distance_m;
    a.type = JunctionType::kTrafficLight;
  }
  if (in.connection != kNone) a.connection = in.connection;
  if (a.connection == kNone) a.connection = DefaultConnection(map, a.lane);
  if (a.junction == kNone && a.connection != kNone) {
    a.junction = map.edge(map.lane(map.connection(a.connection).from_lane).edge).to;
  }
  return a;
}

struct Ctx {
  const RoadMap& map;
  const TrafficRuleConfig& cfg;
  const WorldSnapshot& snap;
  const TrafficRuleInputs& in;
  TrafficRuleState& state;
  TrafficRuleResult& out;
  RuleReason note = RuleReason::kNoRule;  // what the rules saw when nothing stops the ego (log)
  bool standing_at_wrong_lane = false;    // this update (TrafficRuleState::wrong_lane_standing_since_s)

  bool any_stop() const { return !out.stops.empty(); }
  // The binding proposal so far (nullptr: none).
  const StopPoint* binding() const { return Arbitrate(out.stops); }
};

// Proposes the stop at a line `line_distance_m` ahead on `lane` (the stop
// point stop_margin_m before it), capped by the braking curve.
StopPoint& CapToStop(Ctx& c, LaneId lane, double line_distance_m, RuleReason reason) {
  const double d = line_distance_m - c.cfg.stop_margin_m;
  const double s = lane != kNone ? std::max(0.0, c.map.StopLineS(lane) - c.cfg.stop_margin_m) : 0.0;
  c.out.stops.push_back(MakeStop(c.map, lane, s, d, BrakingCurve{c.cfg.stop_decel_mps2, c.in.grid.dt_s}, reason));
  return c.out.stops.back_mut();
}

void SignalRule(Ctx& c) {
  const SignalAhead& s = *c.snap.signal;
  if (s.distance_m > c.cfg.lookahead_m) return;
  const bool same_light = c.state.yellow_tls == s.tls_id && c.state.yellow_link == s.link_index;
  if (s.state != SignalState::kYellow) {
    c.state.yellow_tls.clear();
    c.state.yellow_link = -1;
  }
  switch (s.state) {
    case SignalState::kRed:
    case SignalState::kRedYellow: CapToStop(c, s.lane, s.distance_m, RuleReason::kRedLight); return;
    case SignalState::kYellow: {
      if (!same_light) {
        const double v = c.snap.ego.speed_mps;
        const double a_req = RequiredDecel(v, s.distance_m - c.cfg.stop_margin_m);
        const bool through_here = c.in.connection != kNone && c.map.connection(c.in.connection).from_lane == s.lane;
        const double vj = through_here ? c.in.through_speed_mps : std::numeric_limits<double>::infinity();
        const bool red_first = s.time_to_switch_s > 0.0 &&
                               YellowArrival(v, s.distance_m, vj, c.cfg.stop_decel_mps2) > s.time_to_switch_s;
        c.state.yellow_tls = s.tls_id;
        c.state.yellow_link = s.link_index;
        c.state.yellow_stop = a_req <= c.cfg.comfortable_decel_mps2 || red_first;
      }
      if (c.state.yellow_stop) {
        CapToStop(c, s.lane, s.distance_m, RuleReason::kYellowStop);
      } else if (!c.any_stop()) {
        c.note = RuleReason::kYellowGo;
      }
      return;
    }
    case SignalState::kGreenPriority:
      if (c.note == RuleReason::kNoRule) c.note = RuleReason::kGreen;
      return;
    default: return;  // green-minor is a yield (junction rule), off: junction rule applies
  }
}

// Full stop at the line: true once done (then the caller decides to go or hold).
bool FullStop(Ctx& c, const Approach& a, RuleReason reason) {
  const double d = a.distance_m - c.cfg.stop_margin_m;
  if (!c.state.full_stop_done && std::abs(c.snap.ego.speed_mps) < c.cfg.stopped_speed_mps &&
      d <= c.cfg.stop_zone_m) {
    c.state.full_stop_done = true;
    c.state.ego_arrival_time_s = c.snap.time_s;
  }
  if (!c.state.full_stop_done) CapToStop(c, a.lane, a.distance_m, reason).release = StopRelease::kGap;
  return c.state.full_stop_done;
}

// Holds the ego at the line (cap 0) until a gap is accepted.
void Hold(Ctx& c, const Approach& a, RuleReason reason) {
  StopPoint& p = CapToStop(c, a.lane, a.distance_m, reason);
  p.speed_cap_mps = 0.0;
  p.hold = true;
  p.release = StopRelease::kGap;
}

// Fills the yield request (region and lanes the planner checks) from the foes.
void FillYield(Ctx& c, const Approach& a, const std::vector<FoePath>& foes) {
  c.out.has_yield = true;
  YieldRequest& y = c.out.yield;
  y.ego_line_distance_m = a.distance_m;
  y.junction = a.junction;
  y.ego_connection = a.connection;
  y.foes = foes;
  if (c.snap.signal) {
    for (FoePath& f : y.foes) f.closed_for_s = ClosedFor(c.map, f.connection, *c.snap.signal);
  }
  y.foe_lanes.clear();
  auto add = [&](LaneId l) {
    if (std::find(y.foe_lanes.begin(), y.foe_lanes.end(), l) == y.foe_lanes.end()) y.foe_lanes.push_back(l);
  };
  for (const FoePath& f : foes) {
    add(f.approach_lane);
    for (LaneId l : f.via) add(l);
  }
}

double CapSoFar(const Ctx& c) {
  const StopPoint* b = c.binding();
  return b != nullptr ? b->speed_cap_mps : kNoSpeedCap;
}

// The foes the ego yields to: the junction's logic when the network has it,
// else every crossing or merging connection.
std::vector<FoePath> FoesOf(const RoadMap& map, ConnectionId c) {
  return HasJunctionLogic(map, c) ? YieldFoes(map, c) : FindFoePaths(map, c);
}

// Front past the line: the ego is in the junction, where no stop point is
// left to stop at; it clears the junction (the collision check still avoids
// the foes). Standing there would block the foes and the followers, who do
// not expect a stop inside a junction. Holds for every junction rule (yield,
// stop sign, all-way stop), also when the rule's memory was lost to a
// junction change of one update (SUMO matching the ego to another lane).
void GoOncePastTheLine(Ctx& c, const Approach& a) {
  if (a.distance_m <= 0.0) c.state.go = true;
}

void StopSignRule(Ctx& c, const Approach& a) {
  GoOncePastTheLine(c, a);
  // The traffic the planner must see a gap in (GapAccepted).
  const std::vector<FoePath> foes = FoesOf(c.map, a.connection);
  if (!foes.empty()) FillYield(c, a, foes);
  c.out.yield.committed = c.state.go;
  if (c.state.go) {
    c.note = RuleReason::kStopSign;
    return;
  }
  if (FullStop(c, a, RuleReason::kStopSign)) {
    if (c.in.path_clear) {
      c.state.go = true;
      c.out.yield.committed = true;
      c.note = RuleReason::kStopSign;
      return;
    }
    Hold(c, a, RuleReason::kStopSign);
  }
  c.out.yield.max_speed_mps = CapSoFar(c);
}

bool InsideJunction(const RoadMap& map, JunctionId j, LaneId lane) {
  if (lane == kNone || !map.lane(lane).internal) return false;
  const Junction& jn = map.junction(j);
  if (std::find(jn.internal_lanes.begin(), jn.internal_lanes.end(), lane) != jn.internal_lanes.end()) return true;
  return map.edge(map.lane(lane).edge).from == j;
}

// Updates the arrival queue from the neighbours; returns whether someone moves inside the junction.
bool UpdateQueue(Ctx& c, JunctionId j) {
  const std::vector<LaneId> incoming = IncomingLanes(c.map, j);
  std::vector<AllWayArrival> kept;
  bool moving_inside = false;
  for (const Neighbor& n : c.snap.neighbors) {
    if (n.type == NeighborType::kPedestrian || n.type == NeighborType::kObstruction) continue;
    if (InsideJunction(c.map, j, n.lane) && n.speed_mps > c.cfg.inside_junction_speed_mps) moving_inside = true;
    if (std::find(incoming.begin(), incoming.end(), n.lane) == incoming.end()) continue;
    const double to_line = c.map.StopLineS(n.lane) - (n.lane_s_m + 0.5 * n.box.length_m);
    if (to_line > c.cfg.allway_arrival_zone_m) continue;
    auto it = std::find_if(c.state.arrivals.begin(), c.state.arrivals.end(),
                           [&](const AllWayArrival& q) { return q.id == n.id; });
    if (it != c.state.arrivals.end()) {
      kept.push_back(*it);
      kept.back().speed_mps = n.speed_mps;
    } else if (n.speed_mps < c.cfg.allway_arrival_speed_mps) {
      kept.push_back(AllWayArrival{n.id, c.snap.time_s, n.lane, n.speed_mps});
    }
  }
  std::sort(kept.begin(), kept.end(),
            [](const AllWayArrival& x, const AllWayArrival& y) { return x.arrival_time_s < y.arrival_time_s; });
  c.state.arrivals = std::move(kept);
  return moving_inside;
}

void AllWayRule(Ctx& c, const Approach& a) {
  const bool moving_inside = UpdateQueue(c, a.junction);
  GoOncePastTheLine(c, a);
  if (c.state.go) {
    c.note = RuleReason::kAllWayStop;
    c.out.queue_position = 0;
    return;
  }
  if (!FullStop(c, a, RuleReason::kAllWayStop)) return;
  int ahead = 0;
  bool ahead_starting = false;
  for (const AllWayArrival& q : c.state.arrivals) {
    if (q.arrival_time_s > c.state.ego_arrival_time_s + c.cfg.arrival_tie_s) continue;
    ++ahead;
    ahead_starting |= q.speed_mps >= c.cfg.allway_arrival_speed_mps;
  }
  c.out.queue_position = ahead;
  // A free turn the earlier arrivals do not use (see the header).
  const bool unused = ahead > 0 && !moving_inside && !ahead_starting;
  if (!unused) {
    c.state.allway_unused_since_s = -1.0;
  } else if (c.state.allway_unused_since_s < 0.0) {
    c.state.allway_unused_since_s = c.snap.time_s;
  }
  const bool forfeited =
      unused && c.snap.time_s - c.state.allway_unused_since_s >= c.cfg.allway_forfeit_s - 1e-9;
  if ((ahead == 0 || forfeited) && !moving_inside) {
    c.state.go = true;
    c.note = RuleReason::kAllWayStop;
  } else {
    Hold(c, a, RuleReason::kAllWayStop);  // not our turn, or someone goes out of turn
  }
}

bool IsPermissive(const RoadMap& map, const Approach& a, const WorldSnapshot& snap, const std::vector<FoePath>& foes) {
  if (snap.signal && snap.signal->state == SignalState::kGreenMinor) return true;
  // Nobody yields at an unregulated junction: the ego finds its own gap.
  if (a.type == JunctionType::kUnregulated || map.junction(a.junction).type == JunctionType::kUnregulated) return true;
  // With the junction's logic: the ego has foes to yield to (`foes`); at a
  // signal only a minor green yields (a major green is open).
  if (HasJunctionLogic(map, a.connection)) return !(a.type == JunctionType::kTrafficLight && snap.signal);
  if (a.type == JunctionType::kTrafficLight && snap.signal) return false;  // the light decides
  const Connection& con = map.connection(a.connection);
  if (con.state == "m" || con.state == "=" || con.state == "Z") return true;
  if (con.dir == TurnDirection::kLeft) {  // left across oncoming straight traffic
    for (const FoePath& f : foes) {
      if (!f.merge && map.connection(f.connection).dir == TurnDirection::kStraight) return true;
    }
  }
  return false;
}

void YieldRule(Ctx& c, const Approach& a) {
  const std::vector<FoePath> foes = FoesOf(c.map, a.connection);
  if (foes.empty() || !IsPermissive(c.map, a, c.snap, foes)) return;
  FillYield(c, a, foes);
  YieldRequest& y = c.out.yield;
  const double d = a.distance_m - c.cfg.stop_margin_m;
  const bool cannot_stop = RequiredDecel(c.snap.ego.speed_mps, d) > c.cfg.comfortable_decel_mps2 || d <= 0.5;
  GoOncePastTheLine(c, a);
  if (c.in.path_clear && cannot_stop) c.state.go = true;
  y.committed = c.state.go;
  if (c.state.go || c.in.path_clear) {
    if (!c.any_stop()) c.note = RuleReason::kYield;
    return;
  }
  if (std::abs(c.snap.ego.speed_mps) < c.cfg.stopped_speed_mps && d <= c.cfg.stop_zone_m) {
    Hold(c, a, RuleReason::kYield);
  } else {
    CapToStop(c, a.lane, a.distance_m, RuleReason::kYield).release = StopRelease::kGap;
  }
  y.max_speed_mps = CapSoFar(c);
}

void JunctionRule(Ctx& c, const Approach& a) {
  if (a.junction != c.state.junction) {  // a new junction: forget the old one
    const std::string tls = c.state.yellow_tls;
    const int link = c.state.yellow_link;
    const bool ystop = c.state.yellow_stop;
    const double wrong_lane_since = c.state.wrong_lane_standing_since_s;
    c.state = TrafficRuleState{};
    c.state.wrong_lane_standing_since_s = wrong_lane_since;
    c.state.junction = a.junction;
    c.state.yellow_tls = tls;
    c.state.yellow_link = link;
    c.state.yellow_stop = ystop;
  }
  if (a.junction == kNone || a.connection == kNone || a.distance_m > c.cfg.lookahead_m) return;
  const std::string& link = c.map.connection(a.connection).state;
  const JunctionType type = a.type == JunctionType::kOther ? c.map.junction(a.junction).type : a.type;
  if (type == JunctionType::kAllwayStop || link == "w") {
    AllWayRule(c, a);
  } else if ((type == JunctionType::kPriorityStop && !a.ego_has_priority) || link == "s") {
    StopSignRule(c, a);
  } else {
    YieldRule(c, a);
  }
}

// True when `lane` lies on the from-edge of `connection` but has no connection
// onto its destination edge (the paper's WrongLane for the next maneuver).
bool OnWrongLane(const RoadMap& map, LaneId lane, ConnectionId connection) {
  if (lane == kNone || connection == kNone || map.lane(lane).internal) return false;
  const Connection& con = map.connection(connection);
  if (con.from_lane == lane || map.lane(con.from_lane).edge != map.lane(lane).edge) return false;
  const EdgeId to_edge = map.lane(con.to_lane).edge;
  for (ConnectionId o : map.lane(lane).outgoing) {
    if (map.lane(map.connection(o).to_lane).edge == to_edge) return false;
  }
  return true;
}

// The wrong-lane stop `distance_m` ahead of the front on `lane` (front at
// front_s): released by leaving the lane; its virtual obstruction stands at
// the lane end (less the stop margin), so the ego keeps the road it needs to
// steer across into the next lane from a standstill.
// The speed of the traffic the ego merges into: the fastest vehicle on a
// source lane of the route's connection (a lane of the ego's edge leading onto
// its destination edge) within lookahead_m of the ego; 0 without any.
double TrafficSpeedInSourceLanes(const Ctx& c, LaneId lane) {
  const Connection& con = c.map.connection(c.in.connection);
  const EdgeId to_edge = c.map.lane(con.to_lane).edge;
  double v = 0.0;
  for (const Neighbor& n : c.snap.neighbors) {
    if (n.type != NeighborType::kVehicle || n.lane == kNone || n.lane == lane) continue;
    if (c.map.lane(n.lane).edge != c.map.lane(lane).edge) continue;
    if (std::abs(n.lane_s_m - c.snap.ego.lane_s_m) > c.cfg.lookahead_m) continue;
    bool source = false;
    for (ConnectionId o : c.map.lane(n.lane).outgoing) source = source || c.map.lane(c.map.connection(o).to_lane).edge == to_edge;
    if (source) v = std::max(v, n.speed_mps);
  }
  return v;
}

StopPoint& WrongLaneStop(Ctx& c, LaneId lane, double front_s, double distance_m) {
  StopPoint& p = CapToStop(c, lane, distance_m, RuleReason::kWrongLane);
  p.s_m = std::max(0.0, front_s + distance_m - c.cfg.stop_margin_m);
  p.point = c.map.PointOnLane(lane, std::min(p.s_m, c.map.lane_length(lane)));
  p.wall_s_m = std::max(p.s_m, c.map.StopLineS(lane) - c.cfg.stop_margin_m);
  p.release = StopRelease::kLaneChange;
  // A merge matches the speed of the traffic it merges into (a gap in a queue
  // moving at v is only reached at v); never slower than the creep speed.
  p.leave_speed_mps = std::max(TrafficSpeedInSourceLanes(c, lane), c.cfg.wrong_lane_creep_speed_mps);
  return p;
}

// The patience clock (WrongLaneWaitExhausted) runs while the ego stands at
// the wrong-lane stop point itself (within stop_zone_m of it), not while it
// stands in a queue short of it.
void NoteStandingAtWrongLane(Ctx& c, const StopPoint& p) {
  if (c.snap.ego.speed_mps >= c.cfg.stopped_speed_mps || p.distance_m > c.cfg.stop_zone_m) return;
  if (c.state.wrong_lane_standing_since_s < 0.0) c.state.wrong_lane_standing_since_s = c.snap.time_s;
  c.standing_at_wrong_lane = true;
}

void WrongLaneRule(Ctx& c) {
  const LaneId lane = c.snap.ego.lane;
  if (!c.cfg.wrong_lane_rule || !OnWrongLane(c.map, lane, c.in.connection)) return;
  const double front_s = c.snap.ego.lane_s_m + 0.5 * c.snap.ego.box.length_m;
  const double to_end = c.map.StopLineS(lane) - front_s;
  // Every lane still to cross after this one needs its own merge room.
  const int n = std::max(1, LanesToCross(c.map, lane, c.in.connection));
  const double later = (n - 1) * c.cfg.wrong_lane_merge_room_m;
  const double hold = to_end - c.cfg.wrong_lane_merge_room_m - later;  // to the hold point
  const double v = c.snap.ego.speed_mps;
  const double activation = std::max(c.cfg.wrong_lane_activation_m,
                                     v * v / (2.0 * std::max(0.1, c.cfg.wrong_lane_activation_decel_mps2)));
  if (hold - c.cfg.stop_margin_m > activation) return;
  // Another stop (red, stop sign) active, or short of the hold point: stop there.
  if (c.any_stop() || hold - c.cfg.stop_margin_m > c.cfg.stop_zone_m) {
    // Past it: the lane end.
    NoteStandingAtWrongLane(c, WrongLaneStop(c, lane, front_s, hold - c.cfg.stop_margin_m < 0.0 ? to_end : hold));
    return;
  }
  // At or past the hold point with no other stop: creep on, merging when a gap
  // opens, but only as far as leaves wrong_lane_min_room_m to the lane end (a
  // stopped car needs that much road to steer across into the next lane);
  // already closer, it stops where it is (going on would only lose room).
  const double creep_to = to_end - c.cfg.wrong_lane_min_room_m - later;
  StopPoint& p = WrongLaneStop(c, lane, front_s, std::max(creep_to, c.cfg.stop_margin_m));
  p.speed_cap_mps = std::min(p.speed_cap_mps, c.cfg.wrong_lane_creep_speed_mps);
  NoteStandingAtWrongLane(c, p);
}

void CheckInputs(const TrafficRuleConfig& cfg, const WorldSnapshot& snap) {
  (void)cfg;
  if (!std::isfinite(snap.ego.speed_mps) || !std::isfinite(snap.time_s))
    throw std::invalid_argument("traffic_rules: non-finite ego speed or time");
  if (snap.signal && std::isnan(snap.signal->distance_m))
    throw std::invalid_argument("traffic_rules: NaN signal distance");
  if (snap.junction && std::isnan(snap.junction->distance_m))
    throw std::invalid_argument("traffic_rules: NaN junction distance");
}

}  // namespace

TrafficRuleResult ApplyTrafficRules(const RoadMap& map, const TrafficRuleConfig& config, const WorldSnapshot& snapshot,
                                    const TrafficRuleInputs& inputs, TrafficRuleState& state) {
  CheckInputs(config, snapshot);
  if (!(inputs.grid.horizon_s > 0.0)) throw std::invalid_argument("traffic_rules: horizon_s must be > 0");
  TrafficRuleResult out;
  Ctx c{map, config, snapshot, inputs, state, out};
  if (snapshot.signal) SignalRule(c);
  const Approach a = FindApproach(map, snapshot, inputs);
  JunctionRule(c, a);
  WrongLaneRule(c);
  if (!c.standing_at_wrong_lane) state.wrong_lane_standing_since_s = -1.0;
  // The rules' own binding stop, for callers that look at the rules alone.
  const StopPoint* b = Arbitrate(out.stops);
  out.reason = b != nullptr ? b->reason : c.note;
  if (b != nullptr) {
    out.must_stop = true;
    out.hold = b->hold;
    out.v_rule_mps = b->speed_cap_mps;
    out.stop_distance_m = b->distance_m;
    out.stop_lane = b->lane;
    out.stop_s_m = b->s_m;
    out.stop_point = b->point;
  }
  return out;
}

}  // namespace autonovi
