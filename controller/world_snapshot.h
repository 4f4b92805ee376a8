// What perception hands the planner each step: plain value types, filled by
// bridge/perception from SUMO subscriptions (paper, section "Sensing and
// Perception"). All poses follow the conventions in controller/geometry.h.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "controller/geometry.h"
#include "controller/road_map.h"

namespace autonovi {

// The paper's neighbour types T_n.
enum class NeighborType { kVehicle, kCyclist, kPedestrian, kObstruction };
const char* ToString(NeighborType t);

// X_n = {p_n, v_n, l_n, vdot_n, thetadot_n} plus shape O_n.
struct Neighbor {
  std::string id;
  NeighborType type = NeighborType::kVehicle;
  OrientedBox box;                 // centre, heading, length, width
  Vec2 velocity = Vec2::Zero();    // m/s, world frame
  double speed_mps = 0.0;
  double accel_mps2 = 0.0;         // along heading
  double yaw_rate_radps = 0.0;
  LaneId lane = kNone;             // lane in the project's RoadMap, kNone if off-lane
  std::string sumo_lane;           // SUMO lane id ("" for off-lane actors)
  double lane_s_m = 0.0;           // arc length on that lane (box centre)
};

// SUMO link state as seen by the ego.
enum class SignalState { kRed, kYellow, kGreenPriority, kGreenMinor, kRedYellow, kOff, kOffBlinking };
const char* ToString(SignalState s);
// From SUMO's state character (r, y, G, g, u, o, O, s).
SignalState ParseSignalState(char c);

// Next traffic signal on the ego's route.
struct SignalAhead {
  std::string tls_id;
  int link_index = -1;
  SignalState state = SignalState::kOff;
  double time_to_switch_s = 0.0;  // until the light's next phase change
  double distance_m = 0.0;        // along the route from the ego's front to the stop line
  LaneId lane = kNone;            // lane that ends at the stop line
  std::string program_state;      // the light's whole state string (one char per link index)
};

// Next junction on the ego's route.
struct JunctionAhead {
  JunctionId junction = kNone;
  std::string sumo_id;
  JunctionType type = JunctionType::kOther;
  double distance_m = 0.0;     // along the route from the ego's front to the stop line
  LaneId approach_lane = kNone;
  ConnectionId connection = kNone;  // the route's connection through it, if known
  bool ego_has_priority = true;     // link state 'M' (major) vs minor / stop
};

struct EgoObservation {
  OrientedBox box;
  double speed_mps = 0.0;
  double accel_mps2 = 0.0;
  double yaw_rate_radps = 0.0;
  LaneId lane = kNone;
  double lane_s_m = 0.0;
};

struct WorldSnapshot {
  double time_s = 0.0;
  double step_s = 0.05;
  double mu = 1.0;  // road friction from "sensors" (scenario setting)
  EgoObservation ego;
  std::vector<Neighbor> neighbors;  // within the sensing radius, box-to-ego filtered
  std::optional<SignalAhead> signal;
  std::optional<JunctionAhead> junction;
};

}  // namespace autonovi
