// Tests of bridge/session against the real SUMO (networks/demo). gtest
// discovery runs every TEST in its own process, so each has its own SUMO.
// Parameterised tests run with both backends (libsumo in-process, libtraci
// over a socket to a `sumo` server).
#include "bridge/session.h"

#include <signal.h>
#include <sys/types.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "bridge/net_reader.h"
#include "bridge/run_output.h"
#include "bridge/session_files.h"

namespace autonovi::bridge {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const std::string kData = AUTONOVI_DATA_DIR;
const std::string kDemoNet = kData + "/networks/demo/demo.net.xml";
const std::string kDemoRoutes = kData + "/routes/demo.rou.xml";

std::string RunDir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = std::string(info->test_suite_name()) + "_" + info->name();
  for (char& c : name) {
    if (c == '/') c = '_';
  }
  const fs::path d = fs::temp_directory_path() / ("autonovi_session_" + std::to_string(::getpid())) / name;
  fs::remove_all(d);
  return d.string();
}

SessionConfig DemoConfig(Backend b, bool traffic) {
  SessionConfig c;
  c.backend = b;
  c.net_file = kDemoNet;
  if (traffic) c.route_files = {kDemoRoutes};
  c.seed = 7;
  c.run_dir = RunDir();
  return c;
}

// Ego on `lane` with its box centre at arc length s, heading along the lane.
EgoSpec EgoOn(const RoadMap& map, const std::string& lane, double s, std::vector<std::string> route,
              double speed) {
  const LaneId l = map.FindLane(lane);
  EgoSpec e;
  e.route = std::move(route);
  e.center = map.PointOnLane(l, s);
  e.heading_rad = map.HeadingOnLane(l, s);
  e.speed_mps = speed;
  return e;
}

const Neighbor* Find(const WorldSnapshot& w, const std::string& id) {
  for (const Neighbor& n : w.neighbors) {
    if (n.id == id) return &n;
  }
  return nullptr;
}

class SessionBackends : public ::testing::TestWithParam<Backend> {};

// The pose given to SetEgoPose is where SUMO has the ego after Step(), within
// 1 cm and 1 mrad: along a left turn through junction C (W_C_2 -> :C_13_0 ->
// C_N_1), with a lateral offset and a heading offset from the lane.
TEST_P(SessionBackends, PlacedPoseMatchesCommandedPose) {
  const RoadMap map = ReadNet(kDemoNet);
  Session s(DemoConfig(GetParam(), /*traffic=*/true), &map);
  const LaneId a = map.FindLane("W_C_2"), b = map.FindLane("C_N_1");
  std::vector<LaneId> seq = {a};
  for (LaneId v : map.ViaChain(map.FindConnection(a, b))) seq.push_back(v);
  seq.push_back(b);
  const std::vector<std::string> route = {"W_C", "C_N"};
  s.AddEgo(EgoOn(map, "W_C_2", 200.0, route, 8.0));
  double max_err = 0.0, max_heading_err = 0.0;
  bool crossed_junction = false;
  for (int k = 1; k <= 160; ++k) {  // 8 s, 64 m: from 42.8 m before the stop line into C_N
    const RoadMap::PathPoint p = map.PointAlong(seq, 200.0, 0.4 * k);
    const double lateral = 0.3 * std::sin(0.1 * k);  // left of the path
    EgoPose pose;
    pose.center = p.point + lateral * HeadingVector(p.heading_rad + kPi / 2);
    pose.heading_rad = WrapAngle(p.heading_rad + 0.05 * std::cos(0.1 * k));
    pose.speed_mps = 8.0;
    s.SetEgoPose(pose);
    s.Step();
    const EgoObservation& e = s.Sense().ego;
    max_err = std::max(max_err, (e.box.center - pose.center).norm());
    max_heading_err = std::max(max_heading_err, std::abs(WrapAngle(e.box.heading_rad - pose.heading_rad)));
    EXPECT_DOUBLE_EQ(e.speed_mps, 8.0);  // the commanded speed, not SUMO's displacement estimate
    if (e.lane != kNone && map.lane(e.lane).internal) crossed_junction = true;
    if (auto st = s.ActorState("ego")) {
      EXPECT_LT((st->center - pose.center).norm(), 0.01);
    } else {
      ADD_FAILURE() << "ActorState(ego) empty at k=" << k;
    }
  }
  EXPECT_LT(max_err, 0.01);
  EXPECT_LT(max_heading_err, 1e-3);
  EXPECT_TRUE(crossed_junction);
  EXPECT_EQ(map.lane(s.Sense().ego.lane).id, "C_N_1");
  EXPECT_EQ(s.sumo_route(), route);
}

