#include "controller/lane_sequence.h"

namespace autonovi {

LaneId LocateEgoLane(const RoadMap& map, const WorldSnapshot& snapshot,
                     const dynamics::KinematicState& ego, const std::string& vclass) {
  const LaneId l = snapshot.ego.lane;
  if (l >= 0 && static_cast<size_t>(l) < map.lanes().size() && !map.lane(l).center.empty()) return l;
  // 10 m: a lane width and a half either side of a centre line that SUMO did
  // not map the ego onto (between lanes, at a junction's edge).
  const auto at = map.LaneAt(Vec2(ego.x_m, ego.y_m), ego.heading_rad, vclass, true, 10.0);
  return at ? at->lane : kNone;
}

void FollowLane(const RoadMap& map, LaneId lane, double s_m, double ahead_m, std::vector<LaneId>* seq) {
  seq->clear();
  seq->push_back(lane);
  double covered = map.lane_length(lane) - s_m;
  for (int guard = 0; covered < ahead_m && guard < 32; ++guard) {
    const Lane& last = map.lane(seq->back());
    if (last.outgoing.empty()) break;
    ConnectionId pick = last.outgoing.front();
    for (ConnectionId c : last.outgoing) {
      if (map.connection(c).dir == TurnDirection::kStraight) pick = c;
    }
    const Connection& c = map.connection(pick);
    LaneId cur = c.via_lane;
    for (int g = 0; cur != kNone && map.lane(cur).internal && g < 16; ++g) {
      seq->push_back(cur);
      covered += map.lane_length(cur);
      const Lane& il = map.lane(cur);
      if (il.outgoing.empty()) break;
      const Connection& oc = map.connection(il.outgoing.front());
      cur = oc.via_lane != kNone ? oc.via_lane : oc.to_lane;
    }
    if (seq->back() != c.to_lane) {
      seq->push_back(c.to_lane);
      covered += map.lane_length(c.to_lane);
    }
  }
}

}  // namespace autonovi
