// What the collision check sees (paper, "Collision Avoidance" and "Traffic
// Rules"): the tracked neighbours, plus
//   * the binding stop point's virtual obstruction: while a stop point with
//     nothing physical at it (StopOccupant::kLine) lies ahead, a static box
//     wall_depth_m deep across its lane at StopPoint::wall_s_m, so the
//     collision check itself keeps the ego behind the line (no proximity
//     cost: it is no road user);
//   * hesitation copies: a walking pedestrian, or (hesitate_crossing_vehicles)
//     a vehicle predicted free moving across the ego's heading (|sin| of the
//     angle between its velocity and the ego heading >=
//     sin(crossing_min_angle_rad)), may slow or stop anywhere on its
//     straight path; besides the constant-velocity prediction it is also
//     predicted at each fraction f of its velocity (f = 0: standing where it
//     is), so the ego does not plan to pass through the stretch it has yet to
//     clear (paper, "Jaywalking Pedestrian": the ego waits until the
//     pedestrian has moved considerably). Copies add no proximity cost and
//     apply from min_speed_mps on (below it the road user already stands).
#pragma once

#include <vector>

#include "controller/prediction.h"
#include "controller/road_map.h"
#include "controller/stop_point.h"
#include "controller/world_snapshot.h"

namespace autonovi {

constexpr const char* kStopWallId = "__stop_line__";

struct WorldModelConfig {
  bool stop_wall = true;
  double wall_depth_m = 0.5;  // thin: only its near face matters
  std::vector<double> hesitation_speed_fractions{0.0, 0.5};
  double hesitation_min_speed_mps = 0.3;
  double crossing_min_angle_rad = 0.7853981633974483;  // 45 degrees
  // Off: a vehicle pulling out is handled by the blocker stop
  // (controller/stop_sources.h), which anticipates where it may stop.
  bool hesitate_crossing_vehicles = false;
};

// Appends the hesitation copies and the stop wall to `neighbors` (the
// tracked ones); `no_proximity` gets one flag per neighbour (1: no proximity
// cost).
void AddVirtualObstacles(const RoadMap& map, const WorldModelConfig& config,
                         const PredictionConfig& prediction, double ego_heading_rad,
                         const StopPoint* stop, std::vector<Neighbor>* neighbors,
                         std::vector<char>* no_proximity);

}  // namespace autonovi
