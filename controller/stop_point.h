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
// d metres ahead caps v' at d / tau (paper, "Traffic Rules": "v' is set to
// the speed that will reach the stopping point at tau seconds"), so the
// binding point is the one asking the lowest speed cap; on a tie the nearer
// one (it is reached first), then the one proposed first.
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
// capped at d / tau (d clamped at 0), with the virtual obstruction at s_m.
StopPoint MakeStop(const RoadMap& map, LaneId lane, double s_m, double distance_m,
                   double horizon_s, RuleReason reason);

}  // namespace autonovi
