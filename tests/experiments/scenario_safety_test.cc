// Scenario property tests of issue 5 (collision avoidance): the closed loop
// (experiments::RunScenario, real SUMO through libsumo) for the bicycle,
// jaywalk, highway sudden-stop and car-entering variants, every one with each
// of the three ego vehicles. One TEST per variant x vehicle, so gtest
// discovery runs each simulation in its own process (one libsumo per process).
//
// The checks read the run directory the runner writes: metrics.json (through
// RunOutcome::metrics), trace.csv (per-step ego state, box-to-box gaps by
// type, lane) and fcd.xml (the other actors' positions; SUMO reports the front
// bumper, the tests only need coarse positions).
#include <gtest/gtest.h>
#include <tinyxml2.h>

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

#include "controller/control_obstacle.h"
#include "experiments/cli_registry.h"
#include "csv_table.h"
#include "experiments/runner.h"
#include "experiments/scenario.h"

namespace autonovi::experiments {
namespace {

namespace fs = std::filesystem;

using test_support::Csv;
using test_support::ReadCsv;

// Positions of one actor over time from fcd.xml (front bumper, world m).
struct ActorSample {
  double t = 0.0, x = 0.0, y = 0.0, speed = 0.0;
};
std::vector<ActorSample> ActorTrack(const fs::path& fcd, const std::string& id) {
  std::vector<ActorSample> out;
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(fcd.string().c_str()) != tinyxml2::XML_SUCCESS) {
    ADD_FAILURE() << "cannot read " << fcd;
    return out;
  }
  for (const auto* ts = doc.RootElement()->FirstChildElement("timestep"); ts != nullptr;
       ts = ts->NextSiblingElement("timestep")) {
    for (const char* kind : {"vehicle", "person"}) {
      for (const auto* v = ts->FirstChildElement(kind); v != nullptr; v = v->NextSiblingElement(kind)) {
        if (id != v->Attribute("id")) continue;
        out.push_back({ts->DoubleAttribute("time"), v->DoubleAttribute("x"), v->DoubleAttribute("y"),
                       v->DoubleAttribute("speed")});
      }
    }
  }
  return out;
}

// The actor's sample closest in time to t (the track must not be empty).
ActorSample At(const std::vector<ActorSample>& track, double t) {
  ActorSample best = track.front();
  for (const ActorSample& s : track) {
    if (std::fabs(s.t - t) < std::fabs(best.t - t)) best = s;
  }
  return best;
}

struct Run {
  RunOutcome out;
  fs::path dir;
  Csv trace;
};

Run RunVariant(const std::string& scenario, const std::string& vehicle, double end_s) {
  Run r;
  std::string tag = scenario + "-" + vehicle;
  std::replace(tag.begin(), tag.end(), ':', '_');
  r.dir = fs::path(AUTONOVI_TEST_TMP_DIR) / "scenario_safety" / tag;
  fs::remove_all(r.dir);
  const Scenario sc = LoadScenario(scenario, DataDir());
  RunOptions opt;
  opt.vehicle = vehicle;
  opt.out_dir = r.dir.string();
  opt.end_time_s = end_s;
  opt.quiet = true;
  r.out = RunScenario(sc, opt);
  r.trace = ReadCsv(r.dir / "trace.csv");
  return r;
}

// Smallest value of a gap column (inf when never observed).
double MinOf(const Csv& c, const std::string& col) {
  const int k = c.Col(col);
  double m = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < c.rows.size(); ++i) {
    const double v = c.Num(i, k);
    if (!std::isnan(v)) m = std::min(m, v);
  }
  return m;
}

void ExpectNoCollision(const Run& r) {
  EXPECT_EQ(r.out.metrics.collisions, 0) << r.dir;
  EXPECT_EQ(r.out.metrics.sumo_collisions, 0) << r.dir;
}

// ---- Bicycle ------------------------------------------------------------------
// The cyclist rides in e0_0 / e1_0 (y = -4.8); the next lane is index 1.
constexpr double kBicycleEndS = 30.0;

bool InNextLane(const std::string& lane_id) {
  return lane_id.size() > 2 && lane_id.compare(lane_id.size() - 2, 2, "_1") == 0;
}

// Passes with >= 1.5 m of clearance, or in the next lane (never closer than 1 m).
void ExpectSafePass(const Run& r) {
  ExpectNoCollision(r);
  const Csv& c = r.trace;
  const int gap = c.Col("gap_cyclist_m"), lane = c.Col("lane_id"), x = c.Col("x_m");
  for (size_t i = 0; i < c.rows.size(); ++i) {
    const double g = c.Num(i, gap);
    if (std::isnan(g) || g >= 1.5) continue;
    EXPECT_TRUE(InNextLane(c.Str(i, lane)))
        << "t=" << c.Str(i, 0) << ": " << g << " m from the cyclist in lane " << c.Str(i, lane);
    EXPECT_GE(g, 1.0) << "t=" << c.Str(i, 0);
  }
  const std::vector<ActorSample> bike = ActorTrack(r.dir / "fcd.xml", "bike0");
  ASSERT_FALSE(bike.empty());
  const double t_end = c.Num(c.rows.size() - 1, 0);
  EXPECT_GT(c.Num(c.rows.size() - 1, x), At(bike, t_end).x + 5.0) << "the ego did not pass the cyclist";
}

