// Control obstacles (paper, section "Collision Avoidance", after Bareiss and
// van den Berg 2015, without reciprocity).
//
// Ego footprint O_e and neighbour footprint O_n are tight oriented rectangles
// centred on their reference points. The ego at p_e and the neighbour at p_n
// overlap iff the relative position
//     p_en = p_e - p_n  lies in  O_en = O_n (+) -O_e,
// the Minkowski sum of two convex polygons, computed in linear time by merging
// their edges in order of edge angle (at most 4 + 4 = 8 vertices). Headings
// change over the horizon, so O_en is built per sample time from the ego
// heading of the rollout and the neighbour heading of the prediction; for
// rectangles that is exact (not a bounding-disc approximation). The ego box is
// inflated by a safety margin on every side.
//
// The distance from p_en to O_en equals the Euclidean distance between the two
// boxes, which the proximity cost uses (controller/cost.h).
#pragma once

#include <array>
#include <limits>
#include <vector>

#include "controller/geometry.h"
#include "controller/prediction.h"
#include "dynamics/profile.h"

namespace autonovi {

// Convex polygon, vertices counter-clockwise, at most 8 (sum of two quads).
struct ConvexPolygon {
  std::array<Vec2, 8> v;
  int n = 0;
};

// Minkowski sum of convex CCW polygons a (na <= 4) and b (nb <= 4), O(na + nb).
// Parallel edges are merged, so two aligned rectangles give a rectangle.
void MinkowskiSum(const Vec2* a, int na, const Vec2* b, int nb, ConvexPolygon* out);
// Footprint corners CCW of a rectangle centred at the origin.
std::array<Vec2, 4> RectangleAtOrigin(double heading_rad, double length_m, double width_m);
// O_n (+) -O_e for rectangles centred at the origin.
ConvexPolygon ControlObstacleShape(double neighbor_heading_rad, double neighbor_length_m,
                                   double neighbor_width_m, double ego_heading_rad,
                                   double ego_length_m, double ego_width_m);
// Same from the headings' cosines and sines (the hot path: no trigonometry).
ConvexPolygon ControlObstacleShapeCS(double neighbor_cos, double neighbor_sin,
                                     double neighbor_length_m, double neighbor_width_m,
                                     double ego_cos, double ego_sin, double ego_length_m,
                                     double ego_width_m);
// Point in convex CCW polygon (boundary counts as inside).
bool ContainsPoint(const ConvexPolygon& poly, const Vec2& p);
// Euclidean distance from p to the polygon (0 inside).
double DistanceToPolygon(const ConvexPolygon& poly, const Vec2& p);

// Two rectangles without building O_en (the hot paths of the collision check
// and the proximity cost). Each box is given by its heading's cosine / sine and
// its half length / half width; (dx, dy) = p_e - p_n is the ego centre minus
// the neighbour centre. Both agree with the polygon versions above up to
// rounding: BoxesOverlap == ContainsPoint(ControlObstacleShapeCS(..), d) and
// BoxDistance == DistanceToPolygon(ControlObstacleShapeCS(..), d)
// (tests/controller/rollout_equivalence_test.cc).
struct BoxPair {
  double nc, ns, n_half_len, n_half_wid;  // neighbour
  double ec, es, e_half_len, e_half_wid;  // ego
};
// Separating-axis test on the four box axes (touching counts as overlap).
inline bool BoxesOverlap(const BoxPair& b, double dx, double dy);
// Euclidean distance between the boxes, 0 when they overlap.
inline double BoxDistance(const BoxPair& b, double dx, double dy);

// Ego geometry the rollouts carry: the KinematicState position is the centre
// of mass; the footprint centre is box_ahead_of_com_m ahead of it.
struct EgoShape {
  double length_m = 4.0;
  double width_m = 1.8;
  double box_ahead_of_com_m = 0.0;
  Vec2 BoxCenter(const dynamics::KinematicState& s) const {
    return Vec2(s.x_m, s.y_m) + box_ahead_of_com_m * HeadingVector(s.heading_rad);
  }
};

// Footprint centres and heading cosines / sines of one rollout, computed once
// per trajectory so the per-neighbour loops do no trigonometry. The cosines and
// sines are propagated by rotation (cos, sin)(h_i) = R(h_i - h_{i-1}) (cos, sin)(h_{i-1})
// with a series for the small step angle (|error| < 1e-14 over a horizon);
// a heading step above kMaxSeriesStepRad falls back to std::cos / std::sin.
// The bounds are those of the footprint of a box with the given half length
// and half width whose centre lies shift_m ahead of the footprint centre (the
// collision check bounds its inflated box, the cost the real one).
struct EgoSweep {
  static constexpr int kChunk = kChunkSamples;  // samples per culling chunk
  std::vector<double> x, y, c, s;  // footprint centres, heading cosines and sines
  std::vector<Aabb> chunk_bounds;  // of the boxes of samples [k kChunk, (k+1) kChunk) from `first` on
  int n = 0;
  Aabb bounds;  // of the boxes from sample `first` on
  void Compute(const EgoShape& shape, const dynamics::KinematicState* traj, int num_samples,
               int first, double half_len_m, double half_wid_m, double shift_m);
};

// cos and sin of a small angle a (|a| <= kMaxSeriesStepRad) by their Taylor
// series to a^12 / a^13: truncation below 2e-16 for |a| <= 0.35 rad.
inline constexpr double kMaxSeriesStepRad = 0.35;
inline void SmallAngleCosSin(double a, double* c, double* s) {
  const double a2 = a * a;
  *c = 1.0 + a2 * (-1.0 / 2 + a2 * (1.0 / 24 + a2 * (-1.0 / 720 + a2 * (1.0 / 40320 +
       a2 * (-1.0 / 3628800 + a2 * (1.0 / 479001600))))));
  *s = a * (1.0 + a2 * (-1.0 / 6 + a2 * (1.0 / 120 + a2 * (-1.0 / 5040 + a2 * (1.0 / 362880 +
       a2 * (-1.0 / 39916800 + a2 * (1.0 / 6227020800.0)))))));
}

// Margins of the collision check. The ego box is inflated by safety_margin_m
// on every side and extended by front_margin_m ahead: a following gap that
// also absorbs the lag of the PIDs behind the kinematic rollout when the ego
// brakes behind what it follows. It is kept from what the ego can follow, not
// from a standing vehicle it meets: a vehicle standing (slower than
// met_standing_speed_mps) with its heading at the start against the ego's
// (more than 90 degrees apart, StartFrom), such as a car waiting in the
// opposite lane at a junction exit, gets only the side margins (a turn
// sweeping past it is no approach from behind, and it closes in on nobody).
// Moving oncoming traffic keeps the gap: crossing in front of it, the closing
// speed is its speed plus the ego's, and the PID lag counts as when braking.
// A virtual obstruction such as the planner's stop line gets none (a line is
// not a car). The box of a
// pedestrian or cyclist is inflated by vulnerable_margin_m on every side (the
// clearance the ego must keep from them: issue 5 asks >= 1.5 m when passing a
// cyclist, >= 2 m when stopping for a pedestrian), except a pedestrian
// standing on a footway or a cyclist met standing, who get
// standing_vulnerable_margin_m (below).
// A margin already violated at sample 0 (the ego stands closer than the
// margins to a neighbour) would make every candidate collide; for that
// neighbour the margins are scaled down by the largest factor in [0, 1] that
// leaves sample 0 free (StartFrom), so moving away or holding stays possible
// while any further approach is still rejected.
// A neighbour the ego's bare box already touches at sample 0 (a contact
// exists: a bicycle that ran into the ego's flank stands there) leaves no
// candidate free, and no choice of the ego undoes the contact. For it a
// sample counts as a collision only when the boxes overlap and their centres
// are closer than at sample 0 (by more than contact_tolerance_m): holding
// still or moving apart is admissible, pressing on into it is not.
struct CollisionConfig {
  double safety_margin_m = 0.25;     // added to every side of the ego box
  double front_margin_m = 1.0;       // added ahead of the ego box
  double vulnerable_margin_m = 1.6;  // added around pedestrians and cyclists
  // Around a pedestrian standing (slower than met_standing_speed_mps at the
  // start) on a footway (OnFootway in prediction.h): off the carriageway,
  // waiting at a kerb or at a crossing's end (on the crossing within a step
  // of its end, where SUMO places one waiting to cross); and around a
  // cyclist standing with its heading against the ego's (met, as for the
  // following gap below: waiting inside a junction to turn across the
  // ego's way, or at a light in the opposite lane). vulnerable_margin_m is
  // the room for where a walking pedestrian or a riding cyclist may be
  // next, and the passing clearance for overtaking a cyclist; one standing
  // still reaches only its first step or pedal stroke, about 0.5 m (from
  // rest at about 1 m/s^2, the first second), while the ego passes, and a
  // cyclist met is not overtaken. Once it moves, or a cyclist stands in
  // the ego's direction (to be overtaken), the full margin applies.
  // Pinned by control_obstacle_test APedestrianStandingOnAFootwayKeepsTheMarginOfAStep,
  // APedestrianWaitingAtACrossingsEndKeepsTheMarginOfAStep and
  // ACyclistMetStandingKeepsTheMarginOfAStep.
  double standing_vulnerable_margin_m = 0.5;
  // Extra side margin growing with the ego's speed at the start (StartFrom):
  // clamp(lateral_margin_per_mps * v, min_lateral_extra_m, max_lateral_extra_m) on each side, so a
  // swerve past a car at highway speed keeps about a metre.
  double lateral_margin_per_mps = 0.035;
  double max_lateral_extra_m = 0.75;
  // Floor of that extra side margin (at most max_lateral_extra_m): at town
  // speeds the PIDs lag the rollout by about a decimetre, and squeezing past
  // a car stopped across the next lane at 0.3 m is no safe pass.
  double min_lateral_extra_m = 0.3;
  // Towards a vehicle met standing (the following-gap rule below: standing,
  // heading against the ego's), and towards a pedestrian or cyclist that
  // keeps standing_vulnerable_margin_m (its step is in that margin), the
  // floor ramps in with the ego's start
  // speed, min_lateral_extra_m * min(1, v / lateral_floor_speed_mps), full
  // from 10 mph, the town speed where the lag was measured. Such a road user
  // closes in on nobody, so the only error left is the ego's own tracking
  // lag, which grows with its speed: standing there is none, at a creep it
  // is centimetres. A driver clears a junction that a standing car and the
  // ego both block by creeping past it closer than at town speed: with the
  // floor at every speed the ego stood 0.5 m from a car met inside the
  // junction, the car waited for the ego, and neither moved (test:
  // control_obstacle_test AStandingEgoMayCreepPastAStandingCarItMeets). A
  // pedestrian waiting at the kerb on the inside of a turn stands about a
  // metre from the turning lane's swept edge, which 0.25 + 0.3 + 0.5 m
  // closed off from a standstill (AnEgoCreepsPastAPedestrianWaitingAtTheKerb).
  // Anything else keeps the floor: a car standing across the ego's lane
  // (CarEntering10mphRight pins the gap) and moving traffic met when moving
  // off from a yield (City keeps 1 s to collision).
  double lateral_floor_speed_mps = 4.47;
  int first_sample = 1;              // sample 0 is shared by all candidates; not tested
  double contact_tolerance_m = 1e-3;  // rounding only: "closer" means by more than this
  // "Standing" for the following-gap rule above: slower than a walking pace
  // (pinned by control_obstacle_test FollowingGapOnlyTowardsVehiclesTheEgoFollows).
  double met_standing_speed_mps = 0.5;
};

// First collision of a trajectory, if any.
struct CollisionHit {
  int neighbor = -1;  // index into the prediction (-1: none)
  int sample = -1;    // sample index i of the first overlap, t = i * dt
  bool collides() const { return neighbor >= 0; }
};

// Tests rollouts against a prediction. Per trajectory: neighbours whose swept
// footprint bounds cannot meet the ego's (the bounds of its largest inflated
// box) are culled first (AABB test), then per chunk of EgoSweep::kChunk
// samples the same test on the chunk's footprint bounds (the neighbour's come
// with the prediction, grown by sqrt(2) times its margin), then per sample a
// bounding-circle test of the pair's boxes, and only then the exact test
// (BoxesOverlap, the separating-axis form of "p_en inside O_en"). Every cull is
// conservative, so the result equals the plain per-sample Minkowski test.
// Check() uses internal scratch: one checker per thread.
class CollisionChecker {
 public:
  void Prepare(const NeighborPrediction* prediction, const EgoShape& ego,
               const CollisionConfig& config);
  // Scales the margins per neighbour so that the start state x0 (sample 0)
  // is free (see CollisionConfig). Call after Prepare; without it the full
  // margins apply.
  void StartFrom(const dynamics::KinematicState& x0);
  // Margin scale of neighbour n (1: full margins).
  double margin_scale(int n) const {
    return n < static_cast<int>(scale_.size()) ? scale_[static_cast<size_t>(n)] : 1.0;
  }
  // traj has num_samples states at the prediction's sample times (num_samples
  // <= prediction->num_samples()). Reports the earliest overlap over all
  // neighbours (ties: lowest neighbour index). Only neighbours with an index
  // below neighbor_end are tested (the planner's release probe leaves out the
  // stop wall, which the world model appends last).
  CollisionHit Check(const dynamics::KinematicState* traj, int num_samples,
                     int neighbor_end = std::numeric_limits<int>::max()) const;
  // Exact test of one ego state against neighbour n at sample i.
  bool Overlaps(const dynamics::KinematicState& s, int n, int i) const;

