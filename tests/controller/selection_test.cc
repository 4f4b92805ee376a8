// Candidate selection on a hand-built two-lane scene: the follower-gap
// validator, the lexicographic tiers, and branch and bound equal to the full
// evaluation.
#include "controller/selection.h"

#include <gtest/gtest.h>

#include "controller/control_obstacle.h"
#include "controller/prediction.h"
#include "tests/controller/planner_fixtures.h"

namespace autonovi {
namespace {

using testing::MakeNeighbor;

struct Scene {
  RoadMap map = testing::MakeStraightRoad(2, 600.0, 20.0);
  dynamics::DynamicsProfile profile = testing::TestProfile();
  PlanningGrid grid;
  dynamics::KinematicState ego = testing::MakeEgo(100.0, 1.6, 0.0, 14.0);
  std::vector<Neighbor> neighbors;
  NeighborPrediction prediction;
  CollisionChecker checker;
  CandidateSet candidates;
  LaneReference lanes;
  std::vector<CostWeights::Proximity> proximity;
  CostContext cost;
  GuidingArc arc;
  std::vector<LaneId> seq;

  // Candidates: straight on, and steering left into lane in_1 (both at 14 m/s).
  void Build() {
    const int k = grid.intervals();
    prediction.Predict(map, neighbors, grid.dt_s, k, PredictionConfig{});
    const EgoShape shape{profile.length_m, profile.width_m, 0.0};
    checker.Prepare(&prediction, shape, CollisionConfig{});
    checker.StartFrom(ego);
    candidates.Reset(k + 1, 4);
    candidates.rollouts().Reset(ego, grid.dt_s, k, &profile);
    for (double steer : {0.0, 0.02, 0.04}) {
      Candidate c;
      c.speed_mps = 14.0;
      c.steer_rad = steer;
      c.feasible = true;
      c.rolled_out = true;
      const int idx = candidates.Add(c);
      Rollout(ego, 14.0, steer, grid.dt_s, k, profile, candidates.traj(idx));
    }
    seq = {map.FindLane("in_0")};
    BuildLaneReference(map, seq, 100.0, 5.0, 120.0, 1.0, "passenger", &lanes);
    CostWeights w;
    proximity.assign(neighbors.size(), w.ProximityFor(w.TypeConstant(NeighborType::kVehicle)));
    cost.lanes = &lanes;
    cost.prediction = &prediction;
    cost.proximity = &proximity;
    cost.ego = shape;
    cost.weights = w;
    cost.target_speed_mps = 14.0;
    cost.dt_s = grid.dt_s;
    arc = ArcThroughPoints(Vec2(100.0, 1.6), Vec2(121.0, 1.6), Vec2(142.0, 1.6));
  }
  SelectionInput Input(bool prune) {
    SelectionInput in;
    in.map = &map;
    in.candidates = &candidates;
    in.checker = &checker;
    in.prediction = &prediction;
    in.lanes = &lanes;
    in.cost = &cost;
    in.arc = &arc;
    in.guide_speed_mps = 14.0;
    in.start = Vec2(ego.x_m, ego.y_m);
    in.ego_length_m = profile.length_m;
    in.ego_width_m = profile.width_m;
    in.grid = grid;
    in.prune = prune;
    return in;
  }
};

TEST(Selection, FollowerGapRanksACutInDown) {
  Scene s;
  // A car in the left lane 6 m behind the ego's centre at the same speed:
  // box gap ~1.5 m, far below 2.5 m + 0.5 s * 14 m/s.
  const LaneId left = s.map.FindLane("in_1");
  s.neighbors.push_back(MakeNeighbor("f", NeighborType::kVehicle, Vec2(94.0, 4.8), 0.0, 14.0, 4.5, 1.8, left));
  s.neighbors.back().lane_s_m = 94.0;
  s.Build();
  SelectionConfig cfg;
  const SelectionInput in = s.Input(false);
  EXPECT_FALSE(CutsInFront(in, cfg, s.candidates.traj(0), s.candidates.num_samples()));
  EXPECT_TRUE(CutsInFront(in, cfg, s.candidates.traj(2), s.candidates.num_samples()));
  CandidateSelector sel;
  SelectionCounts counts;
  const int chosen = sel.Select(in, cfg, &counts);
  EXPECT_EQ(chosen, 0);
  EXPECT_EQ(sel.fates()[2], CandidateFate::kFollowerGap);
  // The same choice by branch and bound.
  CandidateSelector pruned;
  SelectionCounts pc;
  EXPECT_EQ(pruned.Select(s.Input(true), cfg, &pc), chosen);
}

// The follower brakes at no more than b_f = 4.05 m/s^2 while faster than the
// ego and keeps 2.5 m + 0.5 s * v_f(t) throughout. At equal speeds that is
// the plain 2.5 m + 0.5 s * v; behind an ego that stands, a follower at 5 m/s
// closes 2.58 m before its time gap stops shrinking faster than its speed (at
// v_f = t_h b_f = 2.03 m/s): 2.58 + 2.5 + 1.01 = 6.09 m; an ego pulling away
// at 2 m/s^2 asks 5 + max_t (2.975 t - 3.025 t^2) = 5.73 m; 8 m/s ahead of a
// car at 21 m/s needs far more than the 13 m that ended in a collision.
TEST(Selection, AFasterFollowerNeedsRoomToBrakeToTheEgosSpeed) {
  SelectionConfig cfg;
  const double dt = 0.1;
  auto speeds = [&](double v0, double a) {
    std::vector<dynamics::KinematicState> v(31);
    for (int i = 0; i <= 30; ++i) v[static_cast<size_t>(i)].speed_mps = std::max(0.0, v0 + a * dt * i);
    return v;
  };
  auto keeps = [&](double gap, double vf, const std::vector<dynamics::KinematicState>& ve) {
    return FollowerKeepsGap(cfg, gap, vf, ve.data(), static_cast<int>(ve.size()), dt);
  };
  EXPECT_TRUE(keeps(9.55, 14.0, speeds(14.0, 0.0)));
  EXPECT_FALSE(keeps(9.45, 14.0, speeds(14.0, 0.0)));
  EXPECT_TRUE(keeps(6.15, 5.0, speeds(0.0, 0.0)));
  EXPECT_FALSE(keeps(6.03, 5.0, speeds(0.0, 0.0)));
  EXPECT_TRUE(keeps(5.80, 5.0, speeds(0.0, 2.0)));
  EXPECT_FALSE(keeps(5.65, 5.0, speeds(0.0, 2.0)));
  EXPECT_FALSE(keeps(13.0, 21.0, speeds(8.0, 0.0)));
  EXPECT_FALSE(keeps(13.0, 21.0, speeds(8.0, 2.0)));
  // A slower follower falls back: the standstill and time gap only.
  EXPECT_TRUE(keeps(7.55, 10.0, speeds(14.0, 0.0)));
  EXPECT_FALSE(keeps(7.45, 10.0, speeds(14.0, 0.0)));
  // In a scene: a car 25 m back in the left lane at 24 m/s against the ego's
  // 14 m/s, collision-free over the horizon, is still a cut-in.
  Scene s;
  const LaneId left = s.map.FindLane("in_1");
  s.neighbors.push_back(MakeNeighbor("f", NeighborType::kVehicle, Vec2(75.0, 4.8), 0.0, 24.0, 4.5, 1.8, left));
  s.neighbors.back().lane_s_m = 75.0;
  s.Build();
  const SelectionInput in = s.Input(false);
  EXPECT_TRUE(CutsInFront(in, cfg, s.candidates.traj(2), s.candidates.num_samples()));
  // At the ego's speed it is not.
  Scene same;
  same.neighbors.push_back(MakeNeighbor("f", NeighborType::kVehicle, Vec2(75.0, 4.8), 0.0, 14.0, 4.5, 1.8, left));
  same.neighbors.back().lane_s_m = 75.0;
  same.Build();
  EXPECT_FALSE(CutsInFront(same.Input(false), cfg, same.candidates.traj(2), same.candidates.num_samples()));
}

// The plain definition of TooCloseToMovingTraffic: the exact box distance at
// every sample, no cull.
bool TooCloseByDefinition(const SelectionInput& in, const SelectionConfig& cfg,
                          const dynamics::KinematicState* tr, int num_samples) {
  const NeighborPrediction& pred = *in.prediction;
  for (int n = 0; n < pred.num_neighbors(); ++n) {
    if (pred.type(n) != NeighborType::kVehicle || !pred.follows_lane(n) ||
        pred.poses_of(n)[0].speed_mps < cfg.lane_change_clearance_min_speed_mps)
      continue;
    auto dist = [&](int j) {
      const PredictedPose& q = pred.poses_of(n)[j];
      const Vec2 pe = in.checker->ego().BoxCenter(tr[j]);
      const BoxPair b{q.cos_h, q.sin_h, 0.5 * pred.length_m(n), 0.5 * pred.width_m(n),
                      std::cos(tr[j].heading_rad), std::sin(tr[j].heading_rad),
                      0.5 * in.ego_length_m, 0.5 * in.ego_width_m};
      return BoxDistance(b, pe.x() - q.x_m, pe.y() - q.y_m);
    };
    const double d0 = dist(0);
    for (int j = 1; j < num_samples; ++j) {
      const double d = dist(j);
      if (d < cfg.lane_change_clearance_m && d < d0 - 0.05) return true;
    }
  }
  return false;
}

// The circle cull of TooCloseToMovingTraffic skips only samples whose boxes
// are farther apart than the clearance: over cars in the left lane from 30 m
// behind to 30 m ahead, faster and slower than the ego, the result is the
// plain definition's for every candidate, and both results occur.
TEST(Selection, ClearanceCullChangesNoResult) {
  int close = 0, clear = 0;
  const LaneId left = testing::MakeStraightRoad(2, 600.0, 20.0).FindLane("in_1");
  for (double dx = -30.0; dx <= 30.0; dx += 1.5) {
    for (double v : {8.0, 14.0, 20.0}) {
      Scene s;
      s.neighbors.push_back(MakeNeighbor("c", NeighborType::kVehicle, Vec2(100.0 + dx, 4.8), 0.0, v,
                                         4.5, 1.8, left));
      s.neighbors.back().lane_s_m = 100.0 + dx;
      s.Build();
      SelectionConfig cfg;
      const SelectionInput in = s.Input(false);
      for (int c = 0; c < s.candidates.size(); ++c) {
        const int ns = s.candidates.num_samples();
        const bool want = TooCloseByDefinition(in, cfg, s.candidates.traj(c), ns);
        EXPECT_EQ(TooCloseToMovingTraffic(in, cfg, s.candidates.traj(c), ns), want)
            << "dx " << dx << " v " << v << " candidate " << c;
        (want ? close : clear) += 1;
      }
    }
  }
  EXPECT_GT(close, 0);
  EXPECT_GT(clear, 0);
}

TEST(Selection, WithoutAFollowerTheCutInIsNoLongerRankedDown) {
  Scene s;
  s.Build();
  SelectionConfig cfg;
  const SelectionInput in = s.Input(false);
  EXPECT_FALSE(CutsInFront(in, cfg, s.candidates.traj(2), s.candidates.num_samples()));
  CandidateSelector sel;
  SelectionCounts counts;
  sel.Select(in, cfg, &counts);
  EXPECT_NE(sel.fates()[2], CandidateFate::kFollowerGap);
}

TEST(Selection, ForbiddenLaneChangeIsTheLastResort) {
  Scene s;
  s.Build();
  SelectionConfig cfg;
  SelectionInput in = s.Input(false);
  in.allow_lane_change = false;
  CandidateSelector sel;
  SelectionCounts counts;
  const int chosen = sel.Select(in, cfg, &counts);
  ASSERT_GE(chosen, 0);
  EXPECT_FALSE(sel.costs()[static_cast<size_t>(chosen)].lane_changed);
  EXPECT_EQ(sel.fates()[2], CandidateFate::kLaneChangeBlocked);
}

TEST(Selection, NothingFreeShrinksTheHorizonThenGivesUp) {
  Scene s;
  // A wall of stopped cars across the road 30 m ahead (and beyond its left
  // edge): every candidate hits it after ~1.8 s, so the horizon shrinks.
  for (double y : {1.6, 4.8, 8.0, 11.2})
    s.neighbors.push_back(MakeNeighbor("w" + std::to_string(y), NeighborType::kVehicle, Vec2(130.0, y), 0.0, 0.0));
  s.Build();
  for (int c = 0; c < s.candidates.size(); ++c)
    s.candidates[c].hit = s.checker.Check(s.candidates.traj(c), s.candidates.num_samples());

  SelectionConfig cfg;
  CandidateSelector sel;
  SelectionCounts counts;
  const int chosen = sel.Select(s.Input(false), cfg, &counts);
  ASSERT_GE(chosen, 0);
  EXPECT_LT(sel.used_samples(), s.candidates.num_samples());
  cfg.shrink_fractions.clear();
  EXPECT_EQ(sel.Select(s.Input(false), cfg, &counts), -1);
}

// The way back stays open: a lane change under way into the left lane, which
// is a wrong lane of the next maneuver (its source lane is in_0, the ego's),
// is carried on while the maneuver point p_m is far, and ranked after staying
// once the candidate would end nearer p_m than the least road a lane change
// back needs (8 m here, LeastRoomToLeaveWrongLane's floor).
TEST(Selection, ALaneChangeThatLosesTheManeuverRanksAfterKeepingTheRoute) {
  Scene s;
  s.Build();
  // Steering into the middle of the left lane by the horizon's end.
  Candidate c;
  c.speed_mps = 14.0;
  c.steer_rad = 0.01;
  c.feasible = true;
  c.rolled_out = true;
  const int left = s.candidates.Add(c);
  const int k = s.grid.intervals();
  Rollout(s.ego, 14.0, 0.01, s.grid.dt_s, k, s.profile, s.candidates.traj(left));
  const dynamics::KinematicState& end = s.candidates.traj(left)[k];
  int hint = s.lanes.ego_index;
  double lat = 0.0;
  ASSERT_EQ(s.lanes.Locate(Vec2(end.x_m, end.y_m), &hint, &lat), 1);
  s.lanes.intended = 1;
  s.lanes.has_maneuver = true;
  s.lanes.wrong_lane = {false, false, true};
  s.lanes.changes_to_source = {0, 0, 1};
  // Prices that do not depend on p_m (c_mdist off) and make the change the
  // cheaper candidate: only the order can tell the two cases apart.
  s.cost.weights.mdist = 0.0;
  s.cost.weights.lane = 8.0;
  SelectionConfig cfg;
  auto choose = [&](double maneuver_x, bool prune, CandidateSelector* sel, double room = 8.0) {
    s.lanes.maneuver_point = Vec2(maneuver_x, 1.6);
    SelectionInput in = s.Input(prune);
    in.room_to_return_m = {0.0, 0.0, room};
    SelectionCounts counts;
    return sel->Select(in, cfg, &counts);
  };
  // p_m 60 m beyond the candidate's end: the change goes on.
  CandidateSelector far;
  EXPECT_EQ(choose(end.x_m + 60.0, false, &far), left);
  // p_m 5 m beyond it: staying in the source lane is chosen.
  CandidateSelector near;
  const int chosen = choose(end.x_m + 5.0, false, &near);
  ASSERT_GE(chosen, 0);
  EXPECT_NE(chosen, left);
  EXPECT_EQ(near.fates()[static_cast<size_t>(left)], CandidateFate::kLeavesRoute);
  EXPECT_LT(near.costs()[static_cast<size_t>(left)].total, near.costs()[static_cast<size_t>(chosen)].total)
      << "the order, not the prices, keeps the route";
  CandidateSelector pruned;
  EXPECT_EQ(choose(end.x_m + 5.0, true, &pruned), chosen);
  // Were 5 m enough to change back, the change would go on there too.
  CandidateSelector roomy;
  EXPECT_EQ(choose(end.x_m + 5.0, false, &roomy, 4.0), left);
}

TEST(Selection, FateNames) {
  EXPECT_STREQ(ToString(CandidateFate::kFollowerGap), "follower_gap");
  EXPECT_STREQ(ToString(CandidateFate::kChosen), "chosen");
  EXPECT_STREQ(ToString(CandidateFate::kLeavesRoute), "leaves_route");
}

}  // namespace
}  // namespace autonovi
