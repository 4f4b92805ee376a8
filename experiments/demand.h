// Background demand generated from a density (issue 6: "density is a real
// knob of the demand"), written as a SUMO route file.
//
// Model (per drivable lane, i.e. a normal lane that allows "passenger"):
//   * initial vehicles: n = rho * L / 1000 vehicles (rho in veh/km/lane, L the
//     lane length in m; stochastic rounding), evenly spaced with seeded jitter,
//     departing at begin_s, so the density holds from the first step;
//   * entry flow on every lane nothing leads into (the network's sources):
//     q = rho * v * 3.6 veh/h (fundamental relation q = rho * v with rho in
//     veh/km and v the lane speed limit in km/h), one vehicle every 3600/q s
//     with a seeded phase, from begin_s to end_s;
//   * every vehicle follows a random walk over the edge graph (no U-turn
//     unless it is the only way on) long enough to last until end_s, or until
//     the network ends (then it leaves).
// Pedestrians (only where the network has sidewalks: lanes that allow
// "pedestrian" but not "passenger") and cyclists (vClass bicycle on lanes that
// allow it) are generated at a rate per hour for the whole network: evenly
// spaced departures from begin_s to end_s with seeded jitter, plus the steady
// state population rate * trip_duration already on the road at begin_s.
//
// Everything is drawn from one std::mt19937_64 seeded with DemandSpec::seed:
// the same map, spec and seed give the same file byte for byte. Departures are
// written sorted by time (SUMO requires sorted route files).
#pragma once

#include <string>
#include <vector>

#include "controller/road_map.h"

namespace autonovi::experiments {

// No generated vehicle starts on `lane_id` between from_m and to_m (front
// bumper position along the lane); used to keep the ego's start free.
struct KeepClear {
  std::string lane_id;
  double from_m = 0.0;
  double to_m = 0.0;
};

struct DemandSpec {
  double vehicles_per_km_lane = 0.0;  // rho, >= 0
  double pedestrians_per_hour = 0.0;  // whole network, >= 0
  double cyclists_per_hour = 0.0;     // whole network, >= 0
  double begin_s = 0.0;
  double end_s = 60.0;                // > begin_s
  unsigned long seed = 1;
  std::vector<KeepClear> keep_clear;
  std::string id_prefix = "dem";      // ids: <prefix>_v<n>, _f<n>, _p<n>, _b<n>
  double car_length_m = 4.5;
  double car_width_m = 1.8;
  double pedestrian_speed_mps = 1.25;  // for the trip-duration estimate
  double cyclist_speed_mps = 5.0;
};

struct DemandSummary {
  int initial_vehicles = 0;
  int flow_vehicles = 0;
  int pedestrians = 0;
  int cyclists = 0;
  double drivable_lane_km = 0.0;  // sum of drivable lane lengths
  int entry_lanes = 0;
  std::vector<std::string> warnings;  // e.g. pedestrians asked for, no sidewalk
};

// Throws std::invalid_argument for bad spec values (negative, non-finite,
// end <= begin) and std::runtime_error naming `path` when it cannot be
// written. The file is written to path + ".tmp" and renamed (atomic).
DemandSummary WriteDemand(const RoadMap& map, const DemandSpec& spec, const std::string& path);

// The keep-clear zone for an ego that starts on `lane_id` with its front
// bumper at pos_m and speed v: behind = 10 m + 1.5 s * v + length, ahead =
// 10 m + 2 s * v (generated cars start neither on nor close to it).
KeepClear EgoKeepClear(const std::string& lane_id, double pos_m, double speed_mps, double length_m = 5.0);

}  // namespace autonovi::experiments
