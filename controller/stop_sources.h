// Stop sources besides the traffic rules (controller/traffic_rules.h): road
// users ahead that the ego must not drive into even when the collision
// check over tau would let it (paper, "Jaywalking Pedestrian" and "Car
// Entering the Road": the ego is forced to stop, and resumes once the way is
// clear). Each proposes at most one StopPoint (controller/stop_point.h) on
// the ego's lane sequence ahead; the planner's arbiter picks the binding one.
//
// Pedestrian (PedestrianStopConfig): a pedestrian off crossings and walking
// areas (on no lane or on a normal edge's lane: SUMO's own right of way
// governs crossings) walking across the lane sequence ahead (|sin| of the
// angle between its velocity and the lane >= sin(crossing_min_angle_rad),
// speed >= min_speed_mps) that is in the lane corridor (|lateral| < half the
// lane width + its half size + clear_margin_m) or enters it within tau is a
// stop gap_m short of its box, within range_m. On a sidewalk (a lane closed
// to vehicles) a pedestrian is off the roadway: it asks for a stop only while
// crossing toward the lane, and never holds the latch. The yield is latched
// (PedestrianYieldState): it ends only once the ego has stopped (speed <
// stopped_speed_mps) and the pedestrian is out of the corridor and not
// coming back within tau, or no longer ahead. Released when that happens
// (StopRelease::kSourceClears); a virtual obstruction stands at the point.
//
// Vehicle across the lane (BlockerStopConfig): a vehicle standing across the
// lane sequence ahead (heading off the lane's by at least
// crossing_min_angle_rad, slower than max_speed_mps) is a stop standoff_m
// short of its nearest corner in the lane. A vehicle moving across the road
// off any lane (not predicted along a lane: a car pulling out of a
// driveway) may stop anywhere on its straight path, so it counts as standing
// at the first point of that path over tau (every path_step_s) where it would
// block the lane. The vehicle itself is the obstacle (StopOccupant::kObject):
// no virtual obstruction short of it.
#pragma once

#include <string>
#include <vector>

#include "controller/prediction.h"
#include "controller/road_map.h"
#include "controller/stop_point.h"
#include "controller/world_snapshot.h"

namespace autonovi {

struct PedestrianStopConfig {
  bool enabled = true;
  // Crossing: within 45 degrees of perpendicular to the lane (a pedestrian
  // walking along the road is not crossing it). Pinned by
  // stop_sources_test (PedestrianAlongTheLaneIsNoStop).
  double crossing_min_angle_rad = 0.7853981633974483;
  // Slower than this a pedestrian stands (walking speeds are 1-1.5 m/s).
  double min_speed_mps = 0.3;
  // Stop this far short of the pedestrian's box: room to stop if it steps
  // back, the paper's "forced to stop" with the pedestrian in full view.
  double gap_m = 3.0;
  double clear_margin_m = 0.5;     // corridor beyond the lane edge it must leave
  double range_m = 60.0;           // sensing range of the yield
  double stopped_speed_mps = 0.3;  // the ego counts as stopped below this
};

// The latch of the pedestrian yield, passed in and out.
struct PedestrianYieldState {
  std::string id;        // pedestrian yielded to ("" none)
  bool stopped = false;  // the ego has stopped during that yield
};

struct BlockerStopConfig {
  // Stop this far short of the blocker's nearest corner: the room a car needs
  // to steer out past it from a standstill once it stays (about sqrt(2 R w):
  // R ~ 4.5 m the minimum turning radius, w ~ 1.8 m one car width), pinned by
  // stop_sources_test VehicleStandingAcrossTheLaneIsAStopShortOfIt.
  double standoff_m = 4.0;
  double max_speed_mps = 0.5;          // slower than this a vehicle stands (walking pace)
  double crossing_min_angle_rad = 0.7853981633974483;  // across the lane: >= 45 degrees off it
  bool anticipate_crossing = true;     // a vehicle moving across the road may stop on its path
  double path_step_s = 0.25;           // sampling of that path over tau
  double range_m = 60.0;               // sensing range
};

// Where the stop sources look: the ego's lane sequence ahead and its front.
struct StopSourceInput {
  const RoadMap* map = nullptr;
  const std::vector<LaneId>* lanes = nullptr;  // lane sequence, lanes->front() the ego's
  double front_s_m = 0.0;                      // ego front on lanes->front()
  double ego_speed_mps = 0.0;
  double horizon_s = 3.0;                      // tau
  BrakingCurve braking;                        // every stop's cap (stop_point.h)
};

// The pedestrian stop (if any) is appended to `stops`; updates the latch.
void ProposePedestrianStop(const StopSourceInput& in, const PedestrianStopConfig& config,
                           const std::vector<Neighbor>& neighbors, PedestrianYieldState& state,
                           StopList* stops);

// The blocker stop (if any) is appended to `stops`.
void ProposeBlockerStop(const StopSourceInput& in, const BlockerStopConfig& config,
                        const PredictionConfig& prediction, const std::vector<Neighbor>& neighbors,
                        StopList* stops);

}  // namespace autonovi
