// The multi-objective cost (controller/cost.h), one stated rule per test, on
// hand-built trajectories over hand-built roads (no rollouts, no SUMO): each
// expected value is worked out from the header's formula, not read back from
// EvaluateCost.
//
// The default scene: a straight three-lane road along +x (curb at y = 0, lane
// centres at y = 1.6, 4.8, 8.0), the ego on the middle lane in_1 at x = 100,
// v' = 10 m/s, dt = 0.1 s, 31 samples (sample 0 carries no cost, so every
// per-sample term is counted 30 times).
#include "controller/cost.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "controller/prediction.h"
#include "tests/controller/planner_fixtures.h"

namespace autonovi {
namespace {

using dynamics::KinematicState;
using testing::MakeNeighbor;

constexpr double kDt = 0.1;
constexpr int kIntervals = 30;
constexpr int kSamples = kIntervals + 1;
constexpr int kCosted = kSamples - 1;  // samples 1..30
constexpr double kTargetSpeed = 10.0;  // v'
constexpr double kX0 = 100.0;
constexpr double kLaneWidth = 3.2;

struct Scene {
  RoadMap map;
  LaneReference lanes;
  std::vector<Neighbor> neighbors;
  NeighborPrediction prediction;
  std::vector<CostWeights::Proximity> proximity;
  CostContext cx;
  double centre_y = 0.0;  // y of the current lane's centre line

