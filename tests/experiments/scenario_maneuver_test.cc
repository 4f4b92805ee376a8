// Scenario property tests of issue 5 (maneuvers): the closed loop
// (experiments::RunScenario, real SUMO through libsumo) for dense traffic
// approaching a turn, the S-turns and the simulated city, with each of the
// three ego vehicles.
//   * dense_turn: the ego makes its turn at the stoplight (all goals reached,
//     no re-route: RunOutcome::replans == 0, no collision), changes lanes to
//     progress (it was on the inner lane wc_1 at some time) and turns from the
//     outer lane wc_0 (the last approach lane before the junction).
//   * s_turns: every vehicle completes; the SUV's highest speed on the curves
//     (trace.csv rows on lane s_curves_0) is below the hatchback's and the
//     sports car's, and the curvature binds (all below the 20 m/s limit). The
//     three runs are child processes of the autonovi binary (one libsumo
//     simulation per process), run two at a time.
//   * city: all goals reached without a re-route, no red-light or stop-sign
//     violation, no collision,
//     and it yields on permissive turns (stands for the traffic, then moves
//     off without cutting in front of it).
//   * bicycle:free with the ride envelope (RunOptions::ride): the smoothed
//     longitudinal acceleration stays within 2.40 m/s^2, without it not.
// One TEST per scenario x vehicle (gtest discovery: one process each).
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "experiments/cli_registry.h"
#include "csv_table.h"
#include "experiments/process_pool.h"
#include "experiments/runner.h"
#include "experiments/scenario.h"

