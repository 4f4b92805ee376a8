// Stops, one way. Every reason the ego must stop short of a point ahead (a
// red light, a stop sign, an all-way stop, giving way at a junction, the end
// of a lane that does not lead on, a pedestrian crossing, a vehicle standing
// across the lane) is proposed by its stop source as one StopPoint; the
// arbiter (Arbitrate) picks the binding one, and the planner's later stages
// (behaviour FSM, guiding path, world model, sampling, selection) read only
// the binding point's fields, never its reason, which is for the log and the
// trace.
//
// The rule that binds: every proposed point must be respected, and a point
// d metres ahead caps v' at the braking curve (BrakingCurve): the speed from
// which a driver who holds it for one planning step and then brakes at the
// comfortable b (TrafficRuleConfig::stop_decel_mps2) comes to rest within d.
// The binding point is the one asking the lowest speed cap; on a tie the
// nearer one (it is reached first), then the one proposed first.
// The paper caps v' at d / tau ("the speed that will reach the stopping point
// at tau seconds"). Applied at every update that is v = d / tau, so d decays
// as exp(-t / tau) and the ego never arrives: from 3 m/s the full stop a stop
// sign asks (0.1 m/s) took tau ln 30, about 10 s, at every stop sign of the
// city. On the braking curve the ego decelerates at b and stops at the point
// in about v / b (traffic_rules_test RedStopsBeforeTheLineOnTheBrakingCurve).
#pragma once

#include <array>
#include <cstdint>
#include <limits>

#include "controller/geometry.h"
#include "controller/road_map.h"

namespace autonovi {

// Why a stop point exists: for the log and the trace only.
enum class RuleReason {
  kNoRule,
  kRedLight,
  kYellowStop,
  kYellowGo,      // yellow, cannot stop comfortably: proceed (no cap)
  kGreen,
  kStopSign,
  kAllWayStop,
  kYield,
  kWrongLane,     // on a lane without a connection onto the route's next edge
  kPedestrian,    // a pedestrian crossing the ego's lane ahead
  kBlocked,       // a vehicle standing across the ego's lane ahead
};
const char* ToString(RuleReason r);

// What stands at the stop point, as the collision check sees it.
enum class StopOccupant : std::uint8_t {
  kLine,    // nothing physical (a stop line, a lane end, the edge of a crossing):
            // a virtual obstruction across the lane stands at wall_s_m
  kObject,  // a real obstacle (a vehicle across the lane) that the collision
            // check already sees: no virtual obstruction (one short of it
            // would leave no room to swerve when it stops close ahead)
};

// What releases the stop.
enum class StopRelease : std::uint8_t {
  kSourceClears,  // the source stops proposing it (a light turns green, the
                  // pedestrian or vehicle leaves the lane)
  kGap,           // the ego has stopped (if required) and accepts a gap in the
                  // conflicting traffic (stop sign, yield, all-way turn)
  kLaneChange,    // the ego leaves the lane (the end of a lane that does not
                  // lead on): lane changes stay open while it binds
};

struct StopPoint {
  LaneId lane = kNone;   // lane holding the point
  double s_m = 0.0;      // its arc length on that lane (where the front bumper stops)
  Vec2 point = Vec2::Zero();
  double distance_m = std::numeric_limits<double>::infinity();  // ego front to it (< 0: past it)
  double speed_cap_mps = std::numeric_limits<double>::infinity();  // cap on v' it imposes
  bool hold = false;     // the ego stands at it (cap 0) until released
  StopOccupant occupant = StopOccupant::kLine;
  double wall_s_m = 0.0;  // kLine: arc length on `lane` of the virtual obstruction (>= s_m)
  StopRelease release = StopRelease::kSourceClears;
  // Candidates may be this fast even when v' (the cap) is lower: the stop is
  // left sideways (kLaneChange), so the cap is a target for staying, not a
  // limit for leaving. 0: no such allowance.
  double leave_speed_mps = 0.0;
  RuleReason reason = RuleReason::kNoRule;  // for the log only

  // Distance from the ego front to the virtual obstruction.
  double WallDistance() const { return distance_m + (wall_s_m - s_m); }
};

// The braking curve: the speed v from which holding v for the reaction time
// t_r (the command stands until the next planning update) and then braking
// at b comes to rest within d,
//   v t_r + v^2 / (2 b) = d,  v = b (sqrt(t_r^2 + 2 d / b) - t_r)  (0 for d <= 0).
// With t_r one update, a speed on it applied until the next update never
// passes the point (it covers v t_r <= d); near the point v ~ d / t_r, so the
// last metres close at the update rate, not at tau.
struct BrakingCurve {
  double decel_mps2 = 2.5;  // b
  double reaction_s = 0.1;  // t_r: the planning step
  // Throws std::invalid_argument unless d is finite, b > 0 and t_r >= 0.
  double SpeedWithin(double distance_m) const;
  // The speed for the step after one at v with `remaining_m` left to the
  // rest point: SpeedWithin of what is left once the half of this step's
  // trapezoid that v commits (v dt / 2) is taken off, so stepping at it and
  // summing the distance by trapezoids never passes the point.
  double NextSpeed(double remaining_m, double v_mps, double dt_s) const {
    return SpeedWithin(remaining_m - 0.5 * v_mps * dt_s);
  }
};

// A small fixed-capacity list of proposals (no allocation per update).
class StopList {
 public:
  static constexpr int kCapacity = 8;
  void clear() { n_ = 0; }
  // Drops the proposal when full (cannot happen with the planner's sources,
  // which propose at most one each).
  void push_back(const StopPoint& p) {
    if (n_ < kCapacity) items_[static_cast<size_t>(n_++)] = p;
  }
  StopPoint& back_mut() { return items_[static_cast<size_t>(n_ > 0 ? n_ - 1 : 0)]; }
  int size() const { return n_; }
  bool empty() const { return n_ == 0; }
  const StopPoint& operator[](int i) const { return items_[static_cast<size_t>(i)]; }
  const StopPoint* begin() const { return items_.data(); }
  const StopPoint* end() const { return items_.data() + n_; }

 private:
  std::array<StopPoint, kCapacity> items_{};
  int n_ = 0;
};

// The binding stop point of `stops` (see the header), nullptr when empty.
const StopPoint* Arbitrate(const StopList& stops);

// A stop at arc length s_m on `lane`, distance_m ahead of the ego front,
// capped by the braking curve at d, with the virtual obstruction at s_m.
StopPoint MakeStop(const RoadMap& map, LaneId lane, double s_m, double distance_m,
                   const BrakingCurve& braking, RuleReason reason);
// Where the ego must be at rest for `stop` (nullptr: +inf), from its front
// bumper at `front` heading along `heading_rad`: the stop point, and for a
// line stop no farther than its virtual obstruction less clearance_m (what
// the collision check keeps clear of an obstruction:
// CollisionConfig::safety_margin_m). The obstruction's distance is measured
// from the planner's own pose, along the lane's heading there, not taken from
// distance_m: the sensed arc length of the front may differ from it by the
// simulator's rounding of the pose.
double RestDistance(const RoadMap& map, const StopPoint* stop, const Vec2& front,
                    double clearance_m);

}  // namespace autonovi
