// Neighbour prediction (paper, section "Trajectory Sampling"): the states of
// every neighbour at the planner's sample times t_i = i * dt, i = 0..K, over
// the horizon tau = K * dt.
//
//   * a vehicle or cyclist on a lane (Neighbor::lane != kNone) whose box lies
//     on that lane and is aligned with it (|heading - lane heading| <=
//     max_lane_heading_error_rad) follows the lane's centre line (through
//     successor lanes, preferring the straight connection) at its current
//     speed and acceleration:
//         s(t) = s_0 + v t + a t^2 / 2, speed clamped >= 0 (it stops, it never
//     reverses); the observed pose is carried along the lane rigidly:
//         p(t) = p_obs + (c(s(t)) + l n(s(t))) - (c(s_0) + l n(s_0)),
//         theta(t) = theta_obs + h(s(t)) - h(s_0)
//     (c the centre line, n its left normal, h its heading, l the observed
//     lateral offset), so a stopped vehicle keeps exactly its observed pose
//     (e.g. one standing at an angle across the lane);
//     A vehicle whose box centre lies before the start of its reported lane,
//     or whose box is off that lane's shape but on a lane leading into it
//     (SUMO reports the lane of the front bumper: a car whose front just
//     entered a turn's internal lane) is followed from the lane it comes from
//     (the approach lane whose connection runs via that lane, or the lane
//     before it) on into the reported lane, not through the straight
//     successor: the reported lane says which way it turns, and the box
//     still lies on the lane behind, aligned with it (a U-turn's internal
//     lane starts at an angle to the car that has just entered it);
//   * a vehicle on a lane but across it or off its shape (a car pulling out of
//     a driveway, a vehicle moved across lanes by a script) is predicted free
//     (below), as is a vehicle without a lane;
//   * a pedestrian moves in a straight line at constant velocity;
//   * any other neighbour moves with its current velocity direction, turn rate
//     thetadot and acceleration vdot (speed clamped >= 0), integrated per
//     sample interval (midpoint substeps); the accumulated turn is bounded by
//     +-max_free_turn_rad (a yaw rate observed while pulling out does not go
//     on into a full circle).
//
// Output is stored contiguously (neighbour-major) so the collision check and
// the cost walk it linearly; Predict() reuses its buffers (no allocation after
// warm-up for the same or fewer neighbours).
#pragma once

#include <string>
#include <vector>

#include "controller/geometry.h"
#include "controller/road_map.h"
#include "controller/world_snapshot.h"

namespace autonovi {

// One predicted pose: footprint centre and heading (world frame).
struct PredictedPose {
  double x_m = 0.0;
  double y_m = 0.0;
  double heading_rad = 0.0;
  double speed_mps = 0.0;
  double cos_h = 1.0, sin_h = 0.0;  // of heading_rad (cached for the collision check)
  // Half extents of the footprint's axis-aligned bounds:
  // |cos| L / 2 + |sin| W / 2 along x, |sin| L / 2 + |cos| W / 2 along y.
  double half_x_m = 0.0, half_y_m = 0.0;
};

// Axis-aligned bounds (world frame), used for culling.
struct Aabb {
  double min_x = 0.0, min_y = 0.0, max_x = 0.0, max_y = 0.0;
  bool Overlaps(const Aabb& o) const {
    return min_x <= o.max_x && o.min_x <= max_x && min_y <= o.max_y && o.min_y <= max_y;
  }
  // Overlaps(o grown by m on every side).
  bool OverlapsWithin(const Aabb& o, double m) const {
    return min_x <= o.max_x + m && o.min_x - m <= max_x && min_y <= o.max_y + m &&
           o.min_y - m <= max_y;
  }
};

// Samples per culling chunk: chunk k holds samples [k kChunkSamples, (k+1) kChunkSamples).
inline constexpr int kChunkSamples = 8;

struct PredictionConfig {
  // Successor search depth when a lane-following neighbour runs off its lane.
  int max_successor_lanes = 6;
  // Lane following only when the box heading is within this of the lane's.
  double max_lane_heading_error_rad = 0.35;
  // ... and its centre projects onto the lane (not before its start or past
  // its end by more than this) within half the lane width plus this laterally.
  double lane_tolerance_m = 0.5;
  // Bound on the heading change of a free-moving neighbour over the horizon.
  double max_free_turn_rad = 1.5707963267948966;  // a right angle
  // A pedestrian on a crossing within this of either end stands at the kerb
  // (OnFootway): one step, as CollisionConfig::standing_vulnerable_margin_m.
  double crossing_kerb_reach_m = 0.5;
};

// The lane a neighbour is predicted along (kNone: free) and, when its centre
// lies before its reported lane, that reported lane as the next one.
struct PredictedLanes {
  LaneId first = kNone;
  LaneId next = kNone;
};
PredictedLanes LaneToFollow(const RoadMap& map, const Neighbor& nb, const PredictionConfig& config);

// A lane only pedestrians may use outside a junction (a sidewalk), or a
// walking area. A crossing is not one: it lies on the carriageway.
bool IsFootway(const RoadMap& map, LaneId lane);

// Whether pedestrian `nb` is off the carriageway: on a footway (IsFootway),
// or on a crossing within config.crossing_kerb_reach_m of either end of it
// (its centre's lane_s_m), where one waiting to cross stands. SUMO reports a
// pedestrian that waits at a crossing on the crossing itself, at its start.
bool OnFootway(const RoadMap& map, const Neighbor& nb, const PredictionConfig& config);

class NeighborPrediction {
 public:
  // Predicts every neighbour at t_i = i * dt_s for i = 0..num_intervals.
  // Throws std::invalid_argument for dt_s <= 0, num_intervals < 1 or a
  // non-finite neighbour state (message names the neighbour).
  void Predict(const RoadMap& map, const std::vector<Neighbor>& neighbors, double dt_s,
               int num_intervals, const PredictionConfig& config = {});

