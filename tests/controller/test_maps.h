// Hand-built road maps for controller tests (no SUMO): a small builder on top
// of RoadMap::AddEdge/AddLane/AddConnection/AddJunction/Finalize, plus three
// ready-made maps. Right-hand traffic, lane 0 is the rightmost lane, lane
// width 3.2 m unless given.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "controller/road_map.h"

namespace autonovi::testing {

class MapBuilder {
 public:
  JunctionId AddJunction(const std::string& id, const Vec2& position, JunctionType type);
  // A normal edge with `num_lanes` lanes. `curb` is the road's right boundary in
  // the direction of travel; lane i's centre line is offset left of it by
  // width * (i + 0.5). Lanes get ids "<id>_<i>". Registers the lanes as
  // incoming lanes of junction `to`.
  EdgeId AddRoad(const std::string& id, JunctionId from, JunctionId to, const std::vector<Vec2>& curb,
                 int num_lanes, double speed_limit_mps, double lane_width_m = 3.2);
  // Connection from the end of lane `from` to the start of lane `to` through
  // the junction at the end of `from`, with one internal lane on its own
  // internal edge ":<junction>_<n>" (straight segment for dir s, else a
  // quadratic Bezier through the intersection of the two lane directions) and
  // a second connection internal -> to (as SUMO writes them).
  ConnectionId Connect(LaneId from, LaneId to, TurnDirection dir, const std::string& state = "M",
                       const std::string& tl_id = "", int link_index = -1);
  LaneId FindLane(const std::string& edge_id, int index) const;
  EdgeId FindEdge(const std::string& edge_id) const;
  // Finalizes and returns the map (the builder is left empty).
  RoadMap Build();

  RoadMap& map() { return map_; }

 private:
  RoadMap map_;
  int internal_count_ = 0;
};

// Offsets a polyline sideways (left of travel positive), vertex normals averaged.
std::vector<Vec2> OffsetPolyline(const std::vector<Vec2>& pts, double left_m);

// Straight multi-lane road along +x: edge "in" from x = 0 to x = length, a
// priority junction "J" (10 m long), edge "out" from x = length + 10 to
// 2 length + 10 with `out_lanes` lanes (default = lanes; fewer makes a merge:
// the extra lanes connect to the leftmost out lane). Curb at y = 0, so lane i
// of "in" is at y = 3.2 (i + 0.5). End junctions "start" and "end".
RoadMap MakeStraightRoad(int lanes = 3, double length_m = 200.0, double speed_limit_mps = 13.89,
                         int out_lanes = -1);

// Four-way intersection centred at the origin, junction "C" of `type`, four
// arms of `arm_length_m` beyond the junction box (half size 10 m). Arms are
// named by compass: W, E, S, N; each has an incoming edge "<A>_in" (towards the
// centre) and an outgoing edge "<A>_out", `lanes` lanes each, dead-end
// junctions "<A>_end". Connections from each incoming edge: straight lane i ->
// opposite out lane i; right turn lane 0 -> right arm's out lane 0; left turn
// lane (lanes-1) -> left arm's out lane (lanes-1). Link states:
//   kTrafficLight: "O", tl "C", link indices in creation order (W, E, S, N;
//                  straight lanes, right, left);
//   kAllwayStop:   "w";
//   kPriorityStop: W/E road major ("M", left turns "m"), S/N minor "s";
//   kPriority:     W/E major ("M", left "m"), S/N minor "m";
//   kUnregulated:  "M" everywhere, as netconvert writes it;
//   others:        "=".
// With turnarounds, each dead end gets a U-turn connection "<A>_out" lane
// (lanes-1) -> "<A>_in" lane (lanes-1) (dir t, state "M"), so every edge is
// reachable again after a missed turn.
RoadMap MakeFourWay(JunctionType type, int lanes = 2, double arm_length_m = 100.0,
                    double speed_limit_mps = 13.89, bool turnarounds = false);

// A block with two-way streets, for routing around a turnaround. Junctions
// P (0, 0) and Q (200, 0) on a two-way street ("east" P -> Q, "west" Q -> P),
// an approach from the dead end W (-100, 0) ("in" W -> P, "back" P -> W).
// With `loop`, a street north from Q to R (200, 100) ("QR", and "RQ" back),
// a one-way street R -> T (0, 100) -> P ("RT", "TP") closing the block, and
// "far" Q -> X (300, 0), a dead end. Without it, Q is a dead end.
// One lane per edge, 13.89 m/s, junction boxes 10 m; each two-way pair lies
// 3.2 m apart (lane centres 1.6 m each side of the axis), as netconvert builds
// them. Connections (all one per pair of edges):
//   in -> east (s), in -> back (t: the turnaround at P);
//   east -> west (t: the turnaround at Q), west -> back (s);
//   with `loop`: east -> far (s), east -> QR (l), QR -> RQ (t: at R),
//   QR -> RT (l), RQ -> far (l), RQ -> west (r), RT -> TP (l),
//   TP -> back (r), TP -> east (l).
RoadMap MakeBlock(bool loop);

// Gives junction `junction_id` of `map` a logic in SUMO's form: link i is the
// connection through its internal lane i; two links are foes when their paths
// cross or merge (FindFoePaths), and link i yields to foe link j when
// yields(connection i, connection j).
void AddJunctionLogic(RoadMap* map, const std::string& junction_id,
                      const std::function<bool(ConnectionId, ConnectionId)>& yields);

}  // namespace autonovi::testing
