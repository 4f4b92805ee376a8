// Stage 2 of the planner: the behavior finite-state machine (paper, section
// "Route Choice and Behavior State", Fig. fsm).
//
// The state restricts the control decisions and rescales the cost function
// for delicate maneuvers: each state has a BehaviorParams (steering range
// around phi', sampling spread, cost-weight multipliers, speed cap) that the
// sampling and cost stages consume. The FSM is a pure function of its inputs
// and an explicit BehaviorMemory passed in and out (STYLE.md habit 4).
//
// States and transitions (evaluated in this priority order every step):
//   any -> kEmergency       the planner found no collision-free candidate last step
//                           (inputs.no_feasible_candidate). Left as soon as a candidate
//                           exists again (re-evaluated from the rules below).
//   any -> kChangeLaneLeft/Right
//                           the chosen candidate of the optimisation crossed a lane
//                           boundary (inputs.lane_change != kNoChange with a target lane),
//                           inside a junction only straight through it (no turn or merge
//                           maneuver reported; a new one after junction_lane_change_settle_s
//                           of lane following): a multi-lane internal edge
//                           has neighbour lanes, and a change goes on across the junction. Held until the ego is on the target lane with
//                           |lateral| <= lane_centered_tolerance_m and |heading error| <=
//                           lane_centered_heading_tol_rad, then re-evaluated (usually
//                           kLaneFollow). Aborted (re-evaluated) if the ego ends up on a lane
//                           that is neither origin nor target, or after lane_change_timeout_s,
//                           or when, still on the origin lane, the optimisation chose a
//                           candidate that stays in it (inputs.chose_to_stay): the change
//                           begins with the optimiser's choice and ends with it too (a car
//                           coming up the target lane leaves only candidates that stay, and
//                           the ego goes back instead of pressing on towards it).
//   -> kStopping            the only stop is the wrong-lane stop of the traffic rules
//                           (inputs.wrong_lane, must_stop without hold), moving or not:
//                           lane changes stay allowed and the `wrong_lane` parameter set
//                           is used (cheaper lane crossing, stronger c_mdist), so the ego
//                           merges into a source lane of its maneuver before the junction.
//   -> kWaiting             traffic rules hold the ego (must_stop or hold) and
//                           speed < stopped_speed_mps (red light, stop sign, cross traffic,
//                           all-way stop queue).
//   -> kStopping            traffic rules require a stop ahead (must_stop) and the ego still
//                           moves.
//   -> kTurnLeft/Right      the route's next maneuver is a left (turnaround counts as left)
//                           or right turn and the ego is inside its junction or within
//                           turn_trigger_distance_m of p_m.
//   -> kLaneFollow          otherwise (straight / merge maneuvers keep lane following; merges
//                           are lane changes chosen by the optimisation).
#pragma once

#include <string>
#include <vector>

#include "controller/geometry.h"
#include "controller/road_map.h"
#include "controller/route.h"

namespace autonovi {

enum class BehaviorState {
  kLaneFollow,
  kTurnLeft,
  kTurnRight,
  kChangeLaneLeft,   // also merging to the left
  kChangeLaneRight,  // also merging to the right
  kStopping,         // approaching a stop point (red, yellow, stop sign, queue)
  kWaiting,          // stopped and held (red, stop sign, cross traffic, all-way queue)
  kEmergency,        // no collision-free candidate: brake as hard as S allows
};
const char* ToString(BehaviorState s);

// Multipliers applied to the cost weights of paper section "New Trajectory
// Computation" (1 = the configured weight). Names follow the paper's terms.
struct CostWeightScale {
  double vel = 1.0;    // c_vel   (speed deviation from v')
  double drift = 1.0;  // c_drift (distance from the lane centre line)
  double prog = 1.0;   // c_prog  (progress along the guiding path)
  double accel = 1.0;  // c_accel (longitudinal comfort)
  double yawr = 1.0;   // c_yawr  (yaw-rate comfort)
  double lane = 1.0;   // c_lane  (lane-boundary crossing)
  double mdist = 1.0;  // c_mdist (distance to the next maneuver when in the wrong lane)
  double prox = 1.0;   // c_prox  (proximity to neighbours)
};

// Parameter set of one behavior state.
struct BehaviorParams {
  // Candidate steering angles are limited to phi' +- steer_range_rad (tight
  // around the centre line in turns).
  double steer_range_rad = 0.35;
  // Sampling bias: multipliers of the sampler's base spreads. lateral scales the
  // steering spread, longitudinal the speed spread around (v', phi').
  double lateral_sample_scale = 1.0;
  double longitudinal_sample_scale = 1.0;
  // Fraction of the candidates drawn around the previous solution (rest around v', phi').
  double prev_solution_fraction = 0.3;
  // Extra speed cap for the state (m/s); +inf = none.
  double max_speed_mps = 1e9;
  // Whether candidates may cross a lane boundary (start a lane change).
  bool allow_lane_change = true;
  // Emergency: the planner brakes as hard as the dynamics profile S allows.
  bool brake_max = false;
  CostWeightScale weights;
};

struct BehaviorConfig {
  BehaviorParams lane_follow;
  BehaviorParams turn;          // kTurnLeft and kTurnRight
  BehaviorParams lane_change;   // kChangeLaneLeft and kChangeLaneRight
  BehaviorParams stopping;
  BehaviorParams waiting;
  BehaviorParams emergency;
  BehaviorParams wrong_lane;    // kStopping for the wrong-lane stop (see the header)
  double turn_trigger_distance_m = 15.0;       // within this of p_m a turn starts
  double lane_centered_tolerance_m = 0.4;      // |lateral| to end a lane change
  double lane_centered_heading_tol_rad = 0.08;  // |heading error| to end a lane change
  double lane_change_timeout_s = 10.0;         // give up a lane change after this long
  double stopped_speed_mps = 0.1;              // below this the ego counts as stopped
  // In a junction a lane change may start or go on only with no turn / merge
  // maneuver reported; a new one only after this long in lane following.
  double junction_lane_change_settle_s = 1.0;

