// Equivalence of the planner's fast paths with the straightforward ones:
//   * SeparableRollout vs Rollout (dynamics::EvolveToward step by step);
//   * BoxesOverlap / BoxDistance vs the Minkowski polygon O_en
//     (ContainsPoint / DistanceToPolygon of ControlObstacleShapeCS);
//   * EgoSweep's rotated cosines / sines vs std::cos / std::sin;
//   * CollisionChecker::Check (chunk culling, separating axes) vs a brute-force
//     per-sample, per-neighbour Minkowski test;
//   * EvaluateCost vs a plain re-implementation of the cost (polygon distance
//     for c_prox), on the benchmark's synthetic road: same totals to 1e-9
//     relative and the same chosen candidate.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "controller/control_obstacle.h"
#include "controller/cost.h"
#include "controller/planner.h"
#include "controller/prediction.h"
#include "controller/sampling.h"
#include "tests/controller/planner_fixtures.h"

namespace autonovi {
namespace {

using dynamics::KinematicState;

TEST(SeparableRollout, MatchesEvolveTowardStepByStep) {
  const dynamics::DynamicsProfile p = testing::TestProfile();
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> v0(0.0, 25.0), s0(-0.3, 0.3), h0(-3.1, 3.1);
  std::uniform_real_distribution<double> vt(-1.0, 30.0), st(-0.7, 0.7);
  SeparableRollout sep;
  std::vector<KinematicState> ref(31), fast(31);
  double worst_pos = 0.0, worst_ang = 0.0, worst_v = 0.0;
  for (int trial = 0; trial < 40; ++trial) {
    KinematicState x0;
    x0.x_m = 100.0 * trial;
    x0.y_m = -50.0 + trial;
    x0.heading_rad = h0(rng);
    x0.speed_mps = trial % 7 == 0 ? 0.0 : v0(rng);
    x0.steer_rad = s0(rng);
    sep.Reset(x0, 0.1, 30, &p);
    // Repeated targets exercise the profile cache.
    std::vector<double> speeds{vt(rng), vt(rng), vt(rng), 0.0, x0.speed_mps};
    std::vector<double> steers{st(rng), st(rng), 0.0, x0.steer_rad};
    for (double v : speeds) {
      for (double s : steers) {
        Rollout(x0, v, s, 0.1, 30, p, ref.data());
        sep.Rollout(v, s, fast.data());
        for (int i = 0; i <= 30; ++i) {
          worst_pos = std::max({worst_pos, std::abs(ref[i].x_m - fast[i].x_m),
                                std::abs(ref[i].y_m - fast[i].y_m)});
          worst_ang = std::max({worst_ang, std::abs(ref[i].heading_rad - fast[i].heading_rad),
                                std::abs(ref[i].steer_rad - fast[i].steer_rad)});
          worst_v = std::max(worst_v, std::abs(ref[i].speed_mps - fast[i].speed_mps));
        }
      }
    }
    EXPECT_EQ(sep.num_speed_profiles(), static_cast<int>(speeds.size()) - (x0.speed_mps == 0.0));
  }
  EXPECT_LT(worst_pos, 1e-9);
  EXPECT_LT(worst_ang, 1e-12);
  EXPECT_LT(worst_v, 1e-12);
}

// The stopping control's profile (a target capped by the braking curve at
// the distance covered) is also computed once per (target, stop distance)
// and equals the step-by-step rollout.
TEST(SeparableRollout, StoppingProfilesMatchEvolveToward) {
  const dynamics::DynamicsProfile p = testing::TestProfile();
  const BrakingCurve curve{2.5, 0.1};
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> v0(0.0, 20.0), s0(-0.2, 0.2), d0(0.05, 80.0);
  SeparableRollout sep;
  std::vector<KinematicState> ref(31), fast(31);
  double worst = 0.0;
  for (int trial = 0; trial < 40; ++trial) {
    KinematicState x0;
    x0.heading_rad = 0.1 * trial;
    x0.speed_mps = v0(rng);
    x0.steer_rad = s0(rng);
    sep.Reset(x0, 0.1, 30, &p);
    sep.set_braking(curve);
    const double d = d0(rng), v = x0.speed_mps + 3.0;
    for (double stop : {d, d, std::numeric_limits<double>::infinity()}) {
      Rollout(x0, v, 0.05, 0.1, 30, p, ref.data(), stop, curve);
      sep.Rollout(v, 0.05, fast.data(), stop);
      for (int i = 0; i <= 30; ++i) {
        worst = std::max({worst, std::abs(ref[i].x_m - fast[i].x_m), std::abs(ref[i].y_m - fast[i].y_m),
                          std::abs(ref[i].speed_mps - fast[i].speed_mps)});
      }
    }
    EXPECT_EQ(sep.num_speed_profiles(), 2);  // the repeated stop reuses its profile
  }
  EXPECT_LT(worst, 1e-9);
}

BoxPair RandomPair(std::mt19937& rng, double* dx, double* dy) {
  std::uniform_real_distribution<double> ang(-3.2, 3.2), len(0.3, 12.0), wid(0.3, 3.0),
      off(-12.0, 12.0);
  const double hn = ang(rng), he = ang(rng);
  *dx = off(rng);
  *dy = off(rng);
  return BoxPair{std::cos(hn), std::sin(hn), 0.5 * len(rng), 0.5 * wid(rng),
                 std::cos(he), std::sin(he), 0.5 * len(rng), 0.5 * wid(rng)};
}

TEST(BoxPairGeometry, MatchesMinkowskiPolygon) {
  std::mt19937 rng(5);
  int overlaps = 0;
  for (int k = 0; k < 20000; ++k) {
    double dx, dy;
    const BoxPair b = RandomPair(rng, &dx, &dy);
    const ConvexPolygon o =
        ControlObstacleShapeCS(b.nc, b.ns, 2.0 * b.n_half_len, 2.0 * b.n_half_wid, b.ec, b.es,
                               2.0 * b.e_half_len, 2.0 * b.e_half_wid);
    const double d_ref = DistanceToPolygon(o, Vec2(dx, dy));
    const double d = BoxDistance(b, dx, dy);
    ASSERT_NEAR(d, d_ref, 1e-9) << "case " << k;
    if (d_ref > 1e-9) {
      ASSERT_FALSE(BoxesOverlap(b, dx, dy)) << "case " << k;
    }
    if (ContainsPoint(o, Vec2(dx, dy))) {
      ++overlaps;
      // Inside by more than rounding: both agree.
      ASSERT_TRUE(BoxesOverlap(b, dx, dy)) << "case " << k;
    }
  }
  EXPECT_GT(overlaps, 1000);  // both branches exercised
}

TEST(BoxPairGeometry, AlignedBoxesClosedForm) {
  // Ego 4 x 2 at (10, 3), neighbour 2 x 2 at the origin, both heading +x:
  // gaps 10 - 2 - 1 = 7 along x and 3 - 1 - 1 = 1 along y.
  const BoxPair b{1.0, 0.0, 1.0, 1.0, 1.0, 0.0, 2.0, 1.0};
  EXPECT_NEAR(BoxDistance(b, 10.0, 3.0), std::hypot(7.0, 1.0), 1e-12);
  EXPECT_NEAR(BoxDistance(b, 0.0, 3.0), 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(BoxDistance(b, 2.9, 1.9), 0.0);
  EXPECT_TRUE(BoxesOverlap(b, 3.0, 2.0));   // touching corners
  EXPECT_FALSE(BoxesOverlap(b, 3.01, 0.0));
}

TEST(EgoSweep, RotatedTrigMatchesLibm) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> step(-0.4, 0.4), start(-4.0, 4.0);
  std::vector<KinematicState> traj(31);
  EgoSweep sw;
  double worst = 0.0;
  for (int trial = 0; trial < 200; ++trial) {
    double h = start(rng);
    for (int i = 0; i < 31; ++i) {
      traj[i].x_m = i;
      traj[i].y_m = -i;
      traj[i].heading_rad = h;
      h += trial % 10 == 0 ? 1.5 : step(rng);  // some steps beyond the series range
    }
    sw.Compute(EgoShape{4.0, 1.8, 1.2}, traj.data(), 31, 1, 2.5, 1.1, 0.5);
    for (int i = 0; i < 31; ++i) {
      worst = std::max({worst, std::abs(sw.c[i] - std::cos(traj[i].heading_rad)),
                        std::abs(sw.s[i] - std::sin(traj[i].heading_rad))});
      ASSERT_NEAR(sw.x[i], traj[i].x_m + 1.2 * std::cos(traj[i].heading_rad), 1e-12);
      if (i < 1) continue;
      // The bounds hold every corner of the box (half sizes 2.5 x 1.1, 0.5 m
      // ahead of the footprint centre).
      const OrientedBox box{Vec2(sw.x[i], sw.y[i]) + 0.5 * HeadingVector(traj[i].heading_rad),
                            traj[i].heading_rad, 5.0, 2.2};
      const Aabb& cb = sw.chunk_bounds[static_cast<size_t>(i / EgoSweep::kChunk)];
      for (const Vec2& k : box.Corners()) {
        ASSERT_TRUE(k.x() >= cb.min_x - 1e-9 && k.x() <= cb.max_x + 1e-9 &&
                    k.y() >= cb.min_y - 1e-9 && k.y() <= cb.max_y + 1e-9);
        ASSERT_TRUE(sw.bounds.OverlapsWithin(Aabb{k.x(), k.y(), k.x(), k.y()}, 1e-9));
      }
    }
  }
  EXPECT_LT(worst, 1e-13);
}

// Synthetic road of the benchmark: 4 lanes, ego at x = 800 m on in_1.
struct Scene {
  RoadMap map = testing::MakeStraightRoad(4, 2000.0, 16.0);
  dynamics::DynamicsProfile profile = testing::TestProfile();
  std::vector<Neighbor> neighbors;
  KinematicState ego = testing::MakeEgo(800.0, 4.8, 0.0, 14.0);
};

Scene MakeScene(int n, unsigned seed) {
  Scene s;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> xs(-60.0, 60.0), speed(0.0, 16.0), head(-0.2, 0.2);
  std::uniform_int_distribution<int> lane(0, 3);
  for (int k = 0; k < n; ++k) {
    const int l = lane(rng);
    const double dx = xs(rng);
    const NeighborType t = k % 7 == 3 ? NeighborType::kPedestrian
                                      : (k % 5 == 1 ? NeighborType::kCyclist : NeighborType::kVehicle);
    const bool ped = t == NeighborType::kPedestrian;
    const LaneId lid = ped ? kNone : s.map.FindLane("in_" + std::to_string(l));
    s.neighbors.push_back(testing::MakeNeighbor("n" + std::to_string(k), t,
                                                Vec2(800.0 + dx, 1.6 + 3.2 * l), head(rng),
                                                ped ? 1.3 : speed(rng), ped ? 0.5 : 4.5,
                                                ped ? 0.5 : 1.8, lid));
  }
  return s;
}

// Brute force: every neighbour, every sample, the Minkowski polygon, with the
// margins of CollisionConfig at full scale (no StartFrom): the ego box grown
// by the safety margin and extended by the front margin ahead (not for an
// obstruction), pedestrians and cyclists grown by the vulnerable margin.
CollisionHit CheckReference(const NeighborPrediction& pred, const EgoShape& shape,
                            const CollisionConfig& cfg, const KinematicState* traj, int ns) {
  const double wid = shape.width_m + 2.0 * cfg.safety_margin_m;
  CollisionHit hit;
  for (int i = cfg.first_sample; i < std::min(ns, pred.num_samples()); ++i) {
    for (int n = 0; n < pred.num_neighbors(); ++n) {
      const PredictedPose& q = pred.pose(n, i);
      const NeighborType t = pred.type(n);
      const double front = t == NeighborType::kObstruction ? 0.0 : cfg.front_margin_m;
      const double len = shape.length_m + 2.0 * cfg.safety_margin_m + front;
      const double vm = t == NeighborType::kPedestrian || t == NeighborType::kCyclist
                            ? 2.0 * cfg.vulnerable_margin_m : 0.0;
      const ConvexPolygon o = ControlObstacleShape(q.heading_rad, pred.length_m(n) + vm,
                                                   pred.width_m(n) + vm, traj[i].heading_rad, len, wid);
      const Vec2 c = shape.BoxCenter(traj[i]) + 0.5 * front * HeadingVector(traj[i].heading_rad);
      if (ContainsPoint(o, c - Vec2(q.x_m, q.y_m))) {
        hit.neighbor = n;
        hit.sample = i;
        return hit;
      }
    }
  }
  return hit;
}

TEST(CollisionChecker, MatchesBruteForce) {
  int collisions = 0, checked = 0;
  for (unsigned seed = 1; seed <= 6; ++seed) {
    Scene s = MakeScene(40, seed);
    NeighborPrediction pred;
    pred.Predict(s.map, s.neighbors, 0.1, 30);
    const EgoShape shape{s.profile.length_m, s.profile.width_m, 0.3};
    const CollisionConfig cfg{};
    CollisionChecker checker;
    checker.Prepare(&pred, shape, cfg);
    SamplingConfig sc;
    sc.candidate_count = 200;
    SamplingInput in;
    in.ego = s.ego;
    in.guide_speed_mps = 16.0;
    CandidateSet cands;
    SampleCandidates(in, SamplingBias{}, s.profile, sc, checker, &cands);
    for (int c = 0; c < cands.size(); ++c) {
      if (!cands[c].feasible) continue;
      for (int ns : {31, 17}) {
        const CollisionHit a = checker.Check(cands.traj(c), ns);
        const CollisionHit b = CheckReference(pred, shape, cfg, cands.traj(c), ns);
        ASSERT_EQ(a.sample, b.sample) << "seed " << seed << " candidate " << c;
        ASSERT_EQ(a.neighbor, b.neighbor) << "seed " << seed << " candidate " << c;
        collisions += a.collides();
        ++checked;
      }
    }
  }
  EXPECT_GT(collisions, 50);
  EXPECT_GT(collisions, 0);
  EXPECT_LT(collisions, checked);
}

// The cost as written in cost.h, term by term, with the polygon distance.
double CostReference(const CostContext& cx, const KinematicState* traj, int ns) {
  const LaneReference& lr = *cx.lanes;
  const CostWeights& w = cx.weights;
  int hint = lr.ego_index;
  double total = 0.0;
  const double margin = 0.5 * cx.ego.width_m - w.road_edge_tolerance_m;
  const double left_edge = lr.offset_m[2] + lr.half_width_m[2] - margin;
  const double right_edge = lr.offset_m[0] - lr.half_width_m[0] + margin;
  const NeighborPrediction& pred = *cx.prediction;
  const double r_e = 0.5 * std::hypot(cx.ego.length_m, cx.ego.width_m);
  for (int i = 1; i < ns; ++i) {
    const KinematicState& s = traj[i];
    const Vec2 p(s.x_m, s.y_m);
    double lat = 0.0;
    const int idx = lr.Locate(p, &hint, &lat);
    const double off = lat - lr.offset_m[static_cast<size_t>(idx + 1)];
    total += w.vel * std::pow(cx.target_speed_mps - s.speed_mps, 2) + w.drift * off * off;
    total += w.offroad * (lat > left_edge || lat < right_edge);
    total += w.accel * std::abs(s.speed_mps - traj[i - 1].speed_mps) / cx.dt_s;
    total += w.yawr * std::abs(WrapAngle(s.heading_rad - traj[i - 1].heading_rad)) / cx.dt_s;
    total += w.lane * (idx != lr.intended);
    if (lr.has_maneuver && lr.wrong_lane[static_cast<size_t>(idx + 1)])
      total += w.mdist / std::max((p - lr.maneuver_point).norm(), w.min_maneuver_distance_m);
    const Vec2 e = cx.ego.BoxCenter(s);
    for (int n = 0; n < pred.num_neighbors(); ++n) {
      const double c_type = (*cx.proximity)[static_cast<size_t>(n)].c_type;
      if (c_type <= 0.0) continue;
      const double reach = r_e + pred.radius_m(n) +
                           std::min(w.prox_cutoff_m, std::log(std::max(c_type / w.prox_epsilon, 1.0)));
      const PredictedPose& q = pred.pose(n, i);
      const Vec2 rel = e - Vec2(q.x_m, q.y_m);
      if (rel.norm() > reach) continue;
      const ConvexPolygon o = ControlObstacleShape(q.heading_rad, pred.length_m(n), pred.width_m(n),
                                                   s.heading_rad, cx.ego.length_m, cx.ego.width_m);
      total += c_type * std::exp(-DistanceToPolygon(o, rel));
    }
  }
  const Vec2 disp(traj[ns - 1].x_m - traj[0].x_m, traj[ns - 1].y_m - traj[0].y_m);
  const double tn = cx.target_displacement.norm();
  const Vec2 dir = cx.target_displacement / tn;
  total += w.prog * (cx.target_displacement - disp.dot(dir) * dir).norm() /
           std::max(tn, w.min_progress_norm_m);
  return total;
}

TEST(EvaluateCost, MatchesReferenceAndPicksTheSameCandidate) {
  for (unsigned seed = 11; seed <= 16; ++seed) {
    Scene s = MakeScene(30, seed);
    NeighborPrediction pred;
    pred.Predict(s.map, s.neighbors, 0.1, 30);
    const EgoShape shape{s.profile.length_m, s.profile.width_m, 0.4};
    CollisionChecker checker;
    checker.Prepare(&pred, shape, CollisionConfig{});
    SamplingConfig sc;
    SamplingInput in;
    in.ego = s.ego;
    in.guide_speed_mps = 15.0;
    in.has_previous = true;
    in.previous_speed_mps = 13.0;
    in.previous_steer_rad = 0.01;
    CandidateSet cands;
    SampleCandidates(in, SamplingBias{}, s.profile, sc, checker, &cands);
    LaneReference lr;
    const std::vector<LaneId> seq{s.map.FindLane("in_1")};
    BuildLaneReference(s.map, seq, 800.0, 5.0, 150.0, 1.0, "passenger", &lr);
    lr.has_maneuver = seed % 2 == 0;
    lr.maneuver_point = Vec2(900.0, 4.8);
    lr.wrong_lane = {true, false, false};
    std::vector<CostWeights::Proximity> prox(s.neighbors.size());
    CostWeights w;
    for (size_t n = 0; n < prox.size(); ++n)
      prox[n] = w.ProximityFor(w.TypeConstant(s.neighbors[n].type));
    CostContext cx;
    cx.lanes = &lr;
    cx.prediction = &pred;
    cx.proximity = &prox;
    cx.ego = shape;
    cx.weights = w;
    cx.target_speed_mps = 15.0;
    cx.target_displacement = Vec2(45.0, 0.0);
    int best = -1, best_ref = -1;
    double best_cost = std::numeric_limits<double>::infinity(), best_ref_cost = best_cost;
    for (int c = 0; c < cands.size(); ++c) {
      if (!cands[c].feasible) continue;
      const double a = EvaluateCost(cx, cands.traj(c), 31).total;
      const double b = CostReference(cx, cands.traj(c), 31);
      ASSERT_NEAR(a, b, 1e-9 * std::max(1.0, std::abs(b))) << "seed " << seed << " candidate " << c;
      if (a < best_cost) best_cost = a, best = c;
      if (b < best_ref_cost) best_ref_cost = b, best_ref = c;
    }
    EXPECT_GE(best, 0);
    EXPECT_EQ(best, best_ref) << "seed " << seed;
  }
}

// The planner's branch-and-bound selection (PlannerConfig::prune_candidates)
// picks exactly what evaluating every candidate picks, over a few updates
// (previous-solution samples included) in random traffic, for several
// candidate counts.
TEST(PlannerPruning, ChoosesWhatFullEvaluationChooses) {
  int compared = 0, pruned_checks = 0, full_checks = 0;
  for (unsigned seed = 21; seed <= 32; ++seed) {
    for (int count : {50, 150}) {
      Scene s = MakeScene(static_cast<int>(10 + 3 * (seed % 8)), seed);
      WorldSnapshot snap;
      snap.ego.box = OrientedBox{Vec2(s.ego.x_m, s.ego.y_m), 0.0, s.profile.length_m, s.profile.width_m};
      snap.ego.speed_mps = s.ego.speed_mps;
      snap.ego.lane = s.map.FindLane("in_1");
      snap.neighbors = s.neighbors;
      PlannerConfig full_cfg;
      full_cfg.sampling.candidate_count = count;
      full_cfg.prune_candidates = false;
      PlannerConfig pruned_cfg = full_cfg;
      pruned_cfg.prune_candidates = true;
      Planner full(s.map, s.profile, full_cfg), pruned(s.map, s.profile, pruned_cfg);
      PlannerState fs, ps;
      PlanResult a, b;
      for (int step = 0; step < 3; ++step) {
        snap.time_s = 0.1 * step;
        full.Plan(snap, s.ego, fs, false, &a);
        pruned.Plan(snap, s.ego, ps, false, &b);
        ASSERT_EQ(a.target_speed_mps, b.target_speed_mps) << "seed " << seed << " step " << step;
        ASSERT_EQ(a.target_steer_rad, b.target_steer_rad) << "seed " << seed << " step " << step;
        ASSERT_EQ(a.cost.total, b.cost.total);
        ASSERT_EQ(a.emergency, b.emergency);
        ASSERT_EQ(a.horizon_used_s, b.horizon_used_s);
        ++compared;
        full_checks += a.timing.collision_checked;
        pruned_checks += b.timing.collision_checked;
      }
    }
  }
  EXPECT_EQ(compared, 72);
  EXPECT_LT(pruned_checks, full_checks);  // the pruning does prune
}

// Standing at a red light among standing and passing traffic: every
// candidate is sampled at speed 0, so all keep the start pose; the pruned
// selection costs one of them and still picks what evaluating all of them
// picks (the same command, total and horizon).
// With a car closing in from behind in the ego's lane nothing is free over
// the whole horizon, and the shrunk horizons re-select among every
// candidate's known first collision.
TEST(PlannerPruning, AStandingEgoChoosesWhatFullEvaluationChooses) {
 for (const bool closing : {false, true}) {
  SCOPED_TRACE(closing ? "a car closing in from behind" : "standing traffic");
  Scene s;
  s.ego = testing::MakeEgo(800.0, 4.8, 0.0, 0.0);
  const auto car = [&](const std::string& id, int lane, double x, double v) {
    const LaneId l = s.map.FindLane("in_" + std::to_string(lane));
    return testing::MakeNeighbor(id, NeighborType::kVehicle, Vec2(x, 1.6 + 3.2 * lane), 0.0, v, 4.5, 1.8, l);
  };
  s.neighbors = {car("behind", 1, 792.0, 0.0), car("left", 2, 801.0, 0.0), car("right", 0, 799.0, 0.0),
                 car("passing", 3, 780.0, 12.0)};
  if (closing) s.neighbors[0] = car("closing", 1, 775.0, 12.0);
  WorldSnapshot snap;
  snap.ego.box = OrientedBox{Vec2(s.ego.x_m, s.ego.y_m), 0.0, s.profile.length_m, s.profile.width_m};
  snap.ego.speed_mps = 0.0;
  snap.ego.lane = s.map.FindLane("in_1");
  snap.ego.lane_s_m = 800.0;
  snap.neighbors = s.neighbors;
  SignalAhead red;
  red.tls_id = "J";
  red.link_index = 0;
  red.state = SignalState::kRed;
  red.lane = snap.ego.lane;
  red.distance_m = 0.5;  // front bumper half a metre before the line
  snap.signal = red;
  PlannerConfig full_cfg;
  full_cfg.prune_candidates = false;
  PlannerConfig pruned_cfg = full_cfg;
  pruned_cfg.prune_candidates = true;
  Planner full(s.map, s.profile, full_cfg), pruned(s.map, s.profile, pruned_cfg);
  PlannerState fs, ps;
  PlanResult a, b;
  int shrunk = 0;
  for (int step = 0; step < 3; ++step) {
    snap.time_s = 0.1 * step;
    full.Plan(snap, s.ego, fs, false, &a);
    pruned.Plan(snap, s.ego, ps, false, &b);
    ASSERT_EQ(a.target_speed_mps, 0.0) << "step " << step;
    ASSERT_EQ(a.target_speed_mps, b.target_speed_mps) << "step " << step;
    ASSERT_EQ(a.target_steer_rad, b.target_steer_rad) << "step " << step;
    ASSERT_EQ(a.cost.total, b.cost.total) << "step " << step;
    ASSERT_EQ(a.horizon_used_s, b.horizon_used_s) << "step " << step;
    ASSERT_EQ(a.emergency, b.emergency) << "step " << step;
    if (closing) {
      shrunk += a.horizon_used_s < 3.0 ? 1 : 0;
    } else {
      EXPECT_GT(a.timing.costed, 10) << "step " << step;
      EXPECT_LE(b.timing.costed, 2) << "step " << step;
    }
  }
  if (closing) EXPECT_GE(shrunk, 1);  // the re-selection over shorter horizons ran
 }
}

}  // namespace
}  // namespace autonovi