void BicycleFree(const std::string& vehicle) {
  const Run r = RunVariant("bicycle:free", vehicle, kBicycleEndS);
  ExpectSafePass(r);
}

// With adj0 beside the cyclist: the ego slows (>= 2 m/s below its start
// speed) behind it and enters the next
// lane only once adj0 is clear of the ego (>= 2 m box gap, no vehicle closer
// than 1 m at any time).
void BicycleAdjacent(const std::string& vehicle) {
  const Run r = RunVariant("bicycle:adjacent", vehicle, kBicycleEndS);
  ExpectSafePass(r);
  const Csv& c = r.trace;
  const int lane = c.Col("lane_id"), v = c.Col("speed_mps"), gv = c.Col("gap_vehicle_m");
  size_t first = c.rows.size();
  for (size_t i = 0; i < c.rows.size() && first == c.rows.size(); ++i) {
    if (InNextLane(c.Str(i, lane))) first = i;
  }
  ASSERT_LT(first, c.rows.size()) << "never moved over";
  double v_min = c.Num(0, v);
  for (size_t i = 0; i < first; ++i) v_min = std::min(v_min, c.Num(i, v));
  EXPECT_LT(v_min, c.Num(0, v) - 2.0) << "did not slow before moving over";
  EXPECT_GE(c.Num(first, gv), 2.0) << "moved over at t=" << c.Str(first, 0) << " next to a car";
  EXPECT_GE(MinOf(c, "gap_vehicle_m"), 1.0);
}

// ---- Jaywalker ------------------------------------------------------------------
// The ego drives in e0_1 (y in [-6.4, -3.2]); "jay" walks north along x = 180.
// 40 s (not 30 s as the other jaywalk run): stopping for him and waiting until
// he has left the lane costs the ego ~5-8 s; the scenario itself allows 50 s.
void JaywalkNear(const std::string& vehicle) {
  const Run r = RunVariant("jaywalk:near", vehicle, 40.0);
  ExpectNoCollision(r);
  EXPECT_GE(MinOf(r.trace, "gap_pedestrian_m"), 2.0) << "did not stop short with 2 m to spare";
  const Csv& c = r.trace;
  const int v = c.Col("speed_mps");
  size_t stop = c.rows.size();
  for (size_t i = 0; i < c.rows.size() && stop == c.rows.size(); ++i) {
    if (c.Num(i, v) < 0.3) stop = i;
  }
  ASSERT_LT(stop, c.rows.size()) << "never stopped for the pedestrian";
  size_t go = c.rows.size();
  for (size_t i = stop; i < c.rows.size() && go == c.rows.size(); ++i) {
    if (c.Num(i, v) > 1.0) go = i;
  }
  ASSERT_LT(go, c.rows.size()) << "never moved off again";
  const std::vector<ActorSample> jay = ActorTrack(r.dir / "fcd.xml", "jay");
  ASSERT_FALSE(jay.empty());
  EXPECT_GT(At(jay, c.Num(go, 0)).y, -3.2) << "moved off at t=" << c.Str(go, 0)
                                           << " with the pedestrian still in the ego's lane";
  EXPECT_TRUE(r.out.completed);
}

void JaywalkFar(const std::string& vehicle) {
  const Run r = RunVariant("jaywalk:far", vehicle, 30.0);
  ExpectNoCollision(r);
  EXPECT_GE(MinOf(r.trace, "gap_pedestrian_m"), 2.0);
  EXPECT_TRUE(r.out.completed);
}

// ---- Sudden stop --------------------------------------------------------------------
// From 27 m/s the lead brakes at 8 m/s^2 at t = 10 s; a gap of 0.75 m stays
// (the ego may brake behind it or swerve past it).
void SuddenStop(const std::string& variant, const std::string& vehicle) {
  const Run r = RunVariant("highway:" + variant, vehicle, 25.0);
  ExpectNoCollision(r);
  EXPECT_GE(r.trace.Num(0, r.trace.Col("speed_mps")), 25.0) << "not from highway speed";
  EXPECT_GE(MinOf(r.trace, "gap_vehicle_m"), 0.75);
}

