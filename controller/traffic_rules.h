// Stage 4 of the planner: traffic rules (paper, subsection "Traffic Rules" of
// "Guiding Path").
//
// The rules turn the signal / junction ahead into a speed cap v_rule on the
// guiding path's target speed (v' = min(speed limit, sqrt(mu r g), v_rule)):
//   * red (and red-yellow): stop before the stop line. With d the distance
//     from the ego's front bumper to the stop point (stop line minus
//     stop_margin_m), v_rule = max(d, 0) / tau: "v' is set to the speed that
//     will reach the stopping point at tau seconds". Green removes the cap.
//   * yellow: stop as for red when the required deceleration v^2 / (2 d) is at
//     most comfortable_decel_mps2, else proceed. The decision is latched for
//     that light until it changes away from yellow.
//   * stop sign (JunctionType::kPriorityStop with the ego not having priority,
//     or link state 's'): stop as for red until a full stop (speed <
//     stopped_speed_mps within stop_zone_m of the stop point), then hold at 0
//     until the planner reports the path clear (inputs.path_clear, from its
//     collision check of the guiding path), then go (latched per junction).
//     The result carries a YieldRequest with the crossing foes (has_yield) so
//     the planner's clear check can include FoeArrivesWithin: with v_rule = 0
//     the guiding path itself is trivially collision-free.
//   * all-way stop (kAllwayStop or link state 'w'): full stop as above; a queue
//     of arrival order at the junction's approaches: a neighbour counts as
//     arrived when it is on an incoming lane of the junction, within
//     allway_arrival_zone_m of that lane's stop line and slower than
//     allway_arrival_speed_mps; it leaves the queue when no longer seen there.
//     The ego goes when no queued neighbour arrived before it and no neighbour
//     moves inside the junction (a driver going out of turn is deferred to).
//   * yield (permissive turns: link state 'm', '=', 'Z', green-minor 'g', or a
//     left turn across oncoming straight traffic): "limit the speed controls
//     until the guiding path is safe": a YieldRequest names the foe lanes whose
//     connections cross or merge into the ego's via lanes; until
//     inputs.path_clear the cap is the red-light stop at the line (waiting
//     there once stopped). Once clear, or once the ego can no longer stop
//     comfortably / its front is past the line, it commits and goes.
//   * wrong lane (not in the paper, which leaves it to c_mdist): when the ego is
//     on a normal lane of the route's next maneuver's source edge that has no
//     connection onto the maneuver's destination edge, it must not enter the
//     junction from there. Within wrong_lane_activation_m of the stop point the
//     ego slows to a stop wrong_lane_merge_room_m before the end of its lane
//     (room left to merge into a source lane) as for red; within stop_zone_m of
//     that point, unless another stop (red, stop sign) is active, it creeps on
//     to wrong_lane_min_room_m before the lane end (the stop point then) at most
//     at wrong_lane_creep_speed_mps, so gaps in a moving queue beside it come by
//     while it keeps the road it needs to steer across from a standstill.
//     The planner keeps lane changes allowed while this is the reason
//     (BehaviorInputs::wrong_lane), so the ego merges as soon as a gap allows
//     instead of missing the turn and re-routing.
// Rule state (full-stop flag, all-way queue, arrival times, latches) is kept in
// TrafficRuleState, passed in and out. Failure contract: non-finite inputs or
// tau <= 0 throw std::invalid_argument("traffic_rules: ...").
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "controller/geometry.h"
#include "controller/planning_grid.h"
#include "controller/road_map.h"
#include "controller/stop_point.h"
#include "controller/world_snapshot.h"

