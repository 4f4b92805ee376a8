// The lanes the ego drives along (paper, "Route Planning": the guiding path
// follows the route's lanes; without a route the current lane is followed).
#pragma once

#include <string>
#include <vector>

#include "controller/road_map.h"
#include "controller/world_snapshot.h"
#include "dynamics/profile.h"

namespace autonovi {

// The ego's lane: the snapshot's when it is a lane of the map, else the lane
// at the ego's position and heading (within 10 m, internal lanes included);
// kNone when off every lane.
LaneId LocateEgoLane(const RoadMap& map, const WorldSnapshot& snapshot,
                     const dynamics::KinematicState& ego, const std::string& vclass);

// `lane` and its continuation ahead_m beyond s_m: straight (else first)
// successors through their internal lanes. Reuses `seq`'s storage.
void FollowLane(const RoadMap& map, LaneId lane, double s_m, double ahead_m, std::vector<LaneId>* seq);

// The part of a lane track alongside p: drops the leading lanes that p is
// past the end of (p projects onto their last point) and returns the
// arc-length of p's projection on the first lane kept. A lane-change target
// the ego has passed, because the ego entered the junction after it, goes on
// as that lane's own connection: the lane alongside the ego is the one to
// steer for, not the end of the lane behind it.
double TrimTrackBehind(const RoadMap& map, const Vec2& p, std::vector<LaneId>* seq);

}  // namespace autonovi
