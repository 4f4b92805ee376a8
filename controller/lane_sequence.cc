#include "controller/lane_sequence.h"

#include <cstddef>
#include <stdexcept>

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

double TrimTrackBehind(const RoadMap& map, const Vec2& p, std::vector<LaneId>* seq) {
  if (seq->empty()) throw std::invalid_argument("TrimTrackBehind: empty lane track");
  // Within a millimetre of the end counts as at the end (the projection of a
  // point beyond a polyline lands exactly on its last vertex).
  constexpr double kAtEndM = 1e-3;
  size_t i = 0;
  double s = map.Project((*seq)[0], p).s_m;
  while (i + 1 < seq->size() && s >= map.lane((*seq)[i]).center.length() - kAtEndM) {
    ++i;
    s = map.Project((*seq)[i], p).s_m;
  }
  seq->erase(seq->begin(), seq->begin() + static_cast<std::ptrdiff_t>(i));
  return s;
}

}  // namespace autonovi