namespace autonovi {

constexpr double kNoSpeedCap = std::numeric_limits<double>::infinity();

struct TrafficRuleConfig {
  double stop_margin_m = 1.0;            // stop point this far before the stop line
  double comfortable_decel_mps2 = 3.0;   // yellow: stop if v^2/(2d) <= this
  double stopped_speed_mps = 0.1;        // full stop threshold
  double stop_zone_m = 3.0;              // a full stop counts within this of the stop point
  double allway_arrival_zone_m = 8.0;    // neighbour this close to its stop line has arrived
  double allway_arrival_speed_mps = 0.5;  // ...and slower than this
  double inside_junction_speed_mps = 0.5;  // neighbour on an internal lane faster than this
                                           // is "moving inside the junction"
  double arrival_tie_s = 0.05;           // arrivals within this of the ego's count as earlier
  double conflict_time_gap_s = 4.0;      // FoeArrivesWithin default gap
  double lookahead_m = 150.0;            // signals / junctions farther than this are ignored
  bool wrong_lane_rule = true;           // the wrong-lane stop (see above)
  double wrong_lane_merge_room_m = 20.0;  // stop this far before the end of a wrong lane
  double wrong_lane_activation_m = 60.0;  // ...once the stop point is this close
  double wrong_lane_creep_speed_mps = 3.0;  // past the hold point: creep on...
  double wrong_lane_min_room_m = 8.0;     // ...to this far before the lane end
  // Candidates leaving the wrong lane may be this fast even when v' (the hold
  // point) is lower (StopPoint::leave_speed_mps): a merge from a standstill
  // into a queue must match the queue's speed.
  double wrong_lane_merge_speed_mps = 6.0;
};

// One foe connection of a permissive turn and where it meets the ego's path.
struct FoePath {
  ConnectionId connection = kNone;
  LaneId approach_lane = kNone;        // the foe's normal lane entering the junction
  std::vector<LaneId> via;             // its internal lanes
  Vec2 conflict_point = Vec2::Zero();  // first crossing / merge point with the ego's path
  double conflict_s_m = 0.0;           // foe's arc length along via from the stop line to it
  double ego_conflict_s_m = 0.0;       // ego's arc length along its via from its stop line
  bool merge = false;                  // shares the destination lane instead of crossing
};

// Region and lanes the planner must see clear before a permissive turn.
struct YieldRequest {
  JunctionId junction = kNone;
  ConnectionId ego_connection = kNone;
  std::vector<FoePath> foes;
  std::vector<LaneId> foe_lanes;        // all approach + internal lanes of the foes
  double max_speed_mps = kNoSpeedCap;   // cap until the path is clear
  bool committed = false;               // the ego goes regardless (cannot stop / clear seen)
};

// A vehicle stopped at an all-way stop approach.
struct AllWayArrival {
  std::string id;          // neighbour id
  double arrival_time_s;   // first time seen stopped near the line
  LaneId lane = kNone;
};

// Rule memory, passed in and out.
struct TrafficRuleState {
  // Stop sign / all-way stop / yield at `junction`.
  JunctionId junction = kNone;
  bool full_stop_done = false;
  double ego_arrival_time_s = -1.0;     // time of the ego's full stop (all-way queue)
  bool go = false;                      // latched permission to enter this junction
  std::vector<AllWayArrival> arrivals;  // queue, by arrival time
  // Yellow latch for one signal.
  std::string yellow_tls;
  int yellow_link = -1;
  bool yellow_stop = false;
};

// Inputs from the planner.
struct TrafficRuleInputs {
  // The planner's collision check says the guiding path through the junction
  // is clear (stop sign after the full stop, yield). Default false: hold.
  bool path_clear = false;
  // Connection the route takes through the junction ahead; kNone: use
  // snapshot.junction->connection, else the approach lane's straight (or first)
  // connection.
  ConnectionId connection = kNone;
  PlanningGrid grid;  // tau: a stop d ahead caps v' at d / tau
};

struct TrafficRuleResult {
  // Every stop the rules propose (signal, stop sign, all-way stop, yield,
  // wrong lane); the planner arbitrates them together with its other stop
  // sources. The fields below are the rules' own binding stop (Arbitrate).
  StopList stops;
  double v_rule_mps = kNoSpeedCap;   // speed cap on v'
  bool must_stop = false;            // a stop point is active (v_rule from it)
  bool hold = false;                 // held at the stop point waiting for clearance/turn
  double stop_distance_m = kNoSpeedCap;  // ego front to the stop point (may be < 0)
  LaneId stop_lane = kNone;          // lane holding the stop point
  double stop_s_m = 0.0;             // its arc length on that lane
  Vec2 stop_point = Vec2::Zero();
  RuleReason reason = RuleReason::kNoRule;  // the binding stop's, else what was seen (log)
  bool has_yield = false;
  YieldRequest yield;                // valid when has_yield
  int queue_position = -1;           // all-way: vehicles ahead of the ego in the queue
};

// Speed that reaches a point d metres ahead in tau seconds: max(d, 0) / tau.
double SpeedToReachStop(double distance_m, double horizon_s);
// Deceleration needed to stop within d from speed v: v^2 / (2 d) (+inf for d <= 0, v > 0).
double RequiredDecel(double speed_mps, double distance_m);

// One rules step for the snapshot's signal and junction ahead.
TrafficRuleResult ApplyTrafficRules(const RoadMap& map, const TrafficRuleConfig& config,
                                    const WorldSnapshot& snapshot, const TrafficRuleInputs& inputs,
                                    TrafficRuleState& state);

// Foe connections of `ego_connection` at its junction: connections from other
// approach edges (lanes open to passenger cars or bicycles, not sidewalks) onto
// normal edges, whose via lanes cross the ego's via lanes, or that end on the
// ego's destination lane (merge). Works on the via centre lines (or on the
// straight segment stop line -> destination start when a connection has none).
std::vector<FoePath> FindFoePaths(const RoadMap& map, ConnectionId ego_connection);

// True when a neighbour on a foe's approach or via lane reaches that foe's
// conflict point within time_gap_s at its current speed (distance / max(speed,
// 0.1)); neighbours already inside the conflict area (within 3 m past it on the
// via) count as arriving now.
bool FoeArrivesWithin(const RoadMap& map, const YieldRequest& yield,
                      const std::vector<Neighbor>& neighbors, double time_gap_s);

}  // namespace autonovi
