#include "controller/stop_point.h"

#include <algorithm>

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

StopPoint MakeStop(const RoadMap& map, LaneId lane, double s_m, double distance_m,
                   double horizon_s, RuleReason reason) {
  StopPoint p;
  p.lane = lane;
  p.s_m = s_m;
  p.wall_s_m = s_m;
  p.distance_m = distance_m;
  p.speed_cap_mps = std::max(distance_m, 0.0) / horizon_s;
  p.reason = reason;
  if (lane != kNone) p.point = map.PointOnLane(lane, std::min(s_m, map.lane_length(lane)));
  return p;
}

}  // namespace autonovi
