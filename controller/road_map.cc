#include "controller/road_map.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

namespace autonovi {

JunctionType ParseJunctionType(const std::string& t) {
  if (t == "traffic_light" || t == "traffic_light_unregulated" || t == "traffic_light_right_on_red")
    return JunctionType::kTrafficLight;
  if (t == "priority") return JunctionType::kPriority;
  if (t == "priority_stop") return JunctionType::kPriorityStop;
  if (t == "allway_stop") return JunctionType::kAllwayStop;
  if (t == "right_before_left" || t == "left_before_right") return JunctionType::kRightBeforeLeft;
  if (t == "zipper") return JunctionType::kZipper;
  if (t == "unregulated") return JunctionType::kUnregulated;
  if (t == "dead_end") return JunctionType::kDeadEnd;
  if (t == "internal") return JunctionType::kInternal;
  if (t == "rail_crossing" || t == "rail_signal") return JunctionType::kRailCrossing;
  return JunctionType::kOther;
}

const char* ToString(JunctionType t) {
  switch (t) {
    case JunctionType::kTrafficLight: return "traffic_light";
    case JunctionType::kPriority: return "priority";
    case JunctionType::kPriorityStop: return "priority_stop";
    case JunctionType::kAllwayStop: return "allway_stop";
    case JunctionType::kRightBeforeLeft: return "right_before_left";
    case JunctionType::kZipper: return "zipper";
    case JunctionType::kUnregulated: return "unregulated";
    case JunctionType::kDeadEnd: return "dead_end";
    case JunctionType::kInternal: return "internal";
    case JunctionType::kRailCrossing: return "rail_crossing";
    case JunctionType::kOther: return "other";
  }
  return "other";
}

TurnDirection ParseTurnDirection(const std::string& d) {
  if (d == "s") return TurnDirection::kStraight;
  if (d == "l") return TurnDirection::kLeft;
  if (d == "r") return TurnDirection::kRight;
  if (d == "t") return TurnDirection::kTurnaround;
  if (d == "L") return TurnDirection::kPartialLeft;
  if (d == "R") return TurnDirection::kPartialRight;
  return TurnDirection::kInvalid;
}

char ToChar(TurnDirection d) {
  switch (d) {
    case TurnDirection::kStraight: return 's';
    case TurnDirection::kLeft: return 'l';
    case TurnDirection::kRight: return 'r';
    case TurnDirection::kTurnaround: return 't';
    case TurnDirection::kPartialLeft: return 'L';
    case TurnDirection::kPartialRight: return 'R';
    case TurnDirection::kInvalid: return '?';
  }
  return '?';
}

bool Lane::Allows(const std::string& vclass) const {
  if (vclass.empty()) return true;
  if (!allow.empty()) {
    return std::find(allow.begin(), allow.end(), vclass) != allow.end() ||
           std::find(allow.begin(), allow.end(), "all") != allow.end();
  }
  if (std::find(disallow.begin(), disallow.end(), "all") != disallow.end()) return false;
  return std::find(disallow.begin(), disallow.end(), vclass) == disallow.end();
}

EdgeId RoadMap::AddEdge(Edge e) {
  edges_.push_back(std::move(e));
  return static_cast<EdgeId>(edges_.size() - 1);
}

LaneId RoadMap::AddLane(Lane l) {
  if (l.edge < 0 || static_cast<size_t>(l.edge) >= edges_.size()) {
    throw std::invalid_argument(fmt::format("lane '{}' refers to an unknown edge", l.id));
  }
  const LaneId id = static_cast<LaneId>(lanes_.size());
  edges_[static_cast<size_t>(l.edge)].lanes.push_back(id);
  lanes_.push_back(std::move(l));
  return id;
}

JunctionId RoadMap::AddJunction(Junction j) {
  junctions_.push_back(std::move(j));
  return static_cast<JunctionId>(junctions_.size() - 1);
}

ConnectionId RoadMap::AddConnection(Connection c) {
  const auto n = static_cast<LaneId>(lanes_.size());
  if (c.from_lane < 0 || c.from_lane >= n || c.to_lane < 0 || c.to_lane >= n ||
      c.via_lane >= n) {
    throw std::invalid_argument("connection refers to an unknown lane");
  }
  const ConnectionId id = static_cast<ConnectionId>(connections_.size());
  lanes_[static_cast<size_t>(c.from_lane)].outgoing.push_back(id);
  lanes_[static_cast<size_t>(c.to_lane)].incoming.push_back(id);
  if (c.via_lane >= 0) lanes_[static_cast<size_t>(c.via_lane)].entered_via.push_back(id);
  connections_.push_back(std::move(c));
  return id;
}

void RoadMap::Finalize() {
  lane_by_id_.clear();
  edge_by_id_.clear();
  junction_by_id_.clear();
  for (size_t i = 0; i < lanes_.size(); ++i) lane_by_id_[lanes_[i].id] = static_cast<LaneId>(i);
  for (size_t i = 0; i < edges_.size(); ++i) {
    edge_by_id_[edges_[i].id] = static_cast<EdgeId>(i);
    auto& ls = edges_[i].lanes;
    std::sort(ls.begin(), ls.end(),
              [&](LaneId a, LaneId b) { return lanes_[a].index < lanes_[b].index; });
  }
  for (size_t i = 0; i < junctions_.size(); ++i)
    junction_by_id_[junctions_[i].id] = static_cast<JunctionId>(i);
  LinkConnections();
}

void RoadMap::SetJunctionLogic(JunctionId j, std::vector<LinkRequest> requests) {
  junctions_.at(static_cast<size_t>(j)).requests = std::move(requests);
  for (Connection& c : connections_) c.junction_link = -1;
  LinkConnections();
}

void RoadMap::LinkConnections() {
  // Link i of a junction is the connection whose internal lanes include
  // internal_lanes[i] (SUMO lists one internal lane per link, in link order).
  std::unordered_map<LaneId, int> link_of_lane;
  for (Junction& j : junctions_) {
    j.link_connections.assign(j.internal_lanes.size(), kNone);
    if (j.requests.empty()) continue;
    link_of_lane.clear();
    for (size_t i = 0; i < j.internal_lanes.size(); ++i) link_of_lane[j.internal_lanes[i]] = static_cast<int>(i);
    for (LaneId in : j.incoming_lanes) {
      if (in < 0 || static_cast<size_t>(in) >= lanes_.size() || lanes_[static_cast<size_t>(in)].internal) continue;
      for (ConnectionId c : lanes_[static_cast<size_t>(in)].outgoing) {
        for (LaneId v : ViaChain(c)) {
          auto it = link_of_lane.find(v);
          if (it == link_of_lane.end()) continue;
          connections_[static_cast<size_t>(c)].junction_link = it->second;
          j.link_connections[static_cast<size_t>(it->second)] = c;
          break;
        }
      }
    }
  }
}

JunctionId RoadMap::LinkJunction(ConnectionId c) const {
  const Connection& con = connection(c);
  if (con.junction_link < 0) return kNone;
  return edge(lane(con.from_lane).edge).to;
}

std::vector<int> RoadMap::MustYieldTo(ConnectionId c) const {
  std::vector<int> out;
  const JunctionId j = LinkJunction(c);
  if (j == kNone) return out;
  const Junction& jn = junction(j);
  const size_t i = static_cast<size_t>(connection(c).junction_link);
  if (i >= jn.requests.size()) return out;
  const std::vector<char>& r = jn.requests[i].response;
  for (size_t k = 0; k < r.size(); ++k) {
    if (r[k] && k != i) out.push_back(static_cast<int>(k));
  }
  return out;
}

LaneId RoadMap::FindLane(const std::string& id) const {
  auto it = lane_by_id_.find(id);
  return it == lane_by_id_.end() ? kNone : it->second;
}
EdgeId RoadMap::FindEdge(const std::string& id) const {
  auto it = edge_by_id_.find(id);
  return it == edge_by_id_.end() ? kNone : it->second;
}
JunctionId RoadMap::FindJunction(const std::string& id) const {
  auto it = junction_by_id_.find(id);
  return it == junction_by_id_.end() ? kNone : it->second;
}

double RoadMap::lane_length(LaneId l) const {
  const Lane& ln = lane(l);
  return ln.center.empty() ? ln.length_m : ln.center.length();
}

LanePosition RoadMap::Project(LaneId l, const Vec2& p) const {
  const PolylineProjection pr = lane(l).center.Project(p);
  return LanePosition{l, pr.s_m, pr.lateral_m, pr.distance_m};
}

Vec2 RoadMap::PointOnLane(LaneId l, double s_m) const { return lane(l).center.PointAt(s_m); }

double RoadMap::HeadingOnLane(LaneId l, double s_m) const { return lane(l).center.HeadingAt(s_m); }

RoadMap::PathPoint RoadMap::PointAlong(const std::vector<LaneId>& seq, double s0_m,
                                       double ahead_m) const {
  if (seq.empty()) throw std::invalid_argument("PointAlong: empty lane sequence");
  double s = s0_m + ahead_m;
  for (size_t i = 0; i < seq.size(); ++i) {
    const double len = lane_length(seq[i]);
    if (s <= len || i + 1 == seq.size()) {
      const Polyline& c = lane(seq[i]).center;
      if (s < 0.0) s = 0.0;
      const Vec2 pt = c.PointAt(s, /*extrapolate=*/true);
      return PathPoint{pt, c.HeadingAt(s), i, s};
    }
    s -= len;
  }
  return PathPoint{};  // unreachable
}

LaneId RoadMap::LeftLane(LaneId l, const std::string& vclass) const {
  const Lane& ln = lane(l);
  const Edge& e = edge(ln.edge);
  for (LaneId o : e.lanes) {
    if (lanes_[o].index == ln.index + 1) return lanes_[o].Allows(vclass) ? o : kNone;
  }
  return kNone;
}

LaneId RoadMap::RightLane(LaneId l, const std::string& vclass) const {
  const Lane& ln = lane(l);
  const Edge& e = edge(ln.edge);
  for (LaneId o : e.lanes) {
    if (lanes_[o].index == ln.index - 1) return lanes_[o].Allows(vclass) ? o : kNone;
  }
  return kNone;
}

std::vector<LaneId> RoadMap::Successors(LaneId l) const {
  std::vector<LaneId> out;
  for (ConnectionId c : lane(l).outgoing) {
    const LaneId to = connections_[static_cast<size_t>(c)].to_lane;
    if (std::find(out.begin(), out.end(), to) == out.end()) out.push_back(to);
  }
  return out;
}

ConnectionId RoadMap::FindConnection(LaneId from, LaneId to) const {
  for (ConnectionId c : lane(from).outgoing) {
    if (connections_[static_cast<size_t>(c)].to_lane == to) return c;
  }
  return kNone;
}

std::vector<LaneId> RoadMap::ViaChain(ConnectionId cid) const {
  // SUMO splits an internal path into several internal lanes; they are linked by
  // connections from internal lane to internal lane (or to the final lane).
  std::vector<LaneId> chain;
  const Connection& c = connection(cid);
  LaneId cur = c.via_lane;
  while (cur != kNone && lane(cur).internal && chain.size() < 16) {
    chain.push_back(cur);
    LaneId next = kNone;
    for (ConnectionId o : lane(cur).outgoing) {
      const Connection& oc = connections_[static_cast<size_t>(o)];
      next = oc.via_lane != kNone ? oc.via_lane : oc.to_lane;
      break;
    }
    cur = next;
  }
  return chain;
}

std::optional<LanePosition> RoadMap::LaneAt(const Vec2& p, std::optional<double> heading_rad,
                                            const std::string& vclass, bool include_internal,
                                            double max_distance_m) const {
  std::optional<LanePosition> best;
  double best_score = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < lanes_.size(); ++i) {
    const Lane& ln = lanes_[i];
    if (ln.center.empty()) continue;
    if (ln.internal && !include_internal) continue;
    const Edge& e = edges_[static_cast<size_t>(ln.edge)];
    if (e.function == EdgeFunction::kCrossing || e.function == EdgeFunction::kWalkingArea) continue;
    if (!ln.Allows(vclass)) continue;
    const PolylineProjection pr = ln.center.Project(p);
    if (pr.distance_m > max_distance_m) continue;
    double score = pr.distance_m;
    if (pr.distance_m > 0.5 * ln.width_m) score += 10.0;  // prefer lanes containing p
    if (heading_rad) {
      const double dh = std::abs(WrapAngle(*heading_rad - pr.heading_rad));
      if (dh > kPi / 2) continue;  // opposite direction
      score += 2.0 * dh;
    }
    if (ln.internal) score += 0.25;  // prefer normal lanes where they overlap junctions
    if (score < best_score) {
      best_score = score;
      best = LanePosition{static_cast<LaneId>(i), pr.s_m, pr.lateral_m, pr.distance_m};
    }
  }
  return best;
}

JunctionId RoadMap::JunctionAtEnd(LaneId l) const {
  const Lane& ln = lane(l);
  if (ln.internal) return kNone;
  return edge(ln.edge).to;
}

}  // namespace autonovi
