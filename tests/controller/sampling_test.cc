// Trajectory sampling (controller/sampling.h), one stated rule per test: the
// guide candidate, the even grid and its bias, the previous-solution and
// wide-steer candidates, the feasibility verdicts and the rollouts. The
// default scene: the hatchback profile at (0, 0) heading +x at 10 m/s, v' =
// 10 m/s, phi' = 0, dt = 0.1 s, K = 30 (a 3 s horizon), no neighbours.
#include "controller/sampling.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "controller/prediction.h"
#include "tests/controller/planner_fixtures.h"

namespace autonovi {
namespace {

using dynamics::KinematicState;
using testing::MakeNeighbor;

struct Scene {
  dynamics::DynamicsProfile profile = testing::TestProfile();
  RoadMap map;  // off-lane neighbours only
  std::vector<Neighbor> neighbors;
  NeighborPrediction prediction;
  CollisionChecker checker;
  SamplingInput in;
  SamplingBias bias;
  SamplingConfig config;
  CandidateSet out;

  Scene() {
    in.ego = testing::MakeEgo(0.0, 0.0, 0.0, 10.0);
    in.guide_speed_mps = 10.0;
  }
  void Prepare() {
    prediction.Predict(map, neighbors, in.dt_s, in.num_intervals);
    checker.Prepare(&prediction, EgoShape{profile.length_m, profile.width_m, 0.0},
                    CollisionConfig{});
    checker.StartFrom(in.ego);
  }
  void Sample() {
    Prepare();
    SampleCandidates(in, bias, profile, config, checker, &out);
  }
  int Count(CandidateSource src) const {
    int n = 0;
    for (int c = 0; c < out.size(); ++c) n += out[c].source == src;
    return n;
  }
  double Curvature(double steer_rad) const { return std::tan(steer_rad) / profile.wheelbase_m; }
  double Horizon() const { return in.dt_s * in.num_intervals; }
  // The grid's steering half-span, CurvatureSpan(max(v_ego, v')) * steer_span_scale.
  double GridSpan() const {
    return CurvatureSpan(std::max(in.ego.speed_mps, in.guide_speed_mps), config) *
           bias.steer_span_scale;
  }
};

// The largest difference in pose, speed or steering between two trajectories.
double MaxDifference(const KinematicState* a, const KinematicState* b, int n) {
  double worst = 0.0;
  for (int i = 0; i < n; ++i) {
    worst = std::max({worst, std::abs(a[i].x_m - b[i].x_m), std::abs(a[i].y_m - b[i].y_m),
                      std::abs(a[i].heading_rad - b[i].heading_rad),
                      std::abs(a[i].speed_mps - b[i].speed_mps),
                      std::abs(a[i].steer_rad - b[i].steer_rad)});
  }
  return worst;
}

// Rollout: out[0] = x0, then q at each step. From rest with target speed 0
// the ego stays where it is, steering or not.
TEST(SamplingRollout, FromRestAtTargetSpeedZeroStaysPut) {
  const dynamics::DynamicsProfile p = testing::TestProfile();
  const KinematicState x0 = testing::MakeEgo(3.0, 4.0, 0.7, 0.0);
  std::vector<KinematicState> tr(31);
  for (double steer : {0.0, 0.3}) {
    Rollout(x0, 0.0, steer, 0.1, 30, p, tr.data());
    for (int i = 0; i <= 30; ++i) {
      EXPECT_DOUBLE_EQ(tr[i].x_m, 3.0) << i;
      EXPECT_DOUBLE_EQ(tr[i].y_m, 4.0) << i;
      EXPECT_DOUBLE_EQ(tr[i].heading_rad, 0.7) << i;
      EXPECT_EQ(tr[i].speed_mps, 0.0) << i;
    }
  }
}

// At its target speed v and zero steering the ego drives a straight line
// along its heading: sample i lies v i dt from the start, v K dt in all.
TEST(SamplingRollout, ConstantSpeedZeroSteerIsAStraightLineOfLengthVt) {
  const dynamics::DynamicsProfile p = testing::TestProfile();
  const double v = 12.0, h = 0.3;
  const KinematicState x0 = testing::MakeEgo(-5.0, 2.0, h, v);
  std::vector<KinematicState> tr(31);
  Rollout(x0, v, 0.0, 0.1, 30, p, tr.data());
  for (int i = 0; i <= 30; ++i) {
    EXPECT_NEAR(tr[i].x_m, -5.0 + v * 0.1 * i * std::cos(h), 1e-9) << i;
    EXPECT_NEAR(tr[i].y_m, 2.0 + v * 0.1 * i * std::sin(h), 1e-9) << i;
    EXPECT_NEAR(tr[i].heading_rad, h, 1e-12) << i;
    EXPECT_NEAR(tr[i].speed_mps, v, 1e-12) << i;
  }
  EXPECT_NEAR(std::hypot(tr[30].x_m - x0.x_m, tr[30].y_m - x0.y_m), v * 3.0, 1e-9);
}

// Candidate 0 is the guide (v', phi') when that is collision-free, always
// rolled out, with its trajectory the rollout of (v', phi').
TEST(SamplingGuide, TheGuideIsCandidateZeroAndRolledOut) {
  Scene s;
  s.in.guide_steer_rad = 0.02;
  s.in.defer_rollouts = true;  // the guide is rolled out all the same
  s.Sample();
  ASSERT_GE(s.out.size(), 1);
  const Candidate& g = s.out[0];
  EXPECT_EQ(g.source, CandidateSource::kGuide);
  EXPECT_TRUE(g.feasible);
  EXPECT_TRUE(g.rolled_out);
  EXPECT_FALSE(g.hit.collides());
  EXPECT_EQ(g.speed_mps, 10.0);
  EXPECT_EQ(g.steer_rad, 0.02);
  std::vector<KinematicState> ref(31);
  Rollout(s.in.ego, 10.0, 0.02, 0.1, 30, s.profile, ref.data());
  EXPECT_LT(MaxDifference(s.out.traj(0), ref.data(), 31), 1e-9);
  EXPECT_EQ(s.Count(CandidateSource::kGuide), 1);
}

// The guide's speed is the largest collision-free one of v' (1 - j / steps),
// j = 0..guide_speed_steps, at phi': a car standing 25 m ahead rules out the
// higher ones.
TEST(SamplingGuide, TheGuideSearchesDownInEvenStepsForAFreeSpeed) {
  Scene s;
  s.neighbors = {MakeNeighbor("stopped", NeighborType::kVehicle, Vec2(25.0, 0.0), 0.0, 0.0)};
  s.Sample();
  const int steps = s.config.guide_speed_steps;
  std::vector<KinematicState> tr(31);
  int free_j = -1;
  for (int j = 0; j <= steps && free_j < 0; ++j) {
    const double v = 10.0 * (1.0 - static_cast<double>(j) / steps);
    Rollout(s.in.ego, v, 0.0, 0.1, 30, s.profile, tr.data());
    if (!s.checker.Check(tr.data(), 31).collides()) free_j = j;
  }
  ASSERT_GT(free_j, 0);  // v' itself collides
  const Candidate& g = s.out[0];
  EXPECT_EQ(g.source, CandidateSource::kGuide);
  EXPECT_DOUBLE_EQ(g.speed_mps, 10.0 * (1.0 - static_cast<double>(free_j) / steps));
  EXPECT_FALSE(g.hit.collides());
  EXPECT_TRUE(g.rolled_out);
}

// When every speed collides (a car coming head-on) the guide is still
// candidate 0: the trial whose first collision comes latest.
TEST(SamplingGuide, TheGuideIsACandidateEvenWhenEverySpeedCollides) {
  Scene s;
  s.neighbors = {MakeNeighbor("oncoming", NeighborType::kVehicle, Vec2(30.0, 0.0), kPi, 15.0)};
  s.Sample();
  const int steps = s.config.guide_speed_steps;
  std::vector<KinematicState> tr(31);
  int latest = -1;
  for (int j = 0; j <= steps; ++j) {
    Rollout(s.in.ego, 10.0 * (1.0 - static_cast<double>(j) / steps), 0.0, 0.1, 30, s.profile,
            tr.data());
    const CollisionHit hit = s.checker.Check(tr.data(), 31);
    ASSERT_TRUE(hit.collides()) << j;
    latest = std::max(latest, hit.sample);
  }
  const Candidate& g = s.out[0];
  EXPECT_EQ(g.source, CandidateSource::kGuide);
  EXPECT_TRUE(g.rolled_out);
  ASSERT_TRUE(g.hit.collides());
  EXPECT_EQ(g.hit.sample, latest);
}

// Braking envelopes (sampling.h): with the ride envelope on, the grid and
// previous-solution candidates brake at no more than ride_decel_mps2; a car
// standing 10 m ahead of the ego's front at 10 m/s is beyond that (about
// 13 m to rest at 3.85 m/s^2) but within the hatchback's whole envelope, so
// the ride guide search finds no free speed and a second guide, searched
// within the whole envelope, brakes clear of it. With the envelope off
// (ride_decel_mps2 = +inf) there is one guide only.
TEST(SamplingBraking, AnObstacleOnlyHardBrakingAvoidsGetsAFullEnvelopeGuide) {
  for (const bool ride : {true, false}) {
    Scene s;
    if (ride) s.profile.ride_decel_mps2 = dynamics::kRideDecelMps2;
    const double front = 0.5 * s.profile.length_m;
    s.neighbors = {MakeNeighbor("standing", NeighborType::kVehicle, Vec2(front + 10.0 + 2.25, 0.0), 0.0, 0.0)};
    s.Sample();
    std::vector<KinematicState> tr(31);
    Rollout(s.in.ego, 0.0, 0.0, 0.1, 30, s.profile, tr.data(), std::numeric_limits<double>::infinity(),
            BrakingCurve{}, dynamics::BrakeEnvelope::kFull);
    ASSERT_FALSE(s.checker.Check(tr.data(), 31).collides()) << "the whole envelope stops short";
    if (!ride) {
      EXPECT_EQ(s.Count(CandidateSource::kGuide), 1);
      continue;
    }
    Rollout(s.in.ego, 0.0, 0.0, 0.1, 30, s.profile, tr.data(), std::numeric_limits<double>::infinity(),
            BrakingCurve{}, dynamics::BrakeEnvelope::kRide);
    ASSERT_TRUE(s.checker.Check(tr.data(), 31).collides()) << "the ride envelope does not";
    ASSERT_EQ(s.Count(CandidateSource::kGuide), 2);
    EXPECT_EQ(s.out[0].brake, dynamics::BrakeEnvelope::kRide);
    EXPECT_TRUE(s.out[0].hit.collides());
    EXPECT_EQ(s.out[1].source, CandidateSource::kGuide);
    EXPECT_EQ(s.out[1].brake, dynamics::BrakeEnvelope::kFull);
    EXPECT_FALSE(s.out[1].hit.collides());
    // Grid-sourced candidates in the whole envelope are the 18 swerves only
    // (2 sides x 3 fractions x 3 speeds at 10 m/s, SamplingCount).
    int full_grid = 0;
    for (int c = 0; c < s.out.size(); ++c) {
      const Candidate& cand = s.out[c];
      const bool grid = cand.source == CandidateSource::kGrid || cand.source == CandidateSource::kPrevious;
      if (grid && cand.brake == dynamics::BrakeEnvelope::kFull) ++full_grid;
      if (cand.brake != dynamics::BrakeEnvelope::kRide || !cand.rolled_out) continue;
      const KinematicState* t = s.out.traj(c);
      for (int i = 1; i <= 30; ++i) {
        EXPECT_GE((t[i].speed_mps - t[i - 1].speed_mps) / 0.1, -dynamics::kRideDecelMps2 - 1e-9) << c << " " << i;
      }
    }
    EXPECT_EQ(full_grid, 18);
  }
}

// SamplingConfig::candidate_count is the total C, guide, previous-solution
// and wide-steer candidates included.
TEST(SamplingCount, TheTotalIsTheConfiguredCandidateCount) {
  for (int count : {150, 60, 25}) {
    for (bool previous : {false, true}) {
      Scene s;
      s.config.candidate_count = count;
      s.in.has_previous = previous;
      s.in.previous_speed_mps = 9.0;
      s.Sample();
      EXPECT_EQ(s.out.size(), count) << "C = " << count << " previous " << previous;
    }
  }
  // The default split at 10 m/s: 1 guide, lround(0.15 C) = 23 previous-solution
  // and 2 * 3 fractions * 3 speeds = 18 wide-steer (grid-sourced) candidates.
  Scene s;
  s.in.has_previous = true;
  s.in.previous_speed_mps = 9.0;
  s.Sample();
  EXPECT_EQ(s.Count(CandidateSource::kGuide), 1);
  EXPECT_EQ(s.Count(CandidateSource::kPrevious), 23);
  EXPECT_EQ(s.Count(CandidateSource::kGrid), 150 - 1 - 23);
}

// The same for a candidate count below the wide-steer share: C = 10 may hold
// no more than 10 candidates.
TEST(SamplingCount, ASmallCandidateCountIsRespectedWithWideSteering) {
  for (int count : {1, 2, 10, 19}) {
    Scene s;
    s.config.candidate_count = count;
    s.Sample();
    EXPECT_EQ(s.out.size(), count) << "C = " << count;
  }
}

// Grid speeds lie in [v' - 8 k, v' + 1 k] (k = speed_span_scale) with both
// ends sampled; the steering grid spans kappa' + bias +- CurvatureSpan(v) *
// steer_span_scale, ends included (wide-steer candidates switched off here).
TEST(SamplingGrid, SpeedsAndCurvaturesSpanTheBiasedGrid) {
  Scene s;
  s.config.wide_speed_count = 0;
  s.in.guide_steer_rad = 0.01;
  s.bias.speed_span_scale = 0.5;
  s.bias.steer_span_scale = 0.5;
  s.bias.steer_bias_1pm = 0.002;
  s.Sample();
  const double kappa0 = s.Curvature(0.01) + 0.002, span = s.GridSpan();
  EXPECT_DOUBLE_EQ(span, 0.5 * 2.5 / 100.0);
  double v_min = 1e9, v_max = -1e9, dk_min = 1e9, dk_max = -1e9;
  int grid = 0;
  for (int c = 0; c < s.out.size(); ++c) {
    if (s.out[c].source != CandidateSource::kGrid) continue;
    ++grid;
    const double v = s.out[c].speed_mps, dk = s.Curvature(s.out[c].steer_rad) - kappa0;
    EXPECT_GE(v, 10.0 - 8.0 * 0.5 - 1e-12);
    EXPECT_LE(v, 10.0 + 1.0 * 0.5 + 1e-12);
    EXPECT_LE(std::abs(dk), span + 1e-12);
    v_min = std::min(v_min, v);
    v_max = std::max(v_max, v);
    dk_min = std::min(dk_min, dk);
    dk_max = std::max(dk_max, dk);
  }
  EXPECT_EQ(grid, 149);
  EXPECT_NEAR(v_min, 6.0, 1e-12);
  EXPECT_NEAR(v_max, 10.5, 1e-12);
  EXPECT_NEAR(dk_min, -span, 1e-12);
  EXPECT_NEAR(dk_max, span, 1e-12);
}

// The grid's lower end stops at 0 m/s near rest.
TEST(SamplingGrid, SpeedsAreNeverNegative) {
  Scene s;
  s.in.ego.speed_mps = 2.0;
  s.in.guide_speed_mps = 3.0;
  s.Sample();
  double v_min = 1e9;
  for (int c = 0; c < s.out.size(); ++c) v_min = std::min(v_min, s.out[c].speed_mps);
  EXPECT_EQ(v_min, 0.0);
}

// SamplingBias::max_speed_mps caps every candidate, the guide included, and
// max_steer_offset_rad keeps every steering within phi' +- the offset (the
// previous-solution and wide-steer ones too).
TEST(SamplingGrid, TheBiasCapsSpeedAndSteeringOffset) {
  Scene s;
  s.in.guide_steer_rad = 0.03;
  s.in.has_previous = true;
  s.in.previous_speed_mps = 11.0;
  s.in.previous_steer_rad = 0.2;  // far outside the allowed offset
  s.bias.max_speed_mps = 9.0;
  s.bias.max_steer_offset_rad = 0.01;
  s.Sample();
  EXPECT_DOUBLE_EQ(s.out[0].speed_mps, 9.0);
  double v_max = 0.0;
  for (int c = 0; c < s.out.size(); ++c) {
    EXPECT_LE(s.out[c].speed_mps, 9.0) << c;
    EXPECT_LE(std::abs(s.out[c].steer_rad - 0.03), 0.01 + 1e-12) << c;
    v_max = std::max(v_max, s.out[c].speed_mps);
  }
  EXPECT_EQ(v_max, 9.0);
}

// CurvatureSpan(v) = clamp(lateral_accel_span / max(v, min_span_speed)^2,
// min_curvature_span, max_curvature_span).
TEST(SamplingGrid, CurvatureSpanIsTheClampedLateralAccelerationSpan) {
  SamplingConfig c;
  EXPECT_DOUBLE_EQ(CurvatureSpan(10.0, c), 2.5 / 100.0);
  EXPECT_DOUBLE_EQ(CurvatureSpan(5.0, c), 2.5 / 25.0);
  EXPECT_DOUBLE_EQ(CurvatureSpan(1.0, c), 0.25);  // 2.5 / 3^2 = 0.28, above the maximum
  EXPECT_DOUBLE_EQ(CurvatureSpan(0.0, c), 0.25);
  EXPECT_DOUBLE_EQ(CurvatureSpan(30.0, c), 0.004);  // 2.5 / 900 = 0.0028, below the minimum
  c.min_span_speed_mps = 6.0;
  EXPECT_DOUBLE_EQ(CurvatureSpan(5.0, c), 2.5 / 36.0);
  c.max_curvature_span_1pm = 0.05;
  EXPECT_DOUBLE_EQ(CurvatureSpan(5.0, c), 0.05);
}

// Previous-solution candidates come only with has_previous: lround(C f) of
// them (f = previous_fraction, or the bias's override) at v_{t-1} and +-0.5
// m/s, their curvatures within +-(n - 1) / 2 * 0.15 kappa_span of
// kappa_{t-1}, n = ceil(count / 3) steering rows.
TEST(SamplingPrevious, OnlyWithAPreviousSolutionAndAroundIt) {
  Scene none;
  none.Sample();
  EXPECT_EQ(none.Count(CandidateSource::kPrevious), 0);

  Scene s;
  s.in.has_previous = true;
  s.in.previous_speed_mps = 7.0;
  s.in.previous_steer_rad = 0.02;
  s.Sample();
  const int n = 23;  // lround(150 * 0.15)
  EXPECT_EQ(s.Count(CandidateSource::kPrevious), n);
  const double kappa_prev = s.Curvature(0.02);
  const double half = 0.5 * ((n + 2) / 3 - 1) * 0.15 * s.GridSpan();
  for (int c = 0; c < s.out.size(); ++c) {
    if (s.out[c].source != CandidateSource::kPrevious) continue;
    const double v = s.out[c].speed_mps;
    EXPECT_TRUE(std::abs(v - 6.5) < 1e-12 || std::abs(v - 7.0) < 1e-12 || std::abs(v - 7.5) < 1e-12)
        << v;
    EXPECT_LE(std::abs(s.Curvature(s.out[c].steer_rad) - kappa_prev), half + 1e-12);
  }

  Scene more;
  more.in.has_previous = true;
  more.in.previous_speed_mps = 7.0;
  more.bias.previous_fraction = 0.3;
  more.Sample();
  EXPECT_EQ(more.Count(CandidateSource::kPrevious), 45);
  EXPECT_EQ(more.out.size(), 150);
}

// The candidates (after the guide) at a wide-steer control: a curvature
// offset of +-f kappa_lim from kappa' = 0, f in {0.4, 0.7, 1}, at v' - 2 j
// m/s, j = 0, 1, 2.
int WideSteerCandidates(const Scene& s, double kappa_lim) {
  int n = 0;
  for (int c = 1; c < s.out.size(); ++c) {
    const double f = std::abs(s.Curvature(s.out[c].steer_rad)) / kappa_lim;
    const double v = s.out[c].speed_mps;
    n += (std::abs(f - 0.4) < 1e-9 || std::abs(f - 0.7) < 1e-9 || std::abs(f - 1.0) < 1e-9) &&
         (v == 10.0 || v == 8.0 || v == 6.0);
  }
  return n;
}

// Wide-steer candidates: curvature offsets +-f kappa_lim, kappa_lim =
// a_lat,max / v^2, at v', v' - 2 and v' - 4 (18 of them), beyond the grid
// and only when kappa_lim exceeds the grid span (at 10 m/s: 0.082 against
// 0.025; not against a grid spanning 10 m/s^2 of lateral acceleration, 0.1).
TEST(SamplingWide, SwervesOnlyWhenTheLateralLimitExceedsTheGrid) {
  Scene s;
  s.Sample();
  const double kappa_lim = s.profile.LateralAccelLimit() / 100.0;
  ASSERT_GT(kappa_lim, 1.05 * s.GridSpan());
  EXPECT_EQ(WideSteerCandidates(s, kappa_lim), 18);
  int beyond_grid = 0;
  for (int c = 0; c < s.out.size(); ++c) {
    if (std::abs(s.Curvature(s.out[c].steer_rad)) <= s.GridSpan() + 1e-12) continue;
    ++beyond_grid;
    EXPECT_EQ(s.out[c].source, CandidateSource::kGrid);
  }
  EXPECT_EQ(beyond_grid, 18);

  Scene covered;
  covered.config.lateral_accel_span_mps2 = 10.0;
  covered.Sample();
  ASSERT_LT(kappa_lim, covered.GridSpan());
  EXPECT_EQ(WideSteerCandidates(covered, kappa_lim), 0);
  for (int c = 0; c < covered.out.size(); ++c) {
    EXPECT_LE(std::abs(covered.Curvature(covered.out[c].steer_rad)), covered.GridSpan() + 1e-12);
  }
  EXPECT_EQ(covered.out.size(), 150);
}

// S decides feasibility: every candidate's verdict is profile.Feasible(x0,
// v_c, phi_c, horizon); infeasible ones are not rolled out, feasible ones are,
// with the rollout of (v_c, phi_c). A grid spanning 20 m/s^2 of lateral
// acceleration (above the tyres' 8.2) makes its outer columns infeasible.
TEST(SamplingFeasibility, InfeasibleCandidatesAreMarkedAndNotRolledOut) {
  Scene s;
  s.config.lateral_accel_span_mps2 = 20.0;
  s.Sample();
  std::vector<KinematicState> ref(31);
  int feasible = 0, infeasible = 0;
  for (int c = 0; c < s.out.size(); ++c) {
    const Candidate& k = s.out[c];
    EXPECT_EQ(k.feasible, s.profile.Feasible(s.in.ego, k.speed_mps, k.steer_rad, s.Horizon())) << c;
    if (!k.feasible) {
      ++infeasible;
      EXPECT_FALSE(k.rolled_out) << c;
      continue;
    }
    ++feasible;
    ASSERT_TRUE(k.rolled_out) << c;
    Rollout(s.in.ego, k.speed_mps, k.steer_rad, 0.1, 30, s.profile, ref.data());
    EXPECT_LT(MaxDifference(s.out.traj(c), ref.data(), 31), 1e-9) << c;
  }
  EXPECT_GT(feasible, 10);
  EXPECT_GT(infeasible, 10);
}

// With defer_rollouts only the guide is rolled out; EnsureRollout then rolls
// a feasible candidate out (the same trajectory) and leaves an infeasible one.
TEST(SamplingFeasibility, DeferredRolloutsWaitForEnsureRollout) {
  Scene s;
  s.config.lateral_accel_span_mps2 = 20.0;
  s.in.has_previous = true;
  s.in.previous_speed_mps = 9.5;
  s.in.defer_rollouts = true;
  s.Sample();
  EXPECT_TRUE(s.out[0].rolled_out);
  std::vector<KinematicState> ref(31);
  int deferred = 0;
  for (int c = 1; c < s.out.size(); ++c) {
    EXPECT_FALSE(s.out[c].rolled_out) << c;
    s.out.EnsureRollout(c);
    EXPECT_EQ(s.out[c].rolled_out, s.out[c].feasible) << c;
    if (!s.out[c].feasible) continue;
    ++deferred;
    Rollout(s.in.ego, s.out[c].speed_mps, s.out[c].steer_rad, 0.1, 30, s.profile, ref.data());
    EXPECT_LT(MaxDifference(s.out.traj(c), ref.data(), 31), 1e-9) << c;
  }
  EXPECT_GT(deferred, 10);
}

// The stopping control (header item 5): v' capped by the braking curve to
// rest d ahead. From 6 m/s with 10 m left it holds v' until the curve
// (7.8 m), then brakes at about b and stands at most d on, within the 3 s
// horizon; without a stop it is not there.
TEST(SamplingStop, TheStoppingControlDrivesOnThenBrakesToRestAtTheStopDistance) {
  Scene s;
  s.in.ego = testing::MakeEgo(0.0, 0.0, 0.0, 6.0);
  s.in.guide_speed_mps = 6.0;
  s.Sample();
  EXPECT_EQ(s.Count(CandidateSource::kStop), 0);
  s.in.stop_distance_m = 10.0;
  s.in.braking = BrakingCurve{2.5, 0.1};
  s.Sample();
  ASSERT_EQ(s.Count(CandidateSource::kStop), 1);
  EXPECT_EQ(s.out.size(), s.config.candidate_count);  // taken out of the grid's share
  int c = 0;
  while (s.out[c].source != CandidateSource::kStop) ++c;
  ASSERT_TRUE(s.out[c].feasible);
  ASSERT_TRUE(s.out[c].rolled_out);
  EXPECT_DOUBLE_EQ(s.out[c].stop_distance_m, 10.0);
  const KinematicState* tr = s.out.traj(c);
  double covered = 0.0, hardest = 0.0;
  for (int i = 1; i <= s.in.num_intervals; ++i) {
    covered += 0.5 * s.in.dt_s * (tr[i - 1].speed_mps + tr[i].speed_mps);
    hardest = std::min(hardest, (tr[i].speed_mps - tr[i - 1].speed_mps) / s.in.dt_s);
    EXPECT_LE(tr[i].speed_mps, 6.0 + 1e-9);
  }
  EXPECT_LE(covered, 10.0 + 1e-9);
  EXPECT_GT(covered, 9.9);                       // it arrives: no creep short of the point
  EXPECT_LT(tr[s.in.num_intervals].speed_mps, 0.1);  // a full stop (TrafficRuleConfig::stopped_speed_mps)
  EXPECT_GT(tr[3].speed_mps, 5.9);               // holds v' until the curve asks it to brake
  EXPECT_GT(hardest, -3.5);                      // about b, not a deadbeat stop
  EXPECT_LT(hardest, -2.0);
  // The command is the speed after one step; the trackers get its acceleration.
  EXPECT_DOUBLE_EQ(CommandSpeed(s.out[c], tr), tr[1].speed_mps);
  EXPECT_DOUBLE_EQ(CommandAccel(s.out[c], tr, s.in.num_intervals, s.in.dt_s),
                   (tr[2].speed_mps - tr[1].speed_mps) / s.in.dt_s);
  // The plain rollout with the same stop gives the same trajectory.
  std::vector<KinematicState> ref(31);
  Rollout(s.in.ego, s.out[c].speed_mps, s.out[c].steer_rad, 0.1, 30, s.profile, ref.data(), 10.0,
          s.in.braking);
  EXPECT_LT(MaxDifference(tr, ref.data(), 31), 1e-9);
  // A set-point candidate's command is its target, with no acceleration.
  EXPECT_DOUBLE_EQ(CommandSpeed(s.out[0], s.out.traj(0)), s.out[0].speed_mps);
  EXPECT_DOUBLE_EQ(CommandAccel(s.out[0], s.out.traj(0), s.in.num_intervals, s.in.dt_s), 0.0);
}

// Close to the point and slow, the paper's d / tau creep: a constant target
// that stays short of 2 m over 3 s is at most 0.67 m/s. The stopping control
// instead closes the 2 m and stands.
TEST(SamplingStop, CloseToThePointTheStoppingControlStillArrives) {
  Scene s;
  s.in.ego = testing::MakeEgo(0.0, 0.0, 0.0, 0.5);
  s.in.guide_speed_mps = BrakingCurve{}.SpeedWithin(2.0);
  s.in.stop_distance_m = 2.0;
  s.Sample();
  int c = 0;
  while (s.out[c].source != CandidateSource::kStop) ++c;
  const KinematicState* tr = s.out.traj(c);
  const double ahead = tr[s.in.num_intervals].x_m - tr[0].x_m;
  EXPECT_LE(ahead, 2.0 + 1e-9);
  EXPECT_GT(ahead, 1.9);
  EXPECT_LT(tr[s.in.num_intervals].speed_mps, 0.05);
}

TEST(SamplingNames, CandidateSources) {
  EXPECT_STREQ(ToString(CandidateSource::kStop), "stop");
  EXPECT_STREQ(ToString(CandidateSource::kGuide), "guide");
  EXPECT_STREQ(ToString(CandidateSource::kGrid), "grid");
  EXPECT_STREQ(ToString(CandidateSource::kPrevious), "previous");
  EXPECT_STREQ(ToString(CandidateSource::kEmergency), "emergency");
}

}  // namespace
}  // namespace autonovi