  // Defaults per state (turns: steering +-0.12 rad, drift x3, no lane change;
  // lane change: drift x0.2, lane x0; stopping/waiting: vel x2; emergency: brake;
  // wrong lane: as stopping with lane x0.25, mdist x4).
  static BehaviorConfig Defaults();
};

// Parameter set of a state.
const BehaviorParams& ParamsFor(const BehaviorConfig& config, BehaviorState s);

enum class LaneChangeDirection { kNoChange, kLeft, kRight };

// Inputs of one FSM step, gathered by the planner from the route tracker, the
// traffic rules and the previous step's optimisation result.
struct BehaviorInputs {
  double time_s = 0.0;
  // Ego, on the map.
  LaneId ego_lane = kNone;
  double lateral_offset_m = 0.0;   // signed, left of the lane centre positive
  double heading_error_rad = 0.0;  // ego heading - lane heading, wrapped
  double speed_mps = 0.0;
  // Route (RouteStatus).
  bool has_maneuver = false;
  ManeuverKind maneuver = ManeuverKind::kStraight;
  double distance_to_maneuver_m = 1e9;
  bool in_junction = false;
  // Traffic rules (TrafficRuleResult).
  bool must_stop = false;  // a stop point is active ahead
  bool hold = false;       // rules hold the ego where it is (waiting for clearance)
  // The stop is the rules' wrong-lane stop (RuleReason::kWrongLane): the ego is on
  // a lane without a connection onto the route's next edge.
  bool wrong_lane = false;
  // Optimisation (previous step's chosen candidate).
  LaneChangeDirection lane_change = LaneChangeDirection::kNoChange;
  LaneId lane_change_target = kNone;
  // During a lane change: the chosen candidate, from the origin lane, never
  // crossed into another lane (the optimiser chose to stay).
  bool chose_to_stay = false;
  bool no_feasible_candidate = false;
};

// FSM state carried between steps.
struct BehaviorMemory {
  BehaviorState state = BehaviorState::kLaneFollow;
  double entered_time_s = 0.0;      // when `state` was entered
  LaneId lane_change_origin = kNone;
  LaneId lane_change_target = kNone;
  int transitions = 0;              // number of state changes so far
  const char* reason = "";          // why the last transition happened (a literal, for traces)
};

struct BehaviorResult {
  BehaviorState state = BehaviorState::kLaneFollow;
  bool changed = false;
  BehaviorParams params;
  const char* reason = "";  // a string literal (no allocation per step)
};

// One FSM step: updates `memory` and returns the state and its parameters.
BehaviorResult StepBehavior(const BehaviorConfig& config, const BehaviorInputs& in,
                            BehaviorMemory& memory);

// Which lane boundary a candidate trajectory crosses, judged against the ego's
// lane: the first point whose |lateral offset| exceeds half the lane width
// gives the direction (left if lateral > 0). `target` receives the adjacent
// lane on that side (kNone if the boundary is the road edge). Points before
// the first one inside the lane are skipped (a change onto ego_lane finishing). On an internal
// lane the neighbours are those of its internal edge (straight multi-lane junctions).
LaneChangeDirection CandidateLaneChange(const RoadMap& map, LaneId ego_lane,
                                        const std::vector<Vec2>& trajectory, LaneId* target,
                                        const std::string& vclass = "passenger");

}  // namespace autonovi
