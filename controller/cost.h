// Multi-objective cost of a candidate trajectory (paper, section "New
// Trajectory Computation"):
//
//   C = sum_{i=1..I} c_path(i) + c_cmft(i) + c_mnvr(i) + c_prox(i)
//
//   c_path  = w_vel (v'_i - v_i)^2 + w_drift ||p_i - l_p||^2   (+ w_prog c_prog at i = I)
//             v'_i = v' without a binding stop; with one d ahead (where the
//             ego must be at rest) v'_i = min(v', NextSpeed(d - s_{i-1}, v_{i-1})),
//             s_i the distance the candidate has covered by sample i
//             (trapezoids of its speeds): the braking curve the guiding path
//             caps v' with now, read where the candidate is (the stopping
//             control of sampling.h steps at exactly this). Against a
//             constant v' the candidate that brakes to rest at the point
//             pays for every sample it is slower than v', and one creeping
//             toward it at d / tau pays less;
//             c_prog = ||p_tar - p_I,tar|| / ||p_tar||, p_tar the displacement that
//             following the guiding arc at v' for the horizon gives, p_I,tar the
//             projection of the final displacement p_I - p_0 onto p_tar; ||p_tar|| is
//             floored at min_progress_norm_m (v' = 0 would divide by zero);
//             l_p is the closest centre-line point of the lane sample i is in (the
//             new lane once a lane boundary is crossed);
//   c_cmft  = w_accel |vdot_i| + w_yawr |thetadot_i|   (finite differences over dt);
//   c_mnvr  = w_lane LaneChanged_i + w_mdist WrongLane_i / max(||p_i - p_m||, 1 m);
//             LaneChanged_i: sample i is in another lane than the intended one
//             (the destination during a lane change, else the current lane);
//             WrongLane_i: that lane is not a valid source lane of the next maneuver;
//   c_prox  = sum_n C_type(T_n) exp(-d_n(i)), where d_n(i) is the Euclidean
//             distance between the ego and neighbour boxes (not between their
//             centres: for long vehicles the centre distance says little about the
//             gap), equal to the distance from p_en to the Minkowski polygon of
//             controller/control_obstacle.h and computed as the smallest
//             corner-to-box distance (BoxDistance, no polygon is built).
//             Pairs whose bounding circles are farther apart than
//             min(prox_cutoff_m, ln(C_type / prox_epsilon)) are skipped: their term
//             is below prox_epsilon (0.05) per sample. The circle test is reached
//             only for neighbours whose footprint bounds (over the horizon and
//             per chunk of 8 samples, NeighborPrediction::chunk_bounds) come
//             close enough to the ego's, a conservative cull that changes no term.
//   c_road  = w_offroad per sample whose footprint leaves the road (the outer edge
//             of the outermost lane next to the current one, less road_edge_tolerance_m)
//             -- not in the paper, whose lanes always had neighbours or curbs: without
//             it the ego squeezes past obstacles on the shoulder.
//
// Lanes: the reference is the current lane's centre line, resampled every
// resample_step_m, plus its left and right neighbours, assumed parallel at the
// offset (w_cur + w_adj) / 2 (true on SUMO edges away from junctions).
// Evaluation is linear in the samples and the (culled) neighbours and
// allocation-free.
#pragma once

#include <algorithm>
#include <array>
#include <limits>
#include <vector>

#include "controller/behavior.h"
#include "controller/control_obstacle.h"
#include "controller/prediction.h"
#include "controller/road_map.h"
#include "controller/stop_point.h"

namespace autonovi {

// Every weight of the cost, defaults tuned on the behavioural tests.
struct CostWeights {
  double vel = 1.0;        // per (m/s)^2 per sample
  double drift = 2.0;      // per m^2 per sample
  double prog = 20.0;      // per unit of c_prog (final sample)
  double accel = 0.3;      // per m/s^2 per sample
  double yawr = 3.0;       // per rad/s per sample
  double lane = 4.0;       // per sample in a lane other than the intended one
  double mdist = 40.0;     // per 1/m per sample in a wrong lane
  double prox = 1.0;       // multiplies every C_type
  double prox_vehicle = 20.0;      // C_type: vehicle
  double prox_cyclist = 300.0;     // C_type: cyclist (above vehicles)
  double prox_pedestrian = 1000.0; // C_type: pedestrian (above vehicles)
  double prox_obstruction = 20.0;  // C_type: obstruction
  double prox_cutoff_m = 8.0;
  double prox_epsilon = 0.05;  // pairs contributing less than this per sample are skipped
  double offroad = 500.0;  // per sample with the footprint off the road
  double road_edge_tolerance_m = 0.2;
  double min_progress_norm_m = 1.0;
  double min_maneuver_distance_m = 1.0;