// SUMO reports a placed ego's speed as its displacement over the step (the
// mean speed of the step), and that speed is what FCD, SSM and SUMO's own
// braking check see. Accelerating on a straight lane from 10 m/s to 1.6x the
// 13.89 m/s limit (beyond SUMO's per-vehicle speed-factor cap of a default
// vType), SUMO's speed must stay the step's mean speed: no cap, no lag.
TEST_P(SessionBackends, SumoReportsTheEgosTrueSpeedAboveTheLimit) {
  const RoadMap map = ReadNet(kDemoNet);
  Session s(DemoConfig(GetParam(), /*traffic=*/false), &map);
  const LaneId l = map.FindLane("W_C_2");
  const double s0 = 20.0, v0 = 10.0, a = 3.0, dt = 0.05;
  s.AddEgo(EgoOn(map, "W_C_2", s0, {"W_C", "C_N"}, v0));
  double max_err = 0.0, v_end = v0;
  for (int k = 1; k <= 80; ++k) {  // 4 s: 10 -> 22 m/s, 112 m, all on W_C_2
    const double t = k * dt, v = v0 + a * t, arc = s0 + v0 * t + 0.5 * a * t * t;
    EgoPose pose;
    pose.center = map.PointOnLane(l, arc);
    pose.heading_rad = map.HeadingOnLane(l, arc);
    pose.speed_mps = v;
    pose.accel_mps2 = a;
    s.SetEgoPose(pose);
    s.Step();
    const std::optional<ActorSnapshot> st = s.ActorState("ego");
    ASSERT_TRUE(st.has_value());
    const double v_mean = v - 0.5 * a * dt;  // displacement / dt over this step
    if (k > 1) max_err = std::max(max_err, std::abs(st->speed_mps - v_mean));
    v_end = st->speed_mps;
  }
  EXPECT_LT(max_err, 0.02);
  EXPECT_GT(v_end, 1.55 * 13.89);
}

// SUMO bounds every lane's search for followers (lane changes, insertion) by
// the braking distance at the lane limit times the largest speed factor of
// any vehicle at its departure. The project-driven ego departs at the factor
// 1, so that bound stays traffic's own, and only then gets the factor whose
// cap reaches its top speed on the slowest lane: both ways of adding it.
TEST_P(SessionBackends, TheEgoDepartsAtSpeedFactorOneAndGetsItsOwnAfter) {
  const RoadMap map = ReadNet(kDemoNet);
  double min_limit = std::numeric_limits<double>::infinity();
  for (const Lane& l : map.lanes()) {
    if (l.speed_limit_mps > 0.0) min_limit = std::min(min_limit, l.speed_limit_mps);
  }
  for (const bool sumo_inserts : {false, true}) {
    SCOPED_TRACE(sumo_inserts ? "inserted by SUMO" : "placed");
    Session s(DemoConfig(GetParam(), /*traffic=*/false), &map);
    EgoSpec e = EgoOn(map, "W_C_2", 20.0, {"W_C", "C_N"}, 0.0);
    if (sumo_inserts) {
      e.depart_lane = 2;  // W_C_2
      e.depart_pos_m = 30.0;
    }
    ASSERT_TRUE(s.AddEgo(e));
    const std::optional<ActorSnapshot> st = s.ActorState(e.id);
    ASSERT_TRUE(st.has_value());
    EXPECT_DOUBLE_EQ(st->type_speed_factor, 1.0);
    EXPECT_GE(st->speed_factor * min_limit, e.vehicle.max_speed_mps - 1e-9);
    EXPECT_GT(st->speed_factor, 1.0);
    s.Close();
  }
}

TEST_P(SessionBackends, SumoRouteFollowsTheProjectRoute) {
  const RoadMap map = ReadNet(kDemoNet);
  Session s(DemoConfig(GetParam(), /*traffic=*/false), &map);
  EgoSpec e = EgoOn(map, "W_C_2", 100.0, {"W_C", "C_E", "E_X"}, 0.0);
  s.AddEgo(e);
  EXPECT_EQ(s.sumo_route(), std::vector<std::string>({"W_C", "C_E", "E_X"}));
  s.SetRoute({"W_C", "C_N"});
  s.SetEgoPose(EgoPose{e.center, e.heading_rad, 0.0, 0.0});
  s.Step();
  EXPECT_EQ(s.sumo_route(), std::vector<std::string>({"W_C", "C_N"}));
  ASSERT_TRUE(s.Sense().junction);
  EXPECT_EQ(map.lane(map.connection(s.Sense().junction->connection).to_lane).id, "C_N_1");
}

