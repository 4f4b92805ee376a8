#include "controller/route.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <stdexcept>
#include <tuple>

#include <fmt/format.h>

namespace autonovi {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kStartParent = -2;  // parent marker of the edges reached from the start

bool Finite(const Vec2& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }

// The search's cost: (turnarounds, travel time), compared lexicographically
// (route.h: turnarounds are a last resort).
struct Cost {
  int turnarounds = 0;
  double time_s = 0.0;
};
bool Less(const Cost& a, const Cost& b) {
  return a.turnarounds != b.turnarounds ? a.turnarounds < b.turnarounds : a.time_s < b.time_s;
}

template <typename T>
bool Contains(const std::vector<T>& v, const T& x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

}  // namespace

const char* ToString(ManeuverKind k) {
  switch (k) {
    case ManeuverKind::kStraight: return "straight";
    case ManeuverKind::kLeft: return "left";
    case ManeuverKind::kRight: return "right";
    case ManeuverKind::kMerge: return "merge";
    case ManeuverKind::kTurnaround: return "turnaround";
  }
  return "straight";
}

RouteGoal RouteGoal::AtEdge(EdgeId e) {
  RouteGoal g;
  g.kind = Kind::kEdge;
  g.edge = e;
  return g;
}
RouteGoal RouteGoal::AtLane(LaneId l) {
  RouteGoal g;
  g.kind = Kind::kLane;
  g.lane = l;
  return g;
}
RouteGoal RouteGoal::AtPoint(const Vec2& p) {
  RouteGoal g;
  g.kind = Kind::kPoint;
  g.point = p;
  return g;
}

bool RoadTransition::IsSourceLane(LaneId l) const { return Contains(source_lanes, l); }
bool RoadTransition::IsDestLane(LaneId l) const { return Contains(dest_lanes, l); }

int RoutePlan::IndexOfEdge(EdgeId e) const {
  for (size_t i = 0; i < edges.size(); ++i) {
    if (edges[i] == e) return static_cast<int>(i);
  }
  return -1;
}

// ---------------------------------------------------------------- Router ---

Router::Router(const RoadMap& map, RouteConfig config) : map_(map), config_(std::move(config)) {
  for (const Lane& ln : map_.lanes()) {
    if (ln.Allows(config_.vclass)) max_speed_mps_ = std::max(max_speed_mps_, ln.speed_limit_mps);
  }
  for (size_t c = 0; c < map_.connections().size(); ++c) {
    const Connection& con = map_.connections()[c];
    if (map_.lane(con.from_lane).internal || con.via_lane == kNone) continue;
    for (LaneId l : map_.ViaChain(static_cast<ConnectionId>(c))) {
      internal_owner_.emplace(l, static_cast<ConnectionId>(c));
    }
  }
  arcs_.resize(map_.edges().size());
  for (size_t e = 0; e < map_.edges().size(); ++e) {
    if (!EdgeUsable(static_cast<EdgeId>(e))) continue;
    for (LaneId l : map_.edges()[e].lanes) {
      const Lane& ln = map_.lane(l);
      if (!ln.Allows(config_.vclass)) continue;
      for (ConnectionId c : ln.outgoing) {
        const Connection& con = map_.connection(c);
        const Lane& to = map_.lane(con.to_lane);
        if (!to.Allows(config_.vclass) || !EdgeUsable(to.edge)) continue;
        double via_s = 0.0;
        const std::vector<LaneId> chain = map_.ViaChain(c);
        for (LaneId v : chain) via_s += LaneTime(v);
        if (chain.empty()) {  // no internal lane: charge the straight gap
          const Vec2 a = map_.PointOnLane(l, map_.lane_length(l));
          const Vec2 b = map_.PointOnLane(con.to_lane, 0.0);
          via_s += (b - a).norm() / std::max(to.speed_limit_mps, config_.min_speed_limit_mps);
        }
        const Arc arc{to.edge, via_s + EdgeTime(to.edge), TurnaroundsOf(con)};
        auto& arcs = arcs_[e];
        auto it = std::find_if(arcs.begin(), arcs.end(), [&](const Arc& a) { return a.to == to.edge; });
        if (it == arcs.end()) {
          arcs.push_back(arc);
        } else if (Less({arc.turnarounds, arc.cost_s}, {it->turnarounds, it->cost_s})) {
          *it = arc;
        }
      }
    }
  }
}

bool Router::EdgeUsable(EdgeId e) const {
  const Edge& ed = map_.edge(e);
  if (ed.function != EdgeFunction::kNormal) return false;
  for (LaneId l : ed.lanes) {
    if (map_.lane(l).Allows(config_.vclass)) return true;
  }
  return false;
}

int Router::TurnaroundsOf(const Connection& con) {
  return con.dir == TurnDirection::kTurnaround ? 1 : 0;
}

double Router::LaneTime(LaneId lane) const {
  const Lane& ln = map_.lane(lane);
  return map_.lane_length(lane) / std::max(ln.speed_limit_mps, config_.min_speed_limit_mps);
}

// Fastest usable lane of the edge (lanes of one edge normally share length and limit).
double Router::EdgeTime(EdgeId e) const {
  double t = kInf;
  for (LaneId l : map_.edge(e).lanes) {
    if (map_.lane(l).Allows(config_.vclass)) t = std::min(t, LaneTime(l));
  }
  return std::isfinite(t) ? t : 0.0;
}

double Router::EdgeLength(EdgeId e) const {
  double len = kInf;
  for (LaneId l : map_.edge(e).lanes) {
    if (map_.lane(l).Allows(config_.vclass)) len = std::min(len, map_.lane_length(l));
  }
  return std::isfinite(len) ? len : 0.0;
}

Vec2 Router::EdgeStartPoint(EdgeId e) const {
  const Edge& ed = map_.edge(e);
  return ed.lanes.empty() ? Vec2::Zero() : map_.PointOnLane(ed.lanes.front(), 0.0);
}

Vec2 Router::EdgeEndPoint(EdgeId e) const {
  const Edge& ed = map_.edge(e);
  if (ed.lanes.empty()) return Vec2::Zero();
  return map_.PointOnLane(ed.lanes.front(), map_.lane_length(ed.lanes.front()));
}

ConnectionId Router::ConnectionOfInternalLane(LaneId lane) const {
  auto it = internal_owner_.find(lane);
  return it == internal_owner_.end() ? kNone : it->second;
}

EdgeId Router::RoutingEdge(LaneId lane) const {
  const Lane& ln = map_.lane(lane);
  if (!ln.internal) return ln.edge;
  const ConnectionId c = ConnectionOfInternalLane(lane);
  return c == kNone ? kNone : map_.lane(map_.connection(c).from_lane).edge;
}

ManeuverKind Router::KindOf(EdgeId from_edge, EdgeId to_edge, TurnDirection dir) const {
  switch (dir) {
    case TurnDirection::kLeft: return ManeuverKind::kLeft;
    case TurnDirection::kRight: return ManeuverKind::kRight;
    case TurnDirection::kTurnaround: return ManeuverKind::kTurnaround;
    default: break;
  }
  // Another road entering the destination edge without turning: the roads join.
  for (LaneId l : map_.edge(to_edge).lanes) {
    for (ConnectionId c : map_.lane(l).incoming) {
      const Connection& con = map_.connection(c);
      const Lane& from = map_.lane(con.from_lane);
      if (from.internal || from.edge == from_edge) continue;
      if (con.dir == TurnDirection::kStraight || con.dir == TurnDirection::kPartialLeft ||
          con.dir == TurnDirection::kPartialRight) {
        return ManeuverKind::kMerge;
      }
    }
  }
  return ManeuverKind::kStraight;
}

RoadTransition Router::MakeTransition(EdgeId from_edge, EdgeId to_edge) const {
  RoadTransition t;
  t.from_edge = from_edge;
  t.to_edge = to_edge;
  t.junction = map_.edge(from_edge).to;
  for (LaneId l : map_.edge(from_edge).lanes) {  // rightmost first
    if (!map_.lane(l).Allows(config_.vclass)) continue;
    for (ConnectionId c : map_.lane(l).outgoing) {
      const Connection& con = map_.connection(c);
      const Lane& to = map_.lane(con.to_lane);
      if (to.edge != to_edge || !to.Allows(config_.vclass)) continue;
      t.connections.push_back(c);
      if (!Contains(t.source_lanes, l)) t.source_lanes.push_back(l);
      if (!Contains(t.dest_lanes, con.to_lane)) t.dest_lanes.push_back(con.to_lane);
    }
  }
  if (t.connections.empty()) {
    throw std::invalid_argument(fmt::format("route: no connection from edge '{}' to edge '{}'",
                                            map_.edge(from_edge).id, map_.edge(to_edge).id));
  }
  t.dir = map_.connection(t.connections.front()).dir;
  t.kind = KindOf(from_edge, to_edge, t.dir);
  if (t.kind == ManeuverKind::kStraight && t.source_lanes.size() > t.dest_lanes.size()) {
    t.kind = ManeuverKind::kMerge;  // lanes drop
  }
  const bool leftish = t.kind == ManeuverKind::kLeft || t.kind == ManeuverKind::kTurnaround;
  t.start_lane = leftish ? t.source_lanes.back() : t.source_lanes.front();
  t.start_s_m = map_.StopLineS(t.start_lane);
  t.start_point = map_.PointOnLane(t.start_lane, t.start_s_m);
  return t;
}

// ---------------------------------------------------------------- A* ---

std::optional<RoutePlan> Router::Plan(const LanePosition& start, const RouteGoal& goal) const {
  const auto n_lanes = static_cast<LaneId>(map_.lanes().size());
  if (start.lane < 0 || start.lane >= n_lanes || !std::isfinite(start.s_m)) {
    throw std::invalid_argument("route: start lane out of range or non-finite arc length");
  }
  // Resolve the goal to (edge, arc length, lane).
  EdgeId goal_edge = kNone;
  double goal_s = 0.0;
  LaneId goal_lane = kNone;
  switch (goal.kind) {
    case RouteGoal::Kind::kEdge:
      if (goal.edge < 0 || goal.edge >= static_cast<EdgeId>(map_.edges().size()))
        throw std::invalid_argument("route: goal edge out of range");
      goal_edge = goal.edge;
      goal_s = EdgeLength(goal_edge);
      break;
    case RouteGoal::Kind::kLane:
      if (goal.lane < 0 || goal.lane >= n_lanes) throw std::invalid_argument("route: goal lane out of range");
      goal_lane = goal.lane;
      goal_edge = map_.lane(goal.lane).edge;
      goal_s = map_.lane_length(goal.lane);
      break;
    case RouteGoal::Kind::kPoint: {
      if (!Finite(goal.point)) throw std::invalid_argument("route: non-finite goal point");
      const auto lp = map_.LaneAt(goal.point, std::nullopt, config_.vclass, false, config_.snap_distance_m);
      if (!lp) return std::nullopt;  // off-road goal: unreachable
      goal_lane = lp->lane;
      goal_edge = map_.lane(lp->lane).edge;
      goal_s = lp->s_m;
      break;
    }
  }
  if (!EdgeUsable(goal_edge)) return std::nullopt;

  const Lane& sl = map_.lane(start.lane);
  if (!sl.internal) return Search(sl.edge, start.s_m, start, goal, goal_edge, goal_s, goal_lane);
  // On an internal lane: search from the connection's destination edge and
  // prepend the transition being driven.
  const ConnectionId c = ConnectionOfInternalLane(start.lane);
  if (c == kNone) return std::nullopt;
  const Connection& con = map_.connection(c);
  const EdgeId from_e = map_.lane(con.from_lane).edge;
  const EdgeId to_e = map_.lane(con.to_lane).edge;
  auto plan = Search(to_e, 0.0, start, goal, goal_edge, goal_s, goal_lane);
  if (!plan) return std::nullopt;
  plan->edges.insert(plan->edges.begin(), from_e);
  plan->maneuvers.insert(plan->maneuvers.begin(), MakeTransition(from_e, to_e));
  return plan;
}

std::optional<RoutePlan> Router::Plan(const EgoObservation& ego, const RouteGoal& goal) const {
  if (ego.lane != kNone) {
    return Plan(LanePosition{ego.lane, ego.lane_s_m, 0.0, 0.0}, goal);
  }
  if (!Finite(ego.box.center)) throw std::invalid_argument("route: non-finite ego position");
  const auto lp = map_.LaneAt(ego.box.center, ego.box.heading_rad, config_.vclass, true,
                              config_.snap_distance_m);
  if (!lp) return std::nullopt;
  return Plan(*lp, goal);
}

std::optional<RoutePlan> Router::PlanThroughLane(const LanePosition& start, const RouteGoal& goal) const {
  if (start.lane < 0 || start.lane >= static_cast<LaneId>(map_.lanes().size()) || !std::isfinite(start.s_m)) {
    throw std::invalid_argument("route: start lane out of range or non-finite arc length");
  }
  const Lane& sl = map_.lane(start.lane);
  if (sl.internal) return std::nullopt;
  std::optional<RoutePlan> best;
  Cost best_cost{std::numeric_limits<int>::max(), kInf};
  for (ConnectionId c : sl.outgoing) {
    const Connection& con = map_.connection(c);
    const Lane& to = map_.lane(con.to_lane);
    if (to.internal || !to.Allows(config_.vclass) || !EdgeUsable(to.edge)) continue;
    // The connection's destination lane at its start, as if already through.
    auto plan = Plan(LanePosition{con.to_lane, 0.0, 0.0, 0.0}, goal);
    if (!plan) continue;
    double via_s = 0.0;
    for (LaneId v : map_.ViaChain(c)) via_s += LaneTime(v);
    const Cost cost{plan->turnarounds + TurnaroundsOf(con), plan->travel_time_s + via_s};
    if (Less(cost, best_cost)) {
      best_cost = cost;
      best = std::move(plan);
    }
  }
  if (!best) return std::nullopt;
  const EdgeId to_e = best->edges.front();
  const double rest_s = std::max(0.0, map_.lane_length(start.lane) - start.s_m);
  best->edges.insert(best->edges.begin(), sl.edge);
  best->maneuvers.insert(best->maneuvers.begin(), MakeTransition(sl.edge, to_e));
  best->start = start;
  best->turnarounds = best_cost.turnarounds;
  best->travel_time_s =
      best_cost.time_s + LaneTime(start.lane) * rest_s / std::max(map_.lane_length(start.lane), 1e-9);
  for (LaneId v : map_.ViaChain(best->maneuvers.front().connections.front())) best->length_m += map_.lane_length(v);
  best->length_m += rest_s;
  return best;
}

std::optional<RoutePlan> Router::Search(EdgeId start_edge, double start_s_m, const LanePosition& start,
                                        const RouteGoal& goal, EdgeId goal_edge, double goal_s_m,
                                        LaneId goal_lane) const {
  RoutePlan plan;
  plan.start = start;
  plan.goal = goal;
  plan.goal_s_m = goal_s_m;
  plan.goal_lane = goal_lane;
  const double start_len = EdgeLength(start_edge);
  const double start_frac = start_len > 0.0 ? std::clamp(start_s_m / start_len, 0.0, 1.0) : 0.0;
  if (start_edge == goal_edge && goal_s_m >= start_s_m - config_.goal_reached_tolerance_m) {
    plan.edges = {start_edge};
    plan.length_m = std::max(0.0, goal_s_m - start_s_m);
    plan.travel_time_s = start_len > 0.0 ? EdgeTime(start_edge) * plan.length_m / start_len : 0.0;
    return plan;
  }
  // A* on the lexicographic cost (turnarounds, time). The heuristic
  // (0, distance / max speed) is consistent in that order too: an arc with a
  // turnaround raises the first key, one without satisfies the time-only
  // consistency, so the first expansion of an edge is optimal.
  const size_t n = map_.edges().size();
  std::vector<Cost> g(n, Cost{std::numeric_limits<int>::max(), kInf});
  std::vector<int> parent(n, kNone);
  std::vector<char> closed(n, 0);
  const Vec2 goal_point = EdgeStartPoint(goal_edge);
  auto h = [&](EdgeId e) {
    return e == goal_edge ? 0.0 : (EdgeEndPoint(e) - goal_point).norm() / max_speed_mps_;
  };
  using Item = std::tuple<int, double, EdgeId>;  // (turnarounds, f = g + h, edge)
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  auto relax = [&](const Cost& from, const Arc& a, int parent_id) {
    const auto ti = static_cast<size_t>(a.to);
    const Cost ga{from.turnarounds + a.turnarounds, from.time_s + a.cost_s};
    if (closed[ti] || !Less(ga, g[ti])) return;
    g[ti] = ga;
    parent[ti] = parent_id;
    open.push({ga.turnarounds, ga.time_s + h(a.to), a.to});
  };
  const Cost g0{0, EdgeTime(start_edge) * (1.0 - start_frac)};
  for (const Arc& a : arcs_[static_cast<size_t>(start_edge)]) relax(g0, a, kStartParent);
  while (!open.empty()) {
    const EdgeId e = std::get<2>(open.top());
    open.pop();
    const auto ei = static_cast<size_t>(e);
    if (closed[ei]) continue;
    closed[ei] = 1;
    if (e == goal_edge) break;
    for (const Arc& a : arcs_[ei]) relax(g[ei], a, e);
  }
  const auto gi = static_cast<size_t>(goal_edge);
  if (!std::isfinite(g[gi].time_s)) return std::nullopt;
  std::vector<EdgeId> rev;
  for (int e = goal_edge; e != kStartParent; e = parent[static_cast<size_t>(e)]) {
    rev.push_back(e);
    if (rev.size() > n + 1) throw std::logic_error("route: cycle in A* parents");
  }
  rev.push_back(start_edge);
  plan.edges.assign(rev.rbegin(), rev.rend());
  const double goal_len = EdgeLength(goal_edge);
  const double goal_frac = goal_len > 0.0 ? std::clamp(goal_s_m / goal_len, 0.0, 1.0) : 1.0;
  plan.travel_time_s = g[gi].time_s - EdgeTime(goal_edge) * (1.0 - goal_frac);
  plan.turnarounds = g[gi].turnarounds;
  plan.length_m = start_len * (1.0 - start_frac);
  for (size_t i = 0; i + 1 < plan.edges.size(); ++i) {
    plan.maneuvers.push_back(MakeTransition(plan.edges[i], plan.edges[i + 1]));
    const auto chain = map_.ViaChain(plan.maneuvers.back().connections.front());
    for (LaneId v : chain) plan.length_m += map_.lane_length(v);
    plan.length_m += (i + 2 == plan.edges.size()) ? goal_s_m : EdgeLength(plan.edges[i + 1]);
  }
  return plan;
}

// ------------------------------------------------------- lane sequence ---

std::vector<LaneId> Router::LaneSequenceAhead(const RoutePlan& plan, LaneId lane, double s_m,
                                              double ahead_m) const {
  std::vector<LaneId> seq;
  int idx = -1;
  double covered = 0.0;
  const Lane& ln = map_.lane(lane);
  if (ln.internal) {
    const ConnectionId c = ConnectionOfInternalLane(lane);
    if (c == kNone) return seq;
    const Connection& con = map_.connection(c);
    idx = plan.IndexOfEdge(map_.lane(con.to_lane).edge);
    if (idx < 0) return seq;
    const auto chain = map_.ViaChain(c);
    auto it = std::find(chain.begin(), chain.end(), lane);
    for (; it != chain.end(); ++it) {
      seq.push_back(*it);
      covered += map_.lane_length(*it);
    }
    covered -= s_m;
    seq.push_back(con.to_lane);
    covered += map_.lane_length(con.to_lane);
  } else {
    idx = plan.IndexOfEdge(ln.edge);
    if (idx < 0) return seq;
    seq.push_back(lane);
    covered = map_.lane_length(lane) - s_m;
  }
  const int last = static_cast<int>(plan.edges.size()) - 1;
  while (covered < ahead_m && idx < last) {
    const LaneId cur = seq.back();
    const EdgeId next_edge = plan.edges[static_cast<size_t>(idx + 1)];
    const EdgeId after = idx + 2 <= last ? plan.edges[static_cast<size_t>(idx + 2)] : kNone;
    ConnectionId best = kNone;
    int best_score = -1;
    for (ConnectionId c : map_.lane(cur).outgoing) {
      const LaneId to = map_.connection(c).to_lane;
      if (map_.lane(to).edge != next_edge || !map_.lane(to).Allows(config_.vclass)) continue;
      int score = 0;
      if (after != kNone) {
        for (ConnectionId o : map_.lane(to).outgoing) {
          if (map_.lane(map_.connection(o).to_lane).edge == after) score = 1;
        }
      } else if (to == plan.goal_lane) {
        score = 1;
      }
      if (score > best_score) {
        best = c;
        best_score = score;
      }
    }
    if (best == kNone) break;  // WrongLane: the sequence ends at the current lane
    for (LaneId v : map_.ViaChain(best)) {
      seq.push_back(v);
      covered += map_.lane_length(v);
    }
    seq.push_back(map_.connection(best).to_lane);
    covered += map_.lane_length(seq.back());
    ++idx;
  }
  return seq;
}

// ------------------------------------------------------------ tracking ---

bool StartRoute(const Router& router, const EgoObservation& ego, const RouteGoal& goal,
                RouteTrackerState& state) {
  state = RouteTrackerState{};
  state.goal = goal;
  state.has_goal = true;
  state.plan = router.Plan(ego, goal);
  state.unreachable = !state.plan.has_value();
  return state.plan.has_value();
}

namespace {

// Where the ego is on the plan: edge index and whether inside the junction of
// maneuvers[index]. -1 when off the route.
struct Location {
  int edge_index = -1;
  bool in_junction = false;
};

Location Locate(const Router& router, const RoutePlan& plan, LaneId lane) {
  const RoadMap& map = router.map();
  Location loc;
  if (!map.lane(lane).internal) {
    loc.edge_index = plan.IndexOfEdge(map.lane(lane).edge);
    return loc;
  }
  const ConnectionId c = router.ConnectionOfInternalLane(lane);
  if (c == kNone) return loc;
  const Connection& con = map.connection(c);
  const EdgeId from_e = map.lane(con.from_lane).edge;
  const EdgeId to_e = map.lane(con.to_lane).edge;
  for (size_t i = 0; i + 1 < plan.edges.size(); ++i) {
    if (plan.edges[i] == from_e && plan.edges[i + 1] == to_e) {
      loc.edge_index = static_cast<int>(i);
      loc.in_junction = true;
      return loc;
    }
  }
  return loc;
}

double RemainingDistance(const Router& router, const RoutePlan& plan, const Location& loc,
                         LaneId lane, double s_m) {
  const RoadMap& map = router.map();
  const size_t last = plan.edges.size() - 1;
  auto idx = static_cast<size_t>(loc.edge_index);
  double d = 0.0;
  if (loc.in_junction) {
    const ConnectionId c = router.ConnectionOfInternalLane(lane);
    const auto chain = map.ViaChain(c);
    auto it = std::find(chain.begin(), chain.end(), lane);
    for (; it != chain.end(); ++it) d += map.lane_length(*it);
    d -= s_m;
    ++idx;
    d += idx == last ? plan.goal_s_m : map.lane_length(map.connection(c).to_lane);
  } else {
    d = (idx == last ? plan.goal_s_m : map.lane_length(lane)) - s_m;
  }
  for (size_t i = idx; i < last; ++i) {
    const RoadTransition& m = plan.maneuvers[i];
    for (LaneId v : map.ViaChain(m.connections.front())) d += map.lane_length(v);
    d += i + 1 == last ? plan.goal_s_m : map.lane_length(m.dest_lanes.front());
  }
  return std::max(0.0, d);
}

}  // namespace

namespace {

// Inside the junction of the route's next maneuver, SUMO may map the ego (by
// its front bumper) onto another connection's internal lane, e.g. the
// crossing through lane during a wide right turn. The ego is then put on the
// nearest internal lane of the maneuver's own connections instead (the one its
// box centre is closest to laterally), so the route neither counts a missed
// turn nor follows the foreign lane. `ego` is left as it is when it is not on
// an internal lane of that junction or already on the route's via lanes.
EgoObservation SnapToRouteVia(const Router& router, const RoutePlan& plan, EdgeId last_edge,
                              const EgoObservation& ego) {
  const RoadMap& map = router.map();
  const Lane& ln = map.lane(ego.lane);
  if (!ln.internal || last_edge == kNone) return ego;
  for (size_t i = 0; i + 1 < plan.edges.size() && i < plan.maneuvers.size(); ++i) {
    const RoadTransition& m = plan.maneuvers[i];
    if (plan.edges[i] != last_edge || m.junction == kNone) continue;
    if (map.edge(ln.edge).from != m.junction) return ego;
    LaneId best = kNone;
    double best_lat = std::numeric_limits<double>::infinity(), best_s = 0.0;
    for (ConnectionId c : m.connections) {
      for (LaneId v : map.ViaChain(c)) {
        if (v == ego.lane) return ego;  // already on the route
        const LanePosition lp = map.Project(v, ego.box.center);
        if (std::fabs(lp.lateral_m) < best_lat) {
          best_lat = std::fabs(lp.lateral_m);
          best = v;
          best_s = lp.s_m;
        }
      }
    }
    if (best == kNone) return ego;
    EgoObservation snapped = ego;
    snapped.lane = best;
    snapped.lane_s_m = best_s;
    return snapped;
  }
  return ego;
}

}  // namespace

bool CommitToLane(const Router& router, const EgoObservation& ego, RouteTrackerState& state) {
  if (!state.has_goal || ego.lane == kNone) return false;
  auto plan = router.PlanThroughLane(LanePosition{ego.lane, ego.lane_s_m, 0.0, 0.0}, state.goal);
  if (!plan) return false;
  state.plan = std::move(plan);
  state.unreachable = false;
  ++state.replans;
  return true;
}

RouteStatus UpdateRoute(const Router& router, const EgoObservation& observed, RouteTrackerState& state) {
  RouteStatus st;
  st.distance_to_maneuver_m = kInf;
  st.distance_to_goal_m = kInf;
  if (!state.plan || observed.lane == kNone) {
    st.has_plan = state.plan.has_value();
    st.goal_reached = state.goal_reached;
    return st;
  }
  const RoadMap& map = router.map();
  if (observed.lane < 0 || observed.lane >= static_cast<LaneId>(map.lanes().size()) ||
      !std::isfinite(observed.lane_s_m)) {
    throw std::invalid_argument("route: ego lane out of range or non-finite arc length");
  }
  const EgoObservation ego = SnapToRouteVia(router, *state.plan, state.last_edge, observed);
  st.lane = ego.lane;
  st.lane_s_m = ego.lane_s_m;
  Location loc = Locate(router, *state.plan, ego.lane);
  if (loc.edge_index < 0) {  // left the route (missed turn): re-plan from here
    ++state.replans;
    st.replanned = true;
    state.plan = router.Plan(LanePosition{ego.lane, ego.lane_s_m, 0.0, 0.0}, state.goal);
    state.unreachable = !state.plan.has_value();
    if (!state.plan) return st;
    loc = Locate(router, *state.plan, ego.lane);
    if (loc.edge_index < 0) return st;
  }
  const RoutePlan& plan = *state.plan;
  state.last_edge = router.RoutingEdge(ego.lane);
  st.has_plan = true;
  st.on_route = true;
  st.edge_index = loc.edge_index;
  st.in_junction = loc.in_junction;
  const auto idx = static_cast<size_t>(loc.edge_index);
  const bool on_goal_edge = idx + 1 == plan.edges.size();
  if (!on_goal_edge) {
    st.maneuver = plan.maneuvers[idx];
    if (loc.in_junction) {
      st.distance_to_maneuver_m = 0.0;
    } else {
      st.wrong_lane = !st.maneuver->IsSourceLane(ego.lane);
      const double front_s = ego.lane_s_m + 0.5 * ego.box.length_m;
      st.distance_to_maneuver_m = std::max(0.0, map.lane_length(ego.lane) - front_s);
    }
  }
  st.distance_to_goal_m = RemainingDistance(router, plan, loc, ego.lane, ego.lane_s_m);
  if (on_goal_edge && !loc.in_junction &&
      ego.lane_s_m >= plan.goal_s_m - router.config().goal_reached_tolerance_m) {
    state.goal_reached = true;
  }
  st.goal_reached = state.goal_reached;
  st.lane_sequence = router.LaneSequenceAhead(plan, ego.lane, ego.lane_s_m,
                                              router.config().lane_sequence_ahead_m);
  return st;
}

}  // namespace autonovi