  // The ego on lane `lane_index` of a straight road of `num_lanes` lanes.
  explicit Scene(int num_lanes = 3, int lane_index = 1)
      : map(testing::MakeStraightRoad(num_lanes, 400.0, 20.0)),
        centre_y(kLaneWidth * (lane_index + 0.5)) {
    const std::vector<LaneId> seq{map.FindLane("in_" + std::to_string(lane_index))};
    BuildLaneReference(map, seq, kX0, 5.0, 120.0, 1.0, "passenger", &lanes);
    cx.lanes = &lanes;
    cx.ego = EgoShape{4.0, 1.8, 0.0};
    cx.target_speed_mps = kTargetSpeed;
    cx.target_displacement = Vec2(kTargetSpeed * kDt * kIntervals, 0.0);  // p_tar: 30 m along +x
    cx.dt_s = kDt;
  }
  // Predicts the neighbours and gives each its type's C_type and reach.
  void Predict() {
    prediction.Predict(map, neighbors, kDt, kIntervals);
    proximity.clear();
    for (const Neighbor& n : neighbors) {
      proximity.push_back(cx.weights.ProximityFor(cx.weights.TypeConstant(n.type)));
    }
    cx.prediction = &prediction;
    cx.proximity = &proximity;
  }
};

// A trajectory along +x: sample i at (x(i), centre_y + lateral(i)), heading 0, speed v(i).
std::vector<KinematicState> Along(const Scene& s, const std::function<double(int)>& x,
                                  const std::function<double(int)>& lateral,
                                  const std::function<double(int)>& v) {
  std::vector<KinematicState> tr(kSamples);
  for (int i = 0; i < kSamples; ++i) {
    tr[i] = testing::MakeEgo(x(i), s.centre_y + lateral(i), 0.0, v(i));
  }
  return tr;
}

// Constant speed v along the lane at a constant lateral offset.
std::vector<KinematicState> Cruise(const Scene& s, double v, double lateral_m = 0.0) {
  return Along(
      s, [v](int i) { return kX0 + v * kDt * i; }, [lateral_m](int) { return lateral_m; },
      [v](int) { return v; });
}

CostTerms Cost(const Scene& s, const std::vector<KinematicState>& tr) {
  return EvaluateCost(s.cx, tr.data(), static_cast<int>(tr.size()));
}

// BuildLaneReference: the neighbours sit at (w_cur + w_adj) / 2 left and right.
TEST(CostLanes, ReferenceHasBothNeighboursAtTheSumOfHalfWidths) {
  Scene s;
  EXPECT_EQ(s.lanes.lanes[0], s.map.FindLane("in_0"));
  EXPECT_EQ(s.lanes.lanes[1], s.map.FindLane("in_1"));
  EXPECT_EQ(s.lanes.lanes[2], s.map.FindLane("in_2"));
  EXPECT_DOUBLE_EQ(s.lanes.offset_m[0], -kLaneWidth);
  EXPECT_DOUBLE_EQ(s.lanes.offset_m[2], kLaneWidth);
  for (double hw : s.lanes.half_width_m) EXPECT_DOUBLE_EQ(hw, 0.5 * kLaneWidth);
  EXPECT_EQ(s.lanes.intended, 0);
}

// On the lane centre at exactly v', moving by p_tar: every term is 0 (no
// neighbours, and the maneuver distance term only counts in a wrong lane).
TEST(CostPath, CentreLineAtTargetSpeedCostsNothing) {
  Scene s;
  s.lanes.has_maneuver = true;
  s.lanes.maneuver_point = Vec2(kX0 + 40.0, s.centre_y);
  s.lanes.wrong_lane = {true, false, true};  // only the neighbours are wrong
  const CostTerms t = Cost(s, Cruise(s, kTargetSpeed));
  EXPECT_NEAR(t.vel, 0.0, 1e-12);
  EXPECT_NEAR(t.drift, 0.0, 1e-12);
  EXPECT_NEAR(t.prog, 0.0, 1e-9);
  EXPECT_NEAR(t.accel, 0.0, 1e-12);
  EXPECT_NEAR(t.yawr, 0.0, 1e-12);
  EXPECT_EQ(t.lane, 0.0);
  EXPECT_EQ(t.mdist, 0.0);
  EXPECT_EQ(t.prox, 0.0);
  EXPECT_EQ(t.offroad, 0.0);
  EXPECT_FALSE(t.lane_changed);
  EXPECT_NEAR(t.total, 0.0, 1e-9);
}

// c_vel = w_vel (v' - v_i)^2 per costed sample: 2 m/s below v' is 4 per sample,
// and sample 0 (the current state) is not costed.
TEST(CostPath, SpeedDeficitCostsItsSquarePerCostedSample) {
  Scene s;
  s.cx.weights.vel = 1.5;
  std::vector<KinematicState> tr = Cruise(s, kTargetSpeed - 2.0);
  EXPECT_NEAR(Cost(s, tr).vel, 1.5 * 4.0 * kCosted, 1e-9);
  EXPECT_NEAR(Cost(s, tr).accel, 0.0, 1e-12);
  // Sample 0 standing still changes c_vel not at all.
  tr[0].speed_mps = 0.0;
  EXPECT_NEAR(Cost(s, tr).vel, 1.5 * 4.0 * kCosted, 1e-9);
  // Above v' costs the same as below.
  EXPECT_NEAR(Cost(s, Cruise(s, kTargetSpeed + 2.0)).vel, 1.5 * 4.0 * kCosted, 1e-9);
}

// With a binding stop d ahead, v'_i is the braking curve where the candidate
// is: a candidate braking along it to rest at d pays no c_vel, and one
// creeping at the d / tau that keeps a constant target clear of the point
// pays for being slower than the curve lets it be.
TEST(CostPath, WithAStopTheReferenceIsTheBrakingCurveWhereTheCandidateIs) {
  Scene s;
  s.cx.stop_distance_m = 8.0;
  s.cx.stop_braking = BrakingCurve{2.5, kDt};
  // Speeds stepped exactly as the stopping control steps them.
  std::vector<double> v(kSamples);
  v[0] = s.cx.stop_braking.SpeedWithin(8.0);
  double covered = 0.0;
  for (int i = 1; i < kSamples; ++i) {
    v[i] = std::min(kTargetSpeed, s.cx.stop_braking.NextSpeed(8.0 - covered, v[i - 1], kDt));
    covered += 0.5 * kDt * (v[i - 1] + v[i]);
  }
  EXPECT_LE(covered, 8.0 + 1e-9);
  std::vector<double> x(kSamples, kX0);
  for (int i = 1; i < kSamples; ++i) x[i] = x[i - 1] + 0.5 * kDt * (v[i - 1] + v[i]);
  const auto on_curve = Along(s, [&](int i) { return x[i]; }, [](int) { return 0.0; }, [&](int i) { return v[i]; });
  EXPECT_NEAR(Cost(s, on_curve).vel, 0.0, 1e-12);
  const double creep = 8.0 / (kDt * kIntervals);
  const CostTerms c = Cost(s, Cruise(s, creep));
  EXPECT_GT(c.vel, 10.0);
  // Without the stop the same creep pays the full (v' - v)^2.
  s.cx.stop_distance_m = std::numeric_limits<double>::infinity();
  EXPECT_NEAR(Cost(s, Cruise(s, creep)).vel, (kTargetSpeed - creep) * (kTargetSpeed - creep) * kCosted, 1e-9);
  // The speed bound the pruning relies on follows the same reference.
  s.cx.stop_distance_m = 8.0;
  EXPECT_EQ(SpeedCostBound(s.cx, v.data(), kSamples), Cost(s, on_curve).vel + Cost(s, on_curve).accel);
}

// c_drift = w_drift ||p_i - l_p||^2 per costed sample: squared, not absolute,
// on either side, and sample 0 is not costed.
TEST(CostPath, DriftIsTheSquaredOffsetFromTheCentreLine) {
  Scene s;
  const double w = s.cx.weights.drift;  // 2
  EXPECT_NEAR(Cost(s, Cruise(s, kTargetSpeed, 1.0)).drift, w * 1.0 * kCosted, 1e-9);
  EXPECT_NEAR(Cost(s, Cruise(s, kTargetSpeed, -0.5)).drift, w * 0.25 * kCosted, 1e-9);
  EXPECT_NEAR(Cost(s, Cruise(s, kTargetSpeed, 1.5)).drift, w * 2.25 * kCosted, 1e-9);
  std::vector<KinematicState> tr = Cruise(s, kTargetSpeed);
  tr[0].y_m += 1.0;
  EXPECT_NEAR(Cost(s, tr).drift, 0.0, 1e-12);
}

// On a curve the reference is the centre line resampled every 1 m: a path
// concentric with the lane centre (radius 58.4 m) 1 m inside it costs
// w_drift * 1^2 per sample to within the chords' sagitta (~2 mm, twice).
TEST(CostPath, DriftOnACurveToTheResamplingAccuracy) {
  const RoadMap map = testing::MakeCurvedRoad(60.0);
  const double r_centre = 60.0 - 1.6;
  LaneReference lanes;
  BuildLaneReference(map, {map.FindLane("curve_0")}, 20.0, 5.0, 50.0, 1.0, "passenger", &lanes);
  CostContext cx;
  cx.lanes = &lanes;
  cx.ego = EgoShape{4.0, 1.8, 0.0};
  cx.target_speed_mps = kTargetSpeed;
  cx.dt_s = kDt;
  std::vector<KinematicState> tr(kSamples);
  for (int i = 0; i < kSamples; ++i) {
    const double a = -kPi / 2 + (20.0 + 1.0 * i) / r_centre;  // 1 m of centre line per sample
    tr[i] = testing::MakeEgo((r_centre - 1.0) * std::cos(a), (r_centre - 1.0) * std::sin(a),
                             a + kPi / 2, kTargetSpeed);
  }
  const CostTerms t = EvaluateCostWithoutProximity(cx, tr.data(), kSamples);
  EXPECT_NEAR(t.drift, cx.weights.drift * 1.0 * kCosted, cx.weights.drift * 0.015 * kCosted);
  EXPECT_EQ(t.lane, 0.0);
}

// c_accel = w_accel |v_i - v_{i-1}| / dt: a constant acceleration a costs
// w_accel |a| per costed sample, accelerating or braking.
TEST(CostComfort, ConstantAccelerationCostsItsMagnitudePerSample) {
  Scene s;
  const double w = s.cx.weights.accel;  // 0.3
  for (double a : {2.0, -1.5}) {
    const std::vector<KinematicState> tr = Along(
        s, [a](int i) { return kX0 + 6.0 * kDt * i + 0.5 * a * (kDt * i) * (kDt * i); },
        [](int) { return 0.0; }, [a](int i) { return 8.0 + a * kDt * i; });
    EXPECT_NEAR(Cost(s, tr).accel, w * std::abs(a) * kCosted, 1e-9) << "a = " << a;
  }
}

// c_yawr = w_yawr |thetadot|, the heading change wrapped to (-pi, pi] over
// dt: turning through +-pi at 0.2 rad/s costs w_yawr * 0.2 per sample, not
// the 2 pi jump of the raw headings.
TEST(CostComfort, YawRateIsTheWrappedHeadingChangeOverDt) {
  Scene s;
  std::vector<KinematicState> tr = Cruise(s, kTargetSpeed);
  for (int i = 0; i < kSamples; ++i) {
    double h = kPi - 0.3 + 0.02 * i;
    if (h > kPi) h -= 2.0 * kPi;
    tr[i].heading_rad = h;
  }
  EXPECT_NEAR(Cost(s, tr).yawr, s.cx.weights.yawr * 0.2 * kCosted, 1e-9);
}

// A path drifting left at 1 m per 10 samples from 0.25 m: samples 14..30
// (lateral 1.65..3.25 m) are past the lane boundary at 1.6 m, in in_2.
double LeftDrift(int i) { return 0.25 + 0.1 * i; }
constexpr int kSamplesInLeftLane = 17;     // i = 14..30
constexpr int kSamplesInCurrentLane = 13;  // i = 1..13

// c_lane = w_lane per sample outside the intended lane; lane_changed and
// first_changed_index name the lane entered. c_drift is then measured from
// the new lane's centre line.
TEST(CostManeuver, MovingIntoTheLeftLaneCostsLaneAndMeasuresDriftFromIt) {
  Scene s;
  const std::vector<KinematicState> tr = Along(
      s, [](int i) { return kX0 + kTargetSpeed * kDt * i; }, LeftDrift,
      [](int) { return kTargetSpeed; });
  const CostTerms t = Cost(s, tr);
  EXPECT_TRUE(t.lane_changed);
  EXPECT_EQ(t.first_changed_index, 1);
  EXPECT_NEAR(t.lane, s.cx.weights.lane * kSamplesInLeftLane, 1e-12);
  double drift = 0.0;
  for (int i = 1; i < kSamples; ++i) {
    const double off = LeftDrift(i) > 0.5 * kLaneWidth ? LeftDrift(i) - kLaneWidth : LeftDrift(i);
    drift += off * off;
  }
  EXPECT_NEAR(t.drift, s.cx.weights.drift * drift, 1e-9);
  EXPECT_EQ(t.offroad, 0.0);

  // During a lane change to the left (intended = +1) the samples still in
  // the current lane are the ones outside the intended lane.
  s.lanes.intended = 1;
  const CostTerms c = Cost(s, tr);
  EXPECT_TRUE(c.lane_changed);
  EXPECT_NEAR(c.lane, s.cx.weights.lane * kSamplesInCurrentLane, 1e-12);

  // Mirrored to the right: the same count, lateral index -1.
  s.lanes.intended = 0;
  const std::vector<KinematicState> right = Along(
      s, [](int i) { return kX0 + kTargetSpeed * kDt * i; }, [](int i) { return -LeftDrift(i); },
      [](int) { return kTargetSpeed; });
  const CostTerms r = Cost(s, right);
  EXPECT_TRUE(r.lane_changed);
  EXPECT_EQ(r.first_changed_index, -1);
  EXPECT_NEAR(r.lane, s.cx.weights.lane * kSamplesInLeftLane, 1e-12);

  // Staying inside the boundary (lateral <= 1.5 m) is no lane change.
  const CostTerms in = Cost(s, Cruise(s, kTargetSpeed, 1.5));
  EXPECT_FALSE(in.lane_changed);
  EXPECT_EQ(in.lane, 0.0);
}

// c_mdist = w_mdist / max(||p_i - p_m||, 1 m) per sample in a lane flagged
// wrong: it grows as p_m gets closer, and is 0 without a maneuver.
TEST(CostManeuver, WrongLaneCostGrowsAsTheManeuverPointNears) {
  Scene s;
  s.lanes.wrong_lane = {false, true, false};  // the current lane is wrong
  s.lanes.has_maneuver = true;
  const std::vector<KinematicState> tr = Cruise(s, kTargetSpeed);  // x = 100..130
  auto expected = [&](double x_m) {
    double sum = 0.0;
    for (int i = 1; i < kSamples; ++i) {
      sum += 1.0 / std::max(std::abs(kX0 + kTargetSpeed * kDt * i - x_m), 1.0);
    }
    return s.cx.weights.mdist * sum;
  };
  double previous = 0.0;
  for (double x_m : {400.0, 200.0, 150.0, 131.0, 115.0}) {  // 115: on the path (the 1 m floor)
    s.lanes.maneuver_point = Vec2(x_m, s.centre_y);
    const double c = Cost(s, tr).mdist;
    EXPECT_NEAR(c, expected(x_m), 1e-9) << "p_m at x = " << x_m;
    EXPECT_GT(c, previous) << "p_m at x = " << x_m;
    previous = c;
  }
  s.lanes.has_maneuver = false;
  EXPECT_EQ(Cost(s, tr).mdist, 0.0);
}

// WrongLane_i is the flag of the lane sample i is in: moving from a valid
// current lane into a wrong left lane costs only the samples in the left lane.
TEST(CostManeuver, WrongLaneCountsOnlyTheSamplesInTheWrongLane) {
  Scene s;
  s.lanes.wrong_lane = {false, false, true};
  s.lanes.has_maneuver = true;
  s.lanes.maneuver_point = Vec2(kX0 + 50.0, s.centre_y);
  const std::vector<KinematicState> tr = Along(
      s, [](int i) { return kX0 + kTargetSpeed * kDt * i; }, LeftDrift,
      [](int) { return kTargetSpeed; });
  double sum = 0.0;
  for (int i = 1; i < kSamples; ++i) {
    if (LeftDrift(i) <= 0.5 * kLaneWidth) continue;
    sum += 1.0 / std::hypot(kTargetSpeed * kDt * i - 50.0, LeftDrift(i));
  }
  EXPECT_NEAR(Cost(s, tr).mdist, s.cx.weights.mdist * sum, 1e-9);
  EXPECT_EQ(Cost(s, Cruise(s, kTargetSpeed)).mdist, 0.0);  // staying in the valid lane
}

// c_prog = w_prog ||p_tar - p_I,tar|| / max(||p_tar||, 1 m), p_I,tar the
// projection of the final displacement onto p_tar: half the progress costs
// w_prog / 2, lateral displacement is not progress, and with p_tar = 0 the
// norm is floored (the projection is then onto the start heading).
TEST(CostPath, ProgressIsTheShortfallAlongTheTargetDisplacement) {
  Scene s;
  const double w = s.cx.weights.prog;  // 20
  EXPECT_NEAR(Cost(s, Cruise(s, 0.5 * kTargetSpeed)).prog, 0.5 * w, 1e-9);
  std::vector<KinematicState> tr = Cruise(s, 0.5 * kTargetSpeed);
  tr.back().y_m += 1.0;  // 15 m along p_tar, 1 m to the side
  EXPECT_NEAR(Cost(s, tr).prog, 0.5 * w, 1e-9);
  std::vector<KinematicState> stopped = Cruise(s, 0.0);
  EXPECT_NEAR(Cost(s, stopped).prog, w, 1e-9);
  s.cx.target_displacement = Vec2::Zero();  // v' = 0
  stopped.back().x_m += 0.5;
  EXPECT_NEAR(Cost(s, stopped).prog, w * 0.5 / s.cx.weights.min_progress_norm_m, 1e-9);
}

// c_road: the footprint may pass the outer edge of the outermost lane by
// road_edge_tolerance_m (0.2 m), i.e. the centre of the 1.8 m wide ego may be
// 1.6 - 0.9 + 0.2 = 0.9 m from a lone lane's centre; beyond, every sample
// costs w_offroad, on either side.
TEST(CostRoad, FootprintBeyondTheRoadEdgeCostsOffroadPerSample) {
  Scene s(1, 0);
  const double w = s.cx.weights.offroad;  // 500
  EXPECT_EQ(Cost(s, Cruise(s, kTargetSpeed, 0.85)).offroad, 0.0);
  EXPECT_EQ(Cost(s, Cruise(s, kTargetSpeed, -0.85)).offroad, 0.0);
  EXPECT_EQ(Cost(s, Cruise(s, kTargetSpeed, 0.95)).offroad, w * kCosted);
  EXPECT_EQ(Cost(s, Cruise(s, kTargetSpeed, -0.95)).offroad, w * kCosted);
  // Leaving the road part-way: samples 8..30 (lateral 0.92..2.02 m) are off it.
  const std::vector<KinematicState> tr = Along(
      s, [](int i) { return kX0 + kTargetSpeed * kDt * i; }, [](int i) { return 0.52 + 0.05 * i; },
      [](int) { return kTargetSpeed; });
  EXPECT_EQ(Cost(s, tr).offroad, w * 23);
  // The tolerance is a weight field: without it the same 0.85 m is off the road.
  s.cx.weights.road_edge_tolerance_m = 0.0;
  EXPECT_EQ(Cost(s, Cruise(s, kTargetSpeed, 0.85)).offroad, w * kCosted);
}

// With neighbours the edge is that of the outermost neighbour lane: from the
// middle of three lanes the edge is 3.2 + 1.6 - 0.9 + 0.2 = 4.1 m away.
TEST(CostRoad, TheEdgeIsTheOuterEdgeOfTheNeighbourLane) {
  Scene s;
  const double w = s.cx.weights.offroad;
  EXPECT_EQ(Cost(s, Cruise(s, kTargetSpeed, 4.05)).offroad, 0.0);
  EXPECT_EQ(Cost(s, Cruise(s, kTargetSpeed, -4.05)).offroad, 0.0);
  EXPECT_EQ(Cost(s, Cruise(s, kTargetSpeed, 4.15)).offroad, w * kCosted);
  EXPECT_EQ(Cost(s, Cruise(s, kTargetSpeed, -4.15)).offroad, w * kCosted);
}

// c_prox with the ego standing at (100, 4.8) (box 4 x 1.8) and a standing
// neighbour: the same distance d at every costed sample.
double StandingProximity(Scene* s, const Neighbor& n) {
  s->neighbors = {n};
  s->Predict();
  return ProximityCost(s->cx, Cruise(*s, 0.0).data(), kSamples);
}

// A vehicle (4.5 x 1.8, C_type 20) 2 m ahead box to box costs 20 exp(-2) per
// sample; the box distance, not the centre distance (6.25 m), is d.
TEST(CostProximity, NearNeighbourAddsCTypeTimesExpOfMinusTheBoxDistance) {
  Scene s;
  const double c_vehicle = s.cx.weights.prox_vehicle;
  const Neighbor car = MakeNeighbor("car", NeighborType::kVehicle,
                                    Vec2(kX0 + 2.0 + 2.0 + 2.25, s.centre_y), 0.0, 0.0);
  EXPECT_NEAR(StandingProximity(&s, car), c_vehicle * std::exp(-2.0) * kCosted, 1e-9);
  // Diagonally ahead left, 3 m ahead and 4 m beside box to box: d is the
  // corner-to-corner 5 m.
  const Neighbor diag =
      MakeNeighbor("diag", NeighborType::kVehicle,
                   Vec2(kX0 + 2.0 + 3.0 + 2.25, s.centre_y + 0.9 + 4.0 + 0.9), 0.0, 0.0);
  EXPECT_NEAR(StandingProximity(&s, diag), c_vehicle * std::exp(-5.0) * kCosted, 1e-9);
  // w_prox multiplies every C_type.
  s.cx.weights.prox = 2.0;
  EXPECT_NEAR(StandingProximity(&s, car), 2.0 * c_vehicle * std::exp(-2.0) * kCosted, 1e-9);
}

// Pairs whose bounding circles are farther apart than the reach
// min(prox_cutoff_m, ln(C_type / prox_epsilon)) add 0. For a vehicle the reach
// is ln(20 / 0.05) = 5.99 m; the circles have radii hypot(2, 0.9) and
// hypot(2.25, 0.9), so centres 11 m apart are skipped (their term 20 exp(-6.75)
// would be 0.023 per sample) while at 10.5 m the term 20 exp(-6.25) is added.
TEST(CostProximity, NeighbourBeyondTheReachAddsNothing) {
  Scene s;
  const double reach = std::min(s.cx.weights.prox_cutoff_m, std::log(20.0 / 0.05));
  const double circles = std::hypot(2.0, 0.9) + std::hypot(2.25, 0.9);
  ASSERT_GT(11.0, circles + reach);
  ASSERT_LT(10.5, circles + reach);
  const Vec2 far(kX0 + 11.0, s.centre_y), near(kX0 + 10.5, s.centre_y);
  EXPECT_EQ(StandingProximity(&s, MakeNeighbor("far", NeighborType::kVehicle, far, 0.0, 0.0)), 0.0);
  EXPECT_NEAR(StandingProximity(&s, MakeNeighbor("near", NeighborType::kVehicle, near, 0.0, 0.0)),
              20.0 * std::exp(-6.25) * kCosted, 1e-9);
  // C_type = 0 switches a neighbour off, even touching the ego.
  s.neighbors = {
      MakeNeighbor("touch", NeighborType::kVehicle, Vec2(kX0 + 4.25, s.centre_y), 0.0, 0.0)};
  s.Predict();
  s.proximity[0] = s.cx.weights.ProximityFor(0.0);
  EXPECT_EQ(ProximityCost(s.cx, Cruise(s, 0.0).data(), kSamples), 0.0);
}

// With stop_above the sum stops after the first neighbour that takes it
// above: two cars at 2 m (each 20 exp(-2) per sample) give the full sum
// without a limit, one car's worth with a limit below that, and the full sum
// when the limit is not reached.
TEST(CostProximity, StopAboveEndsTheSumOnceExceeded) {
  Scene s;
  const double one = s.cx.weights.prox_vehicle * std::exp(-2.0) * kCosted;
  s.neighbors = {
      MakeNeighbor("ahead", NeighborType::kVehicle, Vec2(kX0 + 2.0 + 2.0 + 2.25, s.centre_y), 0.0, 0.0),
      MakeNeighbor("behind", NeighborType::kVehicle, Vec2(kX0 - 2.0 - 2.0 - 2.25, s.centre_y), 0.0, 0.0)};
  s.Predict();
  const auto tr = Cruise(s, 0.0);
  const double full = ProximityCost(s.cx, tr.data(), kSamples);
  EXPECT_NEAR(full, 2.0 * one, 1e-9);
  const double partial = ProximityCost(s.cx, tr.data(), kSamples, 0.5 * one);
  EXPECT_NEAR(partial, one, 1e-9);
  EXPECT_GT(partial, 0.5 * one);
  EXPECT_EQ(ProximityCost(s.cx, tr.data(), kSamples, 3.0 * one), full);
}

// ProximityLimit: a c_prox above the limit totals above `total`, and the
// limit is within 1e-6 relative of the exact difference.
TEST(CostProximity, ProximityLimitBoundsTheTotal) {
  CostTerms t;
  t.vel = 113.25;
  t.drift = 3.5;
  t.prog = 2.75;
  t.accel = 1.125;
  t.yawr = 0.8;
  t.offroad = 500.0;
  const double rest = t.vel + t.drift + t.prog + t.accel + t.yawr + t.lane + t.mdist + t.offroad;
  for (double total : {rest + 0.1, rest + 260.0, rest + 1e4}) {
    const double limit = ProximityLimit(t, total);
    EXPECT_NEAR(limit, total - rest, 1e-6 * total);
    CostTerms above = t;
    above.prox = std::nextafter(limit, 1e300);
    EXPECT_GT(above.Sum(), total) << total;
  }
  EXPECT_EQ(ProximityLimit(t, std::numeric_limits<double>::infinity()),
            std::numeric_limits<double>::infinity());
}

// C_type ranks the types: a pedestrian (1000) at the same box distance as a
// vehicle (20) costs 50 times as much; its reach is the 8 m cutoff
// (ln(1000 / 0.05) = 9.9 m is longer).
TEST(CostProximity, PedestrianOutweighsAVehicleAtTheSameDistance) {
  Scene s;
  const double d = 2.0;
  const double vehicle =
      StandingProximity(&s, MakeNeighbor("car", NeighborType::kVehicle,
                                         Vec2(kX0 + 2.0 + d + 2.25, s.centre_y), 0.0, 0.0));
  const double pedestrian = StandingProximity(
      &s, MakeNeighbor("ped", NeighborType::kPedestrian, Vec2(kX0 + 2.0 + d + 0.25, s.centre_y),
                       0.0, 0.0, 0.5, 0.5));
  EXPECT_NEAR(pedestrian, s.cx.weights.prox_pedestrian * std::exp(-d) * kCosted, 1e-9);
  EXPECT_GT(pedestrian, vehicle);
  EXPECT_NEAR(pedestrian / vehicle, 1000.0 / 20.0, 1e-9);
  EXPECT_DOUBLE_EQ(s.cx.weights.ProximityFor(1000.0).reach_m, s.cx.weights.prox_cutoff_m);
}

// Driving past a car parked in the left lane: per sample C exp(-d_i) with d_i
// the gap of the two aligned boxes, for the samples whose bounding circles
// come within the reach (the chunked culls change no term).
TEST(CostProximity, PassingAParkedCarSumsThePerSampleTerms) {
  Scene s;
  const Vec2 parked(kX0 + 20.0, s.centre_y + kLaneWidth);
  s.neighbors = {MakeNeighbor("parked", NeighborType::kVehicle, parked, 0.0, 0.0)};
  s.Predict();
  const std::vector<KinematicState> tr = Cruise(s, kTargetSpeed);  // x = 100..130
  const double reach = std::log(20.0 / 0.05) + std::hypot(2.0, 0.9) + std::hypot(2.25, 0.9);
  double expected = 0.0;
  int within = 0;
  for (int i = 1; i < kSamples; ++i) {
    const double dx = tr[i].x_m - parked.x(), dy = tr[i].y_m - parked.y();
    if (std::hypot(dx, dy) > reach) continue;
    ++within;
    const double gx = std::max(0.0, std::abs(dx) - (2.0 + 2.25));
    const double gy = std::max(0.0, std::abs(dy) - (0.9 + 0.9));
    expected += 20.0 * std::exp(-std::hypot(gx, gy));
  }
  ASSERT_GT(within, 8);        // more than a chunk of samples counts ...
  ASSERT_LT(within, kCosted);  // ... and some are skipped
  EXPECT_NEAR(ProximityCost(s.cx, tr.data(), kSamples), expected, 1e-9);
}

// EvaluateCost is EvaluateCostWithoutProximity with prox = ProximityCost, and
// the split's own total is Sum() with prox = 0.
TEST(CostSplit, EvaluateCostIsTheCostWithoutProximityPlusProximityCost) {
  Scene s;
  s.neighbors = {MakeNeighbor("a", NeighborType::kVehicle,
                              Vec2(kX0 + 15.0, s.centre_y + kLaneWidth), 0.0, 5.0),
                 MakeNeighbor("p", NeighborType::kPedestrian, Vec2(kX0 + 25.0, 10.5), -kPi / 2, 1.2,
                              0.5, 0.5)};
  s.Predict();
  s.lanes.has_maneuver = true;
  s.lanes.maneuver_point = Vec2(kX0 + 60.0, s.centre_y);
  s.lanes.wrong_lane = {false, false, true};
  const std::vector<KinematicState> tr = Along(
      s, [](int i) { return kX0 + 9.0 * kDt * i; }, LeftDrift,
      [](int i) { return 9.0 - 0.05 * i; });
  const CostTerms full = EvaluateCost(s.cx, tr.data(), kSamples);
  const CostTerms part = EvaluateCostWithoutProximity(s.cx, tr.data(), kSamples);
  const double prox = ProximityCost(s.cx, tr.data(), kSamples);
  EXPECT_GT(prox, 0.0);
  EXPECT_EQ(part.prox, 0.0);
  EXPECT_EQ(part.total, part.Sum());
  EXPECT_EQ(full.prox, prox);
  CostTerms joined = part;
  joined.prox = prox;
  EXPECT_EQ(full.total, joined.Sum());
  EXPECT_EQ(full.vel, part.vel);
  EXPECT_EQ(full.drift, part.drift);
  EXPECT_EQ(full.lane, part.lane);
  EXPECT_EQ(full.mdist, part.mdist);
  EXPECT_EQ(full.lane_changed, part.lane_changed);
  EXPECT_GE(full.total, part.total);
}

// SpeedCostBound = w_vel sum (v' - v_i)^2 + w_accel sum |v_i - v_{i-1}| / dt,
// equal to the c_vel + c_accel of the trajectory and never above the total
// with or without c_prox (the candidate pruning relies on it).
TEST(CostSplit, SpeedCostBoundIsNeverAboveTheCost) {
  Scene s;
  s.neighbors = {MakeNeighbor("a", NeighborType::kVehicle, Vec2(kX0 + 12.0, s.centre_y), 0.0, 8.0)};
  s.Predict();
  const std::vector<std::function<double(int)>> speed_profiles{
      [](int) { return kTargetSpeed; }, [](int i) { return 12.0 - 0.2 * i; },
      [](int i) { return 4.0 + 0.3 * i; }, [](int i) { return i % 2 ? 9.0 : 11.0; }};
  for (size_t k = 0; k < speed_profiles.size(); ++k) {
    const auto& v = speed_profiles[k];
    const std::vector<KinematicState> tr = Along(
        s, [](int i) { return kX0 + kTargetSpeed * kDt * i; }, LeftDrift, v);
    std::vector<double> speeds(kSamples);
    double vel = 0.0, accel = 0.0;
    for (int i = 0; i < kSamples; ++i) {
      speeds[i] = v(i);
      if (i == 0) continue;
      vel += (kTargetSpeed - v(i)) * (kTargetSpeed - v(i));
      accel += std::abs(v(i) - v(i - 1)) / kDt;
    }
    const double bound = SpeedCostBound(s.cx, speeds.data(), kSamples);
    EXPECT_NEAR(bound, s.cx.weights.vel * vel + s.cx.weights.accel * accel, 1e-9) << k;
    const CostTerms part = EvaluateCostWithoutProximity(s.cx, tr.data(), kSamples);
    EXPECT_EQ(bound, part.vel + part.accel) << k;
    EXPECT_LE(bound, part.total) << k;
    EXPECT_LE(bound, EvaluateCost(s.cx, tr.data(), kSamples).total) << k;
  }
}

// CostWeights::Scaled multiplies each weight of the paper's terms by the
// behaviour state's scale; the rest (C_type constants, offroad, the cutoffs)
// stays. TypeConstant is w_prox C_type, ProximityFor's reach
// min(prox_cutoff_m, ln(C_type / prox_epsilon)).
TEST(CostWeightsTest, ScaledMultipliesByTheBehaviourScale) {
  const CostWeights w;
  CostWeightScale k;
  k.vel = 2.0;
  k.drift = 0.5;
  k.prog = 3.0;
  k.accel = 0.25;
  k.yawr = 4.0;
  k.lane = 0.1;
  k.mdist = 5.0;
  k.prox = 1.5;
  const CostWeights s = w.Scaled(k);
  EXPECT_DOUBLE_EQ(s.vel, 1.0 * 2.0);
  EXPECT_DOUBLE_EQ(s.drift, 2.0 * 0.5);
  EXPECT_DOUBLE_EQ(s.prog, 20.0 * 3.0);
  EXPECT_DOUBLE_EQ(s.accel, 0.3 * 0.25);
  EXPECT_DOUBLE_EQ(s.yawr, 3.0 * 4.0);
  EXPECT_DOUBLE_EQ(s.lane, 4.0 * 0.1);
  EXPECT_DOUBLE_EQ(s.mdist, 40.0 * 5.0);
  EXPECT_DOUBLE_EQ(s.prox, 1.0 * 1.5);
  EXPECT_DOUBLE_EQ(s.prox_vehicle, w.prox_vehicle);
  EXPECT_DOUBLE_EQ(s.prox_pedestrian, w.prox_pedestrian);
  EXPECT_DOUBLE_EQ(s.offroad, w.offroad);
  EXPECT_DOUBLE_EQ(s.prox_cutoff_m, w.prox_cutoff_m);
  EXPECT_DOUBLE_EQ(s.TypeConstant(NeighborType::kPedestrian), 1.5 * 1000.0);
  EXPECT_DOUBLE_EQ(s.TypeConstant(NeighborType::kCyclist), 1.5 * 300.0);
  EXPECT_DOUBLE_EQ(s.TypeConstant(NeighborType::kObstruction), 1.5 * 20.0);
  EXPECT_DOUBLE_EQ(w.TypeConstant(NeighborType::kVehicle), 20.0);
  EXPECT_DOUBLE_EQ(w.ProximityFor(20.0).reach_m, std::log(400.0));
  EXPECT_DOUBLE_EQ(w.ProximityFor(20.0).c_type, 20.0);
  EXPECT_EQ(w.ProximityFor(0.0).reach_m, 0.0);
  EXPECT_EQ(w.ProximityFor(0.01).reach_m, 0.0);  // below epsilon everywhere
}

}  // namespace
}  // namespace autonovi
