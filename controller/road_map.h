// Road map value types (filled by bridge/net_reader from a SUMO .net.xml) and
// the geometric / topological queries the planner needs. No SUMO dependency.
//
// Lanes, edges, connections and junctions are stored in flat vectors and refer
// to one another by index (LaneId etc. are indices into those vectors); string
// ids are SUMO's and are kept for lookups and output.
#pragma once

#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "controller/geometry.h"

namespace autonovi {

using LaneId = int;        // index into RoadMap::lanes()
using EdgeId = int;        // index into RoadMap::edges()
using JunctionId = int;    // index into RoadMap::junctions()
using ConnectionId = int;  // index into RoadMap::connections()
constexpr int kNone = -1;

enum class JunctionType {
  kTrafficLight,      // traffic_light, traffic_light_unregulated, traffic_light_right_on_red
  kPriority,          // priority
  kPriorityStop,      // priority_stop (minor roads have stop signs)
  kAllwayStop,        // allway_stop
  kRightBeforeLeft,   // right_before_left
  kZipper,            // zipper
  kUnregulated,       // unregulated
  kDeadEnd,           // dead_end
  kInternal,          // internal
  kRailCrossing,      // rail_crossing / rail_signal
  kOther,
};
JunctionType ParseJunctionType(const std::string& sumo_type);
const char* ToString(JunctionType t);

enum class EdgeFunction { kNormal, kInternal, kCrossing, kWalkingArea, kConnector };

// Turn direction of a connection, SUMO's dir attribute.
enum class TurnDirection {
  kStraight,       // s
  kLeft,           // l
  kRight,          // r
  kTurnaround,     // t
  kPartialLeft,    // L
  kPartialRight,   // R
  kInvalid,        // invalid / unknown
};
TurnDirection ParseTurnDirection(const std::string& dir);
char ToChar(TurnDirection d);

struct Lane {
  std::string id;
  EdgeId edge = kNone;
  int index = 0;            // SUMO lane index: 0 is the rightmost lane
  Polyline center;          // centre line in the direction of travel
  double length_m = 0.0;    // SUMO's length attribute (may differ slightly from center.length())
  double width_m = 3.2;
  double speed_limit_mps = 13.89;
  std::vector<std::string> allow;     // empty = all classes allowed unless disallowed
  std::vector<std::string> disallow;
  bool internal = false;
  std::vector<ConnectionId> outgoing;  // connections whose from_lane is this lane
  std::vector<ConnectionId> incoming;  // connections whose to_lane is this lane
  std::vector<ConnectionId> entered_via;  // connections whose via_lane is this lane

  // True if vehicles of the SUMO vClass may use the lane.
  bool Allows(const std::string& vclass) const;
};

struct Edge {
  std::string id;
  EdgeFunction function = EdgeFunction::kNormal;
  JunctionId from = kNone;  // for internal edges: the junction they lie in
  JunctionId to = kNone;
  int priority = 0;
  std::vector<LaneId> lanes;  // ordered by lane index (rightmost first)
};

struct Connection {
  LaneId from_lane = kNone;
  LaneId to_lane = kNone;
  LaneId via_lane = kNone;  // first internal lane crossing the junction, or kNone
  TurnDirection dir = TurnDirection::kInvalid;
  std::string state;         // SUMO link state: M, m, =, s, w, o, O ...
  std::string tl_id;         // traffic light controlling it, empty if none
  int link_index = -1;       // index into that light's state string
  // Index of this connection in its junction's logic (Junction::requests),
  // -1 when the junction has none or the connection is not one of its links
  // (set by RoadMap::Finalize from Junction::internal_lanes).
  int junction_link = -1;
};

// SUMO's junction logic for one link of a junction (a connection through it,
// or a pedestrian crossing), the .net.xml's <request index response foes
// cont>. Entry j refers to link j of the same junction (SUMO writes the bit
// strings with link 0 last; the reader reverses them).
struct LinkRequest {
  std::vector<char> response;  // 1: this link must yield to link j
  std::vector<char> foes;      // 1: link j conflicts with this link (crosses or merges)
  bool cont = false;           // the link may wait inside the junction (internal stop)
};

struct Junction {
  std::string id;
  JunctionType type = JunctionType::kOther;
  Vec2 position = Vec2::Zero();
  std::vector<Vec2> shape;          // polygon, may be empty
  std::vector<LaneId> incoming_lanes;
  // SUMO's intLanes: internal_lanes[i] is an internal lane of link i (the
  // lane after the internal stop for links with cont), crossings included.
  std::vector<LaneId> internal_lanes;
  std::vector<LinkRequest> requests;  // by link index; empty: no logic in the network
  // By link index: the connection from a normal lane that is link i (kNone for
  // a crossing); filled by RoadMap::Finalize.
  std::vector<ConnectionId> link_connections;
};

// A lane position: lane and arc length along its centre line.
struct LanePosition {
  LaneId lane = kNone;
  double s_m = 0.0;
  double lateral_m = 0.0;   // signed, left of the centre line positive
  double distance_m = 0.0;  // |lateral_m|
};

class RoadMap {
 public:
  // --- construction (used by the reader and by tests building maps by hand) ---
  EdgeId AddEdge(Edge e);
  LaneId AddLane(Lane l);  // l.edge must be set; appends to that edge's lane list
  JunctionId AddJunction(Junction j);
  ConnectionId AddConnection(Connection c);  // links into the lanes' in/out lists
  // Sorts edge lane lists by index and builds lookup tables; call once after adding.
  void Finalize();
  // Replaces a junction's logic (one request per entry of its internal_lanes)
  // and links the connections to it again (tests building maps by hand).
  void SetJunctionLogic(JunctionId j, std::vector<LinkRequest> requests);

