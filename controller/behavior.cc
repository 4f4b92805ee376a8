#include "controller/behavior.h"

#include <cmath>
#include <stdexcept>

namespace autonovi {

const char* ToString(BehaviorState s) {
  switch (s) {
    case BehaviorState::kLaneFollow: return "lane_follow";
    case BehaviorState::kTurnLeft: return "turn_left";
    case BehaviorState::kTurnRight: return "turn_right";
    case BehaviorState::kChangeLaneLeft: return "change_lane_left";
    case BehaviorState::kChangeLaneRight: return "change_lane_right";
    case BehaviorState::kStopping: return "stopping";
    case BehaviorState::kWaiting: return "waiting";
    case BehaviorState::kEmergency: return "emergency";
  }
  return "lane_follow";
}

BehaviorConfig BehaviorConfig::Defaults() {
  BehaviorConfig c;
  // Turns: steer close to the guiding arc, stay on the centre line, no lane change.
  c.turn.steer_range_rad = 0.12;
  c.turn.lateral_sample_scale = 0.4;
  c.turn.allow_lane_change = false;
  c.turn.weights.drift = 3.0;
  c.turn.weights.yawr = 0.5;  // yaw rate is expected in a turn
  c.turn.weights.lane = 3.0;
  // Lane change: the centre line of the old lane must not pull back, crossing is wanted.
  c.lane_change.lateral_sample_scale = 1.5;
  c.lane_change.weights.drift = 0.2;
  c.lane_change.weights.lane = 0.0;
  // Stopping / waiting: track v' (the stop speed) closely, little steering.
  c.stopping.steer_range_rad = 0.2;
  c.stopping.longitudinal_sample_scale = 1.5;
  c.stopping.weights.vel = 2.0;
  c.stopping.weights.prog = 0.2;
  // Wrong-lane stop: like stopping, but crossing into the maneuver's lane is wanted.
  c.wrong_lane = c.stopping;
  c.wrong_lane.steer_range_rad = 0.35;
  c.wrong_lane.lateral_sample_scale = 1.5;
  c.wrong_lane.weights.lane = 0.25;
  c.wrong_lane.weights.mdist = 4.0;
  c.wrong_lane.weights.vel = 0.5;  // v' (the hold point) is soft here: a merge runs faster
  c.waiting.steer_range_rad = 0.1;
  c.waiting.allow_lane_change = false;
  c.waiting.weights.vel = 2.0;
  c.waiting.weights.prog = 0.0;
  // Emergency: the planner brakes as hard as S allows; keep collision-relevant terms only.
  c.emergency.brake_max = true;
  c.emergency.longitudinal_sample_scale = 2.0;
  c.emergency.lateral_sample_scale = 2.0;
  c.emergency.weights.vel = 0.0;
  c.emergency.weights.prog = 0.0;
  c.emergency.weights.accel = 0.1;
  c.emergency.weights.prox = 3.0;
  return c;
}

const BehaviorParams& ParamsFor(const BehaviorConfig& config, BehaviorState s) {
  switch (s) {
    case BehaviorState::kLaneFollow: return config.lane_follow;
    case BehaviorState::kTurnLeft:
    case BehaviorState::kTurnRight: return config.turn;
    case BehaviorState::kChangeLaneLeft:
    case BehaviorState::kChangeLaneRight: return config.lane_change;
    case BehaviorState::kStopping: return config.stopping;
    case BehaviorState::kWaiting: return config.waiting;
    case BehaviorState::kEmergency: return config.emergency;
  }
  return config.lane_follow;
}

namespace {

struct Decision {
  BehaviorState state;
  const char* reason;
};

bool IsLaneChange(BehaviorState s) {
  return s == BehaviorState::kChangeLaneLeft || s == BehaviorState::kChangeLaneRight;
}

// Inside the junction of a turn (left, right, turnaround) no lane change may
// start or continue; straight through a junction (a multi-lane internal edge)
// it may, e.g. to swerve around a car stopped just past the junction.
// Lane changes inside a junction: only with no turn (or merge) maneuver
// reported; a new one only after junction_lane_change_settle_s of lane following (a turn that just ended, or a route lost
// inside a turn, does not count as driving straight through).
bool JunctionLaneChangeOk(const BehaviorConfig& c, const BehaviorInputs& in, const BehaviorMemory& m) {
  if (!in.in_junction) return true;
  if (in.has_maneuver && in.maneuver != ManeuverKind::kStraight) return false;
  if (IsLaneChange(m.state)) return true;  // a change begun before the junction goes on
  if (m.state != BehaviorState::kLaneFollow) return false;
  return in.time_s - m.entered_time_s >= c.junction_lane_change_settle_s;
}

// The states that do not depend on a lane change in progress (rules 3-5 of
// the header, in priority order).
Decision RuleAndRouteState(const BehaviorConfig& c, const BehaviorInputs& in) {
  const bool stopped = std::abs(in.speed_mps) < c.stopped_speed_mps;
  if (in.must_stop && in.wrong_lane && !in.hold)
    return {BehaviorState::kStopping, "wrong lane for the next maneuver: stop short, change lanes"};
  if ((in.must_stop || in.hold) && stopped) return {BehaviorState::kWaiting, "held by traffic rules, stopped"};
  if (in.must_stop) return {BehaviorState::kStopping, "stop point ahead"};
  if (in.has_maneuver && (in.in_junction || in.distance_to_maneuver_m <= c.turn_trigger_distance_m)) {
    if (in.maneuver == ManeuverKind::kLeft || in.maneuver == ManeuverKind::kTurnaround)
      return {BehaviorState::kTurnLeft, "route: left turn maneuver"};
    if (in.maneuver == ManeuverKind::kRight) return {BehaviorState::kTurnRight, "route: right turn maneuver"};
  }
  return {BehaviorState::kLaneFollow, "lane following"};
}

// A lane change in progress: finished, aborted or continuing.
bool ContinueLaneChange(const BehaviorConfig& c, const BehaviorInputs& in, const BehaviorMemory& m,
                        const char** reason) {
  if (in.time_s - m.entered_time_s > c.lane_change_timeout_s) {
    *reason = "lane change timed out";
    return false;
  }
  if (in.ego_lane == m.lane_change_target) {
    const bool centred = std::abs(in.lateral_offset_m) <= c.lane_centered_tolerance_m &&
                         std::abs(in.heading_error_rad) <= c.lane_centered_heading_tol_rad;
    if (centred) {
      *reason = "lane change done: centred in the target lane";
      return false;
    }
    return true;
  }
  if (in.ego_lane == m.lane_change_origin) {
    if (!in.chose_to_stay) return true;
    *reason = "lane change abandoned: the chosen candidate stays in the origin lane";
    return false;
  }
  // Straight through a junction the lane ids change under the ego; the change
  // goes on (until the timeout) and ends on the lanes after it.
  if (in.in_junction && JunctionLaneChangeOk(c, in, m)) return true;
  *reason = "lane change aborted: ego on another lane";
  return false;
}

void CheckInputs(const BehaviorInputs& in) {
  if (!std::isfinite(in.time_s) || !std::isfinite(in.speed_mps) || !std::isfinite(in.lateral_offset_m) ||
      !std::isfinite(in.heading_error_rad) || std::isnan(in.distance_to_maneuver_m)) {
    throw std::invalid_argument("behavior: non-finite input");
  }
}

}  // namespace

BehaviorResult StepBehavior(const BehaviorConfig& config, const BehaviorInputs& in, BehaviorMemory& memory) {
  CheckInputs(in);
  Decision d{memory.state, "unchanged"};
  const char* end_reason = nullptr;
  if (in.no_feasible_candidate) {
    d = {BehaviorState::kEmergency, "no collision-free candidate"};
  } else if (IsLaneChange(memory.state) && ContinueLaneChange(config, in, memory, &end_reason)) {
    d = {memory.state, "lane change in progress"};
  } else if (in.lane_change != LaneChangeDirection::kNoChange && in.lane_change_target != kNone &&
             JunctionLaneChangeOk(config, in, memory)) {
    const bool left = in.lane_change == LaneChangeDirection::kLeft;
    d = {left ? BehaviorState::kChangeLaneLeft : BehaviorState::kChangeLaneRight,
         "chosen candidate crosses a lane boundary"};
    if (!IsLaneChange(memory.state) || memory.lane_change_target != in.lane_change_target) {
      memory.lane_change_origin = in.ego_lane;
      memory.lane_change_target = in.lane_change_target;
      memory.entered_time_s = in.time_s;
    }
  } else {
    d = RuleAndRouteState(config, in);
    if (end_reason != nullptr && d.state == BehaviorState::kLaneFollow) d.reason = end_reason;
  }
  BehaviorResult r;
  r.changed = d.state != memory.state;
  if (r.changed) {
    if (!IsLaneChange(d.state)) {
      memory.lane_change_origin = kNone;
      memory.lane_change_target = kNone;
    }
    if (!(IsLaneChange(d.state) && IsLaneChange(memory.state))) memory.entered_time_s = in.time_s;
    memory.state = d.state;
    ++memory.transitions;
    memory.reason = d.reason;
  }
  r.state = memory.state;
  r.params = ParamsFor(config, memory.state);
  if (memory.state == BehaviorState::kStopping && in.wrong_lane && !in.hold) r.params = config.wrong_lane;
  r.reason = d.reason;
  return r;
}

LaneChangeDirection CandidateLaneChange(const RoadMap& map, LaneId ego_lane, const std::vector<Vec2>& trajectory,
                                        LaneId* target, const std::string& vclass) {
  if (target != nullptr) *target = kNone;
  // Internal lanes count too: a straight internal edge has neighbour lanes
  // (LeftLane / RightLane); on a single-lane internal edge the target is kNone.
  if (ego_lane == kNone) return LaneChangeDirection::kNoChange;
  const Lane& ln = map.lane(ego_lane);
  const double half = 0.5 * ln.width_m;
  const double len = map.lane_length(ego_lane);
  // Only a crossing from inside the lane counts: a trajectory that starts
  // beyond a boundary (SUMO assigns the lane by the front bumper, so the
  // centre may still be over the line at the end of a lane change) is
  // finishing the change onto ego_lane, not starting one.
  bool inside = false;
  for (const Vec2& p : trajectory) {
    LanePosition lp = map.Project(ego_lane, p);
    if (lp.s_m >= len - 1e-9 || lp.s_m <= 1e-9) {
      // Beyond an end of the lane: perpendicular offset from the extended end segment.
      const double s_end = lp.s_m <= 1e-9 ? 0.0 : len;
      lp.lateral_m = Cross(HeadingVector(map.HeadingOnLane(ego_lane, s_end)),
                           p - map.PointOnLane(ego_lane, s_end));
    }
    if (std::abs(lp.lateral_m) <= half) {
      inside = true;
      continue;
    }
    if (!inside) continue;
    const bool left = lp.lateral_m > 0.0;
    if (target != nullptr) *target = left ? map.LeftLane(ego_lane, vclass) : map.RightLane(ego_lane, vclass);
    return left ? LaneChangeDirection::kLeft : LaneChangeDirection::kRight;
  }
  return LaneChangeDirection::kNoChange;
}

}  // namespace autonovi
