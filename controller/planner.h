// The AutonoVi planning update (paper, section "Navigation Algorithm"), one
// call per planning step, composed of stages that each live in their own unit
// with their own config and tests; Plan() only composes them:
//
//   1. situation   ego lane, route (A* tracker), lane sequence ahead, tracked
//                  neighbours                        (route.h, lane_sequence.h, tracking.h)
//   2. stops       every stop source proposes StopPoints (traffic rules,
//                  pedestrian, blocker); one binds   (traffic_rules.h, stop_sources.h, stop_point.h)
//   3. behaviour   FSM state, cost scales, sampling bias  (behavior.h)
//   4. guide       guiding arc, v', phi'               (guiding_path.h)
//   5. world       virtual obstacles + neighbour prediction over tau, control
//                  obstacles                          (world_model.h, prediction.h, control_obstacle.h)
//   6. sampling    S-feasible candidate controls and rollouts q  (sampling.h)
//   7. selection   validators, tiers, cost, argmin   (selection.h, cost.h)
//   8. feedback    path clear for the rules' next update; a chosen candidate
//                  over a lane boundary starts a lane change
//
// Path clear (the paper's yield: "limit the speed controls until the guiding
// path is safe"): the guiding path is safe when it is free of every road user
// over tau at the speed the ego will drive it, and for a yield request
// (stop sign, yield, permissive green) every foe's gap is accepted
// (GapAccepted). The path is the guide candidate at v', except while the ego
// approaches a binding stop released by a gap (before it holds there): v' is
// then that stop's braking curve and the guide runs into the stop's own wall,
// so the path was never clear until the ego stood, and a yield the ego met
// under the cap was only released after a full stop at the line. There the
// guide is probed at the release speed (ReleaseSpeed: v' without that stop's
// cap) and without the stop's wall. Holding at the line (v' = 0) the guide
// at rest is free and the gap acceptance alone decides, as before: probed at
// the release speed there, every road user within tau of the line, such as a
// pedestrian waiting at the crossing beside the turn, kept the ego standing
// (corpus 7340017/008-grid: 56 s at one junction instead of none).
//
// All stages share one planning grid (PlannerConfig::grid: tau, dt). If no
// candidate is collision-free over tau, tau is shrunk (selection.h); if still
// none survives the emergency command brakes as hard as S allows with the
// steering kept. Plan() always returns a command.
//
// Without a trace (and PlannerConfig::prune_candidates, the default) the
// selection runs as a best-first branch and bound: rollouts, collision checks
// and c_prox only for the candidates that can still win; the command equals
// the full evaluation's. A trace evaluates every candidate.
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
#include "controller/planning_grid.h"
#include "controller/prediction.h"
#include "controller/right_of_way.h"
#include "controller/road_map.h"
#include "controller/route.h"
#include "controller/sampling.h"
#include "controller/selection.h"
#include "controller/stage_clock.h"
#include "controller/stop_point.h"
#include "controller/stop_sources.h"
#include "controller/tracking.h"
#include "controller/traffic_rules.h"
#include "controller/world_model.h"
#include "controller/world_snapshot.h"
#include "dynamics/profile.h"

