#include "controller/planner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

#include "controller/lane_sequence.h"

namespace autonovi {

namespace {

void CheckEgo(const dynamics::KinematicState& ego) {
  if (!(std::isfinite(ego.x_m) && std::isfinite(ego.y_m) && std::isfinite(ego.heading_rad) &&
        std::isfinite(ego.speed_mps) && std::isfinite(ego.steer_rad))) {
    throw std::invalid_argument("controller/planner.cc: the ego state is not finite");
  }
}

}  // namespace

Planner::Planner(const RoadMap& map, const dynamics::DynamicsProfile& profile,
                 PlannerConfig config)
    : map_(map), profile_(profile), config_(std::move(config)), router_(map, config_.route) {
  config_.grid.Validate("controller/planner.cc");
  k_ = config_.grid.intervals();
  // Lane sequences: reserved so that the first lane change allocates nothing.
  seq_.reserve(64);
  dest_seq_.reserve(64);
  traj_points_.reserve(static_cast<size_t>(k_ + 1));
  probe_.resize(static_cast<size_t>(k_ + 1));
}

bool Planner::SetGoal(const WorldSnapshot& snapshot, const RouteGoal& goal,
                      PlannerState& state) const {
  return StartRoute(router_, snapshot.ego, goal, state.route);
}

PlanResult Planner::Plan(const WorldSnapshot& snapshot, const dynamics::KinematicState& ego,
                         PlannerState& state, bool want_trace) {
  PlanResult r;
  Plan(snapshot, ego, state, want_trace, &r);
  return r;
}

void Planner::Plan(const WorldSnapshot& snapshot, const dynamics::KinematicState& ego,
                   PlannerState& state, bool want_trace, PlanResult* out) {
  StageTimer timer(config_.stage_clock);
  CheckEgo(ego);
  out->timing = PlanTiming{};
  out->has_trace = false;
  out->emergency = false;
  ++state.updates;
  // 1. Situation: ego lane, route, lane sequence ahead, tracked neighbours.
  Situation sit;
  if (!Perceive(snapshot, ego, state, &sit)) {  // off every lane: nothing to follow, stop
    Emergency(ego, out);
    out->timing.total_ms = timer.Total();
    return;
  }
  // 2. Stops: every source proposes, one binds.
  const StopPoint* stop = ProposeStops(snapshot, sit, state);
  // 3. Behaviour.
  const BehaviorResult beh = Behave(snapshot, ego, sit, stop, state);
  const BehaviorParams& params = beh.params;
  out->behavior = beh.state;
  out->behavior_reason = beh.reason;
  out->rule = stop != nullptr ? stop->reason : rules_.reason;
  out->has_stop = stop != nullptr;
  out->stop = stop != nullptr ? *stop : StopPoint{};
  out->timing.route_rules_fsm_ms = timer.Lap();
  // 4. Guiding path.
  const bool changing = beh.state == BehaviorState::kChangeLaneLeft ||
                        beh.state == BehaviorState::kChangeLaneRight;
  const LaneId target = state.behavior.lane_change_target;
  const double cap = SpeedCap(stop, params);
  Guide(ego, sit, changing, target, cap, out);
  out->timing.guide_ms = timer.Lap();
  // 5. World: virtual obstacles, prediction, control obstacles.
  const CostWeights weights = BuildWorld(ego, stop, params);
  out->timing.prediction_ms = timer.Lap();
  out->timing.neighbors = prediction_.num_neighbors();
  // 6. Sampling.
  const bool prune = config_.prune_candidates && !want_trace;
  Sample(ego, state, stop, params, cap, prune);
  out->timing.sampling_ms = timer.Lap();
  out->timing.candidates = candidates_.size();
  // 7. Selection.
  PrepareCost(ego, sit, stop, changing, target, weights);
  const int chosen = Select(ego, stop, params, changing, prune, &timer, out);
  // 8. Feedback: path clear for the rules, the command, a lane change started by the choice.
  UpdatePathClear(snapshot, stop, params, state, want_trace ? &out->trace.path : nullptr);
  Commit(ego, chosen, state, out);
  StartLaneChange(sit, chosen, changing, params.allow_lane_change, state, out);
  if (want_trace) FillTrace(sit, state, out);
  out->timing.total_ms = timer.Total();
}

bool Planner::Perceive(const WorldSnapshot& snapshot, const dynamics::KinematicState& ego,
                       PlannerState& state, Situation* sit) {
  sit->ego_lane = LocateEgoLane(map_, snapshot, ego, config_.route.vclass);
  if (sit->ego_lane == kNone) return false;
  const Vec2 p(ego.x_m, ego.y_m);
  if (state.route.has_goal) {
    sit->route = UpdateRoute(router_, snapshot.ego, state.route);
    // A wrong lane with less road left than it takes to reach a source lane
    // from a standstill (traffic_rules.h, LeastRoomToLeaveWrongLane): the
    // lane change that would release the wrong-lane stop can no longer
    // happen, so the ego drives on through its own lane and re-routes.
    // So does an ego that has stood at the wrong-lane stop for the rules'
    // patience without finding a gap (traffic_rules.h, wrong_lane_patience_s).
    if (sit->route.wrong_lane && sit->route.maneuver && !sit->route.maneuver->connections.empty() &&
        (sit->route.distance_to_maneuver_m <
             LeastRoomToLeaveWrongLane(config_.rules,
                                       LanesToCross(map_, snapshot.ego.lane, sit->route.maneuver->connections.front())) ||
         WrongLaneWaitExhausted(config_.rules, state.rules, snapshot.time_s)) &&
        CommitToLane(router_, snapshot.ego, state.route)) {
      state.rules.wrong_lane_standing_since_s = -1.0;
      sit->route = UpdateRoute(router_, snapshot.ego, state.route);
    }
    // Inside the junction SUMO may map the ego onto another connection's
    // internal lane (route.h, RouteStatus::lane); the ego drives the path of
    // the connection it took, not that lane's shape.
    const LaneId on_route = sit->route.lane;
    if (sit->route.on_route && sit->route.in_junction && on_route != kNone && on_route != sit->ego_lane &&
        map_.lane(on_route).internal) {
      sit->ego_lane = on_route;
    }
  }
  sit->ego_pos = map_.Project(sit->ego_lane, p);
  const RouteStatus& route = sit->route;
  if (!route.lane_sequence.empty() && route.lane_sequence.front() == sit->ego_lane) {
    seq_ = route.lane_sequence;
  } else {
    FollowLane(map_, sit->ego_lane, sit->ego_pos.s_m, config_.route.lane_sequence_ahead_m, &seq_);
  }
  sit->in_junction = route.in_junction || map_.lane(sit->ego_lane).internal;
  if (route.maneuver && !route.maneuver->connections.empty()) {
    sit->connection = route.maneuver->connections.front();
    for (ConnectionId c : route.maneuver->connections) {
      if (map_.connection(c).from_lane == sit->ego_lane) sit->connection = c;
    }
  }
  neighbors_ = snapshot.neighbors;
  TrackNeighbors(config_.tracking, snapshot.time_s, p, &neighbors_, &state.tracks);
  return true;
}

double Planner::ThroughSpeedOf(ConnectionId c) const {
  if (c != through_.connection) through_ = {c, ThroughSpeed(map_, c, profile_.LateralAccelLimit())};
  return through_.speed_mps;
}

const StopPoint* Planner::ProposeStops(const WorldSnapshot& snapshot, const Situation& sit,
                                       PlannerState& state) {
  TrafficRuleInputs rin;
  rin.path_clear = state.path_clear;  // from the previous update
  rin.connection = sit.connection;
  rin.grid = config_.grid;
  if (sit.connection != kNone) rin.through_speed_mps = ThroughSpeedOf(sit.connection);
  rules_ = ApplyTrafficRules(map_, config_.rules, snapshot, rin, state.rules);
  stops_ = rules_.stops;
  StopSourceInput in;
  in.map = &map_;
  in.lanes = &seq_;
  in.front_s_m = snapshot.ego.lane_s_m + 0.5 * snapshot.ego.box.length_m;
  in.ego_speed_mps = snapshot.ego.speed_mps;
  in.horizon_s = config_.grid.horizon_s;
  in.braking = Braking();
  ProposePedestrianStop(in, config_.pedestrian, neighbors_, state.pedestrian, &stops_);
  ProposeBlockerStop(in, config_.blocker, config_.prediction, neighbors_, &stops_);
  return Arbitrate(stops_);
}

BehaviorResult Planner::Behave(const WorldSnapshot& snapshot, const dynamics::KinematicState& ego,
                               const Situation& sit, const StopPoint* stop, PlannerState& state) const {
  BehaviorInputs bin;
  bin.time_s = snapshot.time_s;
  bin.ego_lane = sit.ego_lane;
  bin.lateral_offset_m = sit.ego_pos.lateral_m;
  bin.heading_error_rad = WrapAngle(ego.heading_rad - map_.HeadingOnLane(sit.ego_lane, sit.ego_pos.s_m));
  bin.speed_mps = ego.speed_mps;
  bin.has_maneuver = sit.route.maneuver.has_value();
  if (sit.route.maneuver) bin.maneuver = sit.route.maneuver->kind;
  bin.distance_to_maneuver_m = sit.route.distance_to_maneuver_m;
  bin.in_junction = sit.in_junction;
  bin.must_stop = stop != nullptr;
  bin.hold = stop != nullptr && stop->hold;
  bin.wrong_lane = stop != nullptr && stop->release == StopRelease::kLaneChange;
  bin.lane_change = state.lane_change;
  bin.lane_change_target = state.lane_change_target;
  bin.chose_to_stay = state.chose_to_stay;
  bin.no_feasible_candidate = state.no_feasible_candidate;
  return StepBehavior(config_.behavior, bin, state.behavior);
}

BrakingCurve Planner::Braking() const {
  return BrakingCurve{config_.rules.stop_decel_mps2, config_.grid.dt_s};
}

double Planner::StopRest(const StopPoint* stop, const dynamics::KinematicState& ego) const {
  // The collision check keeps safety_margin_m from the virtual obstruction.
  // The box's front corners reach (w / 2) |sin(heading error)| ahead of its
  // front centre: kRestSlackM covers a heading error of 0.1 rad at a half
  // width of 1 m (an ego ending a swerve or a lane change at the line).
  const EgoShape shape{profile_.length_m, profile_.width_m, config_.box_ahead_of_com_m};
  const Vec2 front = shape.BoxCenter(ego) + 0.5 * profile_.length_m * HeadingVector(ego.heading_rad);
  constexpr double kRestSlackM = 0.1;
  return RestDistance(map_, stop, front, config_.collision.safety_margin_m + kRestSlackM);
}

double Planner::SpeedCap(const StopPoint* stop, const BehaviorParams& params) const {
  const double rule = stop != nullptr ? stop->speed_cap_mps : kNoSpeedCap;
  return std::min({rule, params.max_speed_mps, config_.cruise_speed_mps});
}

void Planner::Guide(const dynamics::KinematicState& ego, const Situation& sit, bool changing,
                    LaneId target, double cap, PlanResult* out) {
  GuidingPathInput gin;
  gin.position = Vec2(ego.x_m, ego.y_m);
  gin.heading_rad = ego.heading_rad;
  gin.speed_mps = ego.speed_mps;
  const double goal_m = sit.route.has_plan ? sit.route.distance_to_goal_m : std::numeric_limits<double>::infinity();
  gin.departure = LaneTrack{&seq_, sit.ego_pos.s_m, goal_m};
  gin.grid = config_.grid;
  if (changing && target != kNone && target != sit.ego_lane) {
    FollowLane(map_, target, map_.Project(target, gin.position).s_m, config_.route.lane_sequence_ahead_m,
               &dest_seq_);
    const double s_t = TrimTrackBehind(map_, gin.position, &dest_seq_);  // past the target: its connection
    gin.destination = LaneTrack{&dest_seq_, s_t, goal_m};
  }
  gin.rule_speed_cap_mps = cap;
  ComputeGuidingPath(map_, gin, profile_, config_.guide, &guide_);
  out->guide_speed_mps = guide_.target_speed_mps;
  out->guide_steer_rad = guide_.target_steer_rad;
  out->guide_arc = guide_.arc;
}

CostWeights Planner::BuildWorld(const dynamics::KinematicState& ego, const StopPoint* stop,
                                const BehaviorParams& params) {
  AddVirtualObstacles(map_, config_.world, config_.prediction, ego.heading_rad, stop, &neighbors_,
                      &no_proximity_);
  prediction_.Predict(map_, neighbors_, config_.grid.dt_s, k_, config_.prediction);
  const CostWeights weights = config_.cost.Scaled(params.weights);
  proximity_.resize(neighbors_.size());
  for (size_t n = 0; n < neighbors_.size(); ++n) {
    proximity_[n] = weights.ProximityFor(no_proximity_[n] ? 0.0 : weights.TypeConstant(neighbors_[n].type));
  }
  const EgoShape shape{profile_.length_m, profile_.width_m, config_.box_ahead_of_com_m};
  checker_.Prepare(&prediction_, shape, config_.collision);
  checker_.StartFrom(ego);  // margins already violated now are relaxed, not fatal
  return weights;
}

void Planner::Sample(const dynamics::KinematicState& ego, const PlannerState& state,
                     const StopPoint* stop, const BehaviorParams& params, double cap, bool defer) {
  SamplingInput sin;
  sin.ego = ego;
  sin.guide_speed_mps = guide_.target_speed_mps;
  sin.guide_steer_rad = guide_.target_steer_rad;
  sin.has_previous = state.has_previous;
  sin.previous_speed_mps = state.previous_speed_mps;
  sin.previous_steer_rad = state.previous_steer_rad;
  sin.dt_s = config_.grid.dt_s;
  sin.num_intervals = k_;
  sin.defer_rollouts = defer;
  sin.stop_distance_m = StopRest(stop, ego);
  sin.braking = Braking();
  SamplingBias bias;
  bias.steer_span_scale = params.lateral_sample_scale;
  bias.speed_span_scale = params.longitudinal_sample_scale;
  bias.max_steer_offset_rad = params.steer_range_rad;
  bias.previous_fraction = params.prev_solution_fraction;
  bias.max_speed_mps = std::min(cap, params.max_speed_mps);
  if (stop != nullptr && stop->leave_speed_mps > 0.0) {
    // A stop left sideways: candidates leaving it may outrun v' (c_vel keeps v').
    const double v_leave = std::min({stop->leave_speed_mps, params.max_speed_mps, config_.cruise_speed_mps});
    bias.max_speed_mps = std::max(bias.max_speed_mps, v_leave);
    sin.guide_speed_mps = std::max(sin.guide_speed_mps, v_leave);  // the grid's centre
  }
  SampleCandidates(sin, bias, profile_, config_.sampling, checker_, &candidates_);
}

void Planner::PrepareCost(const dynamics::KinematicState& ego, const Situation& sit,
                          const StopPoint* stop, bool changing, LaneId target,
                          const CostWeights& weights) {
  BuildLaneReference(map_, seq_, sit.ego_pos.s_m, config_.lane_reference_behind_m,
                     profile_.max_speed_mps * config_.grid.horizon_s + 10.0,
                     config_.lane_reference_step_m, config_.route.vclass, &lane_ref_);
  lane_ref_.intended =
      target != kNone && changing
          ? (target == lane_ref_.lanes[2] ? 1 : (target == lane_ref_.lanes[0] ? -1 : 0))
          : 0;
  const RouteStatus& route = sit.route;
  lane_ref_.has_maneuver = route.maneuver.has_value() && !sit.in_junction;
  lane_ref_.wrong_lane = {false, false, false};
  lane_ref_.changes_to_source = {0, 0, 0};
  if (lane_ref_.has_maneuver) {
    lane_ref_.maneuver_point = route.maneuver->start_point;
    for (size_t k = 0; k < 3; ++k) {
      const LaneId l = lane_ref_.lanes[k];
      lane_ref_.wrong_lane[k] = l != kNone && map_.lane(l).edge == route.maneuver->from_edge &&
                                !route.maneuver->IsSourceLane(l);
      if (!lane_ref_.wrong_lane[k]) continue;
      int changes = std::numeric_limits<int>::max();
      for (LaneId src : route.maneuver->source_lanes)
        changes = std::min(changes, std::abs(map_.lane(src).index - map_.lane(l).index));
      lane_ref_.changes_to_source[k] = changes;
    }
  }
  cost_cx_.lanes = &lane_ref_;
  cost_cx_.prediction = &prediction_;
  cost_cx_.proximity = &proximity_;
  cost_cx_.ego = EgoShape{profile_.length_m, profile_.width_m, config_.box_ahead_of_com_m};
  cost_cx_.weights = weights;
  cost_cx_.target_speed_mps = guide_.target_speed_mps;
  cost_cx_.stop_distance_m = StopRest(stop, ego);
  cost_cx_.stop_braking = Braking();
  cost_cx_.dt_s = config_.grid.dt_s;
}

int Planner::Select(const dynamics::KinematicState& ego, const StopPoint* stop,
                    const BehaviorParams& params, bool changing, bool prune, StageTimer* timer,
                    PlanResult* out) {
  // Pruned checks are timed on the wall clock (SelectionCounts::check_ms);
  // on the CPU clock the selection's time is split in their proportion.
  const bool split = prune && timer->clock() != StageClock::kWall;
  const std::int64_t wall_start = split ? StageClockNs(StageClock::kWall) : 0;
  SelectionInput in;
  in.map = &map_;
  in.candidates = &candidates_;
  in.checker = &checker_;
  in.prediction = &prediction_;
  in.lanes = &lane_ref_;
  in.cost = &cost_cx_;
  in.arc = &guide_.arc;
  in.guide_speed_mps = guide_.target_speed_mps;
  in.start = Vec2(ego.x_m, ego.y_m);
  in.ego_length_m = profile_.length_m;
  in.ego_width_m = profile_.width_m;
  in.allow_lane_change = params.allow_lane_change;
  in.changing_lanes = changing;
  in.stop = stop;
  for (size_t k = 0; k < 3; ++k)
    in.room_to_return_m[k] = LeastRoomToLeaveWrongLane(config_.rules, lane_ref_.changes_to_source[k]);
  in.grid = config_.grid;
  in.prune = prune;
  in.clock = config_.stage_clock;
  SelectionCounts counts;
  const int chosen = selector_.Select(in, config_.selection, &counts);
  out->timing.feasible = counts.feasible;
  out->timing.collision_checked = counts.collision_checked;
  out->timing.collision_free = counts.collision_free;
  out->timing.costed = counts.costed;
  out->timing.collision_ms = counts.check_ms;
  const double selection_ms = timer->Lap();
  if (split) {
    const double wall_ms = StageMs(wall_start, StageClockNs(StageClock::kWall));
    if (wall_ms > 0.0) out->timing.collision_ms *= std::min(1.0, selection_ms / wall_ms);
  }
  out->timing.cost_ms = selection_ms - out->timing.collision_ms;
  return chosen;
}

double Planner::ReleaseSpeed(const BehaviorParams& params) const {
  double v = std::min({guide_.speed_limit_mps, guide_.curve_speed_mps, profile_.max_speed_mps,
                       params.max_speed_mps, config_.cruise_speed_mps});
  for (const StopPoint& p : stops_) {
    if (p.release != StopRelease::kGap) v = std::min(v, p.speed_cap_mps);
  }
  return std::max(0.0, v);
}

bool Planner::PathFree(const StopPoint* stop, const BehaviorParams& params, double* speed_mps,
                       int* hit) {
  // Approaching a gap-released stop (not yet holding at it): the probe.
  const bool gap_stop = stop != nullptr && stop->release == StopRelease::kGap && !stop->hold;
  if (!gap_stop) {
    // The guide candidate at v' (its search found v' itself free).
    *speed_mps = guide_.target_speed_mps;
    *hit = candidates_[0].hit.neighbor;
    return candidates_[0].feasible && !candidates_[0].hit.collides() &&
           candidates_[0].speed_mps >= guide_.target_speed_mps - 1e-9;
  }
  const double v = ReleaseSpeed(params);
  *speed_mps = v;
  // A question, not a control: no S (from rest, v' itself is out of reach
  // within tau); the rollout speeds up as fast as the closed loop can.
  candidates_.rollouts().Rollout(v, guide_.target_steer_rad, probe_.data(),
                                 std::numeric_limits<double>::infinity(), dynamics::BrakeEnvelope::kRide);
  // The stop's own wall is the last neighbour (world_model.h) and is left out.
  int end = static_cast<int>(neighbors_.size());
  if (end > 0 && neighbors_.back().id == kStopWallId) --end;
  const CollisionHit h = checker_.Check(probe_.data(), k_ + 1, end);
  *hit = h.neighbor;
  return !h.collides();
}

void Planner::UpdatePathClear(const WorldSnapshot& snapshot, const StopPoint* stop,
                              const BehaviorParams& params, PlannerState& state,
                              PathClearTrace* trace) {
  double probe_speed = 0.0;
  int hit = -1;
  state.path_clear = PathFree(stop, params, &probe_speed, &hit);
  const bool guide_free = state.path_clear;
  GapRefusal refusal;
  if (rules_.has_yield && state.path_clear) {
    EgoAtJunction ego;
    ego.line_distance_m = rules_.yield.ego_line_distance_m;
    ego.speed_mps = snapshot.ego.speed_mps;
    ego.length_m = profile_.length_m;
    if (rules_.yield.ego_connection != kNone)
      ego.through_speed_mps = ThroughSpeedOf(rules_.yield.ego_connection);
    state.path_clear = GapAccepted(map_, config_.rules.gap, rules_.yield, snapshot.neighbors, ego,
                                   trace != nullptr ? &refusal : nullptr);  // the id copied for the trace only
  }
  if (trace != nullptr) {
    *trace = PathClearTrace{state.path_clear, guide_free, probe_speed,
                            hit >= 0 ? neighbors_[static_cast<size_t>(hit)].id : std::string(),
                            rules_.has_yield && guide_free, guide_free && !state.path_clear, refusal};
  }
}

void Planner::Commit(const dynamics::KinematicState& ego, int chosen, PlannerState& state,
                     PlanResult* out) {
  if (chosen < 0) {
    Emergency(ego, out);
    state.no_feasible_candidate = true;
  } else {
    const Candidate& c = candidates_[chosen];
    const int used = selector_.used_samples();
    out->target_speed_mps = CommandSpeed(c, candidates_.traj(chosen));
    out->target_accel_mps2 = CommandAccel(c, candidates_.traj(chosen), k_, config_.grid.dt_s);
    out->max_decel_mps2 = c.brake == dynamics::BrakeEnvelope::kRide
                              ? profile_.ride_decel_mps2
                              : std::numeric_limits<double>::infinity();
    out->target_steer_rad = c.steer_rad;
    out->source = c.source;
    out->cost = selector_.costs()[static_cast<size_t>(chosen)];
    out->horizon_used_s = (used - 1) * config_.grid.dt_s;
    out->trajectory.assign(candidates_.traj(chosen), candidates_.traj(chosen) + k_ + 1);
    state.no_feasible_candidate = false;
  }
  state.has_previous = true;
  state.previous_speed_mps = out->target_speed_mps;
  state.previous_steer_rad = out->target_steer_rad;
}

void Planner::StartLaneChange(const Situation& sit, int chosen, bool changing, bool allow,
                              PlannerState& state, PlanResult* out) {
  out->lane_change = LaneChangeDirection::kNoChange;
  state.lane_change = LaneChangeDirection::kNoChange;
  state.lane_change_target = kNone;
  state.chose_to_stay = false;
  // A state that forbids lane changes (turns, waiting) may still fall back on a
  // candidate over a boundary (selection's lowest tier); that starts no lane change.
  if (chosen < 0 || !allow || (!changing && !out->cost.lane_changed)) return;
  traj_points_.resize(out->trajectory.size());
  for (size_t i = 0; i < out->trajectory.size(); ++i)
    traj_points_[i] = Vec2(out->trajectory[i].x_m, out->trajectory[i].y_m);
  LaneId tgt = kNone;
  const LaneChangeDirection d =
      CandidateLaneChange(map_, sit.ego_lane, traj_points_, &tgt, config_.route.vclass);
  if (changing) {  // the FSM ends a change the optimiser no longer makes (behavior.h)
    state.chose_to_stay = sit.ego_lane == state.behavior.lane_change_origin && d == LaneChangeDirection::kNoChange;
    return;
  }
  if (d != LaneChangeDirection::kNoChange && tgt != kNone) {
    out->lane_change = d;
    state.lane_change = d;
    state.lane_change_target = tgt;
  }
}

void Planner::Emergency(const dynamics::KinematicState& ego, PlanResult* out) {
  // Lowest target speed S accepts at the current steering: the hardest brake.
  const double step = std::max(0.01, config_.emergency_speed_step_mps);
  const double tau = config_.grid.horizon_s;
  double v = 0.0;
  while (v < ego.speed_mps && !profile_.Feasible(ego, v, ego.steer_rad, tau)) v += step;
  v = std::min(v, ego.speed_mps);
  out->emergency = true;
  out->target_speed_mps = v;
  // The hardest brake: the vehicle's whole braking envelope as the speed
  // loop's feed-forward (a P loop alone brakes at kp v, 3 m/s^2 at 2 m/s).
  out->target_accel_mps2 = v < ego.speed_mps ? profile_.A(ego.speed_mps, -1.0) : 0.0;
  out->max_decel_mps2 = std::numeric_limits<double>::infinity();
  out->target_steer_rad = ego.steer_rad;
  out->source = CandidateSource::kEmergency;
  out->cost = CostTerms{};
  out->horizon_used_s = 0.0;
  out->trajectory.resize(static_cast<size_t>(k_ + 1));
  Rollout(ego, v, ego.steer_rad, config_.grid.dt_s, k_, profile_, out->trajectory.data());
}

void Planner::FillTrace(const Situation& sit, const PlannerState& state, PlanResult* out) {
  PlanTrace& tr = out->trace;
  out->has_trace = true;
  RouteTrace& rt = tr.route;
  rt.edges_ahead.clear();
  rt.source_lanes.clear();
  if (state.route.plan && sit.route.edge_index >= 0) {
    const std::vector<EdgeId>& edges = state.route.plan->edges;
    const size_t first = static_cast<size_t>(sit.route.edge_index);
    for (size_t i = first; i < edges.size() && i < first + 5; ++i) rt.edges_ahead.push_back(edges[i]);
  }
  if (sit.route.maneuver) rt.source_lanes = sit.route.maneuver->source_lanes;
  rt.wrong_lane = sit.route.wrong_lane;
  rt.distance_to_maneuver_m = sit.route.distance_to_maneuver_m;
  rt.replans = state.route.replans;
  tr.guide = guide_;
  tr.rules = rules_;
  tr.stops = stops_;
  const StopPoint* b = Arbitrate(stops_);
  tr.binding_stop = b != nullptr ? static_cast<int>(b - stops_.begin()) : -1;
  const int nc = candidates_.size();
  const int used = selector_.used_samples();
  tr.candidates.resize(static_cast<size_t>(nc));
  for (int c = 0; c < nc; ++c) {
    const Candidate& cand = candidates_[c];
    CandidateTrace& ct = tr.candidates[static_cast<size_t>(c)];
    ct.speed_mps = cand.speed_mps;
    ct.stop_distance_m = cand.stop_distance_m;
    ct.steer_rad = cand.steer_rad;
    ct.source = cand.source;
    ct.fate = used > 0 ? selector_.fates()[static_cast<size_t>(c)] : CandidateFate::kCollides;
    if (!cand.feasible) ct.fate = CandidateFate::kInfeasible;
    ct.hit_neighbor = cand.hit.collides() ? neighbors_[static_cast<size_t>(cand.hit.neighbor)].id : "";
    ct.hit_time_s = cand.hit.collides() ? cand.hit.sample * config_.grid.dt_s : -1.0;
    ct.cost = used > 0 ? selector_.costs()[static_cast<size_t>(c)] : CostTerms{};
    if (cand.feasible) {
      ct.trajectory.assign(candidates_.traj(c), candidates_.traj(c) + candidates_.num_samples());
    } else {
      ct.trajectory.clear();
    }
  }
  tr.predictions.resize(static_cast<size_t>(prediction_.num_neighbors()));
  for (int n = 0; n < prediction_.num_neighbors(); ++n) {
    PredictedNeighborTrace& pt = tr.predictions[static_cast<size_t>(n)];
    pt.id = neighbors_[static_cast<size_t>(n)].id;
    pt.type = prediction_.type(n);
    pt.length_m = prediction_.length_m(n);
    pt.width_m = prediction_.width_m(n);
    pt.follows_lane = prediction_.follows_lane(n);
    pt.poses.assign(prediction_.poses_of(n), prediction_.poses_of(n) + prediction_.num_samples());
  }
}

}  // namespace autonovi
