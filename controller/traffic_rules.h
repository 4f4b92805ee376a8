// Stage 4 of the planner: traffic rules (paper, subsection "Traffic Rules" of
// "Guiding Path").
//
// The rules turn the signal / junction ahead into a speed cap v_rule on the
// guiding path's target speed (v' = min(speed limit, sqrt(mu r g), v_rule)):
//   * red (and red-yellow): stop before the stop line. With d the distance
//     from the ego's front bumper to the stop point (stop line minus
//     stop_margin_m), v_rule is the braking curve sqrt(2 b max(d, 0))
//     (stop_point.h says why not the paper's d / tau). Green removes the cap.
//   * yellow: stop as for red when the required deceleration v^2 / (2 d) is at
//     most comfortable_decel_mps2, or when the ego would not reach the line
//     before the light turns red (YellowArrival: it holds its speed, then
//     brakes at stop_decel_mps2 to its through speed v_j at the line, the
//     speed its guiding path will hold it to in the junction; the yellow
//     lasts the light's time to its next switch): going on yellow is only
//     lawful while the line is crossed on yellow (slowing from 21 m/s to a
//     left turn at 4 m/s, the last 60 m take 4.8 s, against SUMO's 3 s
//     yellow). Without the light's switch time the arrival is not asked.
//     Else proceed. The decision is latched for that light until it changes
//     away from yellow.
//   * stop sign (JunctionType::kPriorityStop with the ego not having priority,
//     or link state 's'): stop as for red until a full stop (speed <
//     stopped_speed_mps within stop_zone_m of the stop point), then hold at 0
//     until the planner reports the path clear (inputs.path_clear, from its
//     collision check of the guiding path), then go (latched per junction).
//     The result carries a YieldRequest with the foes (has_yield) so the
//     planner's clear check includes the gap acceptance (GapAccepted): with
//     v_rule = 0 the guiding path itself is trivially collision-free.
//   * all-way stop (kAllwayStop or link state 'w'): full stop as above; a queue
//     of arrival order at the junction's approaches: a neighbour counts as
//     arrived when it is on an incoming lane of the junction, within
//     allway_arrival_zone_m of that lane's stop line and slower than
//     allway_arrival_speed_mps; it leaves the queue when no longer seen there.
//     The ego goes when no queued neighbour arrived before it and no neighbour
//     moves inside the junction (a driver going out of turn is deferred to).
//     A turn is kept only while it is used: once the ego has made its full
//     stop, nobody moves inside the junction and every earlier arrival still
//     stands, the earlier arrivals have allway_forfeit_s to start; after that
//     they are yielding (to the ego, or stuck) and the ego takes the turn.
//     Without this, drivers who each wait for the other stand for ever (two
//     rules of precedence disagreeing, as when SUMO's all-way stop lets the
//     ego go first while the ego's arrival order says otherwise).
//   * yield: "limit the speed controls until the guiding path is safe". Whom
//     the ego yields to comes from the junction's logic (right_of_way.h:
//     the links its request's response names; at a signal only on a
//     green-minor 'g'); a network without logic falls back on link states
//     ('m', '=', 'Z', 'g') and a left turn across oncoming straight traffic,
//     with every crossing or merging connection as a foe. At an unregulated
//     junction (netconvert's type "unregulated", e.g. the centre of a large
//     right-before-left star; every link 'M', no logic) nobody yields: SUMO's
//     vehicles pass it without braking for foes, so the ego, which has no
//     right of way to rely on either, yields to every crossing or merging
//     connection by the same gap acceptance. A YieldRequest
//     names the foes and their conflict areas; until
//     inputs.path_clear the cap is the red-light stop at the line (waiting
//     there once stopped). Once clear while the ego can no longer stop
//     comfortably, or once its front is past the line (clear or not: no stop
//     point is left inside the junction), it commits and goes.
//   * wrong lane (not in the paper, which leaves it to c_mdist): when the ego is
//     on a normal lane of the route's next maneuver's source edge that has no
//     connection onto the maneuver's destination edge, it must not enter the
//     junction from there. Within wrong_lane_activation_m of the stop point the
//     ego slows to a stop wrong_lane_merge_room_m before the end of its lane
//     (room left to merge into a source lane) as for red; within stop_zone_m of
//     that point, unless another stop (red, stop sign) is active, it creeps on
//     to wrong_lane_min_room_m before the lane end (the stop point then) at most
//     at wrong_lane_creep_speed_mps, so gaps in a moving queue beside it come by
//     while it keeps the road it needs to steer across from a standstill. With
//     n > 1 lanes to cross (LanesToCross), each lane after the first needs its
//     own merge room: both points lie (n - 1) * wrong_lane_merge_room_m earlier.
//     With less road left than LeastRoomToLeaveWrongLane the lane change cannot
//     be made; the planner then drives on through the ego's own lane and
//     re-routes (route.h, CommitToLane), which ends this stop.
//     The stop is released by leaving the lane (StopRelease::kLaneChange):
//     the planner keeps lane changes allowed while it binds, so the ego merges
//     as soon as a gap allows instead of missing the turn and re-routing, and
//     candidates leaving it may match the speed of the traffic in the source
//     lanes (StopPoint::leave_speed_mps; at least the creep speed) although v'
//     (the hold point) is lower.
// Rule state (full-stop flag, all-way queue, arrival times, latches) is kept in
// TrafficRuleState, passed in and out. Failure contract: non-finite inputs or
// tau <= 0 throw std::invalid_argument("traffic_rules: ...").
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "controller/geometry.h"
#include "controller/planning_grid.h"
#include "controller/right_of_way.h"
#include "controller/road_map.h"
#include "controller/stop_point.h"
#include "controller/world_snapshot.h"

