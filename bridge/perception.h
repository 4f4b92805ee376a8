// Perception: turns one step's raw SUMO read-out (bridge/sumo_backend.h) into
// the planner's WorldSnapshot (controller/world_snapshot.h). Paper, section
// "Sensing and Perception": each neighbour n is X_n = {p_n, v_n, l_n, vdot_n,
// thetadot_n}, type T_n and shape O_n. No SUMO header here; unit-testable
// with hand-made RawStep values.
//
// Conversions (SUMO -> project):
//   heading = pi/2 - deg2rad(angle)      (SUMO angle: degrees clockwise from north)
//   centre  = front - (length/2) * (cos heading, sin heading)
//   velocity = speed * (cos heading, sin heading)   (lateral speed ignored)
//   yaw rate = wrap(heading_k - heading_{k-1}) / (t_k - t_{k-1}), 0 the first
//              time an id is seen (SUMO reports none)
//   persons: accel = (v_k - v_{k-1}) / (t_k - t_{k-1}) (SUMO reports none)
//
// Types T_n (from SUMO's vClass and vType id):
//   person                                   -> kPedestrian
//   vClass "bicycle"                         -> kCyclist
//   vClass "ignoring", or a vType id starting with "obstruction", "obstacle"
//   or "parked" (e.g. a stopped box placed by a scenario)  -> kObstruction
//   anything else                            -> kVehicle
//   Persons riding in a vehicle are dropped (the vehicle is reported).
//
// Sensing radius: SUMO's context subscription returns a superset; a neighbour
// is kept when the distance between its box and the ego's box is
// <= sensing_radius_m (BoxDistance, so 0 when touching).
#pragma once

#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "bridge/sumo_backend.h"
#include "controller/road_map.h"
#include "controller/world_snapshot.h"

namespace autonovi::bridge {

// heading (rad, CCW from +x, wrapped to (-pi, pi]) from SUMO's angle.
double HeadingFromSumoAngle(double angle_deg);
// SUMO angle in [0, 360) from a heading.
double SumoAngleFromHeading(double heading_rad);
Vec2 FrontToCenter(const Vec2& front, double heading_rad, double length_m);
Vec2 CenterToFront(const Vec2& center, double heading_rad, double length_m);

NeighborType ClassifyActor(bool is_person, const std::string& vclass, const std::string& type_id);

struct PerceptionConfig {
  double sensing_radius_m = 100.0;
  double road_mu = 1.0;  // copied into WorldSnapshot::mu
};

// Next signal on the route from SUMO's getNextTLS (first entry): state of the
// ego's link, time to the light's next switch (nextSwitch - now), distance from
// the ego's front to the stop line, and the lane ending at that stop line.
std::optional<SignalAhead> SignalFromRaw(const RoadMap& map, const RawStep& raw);

// Next junction on the route. On a normal lane: the junction at its end,
// distance = lane length - arc length of the ego's front, connection = the one
// from the ego's lane to the next route edge (kNone if that lane does not lead
// there). On an internal lane (inside a junction): that junction, distance 0,
// connection = the one whose via chain holds the lane. ego_has_priority: for a
// signalised link, the light shows 'G' for it; otherwise the link state is 'M'
// (major) or 'O' (uncontrolled); false when the connection is unknown.
std::optional<JunctionAhead> FindJunctionAhead(const RoadMap& map,
                                               const std::vector<std::string>& route,
                                               LaneId ego_lane, const Vec2& ego_front,
                                               const RawStep& raw);

class Perception {
 public:
  Perception(const RoadMap& map, PerceptionConfig cfg);

  // Builds the snapshot for raw.time_s. The ego's box uses its SUMO-reported
  // front position and the given footprint; route = the project's route.
  WorldSnapshot Build(const RawStep& raw, double step_s, double ego_length_m, double ego_width_m,
                      const std::vector<std::string>& route);

  const PerceptionConfig& config() const { return cfg_; }

 private:
  struct Track {
    double time_s;
    double heading_rad;
    double speed_mps;
  };
  EgoObservation MakeEgo(const RawStep& raw, double length_m, double width_m);
  Neighbor MakeNeighbor(const RawActor& a, double time_s);
  // Finite differences against the previous observation of `id`.
  void Differentiate(const std::string& id, double time_s, double heading, double speed,
                     double* yaw_rate, double* accel);

  const RoadMap& map_;
  PerceptionConfig cfg_;
  std::unordered_map<std::string, Track> tracks_;       // previous step, by id
  std::unordered_map<std::string, Track> next_tracks_;  // being filled this step
};

}  // namespace autonovi::bridge