namespace autonovi::experiments {
namespace {

namespace fs = std::filesystem;

using test_support::Csv;
using test_support::ReadCsv;

fs::path RunDir(const std::string& scenario, const std::string& vehicle) {
  return fs::path(AUTONOVI_TEST_TMP_DIR) / "scenario_maneuver" / (scenario + "-" + vehicle);
}

RunOutcome RunVariant(const std::string& scenario, const std::string& vehicle, const fs::path& dir,
                      bool ride = false) {
  fs::remove_all(dir);
  const Scenario sc = LoadScenario(scenario, DataDir());
  RunOptions opt;
  opt.ride = ride;
  opt.vehicle = vehicle;
  opt.out_dir = dir.string();
  opt.quiet = true;
  return RunScenario(sc, opt);
}

// Lanes the ego was on, in order, without repeats (trace.csv lane_id column).
std::vector<std::string> LaneHistory(const Csv& trace) {
  const int k = trace.Col("lane_id");
  std::vector<std::string> lanes;
  for (const auto& r : trace.rows) {
    const std::string& l = r[static_cast<size_t>(k)];
    if (!l.empty() && (lanes.empty() || lanes.back() != l)) lanes.push_back(l);
  }
  return lanes;
}

const std::vector<std::string> kVehicles{"hatchback", "sports", "suv"};

class DenseTurn : public ::testing::TestWithParam<std::string> {};

TEST_P(DenseTurn, TurnsAtTheStoplightFromTheOuterLaneWithoutReRoute) {
  const fs::path dir = RunDir("dense_turn", GetParam());
  const RunOutcome out = RunVariant("dense_turn", GetParam(), dir);
  EXPECT_TRUE(out.completed) << "turn not made within the scenario time, see " << dir;
  EXPECT_EQ(out.replans, 0) << "missed the turn and re-routed";
  EXPECT_EQ(out.metrics.collisions, 0);
  const std::vector<std::string> lanes = LaneHistory(ReadCsv(dir / "trace.csv"));
  // Progress: the ego changed to the inner lane at some point.
  auto visited = [&](const char* l) { return std::find(lanes.begin(), lanes.end(), l) != lanes.end(); };
  EXPECT_TRUE(visited("wc_1")) << "never used the inner lane";
  EXPECT_GE(out.metrics.lane_changes, 1);
  // The turn itself: the last normal lane before leaving the edge wc is the outer lane.
  std::string last_wc;
  for (const std::string& l : lanes) {
    if (l.rfind("wc_", 0) == 0) last_wc = l;
  }
  EXPECT_EQ(last_wc, "wc_0");
  EXPECT_TRUE(visited("cs_0") || visited("cs_1")) << "never reached the south arm";
}

INSTANTIATE_TEST_SUITE_P(Vehicles, DenseTurn, ::testing::ValuesIn(kVehicles));

class City : public ::testing::TestWithParam<std::string> {};

// Times at which the ego moves off (speed > 1 m/s) after standing (< 0.3 m/s)
// under the yield rule of a permissive turn (ego_log.csv "rule" column).
std::vector<double> MoveOffsAfterYieldStops(const Csv& log) {
  const int rule = log.Col("rule"), v = log.Col("speed_mps");
  std::vector<double> out;
  bool stopped = false;
  for (size_t i = 0; i < log.rows.size(); ++i) {
    const double speed = log.Num(i, v);
    if (log.Str(i, rule) == "yield" && speed < 0.3) {
      stopped = true;
    } else if (stopped && speed > 1.0) {
      out.push_back(log.Num(i, 0));
      stopped = false;
    }
  }
  return out;
}

// Also "yields on unprotected turns" (issue 5): the ego stands at least once
// for cross or oncoming traffic under the yield rule, and each time it moves
// off it does not cut in front of that traffic: over the next 8 s no vehicle
// comes within 1 m (box to box) and the time to collision stays >= 1 s.
TEST_P(City, ReachesAllGoalsObeyingSignalsAndStopSigns) {
  const fs::path dir = RunDir("city", GetParam());
  const RunOutcome out = RunVariant("city", GetParam(), dir);
  EXPECT_TRUE(out.completed) << "not all goals reached, see " << dir;
  // Every turn of the planned route is reachable in its own lanes: a re-route
  // means a lane change lost a maneuver (selection.h, kLeavesRoute).
  EXPECT_EQ(out.replans, 0) << "left its route and re-routed, see " << dir;
  EXPECT_EQ(out.metrics.red_light_violations, 0);
  EXPECT_EQ(out.metrics.stop_sign_violations, 0);
  EXPECT_EQ(out.metrics.collisions, 0);
  const std::vector<double> offs = MoveOffsAfterYieldStops(ReadCsv(dir / "ego_log.csv"));
  EXPECT_FALSE(offs.empty()) << "never stood for traffic at a permissive turn";
  const Csv trace = ReadCsv(dir / "trace.csv");
  const int gap = trace.Col("gap_vehicle_m"), ttc = trace.Col("ttc_s");
  for (double t0 : offs) {
    for (size_t i = 0; i < trace.rows.size(); ++i) {
      const double t = trace.Num(i, 0);
      if (t < t0 || t > t0 + 8.0) continue;
      const double g = trace.Num(i, gap), c = trace.Num(i, ttc);
      if (!std::isnan(g)) {
        EXPECT_GE(g, 1.0) << "t=" << t << " after the yield stop left at " << t0;
      }
      if (!std::isnan(c)) {
        EXPECT_GE(c, 1.0) << "t=" << t << " after the yield stop left at " << t0;
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Vehicles, City, ::testing::ValuesIn(kVehicles));

// Highest speed on the curved edge and whether the run completed.
struct CurveRun {
  bool completed = false;
  double max_curve_speed_mps = 0.0;
};

CurveRun ReadCurveRun(const fs::path& dir) {
  CurveRun r;
  std::ifstream m(dir / "metrics.json");
  std::stringstream text;
  text << m.rdbuf();
  r.completed = text.str().find("\"completed\": true") != std::string::npos;
  const Csv trace = ReadCsv(dir / "trace.csv");
  const int lane = trace.Col("lane_id"), speed = trace.Col("speed_mps");
  for (const auto& row : trace.rows) {
    if (row[static_cast<size_t>(lane)] != "s_curves_0") continue;
    r.max_curve_speed_mps = std::max(r.max_curve_speed_mps, std::atof(row[static_cast<size_t>(speed)].c_str()));
  }
  return r;
}

TEST(STurns, EveryVehicleCompletesAndTheSuvIsSlowestThroughTheCurves) {
  std::vector<ChildJob> jobs;
  for (const std::string& v : kVehicles) {
    const fs::path dir = RunDir("s_turns", v);
    fs::remove_all(dir);
    fs::create_directories(dir.parent_path());
    jobs.push_back(ChildJob{{AUTONOVI_BIN, "run", "s_turns", "--vehicle", v, "--out", dir.string()},
                            dir.string() + ".log"});
  }
  const std::vector<ChildResult> res = RunChildren(jobs, 2, [](size_t, const ChildResult&) {});
  std::map<std::string, CurveRun> runs;
  for (size_t i = 0; i < kVehicles.size(); ++i) {
    ASSERT_EQ(res[i].exit_code, 0) << kVehicles[i] << ": see " << jobs[i].log_file;
    runs[kVehicles[i]] = ReadCurveRun(RunDir("s_turns", kVehicles[i]));
    EXPECT_TRUE(runs[kVehicles[i]].completed) << kVehicles[i];
    // The curves bind: below the 20 m/s limit, and the ego did drive them.
    EXPECT_GT(runs[kVehicles[i]].max_curve_speed_mps, 5.0) << kVehicles[i];
    EXPECT_LT(runs[kVehicles[i]].max_curve_speed_mps, 19.0) << kVehicles[i];
  }
  EXPECT_LT(runs["suv"].max_curve_speed_mps, runs["hatchback"].max_curve_speed_mps);
  EXPECT_LT(runs["suv"].max_curve_speed_mps, runs["sports"].max_curve_speed_mps);
}

}  // namespace
}  // namespace autonovi::experiments

namespace autonovi::experiments {
namespace {

// The ride envelope end to end (RunOptions::ride, `autonovi run --ride`): in
// bicycle:free the ego speeds up from 12 to 16.7 m/s; with the envelope its
// smoothed longitudinal acceleration (metrics.json comfort) stays within
// nuPlan's 2.40 m/s^2 and no time is spent outside that bound in normal
// driving, without it the whole throttle envelope goes beyond it.
class RideEnvelope : public ::testing::TestWithParam<std::string> {};

TEST_P(RideEnvelope, KeepsTheLongitudinalAccelerationWithinTheComfortBound) {
  for (const bool ride : {false, true}) {
    const fs::path dir = RunDir(ride ? "bicycle-ride" : "bicycle-full", GetParam());
    const RunOutcome out = RunVariant("bicycle:free", GetParam(), dir, ride);
    EXPECT_TRUE(out.completed) << dir;
    EXPECT_EQ(out.metrics.collisions, 0);
    std::ifstream in(dir / "metrics.json");
    const nlohmann::json m = nlohmann::json::parse(in);
    const nlohmann::json& lon = m.at("comfort").at("lon_accel_mps2");
    if (ride) {
      EXPECT_LE(lon.at("max").get<double>(), 2.40) << dir;
      EXPECT_EQ(lon.at("outside_normal_s").get<double>(), 0.0) << dir;
    } else {
      EXPECT_GT(lon.at("max").get<double>(), 2.40) << dir;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Vehicles, RideEnvelope, ::testing::ValuesIn(kVehicles));

}  // namespace
}  // namespace autonovi::experiments
