// The AutonoVi planning update (paper, section "Navigation Algorithm"), one
// call per planning step:
//
//   route (A* tracker) -> traffic rules -> behaviour FSM -> guiding path (v', phi')
//   -> neighbour prediction -> candidate controls (S, q) -> control-obstacle
//   collision check -> cost -> choice -> fed back to the FSM (lane change start).
//
// If no candidate is collision-free over tau, tau is shrunk (the candidates'
// first-collision times are known, so this is a re-selection, not a re-run)
// down to min_horizon_s; if still none survives the emergency command brakes
// as hard as S allows with the steering kept. Plan() always returns a command.
//
// Traffic rules add, while a stop point is active ahead, a virtual static
// obstruction across the lane at the stop point (no proximity cost), so the
// collision check itself keeps the ego behind the line.
//
// Without a trace (and PlannerConfig::prune_candidates, the default) stages 6
// and 8 run as a best-first branch and bound (SelectPruned): rollouts,
// collision checks and c_prox only for the candidates that can still win; the
// command equals the full evaluation's. A trace evaluates every candidate.
//
// Allocation: after the first updates (warm-up), Plan() without a trace
// reuses its buffers (tests/controller/planner_alloc_test.cc; route and rule
// bookkeeping may still allocate on events such as a re-plan, and neighbour
// ids longer than the string's small-buffer size are copied).
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "controller/behavior.h"
#include "controller/control_obstacle.h"
#include "controller/cost.h"
#include "controller/guiding_path.h"
#include "controller/prediction.h"
#include "controller/road_map.h"
#include "controller/route.h"
#include "controller/sampling.h"
#include "controller/traffic_rules.h"
#include "controller/world_snapshot.h"
#include "dynamics/profile.h"