  const EgoShape& ego() const { return ego_; }
  double ego_length_m() const { return len_; }
  double ego_width_m() const { return wid_; }

 private:
  const NeighborPrediction* pred_ = nullptr;
  EgoShape ego_;
  CollisionConfig config_;
  // Boxes of neighbour n at margin scale f: ego half sizes, ego centre shift
  // ahead of the swept centre, neighbour half sizes.
  struct Pair {
    double e_half_len, e_half_wid, shift, n_half_len, n_half_wid;
  };
  Pair PairFor(int n, double f) const;
  // True when an overlap with neighbour n, centres (dx, dy) apart, is a
  // collision (not the contact of sample 0 held or left).
  bool Deepens(int n, double dx, double dy) const {
    const double c = contact_d2_[static_cast<size_t>(n)];
    return c < 0.0 || dx * dx + dy * dy < c;
  }
  // Per neighbour at its margin scale: the pair, the growth of its footprint
  // bounds and the squared sum of the two boxes' bounding radii.
  struct CachedPair {
    Pair pair;
    double grow_m, reach2;
  };
  void CachePairs();
  std::vector<CachedPair> pairs_;
  Pair big_{};  // PairFor(-1, 1): contains every pair's ego box
  bool OverlapAt(const dynamics::KinematicState& s, int n, int i, double f) const;
  double len_ = 0.0, wid_ = 0.0;  // inflated ego box (full margins)
  std::vector<double> scale_;  // per neighbour margin scale (StartFrom)
  std::vector<char> met_;      // per neighbour: a vehicle met, not followed (StartFrom)
  std::vector<char> standing_;  // per neighbour: a pedestrian standing on a footway, a cyclist met standing (StartFrom)
  // Per neighbour in contact at sample 0: the box centres' distance there, less
  // the tolerance, squared (-1: no contact; StartFrom).
  std::vector<double> contact_d2_;
  double lateral_extra_m_ = 0.0;  // speed-dependent side margin (StartFrom)
  double met_lateral_extra_m_ = 0.0;  // the same towards a vehicle met standing (floor ramped in)
  mutable EgoSweep sweep_;  // scratch (a checker is not shared between threads)
};

}  // namespace autonovi

#include "controller/box_pair_inl.h"
