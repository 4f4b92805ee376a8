// Candidate selection (paper, "Control Selection" and "Optimization Based
// Maneuvering"): the chosen control is the argmin, over the candidates that
// pass the validators, of a lexicographic key
//
//     (tier, total cost, index),
//
// where the validators reject
//   * kInfeasible: S(u_c, X) rejects the control (sampling);
//   * kCollides:   its rollout enters a control obstacle within the horizon
//                  used (CollisionChecker);
// and the tier ranks what is still allowed but not preferred, most
// significant first:
//   1. kLaneChangeBlocked: it crosses a lane boundary in a behaviour state
//      that forbids lane changes (turning, waiting) -- allowed only if
//      nothing else is free;
//   2. kFollowerGap: it enters another lane ahead of a vehicle there that
//      could not stay behind it (FollowerKeepsGap): from the entry sample
//      the follower, at its predicted speed, brakes at no more than
//      follower_decel_mps2 whenever it is faster than the ego, while the ego
//      drives the candidate's speeds (and holds the last one after the
//      horizon), and the box gap must stay at least follower_gap_m +
//      follower_headway_s * v_f(t) (a standstill gap and a time gap of the
//      kind traffic codes ask for) until the follower is no faster. At equal
//      speeds that is the standstill gap plus the time gap; a follower
//      closing in needs the distance it closes while braking to the ego's
//      speed on top (a merge at 8 m/s ahead of a car at 21 m/s passed a
//      plain 2.5 m + 0.5 s check at 13 m and ended in the car's bonnet),
//      and an ego that speeds up while it merges asks less of it (from a
//      standstill into a queue moving at 5 m/s: 6.1 m if the ego stood, 5.7 m
//      if it pulls away at 2 m/s^2). Or
//      while entering another lane
//      (or anywhere during a lane change) comes closer than
//      lane_change_clearance_m to a moving vehicle: a lane change is a
//      choice, and is made with room;
//   3. while the binding stop is released by leaving the lane (the wrong-lane
//      stop, StopRelease::kLaneChange) and a maneuver lies ahead: a
//      candidate that merges into a lane nearer a source lane of the
//      maneuver (on the road; fewer lane changes left, none on a source lane:
//      where two are needed the first ends in another wrong lane, and is
//      progress) ranks first, one staying short of the stop point second
//      (kStaysInWrongLane), one passing it last (kPassesStop). c_mdist alone
//      cannot rank them from a standstill: a merge leaves the wrong lane only
//      late in the horizon and pays c_vel, c_prog and comfort for moving.
//      On a lane the route can go on from, the same rank keeps the way back
//      open (kLeavesRoute, second): a candidate ending in a wrong lane of the
//      maneuver's edge closer to the maneuver point p_m than the least road a
//      lane change back needs (SelectionInput::room_to_return_m, from
//      traffic_rules.h LeastRoomToLeaveWrongLane) has lost the maneuver, and
//      the ego would stand at the wrong-lane stop or re-route. c_mdist prices
//      a wrong lane at w_mdist / ||p_i - p_m|| per sample, which a swerve
//      round a pedestrian 10 m before a turn outbids (city, sports, seed 5
//      swerved out of its left-turn lane at a red light and drove 1150 m
//      instead of 572 m); only the order keeps the route whatever the prices.
// The trace records each candidate's fate (the reason it was rejected or
// ranked down). There is no second choice after the argmin.
//
// Without a trace (prune) the argmin is found by best-first branch and bound:
// each candidate carries a lower bound of its total that tightens in three
// stages (SpeedCostBound from the speed profile; the cost without c_prox after
// the rollout; the total after the collision check and c_prox), CostTerms::Sum
// making each a bound of the next. The entry with the smallest (bound, index)
// is advanced one stage at a time; one coming out at the last stage with tier
// 0 is the argmin. Others are set aside and, once every candidate is
// evaluated, compared by the full key. The smallest total of a tier-0
// candidate evaluated so far (the incumbent) bounds the argmin's: the sum of
// c_prox stops once a candidate's total exceeds it (ProximityCost's
// stop_above, ProximityLimit), and such a candidate is dropped, whatever its
// tier. Validators, tier and cost read only
// the poses and speeds of a trajectory, never its steering, so of candidates
// whose rollouts are the same poses and speeds bit for bit only the first
// enters (the others share its key but for a larger index). That is what a
// standing ego (waiting at a red light, in a queue) samples: every candidate
// at speed 0 keeps the start pose whatever its steering, and without this
// each would be checked and costed. The rollouts compared are those of
// candidates that travel less than a micrometre. The choice equals the full evaluation's
// (tests/controller/rollout_equivalence_test.cc).
//
// If nothing is collision-free over tau, the horizon is shrunk to each of
// shrink_fractions (not below min_horizon_s); the candidates' first
// collision times are known, so this is a re-selection over shorter
// horizons, not a re-run.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "controller/cost.h"
#include "controller/guiding_path.h"
#include "controller/planning_grid.h"
#include "controller/road_map.h"
#include "controller/sampling.h"
#include "controller/stage_clock.h"
#include "controller/stop_point.h"

