// Stage 1 of the planner: the global route and its road-transition maneuvers
// (paper, section "Route Choice and Behavior State").
//
// A route is found once by A* over the edge graph of the RoadMap (edges linked
// by lane connections usable by the vehicle class) and is re-planned only when
// the ego leaves it (a missed turn). Edge cost is the travel time at the speed
// limit; the heuristic is straight-line distance / the largest speed limit in
// the map, which never over-estimates the remaining time (admissible).
//
// Turnarounds are a last resort. The search is lexicographic in (number of
// turnaround maneuvers, travel time): a route with fewer turnarounds always
// wins, travel time decides among routes with as many. So a turnaround
// (SUMO dir "t") is taken only where no route without one exists (a dead end,
// a missed turn with no way around the block), and then as few as possible.
// Physical reason: netconvert builds a turnaround as an internal lane from a
// lane to its neighbour in the opposite direction, 3.2 m apart, i.e. a path of
// radius ~1.6 m. A car's tightest circle is its rear-axle turning radius
// wheelbase / tan(max_steer) plus half its width for its outer side: 2.3 m
// (hatchback), 2.3 m (sports), 3.0 m (SUV), all beyond that radius, and the
// outer front corner sweeps further still. The driving stages follow lane
// centre lines within the car's steering limit, so such a turn cannot be
// driven in one sweep. The rule holds for every vehicle without knowing it:
// the router sees only RouteConfig (vehicle class, no geometry), and the
// turnarounds netconvert builds are tighter than any of the three vehicles
// can turn, so counting each dir "t" connection is exact for them.
// The same order applies to every search: the first plan, the re-plan after a
// missed turn (UpdateRoute) and the re-plan through a committed lane
// (PlanThroughLane / CommitToLane). A turnaround the ego is already driving
// (start on its internal lane) is not counted: it is no longer a choice.
//
// The plan is a list of road-transition maneuvers, one per change of road:
// valid source lanes, valid destination lanes, the position p_m where the
// maneuver begins (the stop line = end of the source lanes), and the implied
// behavior (straight, left, right, merge). Lane changes are NOT in the plan:
// they come from the cost function (c_mnvr with WrongLane).
//
// Failure contract: an unreachable goal gives std::nullopt (never a crash);
// malformed input (unknown ids, non-finite positions) throws
// std::invalid_argument whose message starts with "route:".
#pragma once

#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "controller/geometry.h"
#include "controller/road_map.h"
#include "controller/world_snapshot.h"

namespace autonovi {

// Behavior implied by a road transition. Derived from the connection's SUMO
// dir: s, L (partial left), R (partial right) -> kStraight, l -> kLeft,
// r -> kRight, t -> kTurnaround. A straight/partial transition becomes kMerge
// when the destination edge has fewer usable lanes than the source edge, or
// when another edge also enters the destination edge with a s/L/R connection
// (the road joins another, e.g. an on-ramp).
enum class ManeuverKind { kStraight, kLeft, kRight, kMerge, kTurnaround };
const char* ToString(ManeuverKind k);

// Where the route ends.
struct RouteGoal {
  enum class Kind { kEdge, kLane, kPoint };
  Kind kind = Kind::kEdge;
  // kEdge / kLane: the route ends at the END of the edge (SUMO's default
  // arrivalPos), on any lane (kLane: that lane is preferred on the last transition).
  EdgeId edge = kNone;
  LaneId lane = kNone;
  Vec2 point = Vec2::Zero();  // kPoint: snapped to the nearest usable normal lane

  static RouteGoal AtEdge(EdgeId e);
  static RouteGoal AtLane(LaneId l);
  static RouteGoal AtPoint(const Vec2& p);
};

// One road-transition maneuver: from edge `from_edge` onto edge `to_edge`
// through junction `junction`.
struct RoadTransition {
  EdgeId from_edge = kNone;
  EdgeId to_edge = kNone;
  JunctionId junction = kNone;                 // junction between the two edges
  std::vector<LaneId> source_lanes;            // lanes of from_edge with a usable connection to to_edge
  std::vector<LaneId> dest_lanes;              // lanes of to_edge those connections reach
  std::vector<ConnectionId> connections;       // the usable connections, from_edge -> to_edge
  ManeuverKind kind = ManeuverKind::kStraight;
  TurnDirection dir = TurnDirection::kStraight;  // SUMO dir of the connections (first one)
  // p_m: where the maneuver begins, on the source edge. start_s_m is the arc
  // length of the stop line (= lane end, RoadMap::StopLineS) on the
  // representative source lane (`start_lane`: the rightmost source lane for a
  // right turn, the leftmost for a left turn, else the rightmost), and
  // start_point the point there. Every source lane's own p_m is its end.
  LaneId start_lane = kNone;
  double start_s_m = 0.0;
  Vec2 start_point = Vec2::Zero();