// Known actors around the ego come back with the right relative position,
// heading, type and lane.
TEST_P(SessionBackends, NeighboursHaveCorrectRelativePoseAndType) {
  const RoadMap map = ReadNet(kDemoNet);
  Session s(DemoConfig(GetParam(), /*traffic=*/false), &map);
  auto add = [&](const std::string& id, const std::string& edge, int lane, double pos,
                 const std::string& type, const std::string& vclass) {
    TrafficVehicleSpec v;
    v.id = id;
    v.route = {edge};
    v.type_id = type;
    v.create_type = true;
    v.vclass = vclass;
    v.length_m = vclass == "bicycle" ? 1.8 : 4.5;
    v.width_m = vclass == "bicycle" ? 0.65 : 1.8;
    v.depart_lane = lane;
    v.depart_pos_m = pos;
    v.hold_speed_mps = 0.0;
    s.AddVehicle(v);
  };
  add("ahead_left", "W_C", 2, 100.0, "car_t", "passenger");
  add("oncoming", "C_W", 1, 150.0, "car_t2", "passenger");
  add("bike", "W_C", 1, 130.0, "bike_t", "bicycle");
  add("box", "W_C", 2, 60.0, "obstruction_box", "ignoring");
  add("far", "W_C", 2, 235.0, "car_t3", "passenger");
  s.AddPedestrian("walker", {"W_C"}, 90.0, 240.0);
  const Vec2 ego_c = map.PointOnLane(map.FindLane("W_C_1"), 80.0);
  s.AddEgo(EgoOn(map, "W_C_1", 80.0, {"W_C", "C_E"}, 0.0));
  for (int k = 0; k < 4; ++k) {
    s.SetEgoPose(EgoPose{ego_c, 0.0, 0.0, 0.0});
    s.Step();
  }
  const WorldSnapshot& w = s.Sense();
  const Neighbor* n = Find(w, "ahead_left");
  ASSERT_NE(n, nullptr);
  // W_C_2 is y = -1.6, W_C_1 y = -4.8; front at 100 m -> centre at 97.75 m.
  EXPECT_NEAR(n->box.center.x() - ego_c.x(), 17.75, 0.01);
  EXPECT_NEAR(n->box.center.y() - ego_c.y(), 3.2, 0.01);
  EXPECT_NEAR(n->box.heading_rad, 0.0, 1e-3);
  EXPECT_NEAR(n->box.length_m, 4.5, 1e-9);
  EXPECT_NEAR(n->box.width_m, 1.8, 1e-9);
  EXPECT_EQ(n->type, NeighborType::kVehicle);
  EXPECT_EQ(n->sumo_lane, "W_C_2");
  EXPECT_EQ(map.lane(n->lane).id, "W_C_2");
  EXPECT_NEAR(n->lane_s_m, 97.75, 0.01);
  EXPECT_NEAR(n->speed_mps, 0.0, 1e-9);
  const Neighbor* o = Find(w, "oncoming");
  ASSERT_NE(o, nullptr);
  // C_W_1 runs west at y = 4.8 from x = -7.2: front at x = -157.2, centre 2.25 m behind it (east).
  EXPECT_NEAR(o->box.center.x() - ego_c.x(), (-157.2 + 2.25) - ego_c.x(), 0.01);
  EXPECT_NEAR(o->box.center.x(), -154.95, 0.01);
  EXPECT_NEAR(o->box.center.y() - ego_c.y(), 9.6, 0.01);
  EXPECT_NEAR(std::abs(WrapAngle(o->box.heading_rad - w.ego.box.heading_rad)), kPi, 1e-3);
  const Neighbor* bike = Find(w, "bike");
  ASSERT_NE(bike, nullptr);
  EXPECT_EQ(bike->type, NeighborType::kCyclist);
  const Neighbor* box = Find(w, "box");
  ASSERT_NE(box, nullptr);
  EXPECT_EQ(box->type, NeighborType::kObstruction);
  const Neighbor* ped = Find(w, "walker");
  ASSERT_NE(ped, nullptr);
  EXPECT_EQ(ped->type, NeighborType::kPedestrian);
  EXPECT_EQ(ped->sumo_lane, "W_C_0");
  EXPECT_NEAR(std::abs(ped->box.center.y() - (-7.4)), 0.0, 1.0);
  EXPECT_GT(ped->box.width_m, 0.0);
  EXPECT_LT(ped->box.length_m, 1.0);
  // "far" (gap ~ 146 m) is in SUMO but beyond the 100 m sensing radius.
  EXPECT_EQ(Find(w, "far"), nullptr);
  EXPECT_TRUE(s.ActorState("far"));
  EXPECT_FALSE(s.ActorState("nobody"));
}

