// Shared fixtures for the planner-stage tests: the checked-in hatchback
// profile, a curved single-lane road and neighbour / ego builders.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "controller/road_map.h"
#include "controller/world_snapshot.h"
#include "dynamics/profile.h"
#include "tests/controller/test_maps.h"

namespace autonovi::testing {

inline dynamics::DynamicsProfile TestProfile(double mu = 1.0) {
  return dynamics::ProfileFor("hatchback", mu, std::string(AUTONOVI_DATA_DIR) + "/dynamics/profiles");
}

// One lane of a counter-clockwise circular road of curb radius `radius_m`
// (lane centre at radius - 1.6 m) from angle -pi/2 over `sweep_rad`,
// centred at the origin; then a straight edge continuing tangentially.
inline RoadMap MakeCurvedRoad(double radius_m = 60.0, double sweep_rad = kPi / 2,
                              double speed_limit_mps = 20.0) {
  MapBuilder b;
  const JunctionId s = b.AddJunction("s", Vec2(0, -radius_m), JunctionType::kDeadEnd);
  const double a1 = -kPi / 2 + sweep_rad;
  const Vec2 end(radius_m * std::cos(a1), radius_m * std::sin(a1));
  const JunctionId j = b.AddJunction("J", end, JunctionType::kPriority);
  const JunctionId e = b.AddJunction("e", end, JunctionType::kDeadEnd);
  std::vector<Vec2> curb;
  const int n = 90;
  for (int k = 0; k <= n; ++k) {
    const double a = -kPi / 2 + sweep_rad * k / n;
    curb.emplace_back(radius_m * std::cos(a), radius_m * std::sin(a));
  }
  b.AddRoad("curve", s, j, curb, 1, speed_limit_mps);
  const Vec2 t(-std::sin(a1), std::cos(a1));  // tangent at the end
  b.AddRoad("next", j, e, {end + 2.0 * t, end + 102.0 * t}, 1, speed_limit_mps);
  b.Connect(b.FindLane("curve", 0), b.FindLane("next", 0), TurnDirection::kStraight);
  return b.Build();
}

inline Neighbor MakeNeighbor(const std::string& id, NeighborType type, const Vec2& c, double heading,
                             double speed, double length = 4.5, double width = 1.8,
                             LaneId lane = kNone) {
  Neighbor n;
  n.id = id;
  n.type = type;
  n.box.center = c;
  n.box.heading_rad = heading;
  n.box.length_m = length;
  n.box.width_m = width;
  n.speed_mps = speed;
  n.velocity = speed * HeadingVector(heading);
  n.lane = lane;
  return n;
}

inline dynamics::KinematicState MakeEgo(double x, double y, double heading, double speed) {
  dynamics::KinematicState s;
  s.x_m = x;
  s.y_m = y;
  s.heading_rad = heading;
  s.speed_mps = speed;
  return s;
}

}  // namespace autonovi::testing