  double TypeConstant(NeighborType t) const;
  // The c_prox term of one neighbour: C_type (already weighted) and its reach
  // min(prox_cutoff_m, ln(C_type / prox_epsilon)); c_type 0 switches it off.
  struct Proximity {
    double c_type = 0.0;
    double reach_m = 0.0;
  };
  Proximity ProximityFor(double c_type) const;
  // Weights multiplied by a behaviour state's scale.
  CostWeights Scaled(const CostWeightScale& s) const;
};

// The lanes a sample can be in (see the header comment).
struct LaneReference {
  // Dense centre line of the current lane sequence from behind the ego to the
  // horizon, and its unit tangents.
  std::vector<Vec2> points;
  std::vector<Vec2> tangents;
  double step_m = 1.0;
  int ego_index = 0;           // index of the point nearest the ego (search start)
  // Lateral index: -1 right neighbour, 0 current, +1 left neighbour.
  std::array<LaneId, 3> lanes{{kNone, kNone, kNone}};
  std::array<double, 3> offset_m{{0.0, 0.0, 0.0}};     // centre offset, left positive
  std::array<double, 3> half_width_m{{1.6, 1.6, 1.6}};
  std::array<bool, 3> wrong_lane{{false, false, false}};  // WrongLane per lateral index
  // Lane changes from each lateral lane to the nearest source lane of the
  // maneuver (0 on a source lane, or on a lane of another edge).
  std::array<int, 3> changes_to_source{{0, 0, 0}};
  int intended = 0;            // lateral index where LaneChanged is false
  bool has_maneuver = false;
  Vec2 maneuver_point = Vec2::Zero();  // p_m

  // Lateral index and lateral offset (left positive) of p from the current
  // centre line; `hint` is the segment to start the local search from (updated).
  int Locate(const Vec2& p, int* hint, double* lateral_m) const;
};

// Inline: it runs for every sample of every candidate costed.
[[gnu::always_inline]] inline int LaneReference::Locate(const Vec2& p, int* hint, double* lateral_m) const {
  const int n = static_cast<int>(points.size());
  const Vec2* pt = points.data();
  const Vec2* tg = tangents.data();
  // Signed distance of p ahead of point k along its tangent.
  auto ahead = [&](int k) { return (p - pt[k]).dot(tg[k]); };
  int j = std::clamp(*hint, 0, std::max(0, n - 2));
  const int start = j;
  while (j + 2 < n && ahead(j + 1) >= 0.0) ++j;
  // After a forward step ahead(j) >= 0 holds, so the backward walk would not
  // move: it runs only when the forward one did not (the same j either way).
  if (j == start) {
    while (j > 0 && ahead(j) < 0.0) --j;
  }
  *hint = j;
  const double lat = Cross(tg[j], p - pt[j]);
  *lateral_m = lat;
  if (lat > half_width_m[1] && lanes[2] != kNone) return 1;
  if (lat < -half_width_m[1] && lanes[0] != kNone) return -1;
  return 0;
}

// Builds the reference over [s0 - behind_m, s0 + ahead_m] along `seq`.
void BuildLaneReference(const RoadMap& map, const std::vector<LaneId>& seq, double s0_m,
                        double behind_m, double ahead_m, double step_m,
                        const std::string& vclass, LaneReference* out);

// Per-candidate cost terms (weighted contributions) and the total.
struct CostTerms {
  double vel = 0.0, drift = 0.0, prog = 0.0, accel = 0.0, yawr = 0.0, lane = 0.0, mdist = 0.0,
         prox = 0.0, offroad = 0.0;
  double total = 0.0;           // Sum()
  bool lane_changed = false;  // some sample left the intended lane
  int first_changed_index = 0;  // lateral index of the first sample outside it (0: none)
  // The terms added in a fixed order. Floating-point addition is monotone, so
  // the total with prox >= 0 is never below the total with prox = 0 (the
  // bound the planner's candidate pruning relies on).
  double Sum() const;
};

// Everything the cost needs that is shared by the candidates of one update.
struct CostContext {
  const LaneReference* lanes = nullptr;
  const NeighborPrediction* prediction = nullptr;
  const std::vector<CostWeights::Proximity>* proximity = nullptr;  // per neighbour
  EgoShape ego;                 // the real (uninflated) ego box (width also used for c_road)
  CostWeights weights;          // already scaled by the behaviour state
  double target_speed_mps = 0.0;  // v'
  // The binding stop: the ego at rest this far ahead (+inf: none), and the
  // braking curve v'_i follows to it.
  double stop_distance_m = std::numeric_limits<double>::infinity();
  BrakingCurve stop_braking;
  Vec2 target_displacement = Vec2::Zero();  // p_tar
  double dt_s = 0.1;
};

// Cost of one trajectory of num_samples states (sample 0 is the current state
// and carries no cost).
CostTerms EvaluateCost(const CostContext& cx, const dynamics::KinematicState* traj,
                       int num_samples);
// The same split in two: every term but c_prox (prox = 0, total = Sum()), and
// c_prox alone. EvaluateCost = the first with prox set to the second.
CostTerms EvaluateCostWithoutProximity(const CostContext& cx, const dynamics::KinematicState* traj,
                                       int num_samples);
// With a finite stop_above the sum over neighbours stops once it exceeds
// stop_above (checked after each neighbour): the value is then a partial sum,
// above stop_above and never above the full term (a floating-point running
// sum of non-negative terms never decreases), which is all a caller that
// only needs to know the candidate loses asks for.
double ProximityCost(const CostContext& cx, const dynamics::KinematicState* traj, int num_samples,
                     double stop_above = std::numeric_limits<double>::infinity());
// The largest c_prox with which t (its other terms) totals at most `total`,
// plus a margin of 1e-9 relative that covers Sum()'s rounding: a prox above
// it gives t.Sum() > total (infinity when total is).
double ProximityLimit(const CostTerms& t, double total);
// c_vel + c_accel from the speeds v_0..v_{num_samples-1} alone, summed exactly
// as EvaluateCostWithoutProximity sums them: by monotone floating-point
// addition it is never above that total (nor EvaluateCost's) for any
// trajectory with these speeds, so it bounds a candidate before its rollout.
double SpeedCostBound(const CostContext& cx, const double* speeds_mps, int num_samples);

}  // namespace autonovi