// The audit reports a collision when the scripted ego drives into a stopped
// vehicle, at the step when the boxes first overlap.
TEST_P(SessionBackends, AuditReportsDrivingIntoAStoppedVehicle) {
  const RoadMap map = ReadNet(kDemoNet);
  SessionConfig cfg = DemoConfig(GetParam(), /*traffic=*/false);
  Session s(cfg, &map);
  TrafficVehicleSpec v;
  v.id = "stopped";
  v.route = {"W_C"};
  v.type_id = "car_t";
  v.create_type = true;
  v.depart_lane = 1;
  v.depart_pos_m = 120.0;  // rear bumper at 115.5 m
  v.hold_speed_mps = 0.0;
  s.AddVehicle(v);
  const LaneId lane = map.FindLane("W_C_1");
  EgoSpec e = EgoOn(map, "W_C_1", 90.0, {"W_C", "C_E"}, 10.0);
  s.AddEgo(e);  // hatchback: 3.8 m, front at 91.9 m
  double first_hit_s = -1.0;
  for (int k = 1; k <= 80 && first_hit_s < 0.0; ++k) {
    const double centre_s = 90.0 + 0.5 * k;
    s.SetEgoPose(EgoPose{map.PointOnLane(lane, centre_s), 0.0, 10.0, 0.0});
    s.Step();
    for (const AuditHit& h : s.audit_hits()) {
      EXPECT_EQ(h.other_id, "stopped");
      EXPECT_EQ(h.other_type, NeighborType::kVehicle);
      EXPECT_TRUE(h.new_contact);
      first_hit_s = centre_s;
    }
  }
  // Contact when front (centre + 1.9) reaches the rear at 115.5: centre 113.6.
  EXPECT_NEAR(first_hit_s, 113.6, 0.5);
  EXPECT_EQ(s.audit_contacts(), 1);
  const long steps = s.steps(), calls = s.api_calls();
  const double end_s = s.time_s();
  s.Close();
  const std::vector<AuditHit> rows = ReadCollisionsCsv(cfg.run_dir + "/collisions.csv");
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].other_id, "stopped");
  EXPECT_EQ(rows[0].other_type, NeighborType::kVehicle);
  EXPECT_TRUE(rows[0].new_contact);
  EXPECT_NEAR(rows[0].ego_speed_mps, 10.0, 1e-3);
  // summary.json holds the session's own counts, and as many SUMO collisions
  // as sumo_collisions.csv has rows.
  const SessionSummary sum = ReadSessionSummary(cfg.run_dir + "/summary.json");
  EXPECT_EQ(sum.steps, steps);
  EXPECT_EQ(sum.api_calls, calls);
  EXPECT_NEAR(sum.end_time_s, end_s, 1e-9);
  EXPECT_EQ(sum.audit_contacts, 1);
  const std::vector<SumoCollision> sumo = ReadSumoCollisionsCsv(cfg.run_dir + "/sumo_collisions.csv");
  EXPECT_EQ(sum.sumo_collisions, static_cast<long>(sumo.size()));
}

TEST_P(SessionBackends, AuditIsQuietOnAClearRoad) {
  const RoadMap map = ReadNet(kDemoNet);
  SessionConfig cfg = DemoConfig(GetParam(), /*traffic=*/false);
  Session s(cfg, &map);
  const LaneId lane = map.FindLane("W_C_1");
  s.AddEgo(EgoOn(map, "W_C_1", 10.0, {"W_C", "C_E"}, 10.0));
  for (int k = 1; k <= 200; ++k) {
    s.SetEgoPose(EgoPose{map.PointOnLane(lane, 10.0 + 0.5 * k), 0.0, 10.0, 0.0});
    s.Step();
    EXPECT_TRUE(s.audit_hits().empty());
    EXPECT_TRUE(s.sumo_collisions().empty());
  }
  EXPECT_EQ(s.audit_contacts(), 0);
  s.Close();
  EXPECT_TRUE(ReadCollisionsCsv(cfg.run_dir + "/collisions.csv").empty());
  EXPECT_TRUE(ReadSumoCollisionsCsv(cfg.run_dir + "/sumo_collisions.csv").empty());
  EXPECT_EQ(ReadSessionSummary(cfg.run_dir + "/summary.json").audit_contacts, 0);
}

