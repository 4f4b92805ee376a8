#include "controller/stop_point.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace autonovi {

const char* ToString(RuleReason r) {
  switch (r) {
    case RuleReason::kNoRule: return "none";
    case RuleReason::kRedLight: return "red_light";
    case RuleReason::kYellowStop: return "yellow_stop";
    case RuleReason::kYellowGo: return "yellow_go";
    case RuleReason::kGreen: return "green";
    case RuleReason::kStopSign: return "stop_sign";
    case RuleReason::kAllWayStop: return "all_way_stop";
    case RuleReason::kYield: return "yield";
    case RuleReason::kWrongLane: return "wrong_lane";
    case RuleReason::kPedestrian: return "pedestrian";
    case RuleReason::kBlocked: return "blocked";
  }
  return "none";
}

const StopPoint* Arbitrate(const StopList& stops) {
  const StopPoint* best = nullptr;
  for (const StopPoint& p : stops) {
    if (best == nullptr || p.speed_cap_mps < best->speed_cap_mps ||
        (p.speed_cap_mps == best->speed_cap_mps && p.distance_m < best->distance_m)) {
      best = &p;
    }
  }
  return best;
}

double BrakingCurve::SpeedWithin(double distance_m) const {
  if (!(decel_mps2 > 0.0) || !(reaction_s >= 0.0) || !std::isfinite(distance_m)) {
    throw std::invalid_argument("stop_point: the braking curve needs a finite distance, b > 0 and t_r >= 0");
  }
  if (!(distance_m > 0.0)) return 0.0;
  const double b = decel_mps2, t = reaction_s;
  return b * (std::sqrt(t * t + 2.0 * distance_m / b) - t);
}

double RestDistance(const RoadMap& map, const StopPoint* stop, const Vec2& front,
                    double clearance_m) {
  if (stop == nullptr) return std::numeric_limits<double>::infinity();
  if (stop->occupant == StopOccupant::kObject || stop->lane == kNone) return stop->distance_m;
  const double s = std::min(stop->wall_s_m, map.lane_length(stop->lane));
  const Vec2 face = map.PointOnLane(stop->lane, s);
  const double h = map.HeadingOnLane(stop->lane, s);
  const double ahead = (face - front).dot(Vec2(std::cos(h), std::sin(h)));
  return std::min(stop->distance_m, ahead - clearance_m);
}

StopPoint MakeStop(const RoadMap& map, LaneId lane, double s_m, double distance_m,
                   const BrakingCurve& braking, RuleReason reason) {
  StopPoint p;
  p.lane = lane;
  p.s_m = s_m;
  p.wall_s_m = s_m;
  p.distance_m = distance_m;
  p.speed_cap_mps = braking.SpeedWithin(distance_m);
  p.reason = reason;
  if (lane != kNone) p.point = map.PointOnLane(lane, std::min(s_m, map.lane_length(lane)));
  return p;
}

}  // namespace autonovi