  bool IsSourceLane(LaneId l) const;
  bool IsDestLane(LaneId l) const;
};

struct RoutePlan {
  std::vector<EdgeId> edges;                // normal edges from the start edge to the goal edge
  std::vector<RoadTransition> maneuvers;    // maneuvers[i] goes from edges[i] to edges[i+1]
  LanePosition start;                       // where the search started
  RouteGoal goal;
  double goal_s_m = 0.0;                    // arc length on the goal edge where the route ends
  LaneId goal_lane = kNone;                 // the snapped lane for kLane / kPoint goals
  double travel_time_s = 0.0;               // A* cost: free-flow time at the speed limits
  // Turnaround maneuvers ahead (the search's first key, see the header): the
  // connections with dir "t" the route takes after the start.
  int turnarounds = 0;
  double length_m = 0.0;                    // along lane centre lines, start to goal

  // Index of edge e in `edges`, -1 if absent.
  int IndexOfEdge(EdgeId e) const;
};

struct RouteConfig {
  std::string vclass = "passenger";
  double min_speed_limit_mps = 1.0;   // speed limits below this are clamped (avoids 1/0)
  double snap_distance_m = 5.0;       // point goal / ego position: max distance to a lane
  double goal_reached_tolerance_m = 2.0;  // |s_goal - s_ego| on the goal edge counted as arrived
  double lane_sequence_ahead_m = 200.0;   // default length of RouteStatus::lane_sequence ahead
};

// The edge graph and the A* search. Holds a reference to the map, which must
// outlive it. Construction is O(lanes + connections); queries are const and
// thread-compatible.
class Router {
 public:
  explicit Router(const RoadMap& map, RouteConfig config = {});

  const RoadMap& map() const { return map_; }
  const RouteConfig& config() const { return config_; }

  // A* from a lane position (normal or internal lane; on an internal lane the
  // search starts at the end of its connection, on the destination edge).
  // nullopt when the goal cannot be reached (or the point goal is off-road).
  std::optional<RoutePlan> Plan(const LanePosition& start, const RouteGoal& goal) const;
  // Same, snapping the ego's box centre/heading onto the map first
  // (nullopt if the ego is not within snap_distance_m of a usable lane).
  std::optional<RoutePlan> Plan(const EgoObservation& ego, const RouteGoal& goal) const;
  // Same as Plan from a normal lane, but the route leaves the start edge
  // through one of `start.lane`'s own connections (the best of them to the
  // goal in the order (turnarounds, travel time), the connection included): the plan for a vehicle that can no longer change lanes before the
  // junction (CommitToLane). nullopt when none of them leads to the goal, or
  // `start.lane` is internal.
  std::optional<RoutePlan> PlanThroughLane(const LanePosition& start, const RouteGoal& goal) const;

  // Lanes to drive ahead along the route from (lane, s): the lane itself, then
  // for each road transition the internal via lanes of the chosen connection
  // and the destination lane, ... until `ahead_m` of centre line beyond s is
  // covered or the route ends. The connection chosen from a lane is the one
  // whose destination lane can itself continue along the route (else the
  // first). A lane that is not a valid source lane of its maneuver (WrongLane)
  // ends the sequence there: the guiding path follows the current lane and
  // the cost function asks for the lane change. `lane` may be an internal lane
  // of one of the plan's connections. Empty if `lane` is not on the route.
  std::vector<LaneId> LaneSequenceAhead(const RoutePlan& plan, LaneId lane, double s_m,
                                        double ahead_m) const;

  // The connection (from a normal lane) whose via chain holds internal lane
  // `lane`, kNone if none / not internal.
  ConnectionId ConnectionOfInternalLane(LaneId lane) const;
  // Normal edge the ego is on for routing purposes: the lane's edge for a
  // normal lane, the from-edge of its connection for an internal lane.
  EdgeId RoutingEdge(LaneId lane) const;
  // Free-flow travel time of one lane (length / speed limit), seconds.
  double LaneTime(LaneId lane) const;
  // 1 for a turnaround connection (dir t), else 0: its count in the search's
  // first key.
  static int TurnaroundsOf(const Connection& con);
  // Largest speed limit in the map (m/s), the heuristic's divisor.
  double max_speed_limit_mps() const { return max_speed_mps_; }