// The number of SUMO API calls per step does not depend on how many actors
// are around the ego (subscriptions, not polling).
TEST_P(SessionBackends, ApiCallsPerStepIndependentOfTraffic) {
  const RoadMap map = ReadNet(kDemoNet);
  Session s(DemoConfig(GetParam(), /*traffic=*/false), &map);
  const LaneId lane = map.FindLane("W_C_1");
  const Vec2 c = map.PointOnLane(lane, 200.0);
  s.AddEgo(EgoOn(map, "W_C_1", 200.0, {"W_C", "C_E"}, 0.0));
  int added = 0;
  auto add_vehicles = [&](int n) {
    const std::vector<std::pair<std::string, int>> lanes = {{"W_C", 2}, {"C_W", 1}, {"C_W", 2}, {"W_C", 1}};
    for (int i = 0; i < n; ++i, ++added) {
      TrafficVehicleSpec v;
      v.id = "v" + std::to_string(added);
      const auto& [edge, li] = lanes[static_cast<size_t>(added % 4)];
      v.route = {edge};
      v.depart_lane = li;
      // 16 per lane, 7.5 m apart, within ~60 m of the ego (edge W_C_1 keeps its last 20 m clear).
      const double off = 7.5 * (added / 4);
      v.depart_pos_m = edge == "W_C" ? (li == 1 ? 185.0 - off : 230.0 - off) : 10.0 + off;
      v.hold_speed_mps = 0.0;
      s.AddVehicle(v);
    }
  };
  auto calls_per_step = [&](int steps) {
    for (int k = 0; k < 3; ++k) {  // let insertions and first sightings settle
      s.SetEgoPose(EgoPose{c, 0.0, 0.0, 0.0});
      s.Step();
    }
    const long before = s.api_calls();
    for (int k = 0; k < steps; ++k) {
      s.SetEgoPose(EgoPose{c, 0.0, 0.0, 0.0});
      s.Step();
    }
    return static_cast<double>(s.api_calls() - before) / steps;
  };
  add_vehicles(5);
  s.AddPedestrian("p0", {"W_C"}, 180.0, 240.0);
  const double few = calls_per_step(20);
  const size_t n_few = s.Sense().neighbors.size();
  add_vehicles(45);
  s.AddPedestrian("p1", {"W_C"}, 185.0, 240.0);
  s.AddPedestrian("p2", {"C_W"}, 10.0, 100.0);
  const double many = calls_per_step(20);
  const size_t n_many = s.Sense().neighbors.size();
  EXPECT_EQ(n_few, 6u);
  EXPECT_EQ(n_many, 53u);
  EXPECT_DOUBLE_EQ(few, many);
  EXPECT_LE(many, 10.0);
  RecordProperty("calls_per_step", std::to_string(many));
}

// SUMO failing to start (a malformed route file) gives an error quoting SUMO's reason.
TEST_P(SessionBackends, BadInputFileFailsClearly) {
  SessionConfig cfg = DemoConfig(GetParam(), /*traffic=*/false);
  fs::create_directories(cfg.run_dir);
  const std::string bad = cfg.run_dir + "/bad.rou.xml";
  std::ofstream(bad) << "<routes>\n  <vehicle id=\"x\" depart=\"0\" route=\"nowhere\">\n</routes>\n";
  cfg.route_files = {bad};
  try {
    Session s(cfg);
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("failed to start"));
    EXPECT_THAT(e.what(), HasSubstr("bad.rou.xml"));
  }
}