namespace autonovi {

// Neighbour tracking across updates (the planner's side of "Sensing and
// Perception"): the velocity of a neighbour is measured by differencing its
// box centre between consecutive snapshots,
//     v_fd = (c_t - c_{t-dt}) / dt,
// and replaces the reported one (speed along the heading) when they differ by
// more than velocity_mismatch_mps: a pedestrian or vehicle moved by a script
// (SUMO moveToXY) reports speed 0 or a heading that is not its direction of
// motion. Such a neighbour is then predicted free (constant velocity and turn
// rate), not along its lane. A difference above teleport_mps is a jump (a
// SUMO lane change, a re-insertion), not motion, and is ignored. A neighbour
// that drops out of the snapshot for at most ghost_keep_s is kept, moved on at
// its last velocity (a sensing gap must not blank out a close obstacle).
struct TrackingConfig {
  bool measure_velocity = true;
  double velocity_mismatch_mps = 0.5;
  double teleport_mps = 20.0;
  double max_track_gap_s = 0.5;   // older tracks give no velocity
  double ghost_keep_s = 0.6;
  double ghost_range_m = 80.0;    // only ghosts this close to the ego
};

struct NeighborTrack {
  std::string id;
  double time_s = 0.0;            // last seen
  Neighbor last;                  // as last used by the planner (velocity possibly measured)
};

struct PlannerConfig {
  double horizon_s = 3.0;           // tau
  double sample_dt_s = 0.1;         // sample spacing of rollouts and predictions
  // tau fractions tried in order when nothing survives the full horizon.
  std::vector<double> shrink_fractions{0.67, 0.5, 0.33};
  double min_horizon_s = 0.5;
  std::string vclass = "passenger";
  double box_ahead_of_com_m = 0.0;  // ego footprint centre ahead of the centre of mass
  // The driver's preferred cruise speed: v' never exceeds it (besides the speed
  // limit, the curve limit sqrt(mu r g) and the traffic rules). +inf: limits only.
  double cruise_speed_mps = std::numeric_limits<double>::infinity();
  double lane_sequence_ahead_m = 200.0;  // when no route plan: follow the lane this far
  double lane_reference_behind_m = 5.0;
  double lane_reference_step_m = 1.0;
  bool stop_line_obstacle = true;
  double stop_line_obstacle_depth_m = 0.5;
  double emergency_speed_step_mps = 0.25;  // search grid for the hardest feasible brake
  // Hesitation: a walking pedestrian, or a vehicle / cyclist predicted free
  // (not along its lane) that moves across the ego's heading (the angle
  // between its velocity and the ego heading within crossing_min_angle_rad of
  // pi/2 ... i.e. |sin| >= sin(crossing_min_angle_rad)), may slow or stop
  // anywhere on its straight path: a car pulled out of a driveway stops
  // across the road, a jaywalker pauses in the lane. Besides the
  // constant-velocity prediction it is also predicted at each fraction f of
  // its velocity (f = 0: standing where it is now), so the ego does not plan
  // to pass through the stretch p(0) .. p(tau) it has yet to clear (paper,
  // "Jaywalking Pedestrian": the ego waits until the pedestrian has moved
  // considerably). The copies carry the neighbour's id, add no proximity
  // cost, and only apply from hesitation_min_speed_mps on.
  std::vector<double> hesitation_speed_fractions{0.0, 0.5};
  double hesitation_min_speed_mps = 0.3;
  double crossing_min_angle_rad = 0.7853981633974483;  // 45 degrees
  // Off by default: on, it removed the real collisions of car_entering
  // 50mph_both (the ego stopped 2.3 m short) but the ego then creeps into the
  // junction's left internal lane, where SUMO's 1-D along-lane check reports
  // a collision with the van placed across it (SUMO maps the van onto
  // :J_1_1 with its back at pos 3.15; the ego front passes that). With the
  // current planner it also breaks 10/30mph_both and 30mph_right (suv).
  bool hesitate_crossing_vehicles = false;
  // Without a trace, check and cost the candidates by branch and bound
  // (Planner::SelectPruned): the same choice, fewer checks and c_prox terms.
  // A trace always evaluates every candidate.
  bool prune_candidates = true;
  // While the traffic rules' wrong-lane stop is active (RuleReason::kWrongLane)
  // candidates may be as fast as this even when v' (the hold point) is lower:
  // the stop point is then a target of v' only, the virtual obstruction stands
  // at the lane end, and a merge from a standstill into a queue moving at
  // 5-6 m/s must match its speed. Staying in the wrong lane still costs c_vel
  // and ends at the obstruction.
  double wrong_lane_merge_speed_mps = 6.0;
  // Not in the paper: while the wrong-lane stop is active, the cheapest
  // collision-free candidate that ends in a source lane of the maneuver (on the
  // road) is chosen over any candidate that stays. c_mdist alone cannot do it
  // from a standstill: a merge leaves the wrong lane only late in the horizon,
  // so it saves little c_mdist and pays c_vel, c_prog and comfort for moving.
  // Failing a merge, a candidate that stays in the wrong lane must end short
  // of the rules' stop point (hold / creep point, within this tolerance): the
  // virtual obstruction stands at the lane end (merge room), not there.
  bool prefer_wrong_lane_merge = true;
  double wrong_lane_stop_tolerance_m = 0.3;
  // Yield to jaywalkers (paper, "Jaywalking Pedestrian": the ego is
  // forced to stop, and resumes once the pedestrian has moved away; issue 5:
  // stop short with >= 2 m to spare, move off once the pedestrian has left the
  // lane). A pedestrian off crossings and walking areas (on no lane or on a
  // normal edge's lane) walking across the ego's lane sequence ahead (|sin| of
  // the angle between its velocity and the lane >= sin(crossing_min_angle_rad),
  // speed >= hesitation_min_speed_mps) that is in the lane corridor (|lateral|
  // < half lane width + its half size + pedestrian_clear_margin_m) or will be
  // within tau becomes a stop point pedestrian_yield_gap_m short of its box,
  // within pedestrian_yield_range_m (RuleReason::kPedestrian, a traffic-rule
  // stop: v' = d / tau and the virtual obstruction). The yield is latched
  // (PlannerState): it ends only once the ego has come to a stop (speed <
  // pedestrian_stopped_speed_mps) and the pedestrian is out of the corridor
  // and not coming back within tau, or no longer seen.
  // Lane changes give way to vehicles behind in the target lane (not in the
  // paper, whose control obstacles only look at overlap): a candidate whose
  // first sample in another lane has a vehicle behind there closer than
  //     follower_gap_m + follower_headway_s * v_follower
  // (box gap along the ego heading, predicted at that sample) is replaced by
  // the cheapest collision-free candidate that does not (if any): no cut-in
  // a metre in front of a car (bicycle:adjacent cut in front of adj0 at 1.7 m).
  // Only vehicles predicted along their lanes count: a car pulling out across
  // the road (predicted free) is an evasive case for the collision check.
  // And over its horizon no vehicle may come closer than
  // lane_change_clearance_m (box to box; the collision margins let a lane
  // change pass a car diagonally at ~0.6 m, and a lane change is a choice).
  double lane_change_clearance_m = 1.2;
  double lane_change_clearance_min_speed_mps = 2.0;  // ...from vehicles at least this fast
  double follower_gap_m = 2.5;
  double follower_headway_s = 0.5;
  // A vehicle standing across the ego's lane (heading off the lane's by at
  // least crossing_min_angle_rad, slower than blocker_max_speed_mps: a car
  // pulled out across the road) in its corridor ahead is a
  // stop blocker_standoff_m short of its nearest corner in that lane
  // (RuleReason::kBlocked; v' = d / tau, no virtual obstruction: the car
  // itself is the obstacle, and a wall short of it would leave no swerve when
  // it stops close ahead). 4 m: SUMO's along-lane collision check puts such a
  // vehicle onto an internal lane as if it were aligned with it, so the ego
  // must stay about half its length plus 2 m back.
  double blocker_standoff_m = 4.0;
  double blocker_max_speed_mps = 0.5;
  // ... and a vehicle moving across the road off any lane (not predicted along
  // a lane: a car pulling out of a driveway) is treated as standing at the
  // first point of its straight path over the horizon (every
  // blocker_path_step_s) where it would block the lane: it may stop there,
  // and from 50 mph the ego cannot wait to see it stop.
  bool anticipate_crossing_blockers = true;
  double blocker_path_step_s = 0.25;
  bool pedestrian_yield = true;
  double pedestrian_yield_gap_m = 3.0;
  double pedestrian_clear_margin_m = 0.5;
  double pedestrian_yield_range_m = 60.0;
  double pedestrian_stopped_speed_mps = 0.3;
  GuidingPathConfig guide;          // horizon / dt are overwritten from the fields above
  TrackingConfig tracking;
  PredictionConfig prediction;
  CollisionConfig collision;
  SamplingConfig sampling;
  CostWeights cost;
  BehaviorConfig behavior = BehaviorConfig::Defaults();
  TrafficRuleConfig rules;          // horizon_s is overwritten from horizon_s
  RouteConfig route;
};

// Everything carried from one update to the next (STYLE.md habit 4).
struct PlannerState {
  RouteTrackerState route;          // set a goal with Planner::SetGoal (optional)
  BehaviorMemory behavior;
  TrafficRuleState rules;
  bool has_previous = false;        // previous solution (v_{t-1}, phi_{t-1})
  double previous_speed_mps = 0.0;
  double previous_steer_rad = 0.0;
  LaneChangeDirection lane_change = LaneChangeDirection::kNoChange;  // chosen last step
  LaneId lane_change_target = kNone;
  bool no_feasible_candidate = false;  // last step ended in the emergency command
  bool path_clear = false;          // last step's guide check (traffic-rule input)
  long updates = 0;
  std::vector<NeighborTrack> tracks;  // neighbours of the last updates (TrackingConfig)
  std::string pedestrian_yield_id;  // pedestrian yielded to ("" none; PlannerConfig)
  bool pedestrian_yield_stopped = false;  // the ego has stopped during that yield
};

enum class CandidateFate : std::uint8_t {
  kInfeasible,        // S rejected it
  kCollides,          // overlaps neighbour `hit_neighbor` at `hit_time_s` within tau used
  kLaneChangeBlocked,  // crosses a lane boundary in a state that forbids it
  kValid,             // collision-free: costed
  kChosen,
};
const char* ToString(CandidateFate f);

struct CandidateTrace {
  double speed_mps = 0.0;
  double steer_rad = 0.0;
  CandidateSource source = CandidateSource::kGrid;
  CandidateFate fate = CandidateFate::kInfeasible;
  std::string hit_neighbor;   // id of the neighbour it collides with ("" if none)
  double hit_time_s = -1.0;
  CostTerms cost;             // valid for kValid / kChosen / kLaneChangeBlocked
  std::vector<dynamics::KinematicState> trajectory;  // empty when infeasible
};

struct PredictedNeighborTrace {
  std::string id;
  NeighborType type = NeighborType::kVehicle;
  double length_m = 0.0, width_m = 0.0;
  bool follows_lane = false;
  std::vector<PredictedPose> poses;  // at t_i = i * dt
};

// Counts and per-stage wall times (milliseconds) of one update.
struct PlanTiming {
  int neighbors = 0;            // predicted (including the virtual stop line)
  int candidates = 0;
  int feasible = 0;
  int collision_checked = 0;    // trajectories checked (guide search trials excluded)
  int collision_free = 0;       // when pruning: of those examined
  int costed = 0;               // when pruning: with c_prox computed
  double route_rules_fsm_ms = 0.0;
  double guide_ms = 0.0;
  double prediction_ms = 0.0;
  double sampling_ms = 0.0;     // S, rollouts q and the guide forward projection
  double collision_ms = 0.0;    // all candidates
  double cost_ms = 0.0;         // all costed candidates
  double total_ms = 0.0;
};

struct PlanTrace {
  GuidingPath guide;
  TrafficRuleResult rules;
  std::vector<CandidateTrace> candidates;
  std::vector<PredictedNeighborTrace> predictions;
};

struct PlanResult {
  double target_speed_mps = 0.0;   // v' of the chosen candidate
  double target_steer_rad = 0.0;   // phi'
  BehaviorState behavior = BehaviorState::kLaneFollow;
  const char* behavior_reason = "";  // a string literal
  bool emergency = false;          // nothing collision-free even at min_horizon_s
  double horizon_used_s = 0.0;     // tau after shrinking
  double guide_speed_mps = 0.0;    // v' / phi' of the guiding path
  double guide_steer_rad = 0.0;
  GuidingArc guide_arc;            // the guiding arc of this update (for logs and replay)
  CandidateSource source = CandidateSource::kGuide;
  CostTerms cost;                  // of the chosen candidate
  LaneChangeDirection lane_change = LaneChangeDirection::kNoChange;  // chosen crosses a boundary
  RuleReason rule = RuleReason::kNoRule;
  std::vector<dynamics::KinematicState> trajectory;  // chosen rollout, t_i = i * dt
  PlanTiming timing;
  bool has_trace = false;
  PlanTrace trace;                 // filled when want_trace
};

class Planner {
 public:
  // `map` must outlive the planner. Throws std::invalid_argument for a bad
  // config (non-positive horizon / dt, horizon not a multiple of dt).
  Planner(const RoadMap& map, const dynamics::DynamicsProfile& profile, PlannerConfig config = {});