// ---- Car entering ------------------------------------------------------------------------
// The blocker stops across the right lane (one lane) or both lanes near x = 306.
// One lane blocked: the ego brakes and steers into the free lane and passes.
// Both blocked: it stops short, and once the blocker has driven off the road
// it goes on and reaches the goal (the scenario's full length).
// The gap kept is the collision check's side margin at town speed
// (safety_margin_m + min_lateral_extra_m, controller/control_obstacle.h) less
// the decimetre the PIDs lag the rollout by (stated there).
void CarEntering(const std::string& variant, const std::string& vehicle) {
  const bool both = variant.find("both") != std::string::npos;
  const Run r = RunVariant("car_entering:" + variant, vehicle, both ? 70.0 : 20.0);
  ExpectNoCollision(r);
  const CollisionConfig margins;
  constexpr double kTrackingLagM = 0.1;
  EXPECT_GE(MinOf(r.trace, "gap_vehicle_m"), margins.safety_margin_m + margins.min_lateral_extra_m - kTrackingLagM);
  const Csv& c = r.trace;
  const int x = c.Col("x_m"), y = c.Col("y_m"), v = c.Col("speed_mps");
  const size_t last = c.rows.size() - 1;
  const double v0 = c.Num(0, v), y0 = c.Num(0, y);
  double v_min = v0, dy_max = 0.0;
  for (size_t i = 0; i < c.rows.size(); ++i) {
    if (c.Num(i, x) > 312.0) break;  // past the blocker
    v_min = std::min(v_min, c.Num(i, v));
    dy_max = std::max(dy_max, c.Num(i, y) - y0);
  }
  if (variant.find("right") != std::string::npos) {
    EXPECT_GT(c.Num(last, x), 315.0) << "did not get past the blocker";
    EXPECT_GE(dy_max, 2.0) << "did not steer into the free lane";
    EXPECT_LT(v_min, v0 - 0.5) << "did not brake while swerving";
  } else {
    EXPECT_LT(v_min, 0.5) << "did not stop short of the blocker";
    EXPECT_GT(c.Num(last, x), 315.0) << "did not go on once the blocker had left";
    EXPECT_TRUE(r.out.metrics.completed) << "did not reach the goal";
  }
}

// One test per scenario variant x vehicle (one simulation per process: run
// them through ctest, or one --gtest_filter at a time).
TEST(BicycleFree, hatchback) { BicycleFree("hatchback"); }
TEST(BicycleFree, sports) { BicycleFree("sports"); }
TEST(BicycleFree, suv) { BicycleFree("suv"); }

TEST(BicycleAdjacent, hatchback) { BicycleAdjacent("hatchback"); }
TEST(BicycleAdjacent, sports) { BicycleAdjacent("sports"); }
TEST(BicycleAdjacent, suv) { BicycleAdjacent("suv"); }

TEST(JaywalkNear, hatchback) { JaywalkNear("hatchback"); }
TEST(JaywalkNear, sports) { JaywalkNear("sports"); }
TEST(JaywalkNear, suv) { JaywalkNear("suv"); }

TEST(JaywalkFar, hatchback) { JaywalkFar("hatchback"); }
TEST(JaywalkFar, sports) { JaywalkFar("sports"); }
TEST(JaywalkFar, suv) { JaywalkFar("suv"); }

TEST(SuddenStopEmpty, hatchback) { SuddenStop("empty", "hatchback"); }
TEST(SuddenStopEmpty, sports) { SuddenStop("empty", "sports"); }
TEST(SuddenStopEmpty, suv) { SuddenStop("empty", "suv"); }

TEST(SuddenStopTraffic, hatchback) { SuddenStop("traffic", "hatchback"); }
TEST(SuddenStopTraffic, sports) { SuddenStop("traffic", "sports"); }
TEST(SuddenStopTraffic, suv) { SuddenStop("traffic", "suv"); }

TEST(CarEntering10mphRight, hatchback) { CarEntering("10mph_right", "hatchback"); }
TEST(CarEntering10mphRight, sports) { CarEntering("10mph_right", "sports"); }
TEST(CarEntering10mphRight, suv) { CarEntering("10mph_right", "suv"); }

TEST(CarEntering10mphBoth, hatchback) { CarEntering("10mph_both", "hatchback"); }
TEST(CarEntering10mphBoth, sports) { CarEntering("10mph_both", "sports"); }
TEST(CarEntering10mphBoth, suv) { CarEntering("10mph_both", "suv"); }

TEST(CarEntering30mphRight, hatchback) { CarEntering("30mph_right", "hatchback"); }
TEST(CarEntering30mphRight, sports) { CarEntering("30mph_right", "sports"); }
TEST(CarEntering30mphRight, suv) { CarEntering("30mph_right", "suv"); }

TEST(CarEntering30mphBoth, hatchback) { CarEntering("30mph_both", "hatchback"); }
TEST(CarEntering30mphBoth, sports) { CarEntering("30mph_both", "sports"); }
TEST(CarEntering30mphBoth, suv) { CarEntering("30mph_both", "suv"); }

TEST(CarEntering50mphRight, hatchback) { CarEntering("50mph_right", "hatchback"); }
TEST(CarEntering50mphRight, sports) { CarEntering("50mph_right", "sports"); }
TEST(CarEntering50mphRight, suv) { CarEntering("50mph_right", "suv"); }

TEST(CarEntering50mphBoth, hatchback) { CarEntering("50mph_both", "hatchback"); }
TEST(CarEntering50mphBoth, sports) { CarEntering("50mph_both", "sports"); }
TEST(CarEntering50mphBoth, suv) { CarEntering("50mph_both", "suv"); }

}  // namespace
}  // namespace autonovi::experiments