// Baseline mode: SUMO drives the ego after placing it; scripted-event hooks
// (SetVehicleSpeed, MoveActor for a jaywalking pedestrian) act as documented.
TEST_P(SessionBackends, SumoDrivenEgoAndScriptedActors) {
  const RoadMap map = ReadNet(kDemoNet);
  Session s(DemoConfig(GetParam(), /*traffic=*/false), &map);
  s.AddPedestrian("jay", {"W_C"}, 150.0, 240.0);
  EgoSpec e = EgoOn(map, "W_C_1", 50.0, {"W_C", "C_E"}, 5.0);
  e.sumo_driven = true;
  e.max_speed_mps = 8.0;
  s.AddEgo(e);
  const double x0 = s.Sense().ego.box.center.x();
  EXPECT_NEAR(x0, e.center.x(), 0.01);
  for (int k = 0; k < 40; ++k) s.Step();  // 2 s, no SetEgoPose needed
  EXPECT_GT(s.Sense().ego.box.center.x(), x0 + 8.0);
  EXPECT_GT(s.Sense().ego.speed_mps, 5.0);
  // The pedestrian jaywalks: placed on the ego's lane 20 m ahead, facing north.
  const Vec2 ego_c = s.Sense().ego.box.center;
  const Vec2 on_road(ego_c.x() + 20.0, -4.8);
  s.MoveActor("jay", on_road, kPi / 2, 1.0, /*is_person=*/true);
  s.Step();
  const Neighbor* j = Find(s.Sense(), "jay");
  ASSERT_NE(j, nullptr);
  EXPECT_EQ(j->type, NeighborType::kPedestrian);
  EXPECT_LT((j->box.center - on_road).norm(), 0.5);
  // Stopping the ego at 4 m/s^2.
  s.SetVehicleSpeed("ego", 0.0, 4.0);
  for (int k = 0; k < 60; ++k) s.Step();
  EXPECT_NEAR(s.Sense().ego.speed_mps, 0.0, 1e-6);
}

INSTANTIATE_TEST_SUITE_P(Backends, SessionBackends,
                         ::testing::Values(Backend::kLibsumo, Backend::kLibtraci),
                         [](const auto& p) { return std::string(ToString(p.param)); });

// SUMO killed mid-run (libtraci: the server process is killed) gives a clear
// error, and the outputs written so far stay readable.
TEST(SessionLibtraci, ServerKilledMidRunGivesClearErrorAndReadableOutputs) {
  const RoadMap map = ReadNet(kDemoNet);
  SessionConfig cfg = DemoConfig(Backend::kLibtraci, /*traffic=*/true);
  cfg.ego_log_extra_columns = {"note"};
  Session s(cfg, &map);
  const LaneId lane = map.FindLane("W_C_1");
  s.AddEgo(EgoOn(map, "W_C_1", 20.0, {"W_C", "C_E"}, 10.0));
  for (int k = 1; k <= 20; ++k) {
    s.SetEgoPose(EgoPose{map.PointOnLane(lane, 20.0 + 0.5 * k), 0.0, 10.0, 0.0});
    s.Step();
    s.LogEgo(EgoLogRow{0.0, "scripted", 0.0, {"a,b"}});
  }
  const int pid = s.server_pid();
  ASSERT_GT(pid, 0);
  ASSERT_EQ(::kill(pid, SIGKILL), 0);
  try {
    for (int k = 0; k < 5; ++k) {
      s.SetEgoPose(EgoPose{map.PointOnLane(lane, 40.0), 0.0, 10.0, 0.0});
      s.Step();
    }
    ADD_FAILURE() << "no error after the server was killed";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("SUMO connection lost at t=1.05 s"));
    EXPECT_THAT(e.what(), HasSubstr("killed by signal 9"));
  }
  EXPECT_THROW(s.Step(), std::logic_error);
  const CsvTable log = ReadCsvTable(cfg.run_dir + "/ego_log.csv");
  ASSERT_EQ(log.rows.size(), 20u);
  EXPECT_EQ(log.header.front(), "time_s");
  EXPECT_EQ(log.header.back(), "note");
  for (size_t i = 0; i < log.rows.size(); ++i) {
    EXPECT_NEAR(log.Number(i, log.Col("time_s")), 0.05 * static_cast<double>(i + 2), 1e-6);
    EXPECT_EQ(log.rows[i][log.Col("behavior")], "scripted");
    EXPECT_EQ(log.rows[i][log.Col("lane")], "W_C_1");
    EXPECT_EQ(log.rows[i].back(), "a,b");  // quoted on write, one field on read
  }
  std::ifstream cj(cfg.run_dir + "/config.json");
  const nlohmann::json j = nlohmann::json::parse(cj);
  EXPECT_EQ(j["session"]["backend"], "libtraci");
  EXPECT_EQ(j["ego"]["route"][1], "C_E");
  EXPECT_TRUE(ReadCollisionsCsv(cfg.run_dir + "/collisions.csv").empty());
}

}  // namespace
}  // namespace autonovi::bridge