  // Plans a route to `goal` from the snapshot's ego (false: unreachable; the
  // planner then follows the current lane).
  bool SetGoal(const WorldSnapshot& snapshot, const RouteGoal& goal, PlannerState& state) const;

  // One planning update. `ego` is the planner-side state (centre of mass,
  // heading, speed, current steering). Throws std::invalid_argument for a
  // non-finite ego state; otherwise always returns a command.
  PlanResult Plan(const WorldSnapshot& snapshot, const dynamics::KinematicState& ego,
                  PlannerState& state, bool want_trace = false);
  // Same, writing into `out` (reuses its buffers: the allocation-free form).
  void Plan(const WorldSnapshot& snapshot, const dynamics::KinematicState& ego,
            PlannerState& state, bool want_trace, PlanResult* out);

  const PlannerConfig& config() const { return config_; }
  const Router& router() const { return router_; }
  const RoadMap& map() const { return map_; }
  const dynamics::DynamicsProfile& profile() const { return profile_; }
  int num_intervals() const { return k_; }

 private:
  LaneId LocateEgo(const WorldSnapshot& snapshot, const dynamics::KinematicState& ego) const;
  void FollowLane(LaneId lane, double s_m, double ahead_m, std::vector<LaneId>* seq) const;
  void AddStopLine(const TrafficRuleResult& rules);
  void TrackNeighbors(double time_s, const Vec2& ego_p, PlannerState& state);
  void AddHesitation(double ego_heading_rad);
  // The pedestrian yield (PlannerConfig::pedestrian_yield): may turn `rules`
  // into a kPedestrian stop.
  void YieldToPedestrians(const WorldSnapshot& snapshot, PlannerState& state, TrafficRuleResult* rules) const;
  // The blocker stop (PlannerConfig::blocker_standoff_m).
  void StopForBlockers(const WorldSnapshot& snapshot, TrafficRuleResult* rules) const;
  int SelectCandidate(const BehaviorParams& params, int num_samples, PlanResult* out);
  int SelectPruned(const BehaviorParams& params, int num_samples, PlanResult* out);
  // After SelectPruned: evaluates the candidates it did not (a re-selection
  // over all of them follows); no-op after SelectCandidate.
  void CompleteEvaluation(int num_samples);
  // Wrong-lane stop: a collision-free merge into a source lane beats staying.
  int PreferMerge(int chosen, int num_samples, const TrafficRuleResult& rules);
  // Follower gap of lane changes (PlannerConfig::follower_gap_m).
  bool CutsInFront(int c, int num_samples) const;
  int KeepFollowerGap(int chosen, int num_samples, bool changing);
  bool TooCloseWhileEntering(const dynamics::KinematicState* tr, int num_samples) const;
  // Candidate c's front at sample num_samples - 1 is on the rules' stop lane
  // beyond its stop point (by more than wrong_lane_stop_tolerance_m).
  bool PassesStop(int c, int num_samples, const TrafficRuleResult& rules) const;
  // Candidate c's sample num_samples - 1 lies in a neighbour lane that is a
  // source lane of the next maneuver (LaneReference::wrong_lane false).
  bool EndsInSourceLane(int c, int num_samples) const;
  void Emergency(const dynamics::KinematicState& ego, PlanResult* out);
  void FillTrace(const WorldSnapshot& snapshot, int chosen, int used_samples, PlanResult* out);

