// Metrics on synthetic traces with closed-form answers, TTC geometry, the
// metrics.json keys, and the device.ssm parser on real SUMO output.
#include "experiments/metrics.h"
#include "experiments/run_dir.h"

#include "bridge/session.h"
#include "bridge/session_files.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <unistd.h>

namespace autonovi::experiments {
namespace {

namespace fs = std::filesystem;
constexpr double kDt = 0.05;

OrientedBox Box(double x, double y, double heading = 0.0, double length = 4.5, double width = 1.8) {
  OrientedBox b;
  b.center = Vec2(x, y);
  b.heading_rad = heading;
  b.length_m = length;
  b.width_m = width;
  return b;
}

StepSample Ego(double t, double x, double y, double heading, double v) {
  StepSample s;
  s.time_s = t;
  s.ego_box = Box(x, y, heading);
  s.speed_mps = v;
  return s;
}

MetricsAccumulator Acc() { return MetricsAccumulator({"test", "hatchback", "autonovi", 7}); }

TEST(MetricsTest, ConstantDecelerationGivesKnownAccelJerkDistanceAndTime) {
  // v(t) = 20 - 4 t on a straight line, t in [0, 5]: stops after 50 m.
  auto acc = Acc();
  for (int k = 0; k <= 100; ++k) {
    const double t = k * kDt;
    acc.Add(Ego(t, 20.0 * t - 2.0 * t * t, 0.0, 0.0, 20.0 - 4.0 * t));
  }
  acc.MarkCompleted(5.0);
  const RunMetrics m = acc.Result();
  EXPECT_NEAR(m.distance_m, 50.0, 1e-9);
  EXPECT_NEAR(m.max_abs_accel_mps2, 4.0, 1e-9);
  // The filter starts at the first finite-difference value; from then on the
  // acceleration is constant, so the filtered jerk stays 0.
  EXPECT_NEAR(m.max_abs_jerk_mps3, 0.0, 1e-9);
  EXPECT_NEAR(m.max_abs_lat_accel_mps2, 0.0, 1e-12);
  EXPECT_TRUE(m.completed);
  EXPECT_DOUBLE_EQ(m.travel_time_s, 5.0);
  EXPECT_EQ(m.steps, 101);
  EXPECT_DOUBLE_EQ(m.max_speed_mps, 20.0);
}

// The comfort object is evaluated over the whole run: the final result has
// it (the braking ramp is seen), the once-per-second checkpoint leaves it out
// and is otherwise the same result.
TEST(MetricsTest, ComfortInTheFinalResultNotInTheCheckpoint) {
  auto acc = Acc();
  for (int k = 0; k <= 100; ++k) {
    const double t = k * kDt;
    acc.Add(Ego(t, 20.0 * t - 2.0 * t * t, 0.0, 0.0, 20.0 - 4.0 * t));
  }
  const RunMetrics full = acc.Result();
  const RunMetrics checkpoint = acc.CheckpointResult();
  ASSERT_TRUE(full.comfort.has_value());
  EXPECT_NEAR(full.comfort->lon_accel.min, -4.0, 1e-6);
  EXPECT_FALSE(checkpoint.comfort.has_value());
  EXPECT_DOUBLE_EQ(checkpoint.distance_m, full.distance_m);
  EXPECT_EQ(checkpoint.steps, full.steps);
}

TEST(MetricsTest, ReportedConstantAccelerationHasZeroJerk) {
  auto acc = Acc();
  for (int k = 0; k <= 40; ++k) {
    StepSample s = Ego(k * kDt, 0.0, 0.0, 0.0, 10.0);
    s.accel_mps2 = -6.0;
    acc.Add(s);
  }
  const RunMetrics m = acc.Result();
  EXPECT_NEAR(m.max_abs_accel_mps2, 6.0, 1e-12);
  EXPECT_NEAR(m.max_abs_jerk_mps3, 0.0, 1e-12);
  EXPECT_FALSE(m.completed);
  EXPECT_NEAR(m.travel_time_s, 2.0, 1e-12);
}

TEST(MetricsTest, AccelerationRampGivesItsJerkAfterTheFilterLag) {
  // a(t) = 3 t (jerk 3 m/s^3) reported directly; the EMA of a ramp lags by
  // tau but has the ramp's slope, so the filtered jerk converges to 3.
  auto acc = Acc();
  for (int k = 0; k <= 60; ++k) {
    StepSample s = Ego(k * kDt, 0.0, 0.0, 0.0, 5.0);
    s.accel_mps2 = 3.0 * k * kDt;
    acc.Add(s);
  }
  const auto& tr = acc.trace();
  EXPECT_NEAR(tr.back().jerk_mps3, 3.0, 1e-3);
  EXPECT_LE(acc.Result().max_abs_jerk_mps3, 3.0 + 1e-9);
}

TEST(MetricsTest, BrakingStepGivesTheFilteredJerkSpike) {
  // Cruise at 10 m/s, then brake at 8 m/s^2 (reported accel): the first
  // braking step moves the filter by alpha * 8, alpha = dt / (tau + dt).
  auto acc = Acc();
  for (int k = 0; k <= 40; ++k) {
    StepSample s = Ego(k * kDt, 0.0, 0.0, 0.0, 10.0);
    s.accel_mps2 = k < 20 ? 0.0 : -8.0;
    acc.Add(s);
  }
  EXPECT_NEAR(acc.Result().max_abs_jerk_mps3, 8.0 / (0.1 + kDt), 1e-9);
  EXPECT_NEAR(acc.Result().max_abs_accel_mps2, 8.0, 1e-12);
}

TEST(MetricsTest, CircleAtConstantSpeedGivesVSquaredOverR) {
  // v = 10 m/s on R = 25 m: a_lat = 4 m/s^2, yaw rate from headings.
  const double v = 10.0, r = 25.0, w = v / r;
  auto acc = Acc();
  for (int k = 0; k <= 200; ++k) {
    const double t = k * kDt, th = w * t;
    acc.Add(Ego(t, r * std::sin(th), r - r * std::cos(th), th, v));
  }
  const RunMetrics m = acc.Result();
  EXPECT_NEAR(m.max_abs_lat_accel_mps2, v * v / r, 1e-9);
  EXPECT_NEAR(m.distance_m, v * 10.0, 0.01);  // chords of the arc
  EXPECT_NEAR(m.max_abs_accel_mps2, 0.0, 1e-12);
}

TEST(MetricsTest, TimeToCollisionHeadOnAndMissing) {
  // Ego at 0 moving +x at 10, obstacle 24.5 m ahead stopped: the front of
  // the ego (2.25) meets the rear of the other (24.5 - 2.25) after 20 m, 2 s.
  const auto ttc = TimeToCollision(Box(0, 0), Vec2(10, 0), Box(24.5, 0), Vec2(0, 0), 10.0);
  ASSERT_TRUE(ttc);
  EXPECT_NEAR(*ttc, 2.0, 1e-12);
  // Same, but the obstacle is one lane over (3.2 m): never touches.
  EXPECT_FALSE(TimeToCollision(Box(0, 0), Vec2(10, 0), Box(24.5, 3.2), Vec2(0, 0), 10.0));
  // Beyond the horizon.
  EXPECT_FALSE(TimeToCollision(Box(0, 0), Vec2(1, 0), Box(24.5, 0), Vec2(0, 0), 10.0));
  // Crossing paths: a pedestrian (0.5 x 0.5) 10 m ahead, 3 m to the side,
  // walking towards the path at 1 m/s: it enters the ego's lateral extent
  // (|y| <= 0.9 + 0.25) at t = 1.85 s, when the ego front is at 18.5 m:
  // already past it, so the two boxes never overlap.
  EXPECT_FALSE(TimeToCollision(Box(0, 0), Vec2(10, 0), Box(10, 3, 0, 0.5, 0.5), Vec2(0, -1), 10.0));
  // Slow ego (2 m/s): at t = 1.85 the ego spans x in [1.45, 5.95], short of
  // the pedestrian's [9.75, 10.25]; the front reaches 9.75 at t = 3.75 s while
  // the pedestrian is still inside the lateral extent (until t = 4.15 s).
  const auto slow = TimeToCollision(Box(0, 0), Vec2(2, 0), Box(10, 3, 0, 0.5, 0.5), Vec2(0, -1), 10.0);
  ASSERT_TRUE(slow);
  EXPECT_NEAR(*slow, 3.75, 1e-12);
  // Overlapping now: 0.
  EXPECT_NEAR(*TimeToCollision(Box(0, 0), Vec2(0, 0), Box(1, 0), Vec2(0, 0), 10.0), 0.0, 1e-12);
}

// A swerve (issue 14): the ego, 0.3 rad off its lane's direction, passes a
// stopped car 30 m ahead in that lane. Driving straight along its heading it
// clears the car (it leaves the car's lateral extent, |y| <= 0.9 + 1.525,
// after 0.41 s, long before it gets there), so that TTC is undefined; along
// the lane, keeping its lateral place, its corner (2.25, -0.9) rotated, at
// x = 2.25 cos 0.3 + 0.9 sin 0.3 and y = -0.195, meets the car's rear face
// x = 27.75. Off-lane (no road heading) only the heading hypothesis is left.
TEST(MetricsTest, TtcOfASwerveFollowsTheLane) {
  const double h = 0.3, v = 20.0;
  auto sample = [&](bool on_lane) {
    StepSample s = Ego(0.0, 0.0, 0.0, h, v);
    if (on_lane) {
      s.road_heading_rad = 0.0;
      s.lane_id = "hw0_1";
    }
    s.neighbors = {{"lead", NeighborType::kVehicle, Box(30.0, 0.0), Vec2(0, 0)}};
    return s;
  };
  auto acc = Acc();
  acc.Add(sample(true));
  const RunMetrics m = acc.Result();
  ASSERT_TRUE(m.min_ttc_s);
  EXPECT_NEAR(*m.min_ttc_s, (27.75 - (2.25 * std::cos(h) + 0.9 * std::sin(h))) / v, 1e-9);
  EXPECT_EQ(m.min_ttc_actor.value_or(""), "lead");
  ASSERT_EQ(acc.trace().size(), 1u);
  ASSERT_TRUE(acc.trace()[0].ttc_s);
  EXPECT_DOUBLE_EQ(*acc.trace()[0].ttc_s, *m.min_ttc_s);
  EXPECT_EQ(acc.trace()[0].ttc_actor, "lead");
  const auto j = MetricsToJson(m);
  EXPECT_EQ(j["min_ttc_actor"], "lead");
  EXPECT_DOUBLE_EQ(j["min_ttc_time_s"].get<double>(), 0.0);

  auto off_lane = Acc();
  off_lane.Add(sample(false));
  EXPECT_FALSE(off_lane.Result().min_ttc_s);
  EXPECT_FALSE(off_lane.trace()[0].ttc_s);
  EXPECT_TRUE(MetricsToJson(off_lane.Result())["min_ttc_actor"].is_null());
  // On a junction's internal lane (":..."), too: the lane matched there may
  // be another connection or a crossing.
  auto junction = Acc();
  StepSample in_junction = sample(true);
  in_junction.lane_id = ":n1_3_0";
  junction.Add(in_junction);
  EXPECT_FALSE(junction.Result().min_ttc_s);
}

// The heading hypothesis sees a lateral approach the lane one does not: the
// same ego steering 0.3 rad towards a car in the next lane (centre y = 3.2)
// that keeps pace with it along the road (20 cos 0.3 m/s). Along the lane the
// two never meet; along its heading the ego's corner (2.25, 0.9) rotated, at
// y = 2.25 sin 0.3 + 0.9 cos 0.3, reaches the car's near side y = 2.3 while
// the car spans it in x.
TEST(MetricsTest, TtcSeesALateralApproachAlongTheHeading) {
  const double h = 0.3, v = 20.0;
  StepSample s = Ego(0.0, 0.0, 0.0, h, v);
  s.road_heading_rad = 0.0;
  s.lane_id = "hw0_1";
  s.neighbors = {{"beside", NeighborType::kVehicle, Box(3.0, 3.2), Vec2(v * std::cos(h), 0)}};
  auto acc = Acc();
  acc.Add(s);
  const RunMetrics m = acc.Result();
  ASSERT_TRUE(m.min_ttc_s);
  EXPECT_NEAR(*m.min_ttc_s, (2.3 - (2.25 * std::sin(h) + 0.9 * std::cos(h))) / (v * std::sin(h)), 1e-9);
  EXPECT_EQ(m.min_ttc_actor.value_or(""), "beside");
}

TEST(MetricsTest, GapsTtcAndCollisionEventsPerType) {
  auto acc = Acc();
  for (int k = 0; k < 40; ++k) {
    const double t = k * kDt;
    StepSample s = Ego(t, 10.0 * t, 0.0, 0.0, 10.0);
    NeighborSample car{"car", NeighborType::kVehicle, Box(30.0, 0.0), Vec2(0, 0)};
    NeighborSample bike{"bike", NeighborType::kCyclist, Box(10.0 * t, 3.0, 0, 1.8, 0.6), Vec2(10, 0)};
    s.neighbors = {car, bike};
    acc.Add(s);
  }
  RunMetrics m = acc.Result();
  // Ego front at 10 t + 2.25, car rear at 27.75: gap at t = 1.95 is 6.0 m.
  ASSERT_TRUE(m.min_gap_vehicle_m);
  EXPECT_NEAR(*m.min_gap_vehicle_m, 27.75 - (19.5 + 2.25), 1e-9);
  // Bicycle alongside: lateral gap 3 - 0.9 - 0.3.
  EXPECT_NEAR(*m.min_gap_cyclist_m, 1.8, 1e-9);
  EXPECT_FALSE(m.min_gap_pedestrian_m);
  ASSERT_TRUE(m.min_ttc_s);
  EXPECT_NEAR(*m.min_ttc_s, 6.0 / 10.0, 1e-9);
  EXPECT_EQ(m.collisions, 0);

  // Keep driving into the parked car: one collision event while overlapping,
  // a second one after separating and touching again.
  auto acc2 = Acc();
  const double xs[] = {20.0, 25.6, 26.0, 26.2, 20.0, 25.8};
  for (int k = 0; k < 6; ++k) {
    StepSample s = Ego(k * kDt, xs[k], 0.0, 0.0, 1.0);
    s.neighbors = {{"car", NeighborType::kVehicle, Box(30.0, 0.0), Vec2(0, 0)}};
    if (k == 2) s.sumo_collision_ids = {"car"};
    acc2.Add(s);
  }
  m = acc2.Result();
  EXPECT_EQ(m.collisions, 2);
  EXPECT_EQ(m.collided_with, (std::vector<std::string>{"car", "car"}));
  EXPECT_EQ(m.sumo_collisions, 1);
  EXPECT_DOUBLE_EQ(*m.min_gap_vehicle_m, 0.0);
}

// A straight approach to a stop line 50 m ahead at constant speed.
std::vector<StepSample> Approach(double v, double line_x, double t_end) {
  std::vector<StepSample> out;
  for (int k = 0; k * kDt <= t_end + 1e-9; ++k) {
    const double t = k * kDt;
    out.push_back(Ego(t, v * t, 0.0, 0.0, v));
  }
  (void)line_x;
  return out;
}

TEST(MetricsTest, CrossingOnRedIsOneViolationOnGreenNone) {
  for (SignalState state : {SignalState::kRed, SignalState::kGreenPriority, SignalState::kYellow}) {
    auto acc = Acc();
    for (StepSample s : Approach(10.0, 50.0, 8.0)) {
      const double front = s.ego_box.center.x() + 2.25;
      if (front < 50.0) s.signal = SignalSample{"tl", 3, state, 50.0 - front};
      acc.Add(s);
    }
    EXPECT_EQ(acc.Result().red_light_violations, state == SignalState::kRed ? 1 : 0)
        << ToString(state);
  }
}

TEST(MetricsTest, SignalVanishingFarAwayIsNoCrossing) {
  auto acc = Acc();
  int k = 0;
  for (StepSample s : Approach(10.0, 50.0, 2.0)) {
    if (k++ < 20) s.signal = SignalSample{"tl", 0, SignalState::kRed, 40.0};
    acc.Add(s);
  }
  EXPECT_EQ(acc.Result().red_light_violations, 0);
}

// Stop sign at 60 m. Rolling: 10 m/s throughout. Stopping: cruise at 10 m/s,
// brake at 5 m/s^2 from 11 m before the line (stops ~1.2 m short of it),
// stand for 1 s, then leave at 5 m/s.
int StopSignViolations(bool stops, JunctionType type, bool priority) {
  auto acc = Acc();
  double x = 0.0, v = 10.0, stopped_at = -1.0;
  int phase = 0;  // 0 cruise, 1 brake, 2 wait, 3 leave
  for (int k = 0; k < 300; ++k) {
    const double t = k * kDt;
    const double dist = 60.0 - (x + 2.25);
    StepSample s = Ego(t, x, 0.0, 0.0, v);
    if (dist > 0.0) s.junction = JunctionSample{"j", type, priority, dist};
    acc.Add(s);
    if (stops && phase == 0 && dist <= 11.0) phase = 1;
    if (phase == 1) {
      v = std::max(0.0, v - 5.0 * kDt);
      if (v == 0.0) { phase = 2; stopped_at = t; }
    } else if (phase == 2 && t - stopped_at >= 1.0) {
      phase = 3;
      v = 5.0;
    }
    x += v * kDt;
  }
  return acc.Result().stop_sign_violations;
}

TEST(MetricsTest, StopSignViolationUnlessStoppedNearTheLine) {
  EXPECT_EQ(StopSignViolations(false, JunctionType::kPriorityStop, false), 1);
  EXPECT_EQ(StopSignViolations(true, JunctionType::kPriorityStop, false), 0);
  EXPECT_EQ(StopSignViolations(false, JunctionType::kAllwayStop, true), 1);
  EXPECT_EQ(StopSignViolations(true, JunctionType::kAllwayStop, true), 0);
  // On the priority road of a priority_stop junction there is no sign.
  EXPECT_EQ(StopSignViolations(false, JunctionType::kPriorityStop, true), 0);
  EXPECT_EQ(StopSignViolations(false, JunctionType::kTrafficLight, false), 0);
}

TEST(MetricsTest, LaneChangesCountOnlyWithinAnEdge) {
  auto acc = Acc();
  const char* lanes[] = {"e0_0", "e0_0", "e0_1", "e0_1", ":j_0_0", "", "e1_1", "e1_0", "e1_0"};
  double t = 0.0;
  for (const char* l : lanes) {
    StepSample s = Ego(t, t, 0.0, 0.0, 1.0);
    s.lane_id = l;
    acc.Add(s);
    t += kDt;
  }
  EXPECT_EQ(acc.Result().lane_changes, 2);  // e0_0->e0_1 and e1_1->e1_0
}

TEST(MetricsTest, PlannerPercentilesAreNearestRank) {
  auto acc = Acc();
  for (int k = 0; k < 100; ++k) {
    StepSample s = Ego(k * kDt, 0, 0, 0, 0);
    s.planner_ms = static_cast<double>(k + 1);  // 1..100 ms
    acc.Add(s);
  }
  const RunMetrics m = acc.Result();
  ASSERT_TRUE(m.planner_ms);
  EXPECT_DOUBLE_EQ(m.planner_ms->p50, 50.0);
  EXPECT_DOUBLE_EQ(m.planner_ms->p99, 99.0);
  EXPECT_DOUBLE_EQ(m.planner_ms->max, 100.0);
}

TEST(MetricsTest, RejectsNonIncreasingTimeAndNonFiniteInput) {
  auto acc = Acc();
  acc.Add(Ego(1.0, 0, 0, 0, 0));
  EXPECT_THROW(acc.Add(Ego(1.0, 0, 0, 0, 0)), std::invalid_argument);
  EXPECT_THROW(acc.Add(Ego(2.0, std::nan(""), 0, 0, 0)), std::invalid_argument);
}

TEST(MetricsTest, JsonHasEveryRequiredKey) {
  auto acc = Acc();
  acc.Add(Ego(0.0, 0, 0, 0, 1));
  acc.Add(Ego(0.05, 0.05, 0, 0, 1));
  const auto j = MetricsToJson(acc.Result());
  for (const char* k :
       {"scenario", "vehicle", "driver", "seed", "completed", "travel_time_s", "distance_m",
        "collisions", "sumo_collisions", "min_gap_m", "min_ttc_s", "red_light_violations",
        "stop_sign_violations", "lane_changes", "max_abs_accel_mps2", "max_abs_lat_accel_mps2",
        "max_abs_jerk_mps3", "planner_ms", "steps"}) {
    EXPECT_TRUE(j.contains(k)) << k;
  }
  for (const char* k : {"vehicle", "pedestrian", "cyclist"}) EXPECT_TRUE(j["min_gap_m"].contains(k));
  for (const char* k : {"p50", "p99", "max"}) EXPECT_TRUE(j["planner_ms"][k].is_null());
  EXPECT_EQ(j["seed"], 7);
  EXPECT_EQ(j["steps"], 2);
  EXPECT_TRUE(j["min_ttc_s"].is_null());

  const fs::path dir = fs::temp_directory_path() / ("autonovi_metrics_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  WriteMetricsJson((dir / "metrics.json").string(), acc.Result());
  WriteTraceCsv((dir / "trace.csv").string(), acc.trace());
  std::ifstream in(dir / "metrics.json");
  EXPECT_EQ(nlohmann::json::parse(in)["vehicle"], "hatchback");
  std::ifstream csv(dir / "trace.csv");
  std::string header, line;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("time_s,x_m,y_m", 0), 0u);
  int rows = 0;
  while (std::getline(csv, line)) ++rows;
  EXPECT_EQ(rows, 2);
  fs::remove_all(dir);
  EXPECT_THROW(WriteMetricsJson("/nonexistent-dir/metrics.json", acc.Result()), std::runtime_error);
}

TEST(MetricsTest, SampleFromSnapshotCopiesWhatMetricsNeed) {
  RoadMap map;
  Edge e;
  e.id = "e0";
  const EdgeId eid = map.AddEdge(e);
  Lane l;
  l.id = "e0_1";
  l.edge = eid;
  l.index = 1;
  l.center = Polyline({Vec2(0, 0), Vec2(100, 0)});
  l.length_m = 100.0;
  const LaneId lid = map.AddLane(l);
  map.Finalize();
  WorldSnapshot w;
  w.time_s = 3.5;
  w.ego.box = Box(10, 0);
  w.ego.speed_mps = 8.0;
  w.ego.accel_mps2 = -1.0;
  w.ego.yaw_rate_radps = 0.1;
  w.ego.lane = lid;
  Neighbor n;
  n.id = "ped";
  n.type = NeighborType::kPedestrian;
  n.box = Box(20, 3, 0, 0.5, 0.5);
  n.velocity = Vec2(0, -1);
  w.neighbors = {n};
  w.signal = SignalAhead{"tl", 2, SignalState::kRed, 4.0, 30.0, lid, ""};
  JunctionAhead j;
  j.sumo_id = "J";
  j.type = JunctionType::kAllwayStop;
  j.distance_m = 30.0;
  w.junction = j;
  const StepSample s = SampleFromSnapshot(w, map);
  EXPECT_DOUBLE_EQ(s.time_s, 3.5);
  EXPECT_EQ(s.lane_id, "e0_1");
  EXPECT_DOUBLE_EQ(s.accel_mps2, -1.0);
  ASSERT_EQ(s.neighbors.size(), 1u);
  EXPECT_EQ(s.neighbors[0].type, NeighborType::kPedestrian);
  EXPECT_DOUBLE_EQ(s.neighbors[0].velocity.y(), -1.0);
  ASSERT_TRUE(s.signal && s.junction);
  EXPECT_EQ(s.signal->state, SignalState::kRed);
  EXPECT_DOUBLE_EQ(s.signal->distance_m, 30.0);
  EXPECT_EQ(s.junction->id, "J");
  EXPECT_EQ(s.junction->type, JunctionType::kAllwayStop);
  w.ego.lane = kNone;
  EXPECT_EQ(SampleFromSnapshot(w, map).lane_id, "");
}

const std::string kTestData = std::string(AUTONOVI_TEST_DATA_DIR) + "/data";

TEST(SsmTest, ParsesCommittedSumoSample) {
  const auto ego = ParseSsmMinTtc(kTestData + "/ssm_sample.xml", "ego");
  ASSERT_TRUE(ego);
  EXPECT_DOUBLE_EQ(ego->ttc_s, 2.22);
  EXPECT_DOUBLE_EQ(ego->time_s, 14.6);
  EXPECT_EQ(ego->foe, "lead");
  // "side" never came close: no conflict.
  EXPECT_FALSE(ParseSsmMinTtc(kTestData + "/ssm_sample.xml", "side"));
  EXPECT_THROW(ParseSsmMinTtc(kTestData + "/missing.xml", "ego"), std::runtime_error);
  EXPECT_THROW(ParseSsmMinTtc(kTestData + "/ssm_follow.rou.xml", "ego"), std::runtime_error);
}

// Runs the real SUMO on the tiny follow scenario and parses its fresh output:
//   sumo -n networks/highway/highway.net.xml -r ssm_follow.rou.xml --end 120
//     --step-length 0.1 --device.ssm.probability 1 --device.ssm.deterministic true
//     --device.ssm.measures "TTC DRAC PET" --device.ssm.thresholds "10.0 3.0 2.0"
//     --device.ssm.range 50 --device.ssm.file ssm_sample.xml
TEST(SsmTest, ParsesFreshSumoOutput) {
  const fs::path out = fs::temp_directory_path() / ("autonovi_ssm_" + std::to_string(::getpid()) + ".xml");
  const std::string cmd = std::string("sumo -n ") + AUTONOVI_DATA_DIR +
                          "/networks/highway/highway.net.xml -r " + kTestData +
                          "/ssm_follow.rou.xml --end 120 --step-length 0.1"
                          " --device.ssm.probability 1 --device.ssm.deterministic true"
                          " --device.ssm.measures 'TTC DRAC PET' --device.ssm.thresholds '10.0 3.0 2.0'"
                          " --device.ssm.range 50 --no-step-log true --device.ssm.file " +
                          out.string() + " > /dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const auto ego = ParseSsmMinTtc(out.string(), "ego");
  ASSERT_TRUE(ego);
  EXPECT_NEAR(ego->ttc_s, 2.22, 0.05);
  EXPECT_EQ(ego->foe, "lead");
  fs::remove(out);
}

// Standing at a red light is waiting, not being stuck: the standstill less
// its time at red counts only the seconds after the light turned green (and
// any standstill without a signal ahead in full).
TEST(MetricsTest, StandstillOutsideRedLeavesOutTheTimeAtARedLight) {
  auto acc = Acc();
  // Moves 1 s, stands 40 s at a red light, 2 s more after it turns green,
  // moves 1 s, stands 5 s with no signal ahead.
  double x = 0.0;
  for (int k = 0; k <= 980; ++k) {
    const double t = k * kDt;
    const bool stands = (t > 1.0 && t <= 43.0) || t > 44.0;
    const double v = stands ? 0.0 : 5.0;
    x += v * kDt;
    StepSample s = Ego(t, x, 0.0, 0.0, v);
    if (t <= 43.0) s.signal = SignalSample{"J", 0, t <= 41.0 ? SignalState::kRed : SignalState::kGreenPriority, 20.0};
    acc.Add(s);
  }
  const RunMetrics m = acc.Result();
  EXPECT_NEAR(m.max_standstill_s, 42.0, kDt + 1e-9);
  ASSERT_TRUE(m.max_standstill_outside_red_s.has_value());
  EXPECT_NEAR(*m.max_standstill_outside_red_s, 5.0, kDt + 1e-9);
  const nlohmann::json j = MetricsToJson(m);
  EXPECT_NEAR(j["max_standstill_outside_red_s"].get<double>(), 5.0, kDt + 1e-9);
}

// The longest standstill, and the contact categories of metrics.json.
TEST(MetricsTest, LongestStandstillAndCollisionCategories) {
  auto acc = Acc();
  // Moves 2 s, stands 3 s, moves 1 s, stands 1 s.
  double x = 0.0;
  for (int k = 0; k <= 140; ++k) {
    const double t = k * kDt;
    const bool stands = (t > 2.0 && t <= 5.0) || t > 6.0;
    const double v = stands ? 0.0 : 5.0;
    x += v * kDt;
    StepSample s = Ego(t, x, 0.0, 0.0, v);
    s.road_heading_rad = 0.0;
    if (k == 60) {  // struck from behind while standing
      NeighborSample n;
      n.id = "follower";
      n.box = Box(x - 4.45, 0.0);
      n.velocity = Vec2(6.0, 0.0);
      s.neighbors.push_back(n);
    }
    acc.Add(s);
  }
  const RunMetrics m = acc.Result();
  EXPECT_NEAR(m.max_standstill_s, 3.0, kDt + 1e-9);
  EXPECT_EQ(m.collisions, 1);
  EXPECT_EQ(m.collisions_rear_ended, 1);
  EXPECT_EQ(m.collisions_ego_at_fault, 0);
  const nlohmann::json j = MetricsToJson(m);
  EXPECT_EQ(j["collisions_at_fault"], 0);
  EXPECT_EQ(j["collisions_by_category"]["rear_ended"], 1);
  EXPECT_EQ(j["collision_categories"][0], "rear_ended");
}

// metrics.json agrees with the audit (bridge::ContactAtInsertion): a car that
// appears inside the creeping ego in the step SUMO inserts it is at_insertion;
// the same contact with a car that did not enter this step is the ego's.
TEST(MetricsTest, AContactWithACarInsertedThisStepIsAtInsertion) {
  for (const bool inserted : {true, false}) {
    auto acc = Acc();
    for (int k = 0; k <= 2; ++k) {
      const double t = k * kDt;
      // The ego, turned across the exit lane (heading +y), creeps at 0.5 m/s.
      StepSample s = Ego(t, 0.0, 0.5 * t, M_PI / 2, 0.5);
      s.road_heading_rad = 0.0;  // matched to the exit lane (+x)
      if (k == 2) {  // the car appears over the ego's front, driving off along the lane
        s.neighbors.push_back({"car404", NeighborType::kVehicle, Box(1.5, 2.8), Vec2(12.7, 0.0)});
        s.entered_ids = {"car9"};
        if (inserted) s.entered_ids.push_back("car404");
      }
      acc.Add(s);
    }
    const RunMetrics m = acc.Result();
    SCOPED_TRACE(inserted ? "inserted at the contact" : "in the simulation before");
    EXPECT_EQ(m.collisions, 1);
    EXPECT_EQ(m.collisions_at_insertion, inserted ? 1 : 0);
    EXPECT_EQ(m.collisions_ego_at_fault, inserted ? 0 : 1);
  }
}

// The same on the real SUMO (tests/experiments/data/insertion: two dead-end
// roads side by side, "side" north of "exit"). The ego stands on "side",
// turned across it (heading north, creeping at 0.5 m/s), its body reaching
// back over the start of "exit"; SUMO's along-lane insertion check sees no
// vehicle on "exit" and inserts a car there at 12.7 m/s, inside the ego.
// collisions.csv and metrics.json call the contact at_insertion. (The ego's
// front point must stay on a lane: SUMO 1.15's FCD output crashes on a
// vehicle placed off every lane.)
TEST(MetricsTest, ACarSumoInsertsInsideTheEgoIsAtInsertionOnTheRealSumo) {
  bridge::SessionConfig cfg;
  cfg.net_file = kTestData + "/insertion/insertion.net.xml";
  cfg.seed = 7;
  cfg.run_dir = (fs::temp_directory_path() / ("autonovi_insertion_" + std::to_string(::getpid()))).string();
  fs::remove_all(cfg.run_dir);
  bridge::Session s(cfg);
  bridge::EgoSpec ego;
  ego.route = {"side"};
  ego.heading_rad = M_PI / 2;
  // The front on side_0's centre line (y = 1.6), the body reaching over exit_0 (y = -1.6).
  ego.center = Vec2(3.0, 1.6 - ego.vehicle.length_m / 2);
  ego.speed_mps = 0.5;
  ASSERT_TRUE(s.AddEgo(ego));
  auto acc = Acc();
  auto sample = [&] {
    StepSample x = SampleFromSnapshot(s.Sense(), s.road_map());
    x.entered_ids = s.entered_ids();
    acc.Add(x);
  };
  sample();
  bridge::TrafficVehicleSpec car;
  car.id = "car";
  car.route = {"exit"};
  car.depart_pos_m = 5.0;  // front bumper: the box spans x 0.5..5, the ego's 2.15..3.85
  car.depart_speed_mps = 12.7;
  s.AddVehicle(car);
  ego.center.y() += 0.5 * cfg.step_s;
  s.SetEgoPose(bridge::EgoPose{ego.center, ego.heading_rad, 0.5, 0.0});
  s.Step();
  sample();
  EXPECT_THAT(s.entered_ids(), ::testing::Contains("car"));
  ASSERT_EQ(s.audit_hits().size(), 1u);
  EXPECT_EQ(s.audit_hits()[0].other_id, "car");
  EXPECT_EQ(s.audit_hits()[0].category, bridge::CollisionCategory::kAtInsertion);
  s.Close();
  const std::vector<bridge::AuditHit> rows = bridge::ReadCollisionsCsv(cfg.run_dir + "/collisions.csv");
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].other_id, "car");
  EXPECT_TRUE(rows[0].new_contact);
  EXPECT_EQ(rows[0].category, bridge::CollisionCategory::kAtInsertion);
  const RunMetrics m = acc.Result();
  EXPECT_EQ(m.collisions, 1);
  EXPECT_EQ(m.collisions_at_insertion, 1);
  const nlohmann::json j = MetricsToJson(m);
  EXPECT_EQ(j["collisions_at_fault"], 0);
  fs::remove_all(cfg.run_dir);
}

}  // namespace
}  // namespace autonovi::experiments