  // Builds the maneuver from_edge -> to_edge (exposed for tests).
  RoadTransition MakeTransition(EdgeId from_edge, EdgeId to_edge) const;

 private:
  struct Arc {
    EdgeId to;
    double cost_s;        // via lanes + the whole destination edge
    int turnarounds = 0;  // 1 when the arc's best connection is a turnaround (dir t)
  };
  bool EdgeUsable(EdgeId e) const;
  double EdgeTime(EdgeId e) const;
  double EdgeLength(EdgeId e) const;
  Vec2 EdgeStartPoint(EdgeId e) const;
  Vec2 EdgeEndPoint(EdgeId e) const;
  std::optional<RoutePlan> Search(EdgeId start_edge, double start_s_m, const LanePosition& start,
                                  const RouteGoal& goal, EdgeId goal_edge, double goal_s_m,
                                  LaneId goal_lane) const;
  ManeuverKind KindOf(EdgeId from_edge, EdgeId to_edge, TurnDirection dir) const;

  const RoadMap& map_;
  RouteConfig config_;
  double max_speed_mps_ = 1.0;
  std::vector<std::vector<Arc>> arcs_;                        // per edge
  std::unordered_map<LaneId, ConnectionId> internal_owner_;   // internal lane -> connection
};

// Route tracking state, passed in and out each step (STYLE.md habit 4).
struct RouteTrackerState {
  std::optional<RoutePlan> plan;
  RouteGoal goal;
  bool has_goal = false;
  int replans = 0;          // re-plans after leaving the route (not the first plan)
  bool goal_reached = false;
  bool unreachable = false;  // the last (re-)plan found no route
  EdgeId last_edge = kNone;  // routing edge of the previous update
};

// What the rest of the planner needs from the route each step.
struct RouteStatus {
  bool has_plan = false;
  bool on_route = false;        // ego's routing edge is in the plan
  bool replanned = false;       // this update re-planned
  bool goal_reached = false;
  bool in_junction = false;     // ego on an internal lane of the plan's next connection
  int edge_index = -1;          // index of the ego's routing edge in plan->edges
  // The upcoming maneuver (the one leaving the ego's routing edge); nullopt on
  // the goal edge.
  std::optional<RoadTransition> maneuver;
  // True when the ego is on a normal lane of the maneuver's source edge that
  // is not one of its valid source lanes (paper's WrongLane for c_mdist).
  bool wrong_lane = false;
  // Along the ego's lane from the ego's front bumper (lane_s_m + half the box
  // length) to p_m (the end of its lane, the stop line); 0 inside the
  // junction; +inf without a maneuver. Negative never (clamped at 0).
  double distance_to_maneuver_m = 0.0;
  double distance_to_goal_m = 0.0;  // ego centre to goal along the route, +inf if no plan
  // Router::LaneSequenceAhead from the ego's lane (guiding-path waypoints).
  std::vector<LaneId> lane_sequence;
  // The lane the route placed the ego on: the observed one, or inside the
  // maneuver's junction the nearest internal lane of its own connections when
  // SUMO maps the ego (by its front bumper) onto another connection's internal
  // lane; that is no missed turn and no re-plan. (The planner keeps following
  // the observed lane: its lane sequence starts there.)
  LaneId lane = kNone;
  double lane_s_m = 0.0;
};

// Sets the goal and plans from the ego. Returns false (state.unreachable set)
// when no route exists.
bool StartRoute(const Router& router, const EgoObservation& ego, const RouteGoal& goal,
                RouteTrackerState& state);

// A missed lane: the ego on `ego.lane`, a lane of its route's next source
// edge that has no connection onto the route's next edge, can no longer
// change lanes before the junction (too little road left to steer across).
// A driver then drives on through the lane it is in and finds another way
// (the same as a missed turn, decided before the junction instead of in it):
// re-plans with PlanThroughLane and counts it in state.replans. Returns false
// (the plan kept) when no connection of the lane leads to the goal.
bool CommitToLane(const Router& router, const EgoObservation& ego, RouteTrackerState& state);

// One tracking step: locates the ego on the plan; if its routing edge is not
// in the plan (a missed turn) re-plans from the ego's lane with A* and counts
// it in state.replans; fills the status. ego.lane must be a lane of the map
// (kNone gives a status with on_route = false and no re-plan).
RouteStatus UpdateRoute(const Router& router, const EgoObservation& ego, RouteTrackerState& state);

}  // namespace autonovi