  const RoadMap& map_;
  dynamics::DynamicsProfile profile_;
  PlannerConfig config_;
  Router router_;
  int k_ = 30;
  // Per-update buffers, reused.
  std::vector<LaneId> seq_, dest_seq_;
  GuidingPath guide_;
  NeighborPrediction prediction_;
  std::vector<Neighbor> neighbors_;     // snapshot neighbours + virtual stop line
  std::vector<CostWeights::Proximity> proximity_;
  std::vector<char> no_proximity_;      // per neighbour: a virtual copy (no proximity cost)
  CollisionChecker checker_;
  CandidateSet candidates_;
  std::vector<CostTerms> costs_;
  std::vector<CandidateFate> fates_;
  std::vector<char> checked_;  // per candidate: hit is known
  // SelectPruned's heap: a candidate, a lower bound of its total, its stage.
  struct HeapEntry {
    double bound;
    int c, stage;
  };
  std::vector<HeapEntry> heap_, blocked_;
  // Per candidate: 0 bound only, 1 cost without c_prox, kStageDone evaluated
  // (or infeasible / colliding).
  static constexpr char kStageDone = 3;
  std::vector<char> stage_;
  bool all_evaluated_ = true;
  bool allow_lane_change_ = true;
  Vec2 start_ = Vec2::Zero();    // the ego position of this update
  double pruned_check_ms_ = 0.0;
  LaneReference lane_ref_;
  CostContext cost_cx_;
  std::vector<Vec2> traj_points_;
  int used_samples_ = 0;
};

}  // namespace autonovi