namespace autonovi {

struct SelectionConfig {
  std::vector<double> shrink_fractions{0.67, 0.5, 0.33};
  double min_horizon_s = 0.5;  // below this a plan is no plan: the emergency brake
  // Follower gap: a standstill gap and half a second of the follower's speed
  // (pinned by selection_test FollowerGapRanksACutInDown).
  double follower_gap_m = 2.5;
  double follower_headway_s = 0.5;
  // What a cut-in may ask of a faster follower: braking within the comfort
  // bound the project holds its own driving to (nuPlan's longitudinal
  // -4.05 m/s^2, issue "Comfortable driving"); pinned by selection_test
  // AFasterFollowerNeedsRoomToBrakeToTheEgosSpeed. (At the ITE's 3 m/s^2 the
  // ego found no gap in a queue discharging at 5-6 m/s: dense_turn.)
  double follower_decel_mps2 = 4.05;
  // Box-to-box clearance from moving vehicles while entering another lane:
  // the collision margins let a lane change pass a car diagonally at ~0.6 m.
  double lane_change_clearance_m = 1.2;
  double lane_change_clearance_min_speed_mps = 2.0;  // ...from vehicles at least this fast
  bool prefer_leaving_wrong_lane = true;
  double passes_stop_tolerance_m = 0.3;  // front past the stop point by more than this
};

enum class CandidateFate : std::uint8_t {
  kInfeasible,         // S rejected it
  kCollides,           // overlaps a neighbour within the horizon used
  kLaneChangeBlocked,  // tier: crosses a lane boundary in a state that forbids it
  kFollowerGap,        // tier: cuts in front of a follower / too close while changing lanes
  kStaysInWrongLane,   // tier: does not leave the wrong lane (stays short of its stop)
  kPassesStop,         // tier: drives past the wrong-lane stop point
  kLeavesRoute,        // tier: ends in a wrong lane with no room left to change back
  kValid,              // collision-free, tier 0: costed
  kChosen,
};
const char* ToString(CandidateFate f);

// What selection needs from the earlier stages of one update.
struct SelectionInput {
  const RoadMap* map = nullptr;
  CandidateSet* candidates = nullptr;
  const CollisionChecker* checker = nullptr;
  const NeighborPrediction* prediction = nullptr;
  const LaneReference* lanes = nullptr;
  CostContext* cost = nullptr;      // target_displacement is set per horizon
  const GuidingArc* arc = nullptr;  // p_tar = arc point at v' * horizon
  double guide_speed_mps = 0.0;
  Vec2 start = Vec2::Zero();        // the ego position
  double ego_length_m = 0.0, ego_width_m = 0.0;
  bool allow_lane_change = true;    // behaviour state
  bool changing_lanes = false;      // a lane change under way: clearance for every candidate
  const StopPoint* stop = nullptr;  // the binding stop point (nullptr: none)
  // Per lateral index of LaneReference: the least distance to p_m from which
  // a wrong lane can still be left for a source lane (kLeavesRoute).
  std::array<double, 3> room_to_return_m{{0.0, 0.0, 0.0}};
  PlanningGrid grid;
  bool prune = true;                // branch and bound (no trace)
  StageClock clock = StageClock::kWall;  // of the checking pass without pruning
};

struct SelectionCounts {
  int feasible = 0;
  int collision_checked = 0;
  int collision_free = 0;
  int costed = 0;
  // Collision checks inside the selection. Without pruning: the checking pass
  // as a whole, on SelectionInput::clock. With pruning: the sum of the checks
  // on the wall clock, whatever SelectionInput::clock (a thread CPU clock read
  // costs more than many a check: +24 % per update at 41 checks, measured
  // with bench_planner).
  double check_ms = 0.0;
};

class CandidateSelector {
 public:
  // The chosen candidate (-1: nothing collision-free even at min_horizon_s).
  int Select(const SelectionInput& in, const SelectionConfig& config, SelectionCounts* counts);
  // Of the last Select: fates and cost terms per candidate, samples used.
  const std::vector<CandidateFate>& fates() const { return fates_; }
  const std::vector<CostTerms>& costs() const { return costs_; }
  int used_samples() const { return used_samples_; }

