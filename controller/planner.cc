#include "controller/planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

namespace autonovi {

namespace {

using Clock = std::chrono::steady_clock;
double Ms(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

constexpr const char* kStopLineId = "__stop_line__";

}  // namespace

const char* ToString(CandidateFate f) {
  switch (f) {
    case CandidateFate::kInfeasible: return "infeasible";
    case CandidateFate::kCollides: return "collides";
    case CandidateFate::kLaneChangeBlocked: return "lane_change_blocked";
    case CandidateFate::kValid: return "valid";
    case CandidateFate::kChosen: return "chosen";
  }
  return "infeasible";
}

Planner::Planner(const RoadMap& map, const dynamics::DynamicsProfile& profile,
                 PlannerConfig config)
    : map_(map), profile_(profile), config_(std::move(config)), router_(map, config_.route) {
  const double ratio = config_.horizon_s / config_.sample_dt_s;
  if (!(config_.horizon_s > 0.0) || !(config_.sample_dt_s > 0.0) ||
      std::abs(ratio - std::round(ratio)) > 1e-6 || ratio < 2.0) {
    throw std::invalid_argument(fmt::format(
        "controller/planner.cc: horizon {} s must be a multiple (>= 2) of the sample step {} s",
        config_.horizon_s, config_.sample_dt_s));
  }
  k_ = static_cast<int>(std::lround(ratio));
  // Lane sequences: reserved so that the first lane change allocates nothing.
  seq_.reserve(64);
  dest_seq_.reserve(64);
  traj_points_.reserve(static_cast<size_t>(k_ + 1));
  config_.guide.horizon_s = config_.horizon_s;
  config_.guide.waypoint_dt_s = config_.sample_dt_s;
  config_.rules.horizon_s = config_.horizon_s;
}

bool Planner::SetGoal(const WorldSnapshot& snapshot, const RouteGoal& goal,
                      PlannerState& state) const {
  return StartRoute(router_, snapshot.ego, goal, state.route);
}

LaneId Planner::LocateEgo(const WorldSnapshot& snapshot,
                          const dynamics::KinematicState& ego) const {
  const LaneId l = snapshot.ego.lane;
  if (l >= 0 && static_cast<size_t>(l) < map_.lanes().size() && !map_.lane(l).center.empty())
    return l;
  const auto at = map_.LaneAt(Vec2(ego.x_m, ego.y_m), ego.heading_rad, config_.vclass, true, 10.0);
  return at ? at->lane : kNone;
}

void Planner::FollowLane(LaneId lane, double s_m, double ahead_m, std::vector<LaneId>* seq) const {
  // The lane, then straight (else first) successors through their via lanes.
  seq->clear();
  seq->push_back(lane);
  double covered = map_.lane_length(lane) - s_m;
  for (int guard = 0; covered < ahead_m && guard < 32; ++guard) {
    const Lane& last = map_.lane(seq->back());
    if (last.outgoing.empty()) break;
    ConnectionId pick = last.outgoing.front();
    for (ConnectionId c : last.outgoing) {
      if (map_.connection(c).dir == TurnDirection::kStraight) pick = c;
    }
    const Connection& c = map_.connection(pick);
    LaneId cur = c.via_lane;
    for (int g = 0; cur != kNone && map_.lane(cur).internal && g < 16; ++g) {
      seq->push_back(cur);
      covered += map_.lane_length(cur);
      const Lane& il = map_.lane(cur);
      if (il.outgoing.empty()) break;
      const Connection& oc = map_.connection(il.outgoing.front());
      cur = oc.via_lane != kNone ? oc.via_lane : oc.to_lane;
    }
    if (seq->back() != c.to_lane) {
      seq->push_back(c.to_lane);
      covered += map_.lane_length(c.to_lane);
    }
  }
}

void Planner::AddStopLine(const TrafficRuleResult& rules) {
  // A static obstruction across the lane just beyond the stop point.
  if (!config_.stop_line_obstacle || !rules.must_stop || rules.stop_lane == kNone) return;
  // The blocker stop shapes v' only: the vehicle itself is the obstacle, and a
  // wall short of it would leave no swerve when it stops close ahead.
  if (rules.reason == RuleReason::kBlocked) return;
  // The wrong-lane stop (hold / creep point short of the lane end) is a target
  // of v' only: the obstruction stands at the lane end, so the ego keeps the
  // road it needs to steer across into the next lane from a standstill.
  double stop_s = rules.stop_s_m;
  if (rules.reason == RuleReason::kWrongLane)
    stop_s = std::max(stop_s, map_.StopLineS(rules.stop_lane) - config_.rules.stop_margin_m);
  if (!(rules.stop_distance_m + (stop_s - rules.stop_s_m) > 0.2)) return;  // front at / past it
  const Lane& ln = map_.lane(rules.stop_lane);
  Neighbor nb;
  nb.id = kStopLineId;
  nb.type = NeighborType::kObstruction;
  const double depth = config_.stop_line_obstacle_depth_m;
  const double s = std::min(stop_s + 0.5 * depth, map_.lane_length(rules.stop_lane));
  const double h = map_.HeadingOnLane(rules.stop_lane, s);
  nb.box.center = map_.PointOnLane(rules.stop_lane, s) + 0.0 * HeadingVector(h);
  nb.box.heading_rad = h;
  nb.box.length_m = depth;
  nb.box.width_m = ln.width_m;
  nb.lane = kNone;  // static: no lane following
  neighbors_.push_back(nb);
}

void Planner::TrackNeighbors(double time_s, const Vec2& ego_p, PlannerState& state) {
  const TrackingConfig& tc = config_.tracking;
  auto find = [&](const std::string& id) -> NeighborTrack* {
    for (NeighborTrack& t : state.tracks) {
      if (t.id == id) return &t;
    }
    return nullptr;
  };
  const size_t observed = neighbors_.size();
  for (size_t k = 0; k < observed; ++k) {
    Neighbor& nb = neighbors_[k];
    const NeighborTrack* t = find(nb.id);
    if (!tc.measure_velocity || t == nullptr) continue;
    const double dt = time_s - t->time_s;
    if (!(dt > 1e-6) || dt > tc.max_track_gap_s) continue;
    const Vec2 v_fd = (nb.box.center - t->last.box.center) / dt;
    const double mismatch = (v_fd - nb.velocity).norm();
    if (mismatch <= tc.velocity_mismatch_mps || mismatch > tc.teleport_mps) continue;
    nb.velocity = v_fd;
    nb.speed_mps = v_fd.norm();
    nb.accel_mps2 = 0.0;
    nb.lane = kNone;  // not moving with its lane: predicted free
  }
  // Ghosts: recently seen, now missing, close to the ego.
  for (const NeighborTrack& t : state.tracks) {
    const double age = time_s - t.time_s;
    if (!(age > 1e-6) || age > tc.ghost_keep_s) continue;
    bool present = false;
    for (size_t k = 0; k < observed && !present; ++k) present = neighbors_[k].id == t.id;
    if (present) continue;
    Neighbor g = t.last;
    g.box.center = g.box.center + age * g.velocity;
    g.lane = kNone;
    if ((g.box.center - ego_p).norm() > tc.ghost_range_m) continue;
    neighbors_.push_back(g);
  }
  // Update: observed neighbours get a fresh track; ghosts keep their old one.
  for (size_t k = 0; k < observed; ++k) {
    NeighborTrack* t = find(neighbors_[k].id);
    if (t == nullptr) {
      state.tracks.push_back(NeighborTrack{});
      t = &state.tracks.back();
      t->id = neighbors_[k].id;
    }
    t->time_s = time_s;
    t->last = neighbors_[k];
  }
  state.tracks.erase(std::remove_if(state.tracks.begin(), state.tracks.end(),
                                    [&](const NeighborTrack& t) {
                                      return time_s - t.time_s > tc.ghost_keep_s;
                                    }),
                     state.tracks.end());
}

void Planner::AddHesitation(double ego_heading_rad) {
  // Copies of each hesitating neighbour at fractions of its velocity (PlannerConfig).
  const size_t n0 = neighbors_.size();
  no_proximity_.assign(n0, 0);
  const Vec2 e = HeadingVector(ego_heading_rad);
  const double min_sin = std::sin(config_.crossing_min_angle_rad);
  for (size_t k = 0; k < n0; ++k) {
    const Neighbor& nb = neighbors_[k];
    const double v = nb.velocity.norm();
    if (v < config_.hesitation_min_speed_mps) continue;
    if (nb.type != NeighborType::kPedestrian) {
      if (!config_.hesitate_crossing_vehicles || nb.type == NeighborType::kObstruction) continue;
      if (FollowsLane(map_, nb, config_.prediction)) continue;
      const double cross = std::fabs(e.x() * nb.velocity.y() - e.y() * nb.velocity.x()) / v;
      if (cross < min_sin) continue;  // moving along the ego's direction
    }
    for (double f : config_.hesitation_speed_fractions) {
      Neighbor g = neighbors_[k];  // a copy: push_back may reallocate
      g.velocity = f * g.velocity;
      g.speed_mps = f * g.speed_mps;
      g.accel_mps2 = 0.0;
      g.yaw_rate_radps = 0.0;
      g.lane = kNone;
      neighbors_.push_back(g);
      no_proximity_.push_back(1);
    }
  }
}

namespace {

// A crossing pedestrian relative to a lane: arc length, lateral offset and
// lateral speed (left positive), and the corridor half width it must leave.
struct PedestrianOnLane {
  double s_m = 0.0, lateral_m = 0.0, lateral_speed_mps = 0.0, corridor_m = 0.0, half_m = 0.0;
};

// Whether the pedestrian is in the corridor now or enters it within tau.
bool InCorridorWithin(const PedestrianOnLane& q, double tau_s) {
  if (std::fabs(q.lateral_m) < q.corridor_m) return true;
  const double toward = q.lateral_m > 0.0 ? -q.lateral_speed_mps : q.lateral_speed_mps;
  return toward > 1e-6 && (std::fabs(q.lateral_m) - q.corridor_m) / toward <= tau_s;
}

}  // namespace

void Planner::YieldToPedestrians(const WorldSnapshot& snapshot, PlannerState& state,
                                 TrafficRuleResult* rules) const {
  if (!config_.pedestrian_yield || seq_.empty()) {
    state.pedestrian_yield_id.clear();
    return;
  }
  const double tau = config_.horizon_s;
  const double front_s = snapshot.ego.lane_s_m + 0.5 * snapshot.ego.box.length_m;
  const double min_sin = std::sin(config_.crossing_min_angle_rad);
  double best_d = std::numeric_limits<double>::infinity();
  LaneId best_lane = kNone;
  double best_s = 0.0;
  bool latched_seen = false;
  for (const Neighbor& nb : neighbors_) {
    if (nb.type != NeighborType::kPedestrian) continue;
    // On a crossing or walking area SUMO's own right of way applies (the
    // collision check and the hesitation copies handle it): jaywalkers only.
    if (nb.lane != kNone && map_.edge(map_.lane(nb.lane).edge).function != EdgeFunction::kNormal) continue;
    const bool latched = nb.id == state.pedestrian_yield_id;
    const double v = nb.velocity.norm();
    // Along the lane sequence ahead: the first lane whose span holds it.
    double start = -front_s;
    for (LaneId l : seq_) {
      const double len = map_.lane_length(l);
      const LanePosition lp = map_.Project(l, nb.box.center);
      if (lp.s_m <= 1e-6 || lp.s_m >= len - 1e-6) {
        start += len;
        continue;
      }
      const Vec2 t = HeadingVector(map_.HeadingOnLane(l, lp.s_m));
      PedestrianOnLane q;
      q.s_m = lp.s_m;
      q.lateral_m = lp.lateral_m;
      q.lateral_speed_mps = Cross(t, nb.velocity);
      q.half_m = 0.5 * std::max(nb.box.length_m, nb.box.width_m);
      q.corridor_m = 0.5 * map_.lane(l).width_m + q.half_m + config_.pedestrian_clear_margin_m;
      const bool crossing = v >= config_.hesitation_min_speed_mps &&
                            std::fabs(q.lateral_speed_mps) >= min_sin * v;
      const double d = start + q.s_m - q.half_m - config_.pedestrian_yield_gap_m;
      const bool in = InCorridorWithin(q, tau);
      // Latched and the ego not yet stopped: the stop stays even once it is out.
      const bool hold = latched && !state.pedestrian_yield_stopped && start + q.s_m > 0.0;
      if (latched && (in || hold)) latched_seen = true;
      if (((in && (crossing || latched)) || hold) && d < best_d && start + q.s_m > 0.0 &&
          d < config_.pedestrian_yield_range_m) {
        best_d = d;
        best_lane = l;
        best_s = q.s_m - q.half_m - config_.pedestrian_yield_gap_m;
        if (!latched && state.pedestrian_yield_id.empty()) {
          state.pedestrian_yield_id = nb.id;
          state.pedestrian_yield_stopped = false;
          latched_seen = true;
        }
      }
      break;
    }
  }
  if (std::fabs(snapshot.ego.speed_mps) < config_.pedestrian_stopped_speed_mps)
    state.pedestrian_yield_stopped = true;
  // The latched yield ends once that pedestrian is out of the corridor after
  // the ego stopped, or no longer ahead on the lane sequence.
  if (!latched_seen) state.pedestrian_yield_id.clear();
  if (best_lane == kNone) return;
  if (rules->must_stop && rules->stop_distance_m <= best_d) return;  // a nearer stop stays
  rules->must_stop = true;
  rules->hold = false;
  rules->stop_distance_m = best_d;
  rules->v_rule_mps = std::min(rules->v_rule_mps, std::max(best_d, 0.0) / tau);
  rules->reason = RuleReason::kPedestrian;
  rules->stop_lane = best_lane;
  rules->stop_s_m = std::max(0.0, best_s);
  rules->stop_point = map_.PointOnLane(best_lane, rules->stop_s_m);
}

void Planner::StopForBlockers(const WorldSnapshot& snapshot, TrafficRuleResult* rules) const {
  if (!(config_.blocker_standoff_m > 0.0) || seq_.empty()) return;
  const double front_s = snapshot.ego.lane_s_m + 0.5 * snapshot.ego.box.length_m;
  double best_d = std::numeric_limits<double>::infinity();
  LaneId best_lane = kNone;
  double best_s = 0.0;
  // Where a vehicle's box at `center` first spans the corridor of the lane
  // sequence ahead, heading across it: the stop's distance along the sequence
  // from the ego front and its lane / arc length; false if it does not.
  auto blocks = [&](const Neighbor& nb, const Vec2& center, double* d_out, LaneId* lane_out,
                    double* s_out) {
    const auto corners = RectangleAtOrigin(nb.box.heading_rad, nb.box.length_m, nb.box.width_m);
    double start = -front_s;
    for (LaneId l : seq_) {
      const double len = map_.lane_length(l), half = 0.5 * map_.lane(l).width_m;
      // Its box spans part of this lane's corridor (corner offsets straddle it)
      // within the lane's length: s_min the nearest corner's arc length.
      double s_min = std::numeric_limits<double>::infinity(), lo = s_min, hi = -s_min;
      bool on_lane = false;
      for (const Vec2& c : corners) {
        const LanePosition lp = map_.Project(l, center + c);
        lo = std::min(lo, lp.lateral_m);
        hi = std::max(hi, lp.lateral_m);
        s_min = std::min(s_min, lp.s_m);
        on_lane = on_lane || (lp.s_m > 1e-6 && lp.s_m < len - 1e-6);
      }
      if (!on_lane || lo >= half || hi <= -half) s_min = std::numeric_limits<double>::infinity();
      // Across the lane only (a car queued along it is the collision check's).
      const double rel = nb.box.heading_rad - map_.HeadingOnLane(l, std::min(s_min, len));
      if (std::isfinite(s_min) && std::fabs(std::sin(rel)) < std::sin(config_.crossing_min_angle_rad)) return false;
      if (std::isfinite(s_min)) {
        if (!(start + s_min > 0.0)) return false;
        *d_out = start + s_min - config_.blocker_standoff_m;
        *lane_out = l;
        *s_out = s_min - config_.blocker_standoff_m;
        return true;
      }
      start += len;
    }
    return false;
  };
  for (const Neighbor& nb : neighbors_) {
    if (nb.type != NeighborType::kVehicle) continue;
    const double v = nb.velocity.norm();
    const bool standing = v <= config_.blocker_max_speed_mps;
    // A vehicle moving across the road off any lane (a car pulling out of a
    // driveway) may stop anywhere on its path: the first place over the
    // horizon where it would block the lane counts as if it stood there.
    if (!standing && (!config_.anticipate_crossing_blockers || FollowsLane(map_, nb, config_.prediction)))
      continue;
    const double step = config_.blocker_path_step_s;
    const int n_t = standing ? 1 : std::max(1, static_cast<int>(config_.horizon_s / step) + 1);
    for (int k = 0; k < n_t; ++k) {
      double d = 0.0, s_stop = 0.0;
      LaneId lane = kNone;
      if (!blocks(nb, nb.box.center + (k * step) * nb.velocity, &d, &lane, &s_stop)) continue;
      if (d < best_d && d < config_.pedestrian_yield_range_m) {
        best_d = d;
        best_lane = lane;
        best_s = s_stop;
      }
      break;
    }
  }
  if (best_lane == kNone) return;
  if (rules->must_stop && rules->stop_distance_m <= best_d) return;  // a nearer stop stays
  rules->must_stop = true;
  rules->hold = false;
  rules->stop_distance_m = best_d;
  rules->v_rule_mps = std::min(rules->v_rule_mps, std::max(best_d, 0.0) / config_.horizon_s);
  rules->reason = RuleReason::kBlocked;
  rules->stop_lane = best_lane;
  rules->stop_s_m = std::max(0.0, best_s);
  rules->stop_point = map_.PointOnLane(best_lane, rules->stop_s_m);
}

PlanResult Planner::Plan(const WorldSnapshot& snapshot, const dynamics::KinematicState& ego,
                         PlannerState& state, bool want_trace) {
  PlanResult r;
  Plan(snapshot, ego, state, want_trace, &r);
  return r;
}

void Planner::Plan(const WorldSnapshot& snapshot, const dynamics::KinematicState& ego,
                   PlannerState& state, bool want_trace, PlanResult* out) {
  const auto t0 = Clock::now();
  if (!(std::isfinite(ego.x_m) && std::isfinite(ego.y_m) && std::isfinite(ego.heading_rad) &&
        std::isfinite(ego.speed_mps) && std::isfinite(ego.steer_rad))) {
    throw std::invalid_argument("controller/planner.cc: the ego state is not finite");
  }
  out->timing = PlanTiming{};
  out->has_trace = false;
  out->emergency = false;
  ++state.updates;
  const Vec2 p(ego.x_m, ego.y_m);
  start_ = p;
  const double dt = config_.sample_dt_s;

  // --- stage 1: route --------------------------------------------------------
  const LaneId ego_lane = LocateEgo(snapshot, ego);
  if (ego_lane == kNone) {  // off every lane: nothing to follow, stop
    Emergency(ego, out);
    out->timing.total_ms = Ms(t0, Clock::now());
    return;
  }
  RouteStatus route;
  if (state.route.has_goal) route = UpdateRoute(router_, snapshot.ego, state.route);
  const LanePosition ego_pos = map_.Project(ego_lane, p);
  if (!route.lane_sequence.empty() && route.lane_sequence.front() == ego_lane) {
    seq_ = route.lane_sequence;
  } else {
    FollowLane(ego_lane, ego_pos.s_m, config_.lane_sequence_ahead_m, &seq_);
  }

  // --- stage 4: traffic rules (path_clear from the previous update) ----------
  TrafficRuleInputs rin;
  rin.path_clear = state.path_clear;
  if (route.maneuver && !route.maneuver->connections.empty()) {
    rin.connection = route.maneuver->connections.front();
    for (ConnectionId c : route.maneuver->connections) {
      if (map_.connection(c).from_lane == ego_lane) rin.connection = c;
    }
  }
  TrafficRuleResult rules = ApplyTrafficRules(map_, config_.rules, snapshot, rin, state.rules);
  neighbors_ = snapshot.neighbors;  // tracked here: the pedestrian yield needs measured velocities
  TrackNeighbors(snapshot.time_s, p, state);
  YieldToPedestrians(snapshot, state, &rules);
  StopForBlockers(snapshot, &rules);

  // --- stage 2: behaviour FSM --------------------------------------------------
  BehaviorInputs bin;
  bin.time_s = snapshot.time_s;
  bin.ego_lane = ego_lane;
  bin.lateral_offset_m = ego_pos.lateral_m;
  bin.heading_error_rad = WrapAngle(ego.heading_rad - map_.HeadingOnLane(ego_lane, ego_pos.s_m));
  bin.speed_mps = ego.speed_mps;
  bin.has_maneuver = route.maneuver.has_value();
  if (route.maneuver) bin.maneuver = route.maneuver->kind;
  bin.distance_to_maneuver_m = route.distance_to_maneuver_m;
  bin.in_junction = route.in_junction || map_.lane(ego_lane).internal;
  bin.must_stop = rules.must_stop;
  bin.hold = rules.hold;
  bin.wrong_lane = rules.reason == RuleReason::kWrongLane;
  bin.lane_change = state.lane_change;
  bin.lane_change_target = state.lane_change_target;
  bin.no_feasible_candidate = state.no_feasible_candidate;
  const BehaviorResult beh = StepBehavior(config_.behavior, bin, state.behavior);
  const BehaviorParams& params = beh.params;
  out->behavior = beh.state;
  out->behavior_reason = beh.reason;
  out->rule = rules.reason;
  const auto t1 = Clock::now();
  out->timing.route_rules_fsm_ms = Ms(t0, t1);

  // --- stage 3: guiding path -------------------------------------------------
  GuidingPathInput gin;
  gin.position = p;
  gin.heading_rad = ego.heading_rad;
  gin.speed_mps = ego.speed_mps;
  gin.departure = LaneTrack{&seq_, ego_pos.s_m};
  const bool changing = beh.state == BehaviorState::kChangeLaneLeft ||
                        beh.state == BehaviorState::kChangeLaneRight;
  const LaneId target = state.behavior.lane_change_target;
  if (changing && target != kNone && target != ego_lane) {
    const double s_t = map_.Project(target, p).s_m;
    FollowLane(target, s_t, config_.lane_sequence_ahead_m, &dest_seq_);
    gin.destination = LaneTrack{&dest_seq_, s_t};
  }
  gin.rule_speed_cap_mps =
      std::min({rules.v_rule_mps, params.max_speed_mps, config_.cruise_speed_mps});
  ComputeGuidingPath(map_, gin, profile_, config_.guide, &guide_);
  out->guide_speed_mps = guide_.target_speed_mps;
  out->guide_steer_rad = guide_.target_steer_rad;
  out->guide_arc = guide_.arc;
  const auto t2 = Clock::now();
  out->timing.guide_ms = Ms(t1, t2);

  // --- stage 5: prediction ---------------------------------------------------
  AddHesitation(ego.heading_rad);
  AddStopLine(rules);
  no_proximity_.resize(neighbors_.size(), 1);  // the stop line
  prediction_.Predict(map_, neighbors_, dt, k_, config_.prediction);
  const CostWeights weights = config_.cost.Scaled(params.weights);
  proximity_.resize(neighbors_.size());
  for (size_t n = 0; n < neighbors_.size(); ++n) {
    proximity_[n] = weights.ProximityFor(no_proximity_[n] ? 0.0 : weights.TypeConstant(neighbors_[n].type));
  }
  EgoShape shape{profile_.length_m, profile_.width_m, config_.box_ahead_of_com_m};
  checker_.Prepare(&prediction_, shape, config_.collision);
  checker_.StartFrom(ego);  // margins already violated now are relaxed, not fatal
  const auto t3 = Clock::now();
  out->timing.prediction_ms = Ms(t2, t3);
  out->timing.neighbors = prediction_.num_neighbors();

  // --- stage 7: sampling (S, q, guide forward projection) ---------------------
  SamplingInput sin;
  sin.ego = ego;
  sin.guide_speed_mps = guide_.target_speed_mps;
  sin.guide_steer_rad = guide_.target_steer_rad;
  sin.has_previous = state.has_previous;
  sin.previous_speed_mps = state.previous_speed_mps;
  sin.previous_steer_rad = state.previous_steer_rad;
  sin.dt_s = dt;
  sin.num_intervals = k_;
  sin.defer_rollouts = config_.prune_candidates && !want_trace;
  SamplingBias bias;
  bias.steer_span_scale = params.lateral_sample_scale;
  bias.speed_span_scale = params.longitudinal_sample_scale;
  bias.max_steer_offset_rad = params.steer_range_rad;
  bias.previous_fraction = params.prev_solution_fraction;
  bias.max_speed_mps = std::min(gin.rule_speed_cap_mps, params.max_speed_mps);
  if (rules.reason == RuleReason::kWrongLane) {  // merge candidates may outrun v' (AddStopLine)
    const double v_merge = std::min({config_.wrong_lane_merge_speed_mps, params.max_speed_mps,
                                     config_.cruise_speed_mps});
    bias.max_speed_mps = std::max(bias.max_speed_mps, v_merge);
    sin.guide_speed_mps = std::max(sin.guide_speed_mps, v_merge);  // grid centre; c_vel keeps v'
  }
  SampleCandidates(sin, bias, profile_, config_.sampling, checker_, &candidates_);
  const auto t4 = Clock::now();
  out->timing.sampling_ms = Ms(t3, t4);

  // --- stage 6: collision check (all now, or on demand when pruning) --------
  const int nc = candidates_.size();
  const int ns = k_ + 1;
  const bool prune = config_.prune_candidates && !want_trace;
  out->timing.candidates = nc;
  checked_.assign(static_cast<size_t>(nc), 0);
  for (int c = 0; c < nc; ++c) {
    Candidate& cand = candidates_[c];
    if (!cand.feasible) continue;
    ++out->timing.feasible;
    if (cand.source == CandidateSource::kGuide) {  // checked by the projection
      checked_[static_cast<size_t>(c)] = 1;
      continue;
    }
    if (prune) continue;
    cand.hit = checker_.Check(candidates_.traj(c), ns);
    checked_[static_cast<size_t>(c)] = 1;
    ++out->timing.collision_checked;
  }
  const auto t5 = Clock::now();
  out->timing.collision_ms = Ms(t4, t5);

  // Path clear for the rules' next step: the guide candidate at v' is free.
  state.path_clear = candidates_[0].feasible && !candidates_[0].hit.collides() &&
                     candidates_[0].speed_mps >= guide_.target_speed_mps - 1e-9;
  if (rules.has_yield && state.path_clear) {
    state.path_clear = !FoeArrivesWithin(map_, rules.yield, snapshot.neighbors,
                                         config_.rules.conflict_time_gap_s);
  }

  // --- stage 8: cost on the survivors of the longest horizon that has any ----
  BuildLaneReference(map_, seq_, ego_pos.s_m, config_.lane_reference_behind_m,
                     profile_.max_speed_mps * config_.horizon_s + 10.0,
                     config_.lane_reference_step_m, config_.vclass, &lane_ref_);
  const int intended = target != kNone && changing
                           ? (target == lane_ref_.lanes[2] ? 1 : (target == lane_ref_.lanes[0] ? -1 : 0))
                           : 0;
  lane_ref_.intended = intended;
  lane_ref_.has_maneuver = route.maneuver.has_value() && !bin.in_junction;
  if (lane_ref_.has_maneuver) {
    lane_ref_.maneuver_point = route.maneuver->start_point;
    for (size_t k = 0; k < 3; ++k) {
      const LaneId l = lane_ref_.lanes[k];
      lane_ref_.wrong_lane[k] = l != kNone && map_.lane(l).edge == route.maneuver->from_edge &&
                                !route.maneuver->IsSourceLane(l);
    }
  } else {
    lane_ref_.wrong_lane = {false, false, false};
  }
  cost_cx_.lanes = &lane_ref_;
  cost_cx_.prediction = &prediction_;
  cost_cx_.proximity = &proximity_;
  cost_cx_.ego = shape;
  cost_cx_.weights = weights;
  cost_cx_.target_speed_mps = guide_.target_speed_mps;
  cost_cx_.dt_s = dt;

  int used = 0;
  int chosen = [&] {
    int best = prune ? SelectPruned(params, ns, out) : SelectCandidate(params, ns, out);
    if (best >= 0) return best;
    // Nothing survives the full horizon: every candidate has been checked.
    for (double f : config_.shrink_fractions) {
      const int k = static_cast<int>(std::lround(k_ * f));
      if (k * dt < config_.min_horizon_s - 1e-9 || k < 1) continue;
      best = SelectCandidate(params, k + 1, out);
      if (best >= 0) return best;
    }
    return -1;
  }();
  used = used_samples_;
  if (chosen >= 0) chosen = KeepFollowerGap(chosen, used, changing);
  if (chosen >= 0 && rules.reason == RuleReason::kWrongLane && config_.prefer_wrong_lane_merge)
    chosen = PreferMerge(chosen, used, rules);
  const auto t6 = Clock::now();
  // On-demand checks ran inside the selection: their time is collision time.
  out->timing.cost_ms = Ms(t5, t6) - pruned_check_ms_;
  out->timing.collision_ms += pruned_check_ms_;

  if (chosen < 0) {
    Emergency(ego, out);
    state.no_feasible_candidate = true;
  } else {
    const Candidate& c = candidates_[chosen];
    out->target_speed_mps = c.speed_mps;
    out->target_steer_rad = c.steer_rad;
    out->source = c.source;
    out->cost = costs_[static_cast<size_t>(chosen)];
    out->horizon_used_s = (used - 1) * dt;
    out->trajectory.assign(candidates_.traj(chosen), candidates_.traj(chosen) + ns);
    state.no_feasible_candidate = false;
  }
  state.has_previous = true;
  state.previous_speed_mps = out->target_speed_mps;
  state.previous_steer_rad = out->target_steer_rad;

  // --- stage 9 feedback: a chosen candidate crossing a lane boundary ---------
  out->lane_change = LaneChangeDirection::kNoChange;
  state.lane_change = LaneChangeDirection::kNoChange;
  state.lane_change_target = kNone;
  // A state that forbids lane changes (turns, waiting) may still fall back on a
  // candidate over a boundary (SelectCandidate); that starts no lane change.
  if (chosen >= 0 && !changing && out->cost.lane_changed && params.allow_lane_change) {
    traj_points_.resize(out->trajectory.size());
    for (size_t i = 0; i < out->trajectory.size(); ++i)
      traj_points_[i] = Vec2(out->trajectory[i].x_m, out->trajectory[i].y_m);
    LaneId tgt = kNone;
    const LaneChangeDirection d = CandidateLaneChange(map_, ego_lane, traj_points_, &tgt, config_.vclass);
    if (d != LaneChangeDirection::kNoChange && tgt != kNone) {
      out->lane_change = d;
      state.lane_change = d;
      state.lane_change_target = tgt;
    }
  }
  if (want_trace) {
    out->trace.rules = rules;
    FillTrace(snapshot, chosen, used, out);
  }
  out->timing.total_ms = Ms(t0, Clock::now());
}

int Planner::SelectPruned(const BehaviorParams& params, int num_samples, PlanResult* out) {
  // Best-first branch and bound. Each candidate carries a lower bound of its
  // total that tightens in three stages:
  //   0. SpeedCostBound (c_vel + c_accel from the speed profile, no rollout);
  //   1. the cost without c_prox (after the rollout);
  //   2. the total (after the collision check and c_prox; colliding ones drop).
  // CostTerms::Sum makes each stage's value a bound of the next. The entry with
  // the smallest (bound, index) is advanced one stage at a time; the first one
  // to come out at stage 2 is the choice, equal to SelectCandidate's (ties go
  // to the lower index in both). Candidates never advanced keep the fate
  // kValid, no rollout and no cost terms.
  const int nc = candidates_.size();
  costs_.resize(static_cast<size_t>(nc));
  fates_.resize(static_cast<size_t>(nc));
  pruned_check_ms_ = 0.0;
  const double horizon = (num_samples - 1) * config_.sample_dt_s;
  cost_cx_.target_displacement = guide_.arc.PointAt(guide_.target_speed_mps * horizon) - start_;
  // std heaps are max-heaps: "greater" puts the smallest (bound, index) on top.
  auto later = [](const HeapEntry& a, const HeapEntry& b) {
    return a.bound > b.bound || (a.bound == b.bound && a.c > b.c);
  };
  heap_.clear();
  blocked_.clear();
  stage_.assign(static_cast<size_t>(nc), kStageDone);
  all_evaluated_ = false;
  allow_lane_change_ = params.allow_lane_change;
  for (int c = 0; c < nc; ++c) {
    const Candidate& cand = candidates_[c];
    const size_t k = static_cast<size_t>(c);
    costs_[k] = CostTerms{};
    fates_[k] = CandidateFate::kInfeasible;
    if (!cand.feasible) continue;
    if (checked_[k] && cand.hit.collides() && cand.hit.sample < num_samples) {
      fates_[k] = CandidateFate::kCollides;
      continue;
    }
    fates_[k] = CandidateFate::kValid;
    stage_[k] = 0;
    heap_.push_back(HeapEntry{
        SpeedCostBound(cost_cx_, candidates_.rollouts().SpeedProfile(cand.speed_mps), num_samples), c, 0});
  }
  // First the candidates the state allows; only if none is free, the rest
  // (every candidate has then been advanced to stage 1 or dropped).
  for (const bool blocked_pass : {false, true}) {
    if (blocked_pass) heap_.swap(blocked_);
    std::make_heap(heap_.begin(), heap_.end(), later);
    while (!heap_.empty()) {
      std::pop_heap(heap_.begin(), heap_.end(), later);
      const HeapEntry e = heap_.back();
      heap_.pop_back();
      const size_t k = static_cast<size_t>(e.c);
      Candidate& cand = candidates_[e.c];
      if (e.stage == 2) {
        fates_[k] = CandidateFate::kChosen;
        used_samples_ = num_samples;
        return e.c;
      }
      if (e.stage == 0) {
        candidates_.EnsureRollout(e.c);
        costs_[k] = EvaluateCostWithoutProximity(cost_cx_, candidates_.traj(e.c), num_samples);
        stage_[k] = 1;
        const bool blocked = !params.allow_lane_change && costs_[k].lane_changed;
        if (blocked) fates_[k] = CandidateFate::kLaneChangeBlocked;
        HeapEntry next{costs_[k].total, e.c, 1};
        if (blocked != blocked_pass) {
          blocked_.push_back(next);  // the second pass's
          continue;
        }
        heap_.push_back(next);
        std::push_heap(heap_.begin(), heap_.end(), later);
        continue;
      }
      // stage 1 -> 2
      if (!checked_[k]) {
        const auto t0 = Clock::now();
        cand.hit = checker_.Check(candidates_.traj(e.c), num_samples);
        pruned_check_ms_ += Ms(t0, Clock::now());
        checked_[k] = 1;
        ++out->timing.collision_checked;
      }
      stage_[k] = kStageDone;
      if (cand.hit.collides() && cand.hit.sample < num_samples) {
        fates_[k] = CandidateFate::kCollides;
        continue;
      }
      costs_[k].prox = ProximityCost(cost_cx_, candidates_.traj(e.c), num_samples);
      costs_[k].total = costs_[k].Sum();
      ++out->timing.costed;
      ++out->timing.collision_free;
      heap_.push_back(HeapEntry{costs_[k].total, e.c, 2});
      std::push_heap(heap_.begin(), heap_.end(), later);
    }
  }
  used_samples_ = num_samples;
  return -1;
}

void Planner::CompleteEvaluation(int num_samples) {
  // The candidates SelectPruned left behind get what SelectCandidate gives
  // every one: rollout, collision check, cost terms and fate.
  if (all_evaluated_) return;
  all_evaluated_ = true;
  for (int c = 0; c < candidates_.size(); ++c) {
    const size_t k = static_cast<size_t>(c);
    if (k >= stage_.size() || stage_[k] == kStageDone) continue;
    Candidate& cand = candidates_[c];
    candidates_.EnsureRollout(c);
    if (stage_[k] == 0) costs_[k] = EvaluateCostWithoutProximity(cost_cx_, candidates_.traj(c), num_samples);
    stage_[k] = kStageDone;
    if (!checked_[k]) {
      cand.hit = checker_.Check(candidates_.traj(c), num_samples);
      checked_[k] = 1;
    }
    if (cand.hit.collides() && cand.hit.sample < num_samples) {
      fates_[k] = CandidateFate::kCollides;
      costs_[k] = CostTerms{};
      continue;
    }
    costs_[k].prox = ProximityCost(cost_cx_, candidates_.traj(c), num_samples);
    costs_[k].total = costs_[k].Sum();
    const bool blocked = !allow_lane_change_ && costs_[k].lane_changed;
    if (fates_[k] != CandidateFate::kChosen)
      fates_[k] = blocked ? CandidateFate::kLaneChangeBlocked : CandidateFate::kValid;
  }
}

int Planner::SelectCandidate(const BehaviorParams& params, int num_samples, PlanResult* out) {
  // Survivors: feasible and first collision (if any) after sample num_samples - 1.
  const int nc = candidates_.size();
  costs_.resize(static_cast<size_t>(nc));
  fates_.resize(static_cast<size_t>(nc));
  all_evaluated_ = true;
  const double horizon = (num_samples - 1) * config_.sample_dt_s;
  cost_cx_.target_displacement = guide_.arc.PointAt(guide_.target_speed_mps * horizon) - start_;
  int best = -1, best_any = -1;
  double best_cost = std::numeric_limits<double>::infinity(), best_any_cost = best_cost;
  for (int c = 0; c < nc; ++c) {
    const Candidate& cand = candidates_[c];
    costs_[static_cast<size_t>(c)] = CostTerms{};
    if (!cand.feasible) {
      fates_[static_cast<size_t>(c)] = CandidateFate::kInfeasible;
      continue;
    }
    if (cand.hit.collides() && cand.hit.sample < num_samples) {
      fates_[static_cast<size_t>(c)] = CandidateFate::kCollides;
      continue;
    }
    const CostTerms t = EvaluateCost(cost_cx_, candidates_.traj(c), num_samples);
    costs_[static_cast<size_t>(c)] = t;
    ++out->timing.costed;
    const bool blocked = !params.allow_lane_change && t.lane_changed;
    fates_[static_cast<size_t>(c)] = blocked ? CandidateFate::kLaneChangeBlocked : CandidateFate::kValid;
    if (t.total < best_any_cost) {
      best_any_cost = t.total;
      best_any = c;
    }
    if (!blocked && t.total < best_cost) {
      best_cost = t.total;
      best = c;
    }
  }
  out->timing.collision_free = 0;
  for (int c = 0; c < nc; ++c) {
    const CandidateFate f = fates_[static_cast<size_t>(c)];
    if (f == CandidateFate::kValid || f == CandidateFate::kLaneChangeBlocked) ++out->timing.collision_free;
  }
  // A state that forbids lane changes still never returns nothing.
  const int chosen = best >= 0 ? best : best_any;
  if (chosen >= 0) fates_[static_cast<size_t>(chosen)] = CandidateFate::kChosen;
  used_samples_ = num_samples;
  return chosen;
}

bool Planner::CutsInFront(int c, int num_samples) const {
  const dynamics::KinematicState* tr = candidates_.traj(c);
  int hint = lane_ref_.ego_index;
  double lat = 0.0;
  const int idx0 = lane_ref_.Locate(checker_.ego().BoxCenter(tr[0]), &hint, &lat);
  for (int i = 1; i < num_samples; ++i) {
    const Vec2 pe = checker_.ego().BoxCenter(tr[i]);
    const int idx = lane_ref_.Locate(pe, &hint, &lat);
    if (idx == idx0) continue;
    // Sample i enters lane idx: no vehicle comes closer than
    // lane_change_clearance_m (box to box) over the horizon, and every vehicle
    // behind in that lane keeps its gap.
    if (TooCloseWhileEntering(tr, num_samples)) return true;
    const Vec2 h = HeadingVector(tr[i].heading_rad);
    for (int n = 0; n < prediction_.num_neighbors(); ++n) {
      if (prediction_.type(n) != NeighborType::kVehicle || !prediction_.follows_lane(n)) continue;
      const PredictedPose& q = prediction_.poses_of(n)[i];
      const Vec2 pn(q.x_m, q.y_m);
      const double ahead = (pe - pn).dot(h);
      if (ahead <= 0.0 || ahead > 60.0) continue;  // ahead of the ego: the collision check's
      int hn = lane_ref_.ego_index;
      double lat_n = 0.0;
      if (lane_ref_.Locate(pn, &hn, &lat_n) != idx) continue;
      const double gap = ahead - 0.5 * (profile_.length_m + prediction_.length_m(n));
      const double need = config_.follower_gap_m + config_.follower_headway_s * std::max(0.0, q.speed_mps);
      if (gap < need) return true;
    }
    return false;
  }
  return false;
}

bool Planner::TooCloseWhileEntering(const dynamics::KinematicState* tr, int num_samples) const {
  const double ehl = 0.5 * profile_.length_m, ehw = 0.5 * profile_.width_m;
  auto dist = [&](int n, int j) {
    const PredictedPose& q = prediction_.poses_of(n)[j];
    const Vec2 pe = checker_.ego().BoxCenter(tr[j]);
    const BoxPair b{q.cos_h, q.sin_h, 0.5 * prediction_.length_m(n), 0.5 * prediction_.width_m(n),
                    std::cos(tr[j].heading_rad), std::sin(tr[j].heading_rad), ehl, ehw};
    return BoxDistance(b, pe.x() - q.x_m, pe.y() - q.y_m);
  };
  for (int n = 0; n < prediction_.num_neighbors(); ++n) {
    // Moving traffic only: a swerve past a car stopped across the road is
    // left to the collision margins.
    if (prediction_.type(n) != NeighborType::kVehicle || !prediction_.follows_lane(n) ||
        prediction_.poses_of(n)[0].speed_mps < config_.lane_change_clearance_min_speed_mps)
      continue;
    const double d0 = dist(n, 0);
    for (int j = 1; j < num_samples; ++j) {
      const double d = dist(n, j);
      if (d < config_.lane_change_clearance_m && d < d0 - 0.05) return true;  // closing in
    }
  }
  return false;
}

int Planner::KeepFollowerGap(int chosen, int num_samples, bool changing) {
  // During a lane change (until centred in the target lane) the clearance
  // applies to every candidate: the change is still a choice.
  auto bad = [&](int c) {
    return CutsInFront(c, num_samples) ||
           (changing && TooCloseWhileEntering(candidates_.traj(c), num_samples));
  };
  if (!bad(chosen)) return chosen;
  CompleteEvaluation(num_samples);  // the alternatives need every candidate's cost
  int best = -1;
  double best_cost = std::numeric_limits<double>::infinity();
  for (int c = 0; c < candidates_.size(); ++c) {
    const CostTerms& t = costs_[static_cast<size_t>(c)];
    if (fates_[static_cast<size_t>(c)] != CandidateFate::kValid || t.total >= best_cost) continue;
    if (bad(c)) continue;
    best_cost = t.total;
    best = c;
  }
  if (best < 0) return chosen;  // nothing else is collision-free: safety first
  fates_[static_cast<size_t>(chosen)] = CandidateFate::kValid;
  fates_[static_cast<size_t>(best)] = CandidateFate::kChosen;
  return best;
}

bool Planner::EndsInSourceLane(int c, int num_samples) const {
  const dynamics::KinematicState& s = candidates_.traj(c)[num_samples - 1];
  int hint = lane_ref_.ego_index;
  double lat = 0.0;
  const int idx = lane_ref_.Locate(Vec2(s.x_m, s.y_m), &hint, &lat);
  const size_t k = static_cast<size_t>(idx + 1);
  return idx != 0 && lane_ref_.lanes[k] != kNone && !lane_ref_.wrong_lane[k];
}

bool Planner::PassesStop(int c, int num_samples, const TrafficRuleResult& rules) const {
  if (rules.stop_lane == kNone) return false;
  const dynamics::KinematicState& s = candidates_.traj(c)[num_samples - 1];
  const Vec2 front = checker_.ego().BoxCenter(s) + 0.5 * profile_.length_m * HeadingVector(s.heading_rad);
  const LanePosition lp = map_.Project(rules.stop_lane, front);
  return lp.s_m > rules.stop_s_m + config_.wrong_lane_stop_tolerance_m &&
         std::fabs(lp.lateral_m) < 0.5 * map_.lane(rules.stop_lane).width_m;
}

int Planner::PreferMerge(int chosen, int num_samples, const TrafficRuleResult& rules) {
  if (!lane_ref_.has_maneuver || EndsInSourceLane(chosen, num_samples)) return chosen;
  CompleteEvaluation(num_samples);  // the alternatives need every candidate's cost
  // The cheapest valid merge; failing that, the cheapest valid candidate that
  // stays short of the rule's stop point (the merge room is kept).
  int best = -1, best_short = -1;
  double best_cost = std::numeric_limits<double>::infinity(), best_short_cost = best_cost;
  for (int c = 0; c < candidates_.size(); ++c) {
    const CostTerms& t = costs_[static_cast<size_t>(c)];
    const CandidateFate f = fates_[static_cast<size_t>(c)];
    if ((f != CandidateFate::kValid && f != CandidateFate::kChosen) || t.offroad > 0.0) continue;
    if (t.lane_changed && t.total < best_cost && EndsInSourceLane(c, num_samples) &&
        !CutsInFront(c, num_samples)) {
      best_cost = t.total;
      best = c;
    } else if (t.total < best_short_cost && !PassesStop(c, num_samples, rules)) {
      best_short_cost = t.total;
      best_short = c;
    }
  }
  if (best < 0 && PassesStop(chosen, num_samples, rules)) best = best_short;
  if (best < 0 || best == chosen) return chosen;
  fates_[static_cast<size_t>(chosen)] = CandidateFate::kValid;
  fates_[static_cast<size_t>(best)] = CandidateFate::kChosen;
  return best;
}

void Planner::Emergency(const dynamics::KinematicState& ego, PlanResult* out) {
  // Lowest target speed S accepts at the current steering: the hardest brake.
  const double step = std::max(0.01, config_.emergency_speed_step_mps);
  double v = 0.0;
  while (v < ego.speed_mps && !profile_.Feasible(ego, v, ego.steer_rad, config_.horizon_s)) v += step;
  v = std::min(v, ego.speed_mps);
  out->emergency = true;
  out->target_speed_mps = v;
  out->target_steer_rad = ego.steer_rad;
  out->source = CandidateSource::kEmergency;
  out->cost = CostTerms{};
  out->horizon_used_s = 0.0;
  out->trajectory.resize(static_cast<size_t>(k_ + 1));
  Rollout(ego, v, ego.steer_rad, config_.sample_dt_s, k_, profile_, out->trajectory.data());
}

void Planner::FillTrace(const WorldSnapshot& snapshot, int chosen, int used_samples,
                        PlanResult* out) {
  (void)snapshot;
  (void)chosen;
  PlanTrace& tr = out->trace;
  out->has_trace = true;
  tr.guide = guide_;
  const int nc = candidates_.size();
  tr.candidates.resize(static_cast<size_t>(nc));
  for (int c = 0; c < nc; ++c) {
    const Candidate& cand = candidates_[c];
    CandidateTrace& ct = tr.candidates[static_cast<size_t>(c)];
    ct.speed_mps = cand.speed_mps;
    ct.steer_rad = cand.steer_rad;
    ct.source = cand.source;
    ct.fate = used_samples > 0 ? fates_[static_cast<size_t>(c)] : CandidateFate::kCollides;
    if (!cand.feasible) ct.fate = CandidateFate::kInfeasible;
    ct.hit_neighbor = cand.hit.collides() ? neighbors_[static_cast<size_t>(cand.hit.neighbor)].id : "";
    ct.hit_time_s = cand.hit.collides() ? cand.hit.sample * config_.sample_dt_s : -1.0;
    ct.cost = used_samples > 0 ? costs_[static_cast<size_t>(c)] : CostTerms{};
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