  // --- access ---
  const std::vector<Lane>& lanes() const { return lanes_; }
  const std::vector<Edge>& edges() const { return edges_; }
  const std::vector<Junction>& junctions() const { return junctions_; }
  const std::vector<Connection>& connections() const { return connections_; }
  const Lane& lane(LaneId id) const { return lanes_.at(static_cast<size_t>(id)); }
  const Edge& edge(EdgeId id) const { return edges_.at(static_cast<size_t>(id)); }
  const Junction& junction(JunctionId id) const { return junctions_.at(static_cast<size_t>(id)); }
  const Connection& connection(ConnectionId id) const {
    return connections_.at(static_cast<size_t>(id));
  }
  // kNone when unknown.
  LaneId FindLane(const std::string& sumo_id) const;
  EdgeId FindEdge(const std::string& sumo_id) const;
  JunctionId FindJunction(const std::string& sumo_id) const;

  // --- queries ---
  // Closest point on the lane's centre line.
  LanePosition Project(LaneId lane, const Vec2& p) const;
  // Point and heading on a lane at arc length s (clamped to the lane).
  Vec2 PointOnLane(LaneId lane, double s_m) const;
  double HeadingOnLane(LaneId lane, double s_m) const;
  // Walks `ahead_m` along a lane sequence starting at (seq[0], s0). Internal lanes
  // between consecutive sequence lanes must be in the sequence. Past the end of the
  // sequence the last lane is extrapolated straight. Returns point and heading.
  struct PathPoint {
    Vec2 point;
    double heading_rad;
    size_t seq_index;  // index into the sequence of the lane holding the point
    double s_m;        // arc length on that lane
  };
  PathPoint PointAlong(const std::vector<LaneId>& seq, double s0_m, double ahead_m) const;
  // Neighbouring lane on the same edge (left = index + 1), kNone if none or not
  // allowing `vclass` (empty vclass: any).
  LaneId LeftLane(LaneId lane, const std::string& vclass = "passenger") const;
  LaneId RightLane(LaneId lane, const std::string& vclass = "passenger") const;
  // Lanes reachable through a connection (the to_lane, i.e. past any internal lane).
  std::vector<LaneId> Successors(LaneId lane) const;
  // Connection from `from` to `to` (normal lanes), kNone if none.
  ConnectionId FindConnection(LaneId from, LaneId to) const;
  // Internal lanes a connection passes, in order (empty for none).
  std::vector<LaneId> ViaChain(ConnectionId c) const;
  // Lane whose centre line is closest to p among lanes allowing vclass, preferring
  // lanes that contain p (|lateral| <= width/2) and whose heading is within
  // heading_tolerance of `heading` when given. Internal lanes are considered when
  // include_internal is true. nullopt when nothing is within max_distance_m.
  std::optional<LanePosition> LaneAt(const Vec2& p, std::optional<double> heading_rad = std::nullopt,
                                     const std::string& vclass = "passenger",
                                     bool include_internal = true,
                                     double max_distance_m = 5.0) const;
  // Arc length of the stop line of a lane that ends at a junction: the lane's end.
  double StopLineS(LaneId lane) const { return lane_length(lane); }
  // The links connection `c` must yield to at its junction (its request's
  // response bits), as link indices; empty when it has priority or the
  // junction carries no logic.
  std::vector<int> MustYieldTo(ConnectionId c) const;
  // The junction whose logic holds connection c's link (kNone: none).
  JunctionId LinkJunction(ConnectionId c) const;
  // Junction at the end of a normal lane (kNone for internal lanes).
  JunctionId JunctionAtEnd(LaneId lane) const;
  double lane_length(LaneId lane) const;

 private:
  void LinkConnections();  // Connection::junction_link, Junction::link_connections
  std::vector<Lane> lanes_;
  std::vector<Edge> edges_;
  std::vector<Junction> junctions_;
  std::vector<Connection> connections_;
  std::unordered_map<std::string, LaneId> lane_by_id_;
  std::unordered_map<std::string, EdgeId> edge_by_id_;
  std::unordered_map<std::string, JunctionId> junction_by_id_;
  std::unordered_map<LaneId, std::vector<ConnectionId>> via_successors_;  // internal lane -> next internal
};

}  // namespace autonovi