namespace autonovi {

struct PlannerConfig {
  PlanningGrid grid;                // tau and dt, shared by every stage
  double box_ahead_of_com_m = 0.0;  // ego footprint centre ahead of the centre of mass
  // The driver's preferred cruise speed: v' never exceeds it (besides the speed
  // limit, the curve limit sqrt(mu r g) and the traffic rules). +inf: limits only.
  double cruise_speed_mps = std::numeric_limits<double>::infinity();
  // The cost's lane reference (cost.h) reaches this far behind the ego, sampled every step.
  double lane_reference_behind_m = 5.0;
  double lane_reference_step_m = 1.0;
  double emergency_speed_step_mps = 0.25;  // search grid for the hardest feasible brake
  // Without a trace, select by branch and bound (selection.h): the same
  // choice, fewer checks and c_prox terms. A trace always evaluates every candidate.
  bool prune_candidates = true;
  // The clock of PlanTiming's stage times (stage_clock.h): wall by default,
  // the thread's CPU time for timing experiments.
  StageClock stage_clock = StageClock::kWall;
  RouteConfig route;                // also the vehicle class and the lane sequence length
  TrackingConfig tracking;
  TrafficRuleConfig rules;
  PedestrianStopConfig pedestrian;
  BlockerStopConfig blocker;
  BehaviorConfig behavior = BehaviorConfig::Defaults();
  GuidingPathConfig guide;
  WorldModelConfig world;
  PredictionConfig prediction;
  CollisionConfig collision;
  SamplingConfig sampling;
  CostWeights cost;
  SelectionConfig selection;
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
  bool chose_to_stay = false;       // during a lane change: the chosen candidate stayed in its lane
  bool no_feasible_candidate = false;  // last step ended in the emergency command
  bool path_clear = false;          // last step's guide check (traffic-rule input)
  long updates = 0;
  std::vector<NeighborTrack> tracks;  // neighbours of the last updates (TrackingConfig)
  PedestrianYieldState pedestrian;  // the pedestrian stop's latch
};

struct CandidateTrace {
  double speed_mps = 0.0;
  double stop_distance_m = std::numeric_limits<double>::infinity();  // Candidate::stop_distance_m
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

// Counts and per-stage times (milliseconds) of one update, on the clock of
// PlannerConfig::stage_clock, read at the stage boundaries of Planner::Plan
// (seven reads per update). The collision stage: with every candidate
// checked (no pruning) it is one stage, timed as a whole. With pruning the
// checks interleave with the cost evaluation: each is timed on the wall
// clock (SelectionCounts::check_ms), and on the CPU clock collision_ms is the
// selection's CPU time times the checks' share of its wall time. cost_ms is
// the selection's time less collision_ms.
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

// The route as this update saw it (trace only).
struct RouteTrace {
  std::vector<EdgeId> edges_ahead;      // the ego's routing edge and up to 4 after it
  std::vector<LaneId> source_lanes;     // valid source lanes of the next maneuver
  bool wrong_lane = false;
  double distance_to_maneuver_m = 0.0;
  int replans = 0;
};

// The path-clear input of the rules' next step (trace only): the guide
// candidate free at v', and, at a yield, whether the gap was accepted.
struct PathClearTrace {
  bool clear = false;
  bool guide_free = false;    // the guiding path free at probe_speed_mps (Planner::PathFree)
  double probe_speed_mps = 0.0;
  std::string probe_hit;      // the road user the probe first met ("" when free)
  bool gap_checked = false;   // a yield request and the guide free
  bool gap_refused = false;
  GapRefusal refusal;         // when gap_refused
};

struct PlanTrace {
  RouteTrace route;
  PathClearTrace path;
  GuidingPath guide;
  TrafficRuleResult rules;
  StopList stops;          // every proposal of this update (rules, pedestrian, blocker)
  int binding_stop = -1;   // index into stops of the binding one (-1: none)
  std::vector<CandidateTrace> candidates;
  std::vector<PredictedNeighborTrace> predictions;
};

struct PlanResult {
  double target_speed_mps = 0.0;   // v' of the chosen candidate
  double target_accel_mps2 = 0.0;  // its planned acceleration there (CommandAccel)
  // The braking the speed loop may demand: the chosen candidate's envelope
  // (DynamicsProfile::ride_decel_mps2 for the ride envelope, +inf for the
  // vehicle's whole one, as in an emergency stop).
  double max_decel_mps2 = std::numeric_limits<double>::infinity();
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
  RuleReason rule = RuleReason::kNoRule;  // the binding stop's reason, else the rules' (log)
  bool has_stop = false;           // a stop point binds
  StopPoint stop;                  // ...this one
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
  // What the first stage establishes.
  struct Situation {
    LaneId ego_lane = kNone;
    LanePosition ego_pos;
    RouteStatus route;
    ConnectionId connection = kNone;  // the route's connection from the ego lane
    bool in_junction = false;
  };
  bool Perceive(const WorldSnapshot& snapshot, const dynamics::KinematicState& ego,
                PlannerState& state, Situation* sit);
  const StopPoint* ProposeStops(const WorldSnapshot& snapshot, const Situation& sit, PlannerState& state);
  BehaviorResult Behave(const WorldSnapshot& snapshot, const dynamics::KinematicState& ego,
                        const Situation& sit, const StopPoint* stop, PlannerState& state) const;
  double SpeedCap(const StopPoint* stop, const BehaviorParams& params) const;
  BrakingCurve Braking() const;                   // every stop's braking curve
  // Where the ego must be at rest for the binding stop (RestDistance).
  double StopRest(const StopPoint* stop, const dynamics::KinematicState& ego) const;
  void Guide(const dynamics::KinematicState& ego, const Situation& sit, bool changing,
             LaneId target, double cap, PlanResult* out);
  CostWeights BuildWorld(const dynamics::KinematicState& ego, const StopPoint* stop,
                         const BehaviorParams& params);
  void Sample(const dynamics::KinematicState& ego, const PlannerState& state, const StopPoint* stop,
              const BehaviorParams& params, double cap, bool defer);
  void PrepareCost(const dynamics::KinematicState& ego, const Situation& sit, const StopPoint* stop,
                   bool changing, LaneId target, const CostWeights& weights);
  int Select(const dynamics::KinematicState& ego, const StopPoint* stop, const BehaviorParams& params,
             bool changing, bool prune, StageTimer* timer, PlanResult* out);
  // The speed the ego drives once a gap-released stop releases: v' without
  // that stop's cap (the lane's and the curve's limits, the behaviour's and
  // the driver's caps, and every proposal not released by a gap).
  double ReleaseSpeed(const BehaviorParams& params) const;
  // Whether the guiding path is free for the rules' next update (stage 8).
  // The hit's neighbour index goes to *hit (-1: none).
  bool PathFree(const StopPoint* stop, const BehaviorParams& params, double* speed_mps, int* hit);
  void UpdatePathClear(const WorldSnapshot& snapshot, const StopPoint* stop,
                       const BehaviorParams& params, PlannerState& state, PathClearTrace* trace);
  // ThroughSpeed of connection c for this vehicle: a pure function of the map
  // and the profile, so the last connection's value is kept (the route's
  // connection changes once per junction; the yellow rule and the gap
  // acceptance both ask for it every update).
  double ThroughSpeedOf(ConnectionId c) const;
  void Commit(const dynamics::KinematicState& ego, int chosen, PlannerState& state, PlanResult* out);
  void StartLaneChange(const Situation& sit, int chosen, bool changing, bool allow,
                       PlannerState& state, PlanResult* out);
  void Emergency(const dynamics::KinematicState& ego, PlanResult* out);
  void FillTrace(const Situation& sit, const PlannerState& state, PlanResult* out);

  const RoadMap& map_;
  dynamics::DynamicsProfile profile_;
  PlannerConfig config_;
  Router router_;
  int k_ = 30;
  // Per-update buffers, reused (scratch, not state).
  std::vector<LaneId> seq_, dest_seq_;
  TrafficRuleResult rules_;
  StopList stops_;
  GuidingPath guide_;
  NeighborPrediction prediction_;
  std::vector<Neighbor> neighbors_;     // tracked neighbours + virtual obstacles
  std::vector<CostWeights::Proximity> proximity_;
  std::vector<char> no_proximity_;      // per neighbour: a virtual obstacle (no proximity cost)
  CollisionChecker checker_;
  CandidateSet candidates_;
  CandidateSelector selector_;
  LaneReference lane_ref_;
  CostContext cost_cx_;
  std::vector<Vec2> traj_points_;
  std::vector<dynamics::KinematicState> probe_;  // the release probe's rollout (K + 1)
  struct ThroughSpeedMemo {
    ConnectionId connection = kNone;
    double speed_mps = 0.0;
  };
  mutable ThroughSpeedMemo through_;
};

}  // namespace autonovi