namespace autonovi {

constexpr double kNoSpeedCap = std::numeric_limits<double>::infinity();

// Each constant with its reason (a physical one, or the test that pins it).
struct TrafficRuleConfig {
  // The front bumper stops this far before the line: the line stays visible
  // and a crossing's edge is not touched (pinned by traffic_rules_test
  // RedStopsBeforeTheLineOnTheBrakingCurve).
  double stop_margin_m = 1.0;
  // b of every stop point's braking curve (stop_point.h): comfortable
  // braking, the guiding path's preview_decel_mps2, below the 3.4 m/s^2 that
  // stopping-sight-distance design assumes of drivers (AASHTO) and within
  // the comfort bound of -4.05 m/s^2. The stop sources take it from here.
  double stop_decel_mps2 = 2.5;
  // Yellow: stop when v^2 / (2 d) needs at most this; 3 m/s^2 is the
  // deceleration traffic engineering assumes for the yellow interval (ITE:
  // 10 ft/s^2, about 3 m/s^2).
  double comfortable_decel_mps2 = 3.0;
  double stopped_speed_mps = 0.1;        // a full stop: below the speed sensing resolves
  double stop_zone_m = 3.0;              // a full stop counts within this of the stop point
                                         // (less than a car length: at the line, not in a queue)
  // All-way stop queue: a road user has arrived when it stands (slower than a
  // walking pace) within two car lengths of its line.
  double allway_arrival_zone_m = 8.0;
  double allway_arrival_speed_mps = 0.5;
  double inside_junction_speed_mps = 0.5;  // moving inside the junction: faster than that
  // An earlier arrival that has not started this long after its way became
  // free forfeits its turn: the start-up lost time of the first driver in a
  // queue, about 2 s (US Highway Capacity Manual), is what a driver who has
  // the turn takes to go (pinned by traffic_rules_test
  // AllWayStopTakesATurnAnEarlierArrivalDoesNotUse).
  double allway_forfeit_s = 2.0;
  double arrival_tie_s = 0.05;           // arrivals within half a step count as earlier (defer)
  GapAcceptanceConfig gap;               // when a yielding ego may go (right_of_way.h)
  // Signals and junctions farther than this are ignored: the comfortable
  // stopping distance from 30 m/s (v^2 / 2b, b = 3 m/s^2).
  double lookahead_m = 150.0;
  bool wrong_lane_rule = true;           // the wrong-lane stop (see above)
  // Wrong lane: stop this far before the lane end, enough road to steer
  // across into the next lane from a standstill and reach its centre (a lane
  // change takes about 3-4 car lengths at low speed)...
  double wrong_lane_merge_room_m = 20.0;
  // ...once that point is this close: a normal stop from 50 km/h at 2 m/s^2
  // (48 m) with margin; faster, the normal stopping distance
  // v^2 / (2 wrong_lane_activation_decel_mps2) (at 30 m/s on an acceleration
  // lane: 225 m), so the merge is sought while there is road to find a gap
  // and to slow down for none (pinned by traffic_rules_test
  // WrongLaneActivatesAtTheNormalStoppingDistance).
  double wrong_lane_activation_m = 60.0;
  double wrong_lane_activation_decel_mps2 = 2.0;
  // Past the hold point: creep on at a walking-to-cycling pace so gaps in a
  // queue beside it come by...
  double wrong_lane_creep_speed_mps = 3.0;
  // ...to this far before the lane end: the least road a car needs to steer
  // out of a lane from a standstill (about sqrt(2 R w), R ~ 4-5 m minimum
  // turning radius, w a lane width; pinned by traffic_rules_test
  // WrongLaneStopsShortWithMergeRoomThenCreepsOnKeepingRoomToMerge).
  double wrong_lane_min_room_m = 8.0;
  // Standing at the wrong-lane stop this long without a merge: the traffic
  // beside it is a queue or a stream too dense to merge into from a
  // standstill, and does not make room (nothing in the simulation yields to
  // a lane change wish). The ego then takes the way its own lane leads and
  // re-routes (WrongLaneWaitExhausted, route.h CommitToLane) instead of
  // standing for ever (pinned by traffic_rules_test
  // WrongLaneWaitEndsAfterPatience).
  double wrong_lane_patience_s = 10.0;
};

// A vehicle stopped at an all-way stop approach.
struct AllWayArrival {
  std::string id;          // neighbour id
  double arrival_time_s;   // first time seen stopped near the line
  LaneId lane = kNone;
  double speed_mps = 0.0;  // as last seen
};

// Rule memory, passed in and out.
struct TrafficRuleState {
  // Stop sign / all-way stop / yield at `junction`.
  JunctionId junction = kNone;
  bool full_stop_done = false;
  double ego_arrival_time_s = -1.0;     // time of the ego's full stop (all-way queue)
  bool go = false;                      // latched permission to enter this junction
  std::vector<AllWayArrival> arrivals;  // queue, by arrival time
  // Since when the earlier arrivals have let a free turn go unused (< 0: not).
  double allway_unused_since_s = -1.0;
  // Yellow latch for one signal.
  std::string yellow_tls;
  int yellow_link = -1;
  bool yellow_stop = false;
  // Since when the ego stands at a wrong-lane stop (< 0: it does not).
  double wrong_lane_standing_since_s = -1.0;
};

// The ego has stood at a wrong-lane stop for wrong_lane_patience_s by `now_s`
// (TrafficRuleState::wrong_lane_standing_since_s, updated by
// ApplyTrafficRules).
bool WrongLaneWaitExhausted(const TrafficRuleConfig& config, const TrafficRuleState& state, double now_s);

// Inputs from the planner.
struct TrafficRuleInputs {
  // The planner's collision check says the guiding path through the junction
  // is clear (stop sign after the full stop, yield). Default false: hold.
  bool path_clear = false;
  // Connection the route takes through the junction ahead; kNone: use
  // snapshot.junction->connection, else the approach lane's straight (or first)
  // connection.
  ConnectionId connection = kNone;
  PlanningGrid grid;  // dt: the braking curve's reaction time (stop_point.h)
  // v_j of `connection` (right_of_way.h ThroughSpeed, the ego's own lateral
  // limit): the yellow rule's arrival. +inf: not slowed.
  double through_speed_mps = std::numeric_limits<double>::infinity();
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

// Deceleration needed to stop within d from speed v: v^2 / (2 d) (+inf for d <= 0, v > 0).
double RequiredDecel(double speed_mps, double distance_m);
// Time for the ego at v0 to reach a line d ahead when it holds v0 and then
// brakes at b so as to arrive at v_j (no braking when v0 <= v_j; when d is too
// short for b, it brakes harder: the mean of v0 and v_j).
double YellowArrival(double speed_mps, double distance_m, double through_speed_mps, double decel_mps2);

// Lane changes from `lane` to the nearest lane of its edge with a connection
// onto the destination edge of `connection` (0: `lane` has one, or `lane` is
// not on the connection's from-edge).
int LanesToCross(const RoadMap& map, LaneId lane, ConnectionId connection);
// The least road ahead a standing ego on a wrong lane needs to reach a source
// lane `lanes_to_cross` lanes away: wrong_lane_min_room_m to steer out of this
// lane, plus wrong_lane_merge_room_m for each lane after it. With less, the
// lane change that would release the wrong-lane stop cannot be made.
double LeastRoomToLeaveWrongLane(const TrafficRuleConfig& config, int lanes_to_cross);

// One rules step for the snapshot's signal and junction ahead.
TrafficRuleResult ApplyTrafficRules(const RoadMap& map, const TrafficRuleConfig& config,
                                    const WorldSnapshot& snapshot, const TrafficRuleInputs& inputs,
                                    TrafficRuleState& state);

}  // namespace autonovi