 private:
  struct HeapEntry {
    double bound;
    int c, stage;
  };
  // Entry a comes after b: a larger (bound, index).
  static bool Later(const HeapEntry& a, const HeapEntry& b) {
    return a.bound > b.bound || (a.bound == b.bound && a.c > b.c);
  }
  // The entry with the smallest (bound, index) of fresh_[next_fresh_..] and
  // heap_, removed (one of them is not empty).
  HeapEntry PopEntry();
  void CheckAll(const SelectionInput& in, SelectionCounts* counts);
  int SelectPruned(const SelectionInput& in, const SelectionConfig& config, int num_samples,
                   SelectionCounts* counts);
  int SelectFull(const SelectionInput& in, const SelectionConfig& config, int num_samples,
                 SelectionCounts* counts);
  // Tier of candidate c (see the header); sets its fate when > 0.
  int Tier(const SelectionInput& in, const SelectionConfig& config, int c, int num_samples);
  // SelectPruned's stage 1 -> 2 for candidate c: the collision check, then
  // c_prox (stopped once the total exceeds the incumbent) and, below the
  // incumbent, the tier. False: it collides or costs more than the incumbent.
  bool EvaluateFully(const SelectionInput& in, const SelectionConfig& config, int c, int num_samples,
                     SelectionCounts* counts);
  int ArgminDeferred();
  // SelectPruned's heap entries at stage 0; returns the first candidate that
  // stands still (-1: none), leaving out later ones with the same poses.
  int PushEntries(const SelectionInput& in, int num_samples);
  void ShareStandingCheck(CandidateSet& cs, int standing);

  std::vector<CostTerms> costs_;
  std::vector<CandidateFate> fates_;
  std::vector<char> checked_;  // per candidate: hit is known
  std::vector<char> stage_;
  std::vector<int> tier_;
  std::vector<char> tier_known_;  // per candidate: tier_ is computed (SelectPruned)
  double incumbent_ = 0.0;  // smallest total of a tier-0 candidate evaluated (SelectPruned)
  // The entries at stage 0, sorted once by (bound, index), and those of the
  // later stages in a min-heap: popping the smaller head of the two gives the
  // order of one heap of all entries (indices differ, so no two keys tie).
  std::vector<HeapEntry> fresh_;
  size_t next_fresh_ = 0;
  std::vector<HeapEntry> heap_;
  struct SpeedBound {
    const double* speeds;  // a speed profile of the candidate set's rollouts
    double bound;          // its SpeedCostBound
    bool stands_still;
  };
  std::vector<SpeedBound> speed_bounds_;  // PushEntries' scratch
  std::vector<int> same_as_standing_;  // left out: the same poses as an earlier candidate
  std::vector<int> deferred_;
  int used_samples_ = 0;
};

// Validators used by the tiers, exposed for tests.
// Candidate trajectory `traj` enters another lane of `lanes` ahead of a
// vehicle there closer than the follower gap, or comes too close while
// entering (SelectionConfig).
bool CutsInFront(const SelectionInput& in, const SelectionConfig& config,
                 const dynamics::KinematicState* traj, int num_samples);
// True when a follower `gap_m` (box to box) behind the ego at
// `follower_speed_mps` keeps its gap while the ego drives the speeds of `ego`
// (num_samples samples dt_s apart, the last held): the header's item 2.
bool FollowerKeepsGap(const SelectionConfig& config, double gap_m, double follower_speed_mps,
                      const dynamics::KinematicState* ego, int num_samples, double dt_s);
// Comes closer than lane_change_clearance_m to a moving vehicle (closing in).
// Samples whose box centres are farther apart than the clearance plus both
// circumradii skip the exact distance (it exceeds the clearance); the ego's
// box per sample is computed once for all neighbours. The result equals the
// plain per-sample definition (selection_test ClearanceCullChangesNoResult).
bool TooCloseToMovingTraffic(const SelectionInput& in, const SelectionConfig& config,
                             const dynamics::KinematicState* traj, int num_samples);

}  // namespace autonovi