  int num_neighbors() const { return num_neighbors_; }
  int num_samples() const { return num_samples_; }  // K + 1
  double dt_s() const { return dt_s_; }
  // Pose of neighbour n at sample i.
  const PredictedPose& pose(int n, int i) const {
    return poses_[static_cast<size_t>(n * num_samples_ + i)];
  }
  const PredictedPose* poses_of(int n) const {
    return poses_.data() + static_cast<size_t>(n * num_samples_);
  }
  double length_m(int n) const { return dims_[static_cast<size_t>(n)].length_m; }
  double width_m(int n) const { return dims_[static_cast<size_t>(n)].width_m; }
  NeighborType type(int n) const { return dims_[static_cast<size_t>(n)].type; }
  // Half diagonal of the footprint (m).
  double radius_m(int n) const { return dims_[static_cast<size_t>(n)].radius_m; }
  // Bounds of the footprints over the horizon.
  const Aabb& swept_bounds(int n) const { return dims_[static_cast<size_t>(n)].swept; }
  bool follows_lane(int n) const { return dims_[static_cast<size_t>(n)].on_lane; }
  // A pedestrian on a footway (a sidewalk or a walking area: a lane no
  // vehicle may use), off the carriageway; false for a virtual copy (no lane).
  bool on_footway(int n) const { return dims_[static_cast<size_t>(n)].footway; }
  // Bounds of neighbour n's footprints per chunk of kChunkSamples samples,
  // num_chunks() of them.
  int num_chunks() const { return num_chunks_; }
  const Aabb* chunk_bounds(int n) const {
    return chunks_.data() + static_cast<size_t>(n) * static_cast<size_t>(num_chunks_);
  }
  // Oriented footprint of neighbour n at sample i.
  OrientedBox Box(int n, int i) const;

 private:
  struct Dims {
    double length_m = 0.0, width_m = 0.0, radius_m = 0.0;
    NeighborType type = NeighborType::kVehicle;
    bool on_lane = false;
    bool footway = false;
    Aabb swept;
  };
  // Along `track` (its first lane, then the lane it continues into, or kNone).
  void PredictOnLane(const RoadMap& map, const Neighbor& nb, const PredictedLanes& track,
                     const PredictionConfig& config, PredictedPose* out);
  void PredictFree(const Neighbor& nb, const PredictionConfig& config, PredictedPose* out) const;
  // Extends seq_ with successors of its last lane (straight connection first).
  bool ExtendSequence(const RoadMap& map);

  int num_neighbors_ = 0;
  int num_samples_ = 0;
  double dt_s_ = 0.1;
  std::vector<PredictedPose> poses_;
  std::vector<Dims> dims_;
  int num_chunks_ = 0;
  std::vector<Aabb> chunks_;
  std::vector<LaneId> seq_;  // scratch lane sequence for lane following
};

// Whether neighbour nb is predicted along a lane (LaneToFollow names one).
bool FollowsLane(const RoadMap& map, const Neighbor& nb, const PredictionConfig& config);

// Arc length travelled after t seconds from speed v and acceleration a, with
// the speed clamped at zero (no reversing): v t + a t^2 / 2, or v^2 / (2|a|)
// once stopped.
double TravelledDistance(double speed_mps, double accel_mps2, double t_s);

}  // namespace autonovi
