// Unit tests of bridge/perception and bridge/collision_audit with hand-made
// raw SUMO read-outs (no SUMO process): conversions, classification, finite
// differences, the sensing-radius filter, signal and junction ahead.
#include "bridge/perception.h"

#include <cmath>

#include <gtest/gtest.h>

#include "bridge/collision_audit.h"
#include "bridge/net_reader.h"

namespace autonovi::bridge {
namespace {

const std::string kDemoNet = std::string(AUTONOVI_DATA_DIR) + "/networks/demo/demo.net.xml";

TEST(Conversions, SumoAngleAndHeading) {
  EXPECT_NEAR(HeadingFromSumoAngle(0.0), kPi / 2, 1e-12);   // north
  EXPECT_NEAR(HeadingFromSumoAngle(90.0), 0.0, 1e-12);      // east
  EXPECT_NEAR(std::abs(HeadingFromSumoAngle(270.0)), kPi, 1e-12);  // west
  EXPECT_NEAR(HeadingFromSumoAngle(180.0), -kPi / 2, 1e-12);  // south
  for (double a : {0.0, 10.0, 95.5, 181.0, 359.0}) {
    EXPECT_NEAR(SumoAngleFromHeading(HeadingFromSumoAngle(a)), a, 1e-9) << a;
  }
  const Vec2 front(10.0, 5.0);
  const Vec2 c = FrontToCenter(front, kPi / 2, 4.0);
  EXPECT_NEAR(c.x(), 10.0, 1e-12);
  EXPECT_NEAR(c.y(), 3.0, 1e-12);
  EXPECT_NEAR((CenterToFront(c, kPi / 2, 4.0) - front).norm(), 0.0, 1e-12);
}

TEST(Conversions, Classification) {
  EXPECT_EQ(ClassifyActor(true, "pedestrian", "ped"), NeighborType::kPedestrian);
  EXPECT_EQ(ClassifyActor(false, "bicycle", "bike"), NeighborType::kCyclist);
  EXPECT_EQ(ClassifyActor(false, "passenger", "car"), NeighborType::kVehicle);
  EXPECT_EQ(ClassifyActor(false, "truck", "lorry"), NeighborType::kVehicle);
  EXPECT_EQ(ClassifyActor(false, "ignoring", "x"), NeighborType::kObstruction);
  EXPECT_EQ(ClassifyActor(false, "passenger", "obstruction_box"), NeighborType::kObstruction);
  EXPECT_EQ(ClassifyActor(false, "passenger", "parked_car"), NeighborType::kObstruction);
}

class PerceptionOnDemo : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { map_ = new RoadMap(ReadNet(kDemoNet)); }
  static void TearDownTestSuite() { delete map_; }
  // Ego on W_C_1 with its front at x = front_x, heading east.
  static RawStep Step(double t, double front_x) {
    RawStep r;
    r.time_s = t;
    r.ego.present = true;
    r.ego.x = front_x;
    r.ego.y = -4.8;
    r.ego.angle_deg = 90.0;
    r.ego.speed_mps = 10.0;
    r.ego.lane_id = "W_C_1";
    r.ego.road_id = "W_C";
    return r;
  }
  static RawActor Car(const std::string& id, double x, double y, double angle, double speed) {
    RawActor a;
    a.id = id;
    a.x = x;
    a.y = y;
    a.angle_deg = angle;
    a.speed_mps = speed;
    a.accel_mps2 = 0.5;
    a.has_accel = true;
    a.length_m = 5.0;
    a.width_m = 2.0;
    a.vclass = "passenger";
    a.type_id = "car";
    a.lane_id = "W_C_2";
    return a;
  }
  static RoadMap* map_;
};
RoadMap* PerceptionOnDemo::map_ = nullptr;

TEST_F(PerceptionOnDemo, NeighbourBoxesVelocityAndLane) {
  Perception p(*map_, PerceptionConfig{});
  RawStep r = Step(1.0, -100.0);
  r.actors.push_back(Car("a", -80.0, -1.6, 90.0, 8.0));
  const WorldSnapshot w = p.Build(r, 0.05, 4.0, 1.8, {"W_C", "C_E"});
  EXPECT_NEAR(w.ego.box.center.x(), -102.0, 1e-9);
  EXPECT_EQ(map_->lane(w.ego.lane).id, "W_C_1");
  EXPECT_NEAR(w.ego.lane_s_m, 148.0, 1e-9);
  ASSERT_EQ(w.neighbors.size(), 1u);
  const Neighbor& n = w.neighbors[0];
  EXPECT_EQ(n.type, NeighborType::kVehicle);
  EXPECT_NEAR(n.box.center.x(), -82.5, 1e-9);
  EXPECT_NEAR(n.box.center.y(), -1.6, 1e-9);
  EXPECT_NEAR(n.box.heading_rad, 0.0, 1e-12);
  EXPECT_NEAR(n.velocity.x(), 8.0, 1e-9);
  EXPECT_NEAR(n.velocity.y(), 0.0, 1e-9);
  EXPECT_DOUBLE_EQ(n.accel_mps2, 0.5);
  EXPECT_DOUBLE_EQ(n.yaw_rate_radps, 0.0);  // first sighting
  EXPECT_EQ(map_->lane(n.lane).id, "W_C_2");
  EXPECT_NEAR(n.lane_s_m, 250.0 - 82.5, 1e-9);
}

TEST_F(PerceptionOnDemo, YawRateAndPedestrianAccelAreFiniteDifferences) {
  Perception p(*map_, PerceptionConfig{});
  RawActor ped;
  ped.id = "p";
  ped.is_person = true;
  ped.vclass = "pedestrian";
  ped.length_m = 0.25;
  ped.width_m = 0.6;
  ped.x = -90.0;
  ped.y = -8.0;
  ped.angle_deg = 90.0;
  ped.speed_mps = 1.0;
  RawStep r0 = Step(1.0, -100.0);
  r0.actors = {ped, Car("a", -80.0, -1.6, 90.0, 8.0)};
  p.Build(r0, 0.05, 4.0, 1.8, {});
  RawStep r1 = Step(1.05, -99.5);
  ped.angle_deg = 80.0;   // turned 10 degrees to the left (CCW)
  ped.speed_mps = 1.1;
  r1.actors = {ped, Car("a", -79.6, -1.6, 91.0, 8.0)};  // 1 degree to the right
  const WorldSnapshot w = p.Build(r1, 0.05, 4.0, 1.8, {});
  ASSERT_EQ(w.neighbors.size(), 2u);
  EXPECT_EQ(w.neighbors[0].type, NeighborType::kPedestrian);
  EXPECT_NEAR(w.neighbors[0].yaw_rate_radps, (10.0 * kPi / 180.0) / 0.05, 1e-9);
  EXPECT_NEAR(w.neighbors[0].accel_mps2, 0.1 / 0.05, 1e-9);
  EXPECT_NEAR(w.neighbors[1].yaw_rate_radps, -(1.0 * kPi / 180.0) / 0.05, 1e-9);
  // An id that disappears starts over when it comes back.
  RawStep r2 = Step(1.10, -99.0);
  p.Build(r2, 0.05, 4.0, 1.8, {});
  RawStep r3 = Step(1.15, -98.5);
  r3.actors = {Car("a", -70.0, -1.6, 120.0, 8.0)};
  EXPECT_DOUBLE_EQ(p.Build(r3, 0.05, 4.0, 1.8, {}).neighbors[0].yaw_rate_radps, 0.0);
}

TEST_F(PerceptionOnDemo, SensingRadiusIsBoxToBox) {
  Perception p(*map_, PerceptionConfig{50.0, 0.7});
  RawStep r = Step(1.0, -100.0);  // ego box spans x in [-104, -100]
  // Box of "in" spans [-55, -50] (front at -50): gap 45 m. "edge": gap exactly 50 m.
  r.actors = {Car("in", -50.0, -4.8, 90.0, 0.0), Car("edge", -45.0, -4.8, 90.0, 0.0),
              Car("out", -44.0, -4.8, 90.0, 0.0)};
  const WorldSnapshot w = p.Build(r, 0.05, 4.0, 1.8, {});
  ASSERT_EQ(w.neighbors.size(), 2u);
  EXPECT_EQ(w.neighbors[0].id, "in");
  EXPECT_EQ(w.neighbors[1].id, "edge");
  EXPECT_DOUBLE_EQ(w.mu, 0.7);
}

TEST_F(PerceptionOnDemo, SignalAndJunctionAhead) {
  Perception p(*map_, PerceptionConfig{});
  RawStep r = Step(10.0, -100.0);
  r.next_tls.push_back(RawNextTls{"C", 11, 92.8, 'G'});
  r.lights["C"] = RawTrafficLight{"rrrgGGgrrrgGGgGrGr", 37.0};
  const WorldSnapshot w = p.Build(r, 0.05, 4.0, 1.8, {"W_C", "C_E", "E_X"});
  ASSERT_TRUE(w.signal);
  EXPECT_EQ(w.signal->tls_id, "C");
  EXPECT_EQ(w.signal->state, SignalState::kGreenPriority);
  EXPECT_DOUBLE_EQ(w.signal->time_to_switch_s, 27.0);
  EXPECT_DOUBLE_EQ(w.signal->distance_m, 92.8);
  EXPECT_EQ(map_->lane(w.signal->lane).id, "W_C_1");
  ASSERT_TRUE(w.junction);
  EXPECT_EQ(w.junction->sumo_id, "C");
  EXPECT_EQ(w.junction->type, JunctionType::kTrafficLight);
  EXPECT_NEAR(w.junction->distance_m, 92.8, 1e-9);  // front at -100, stop line at -7.2
  ASSERT_NE(w.junction->connection, kNone);
  EXPECT_EQ(map_->lane(map_->connection(w.junction->connection).to_lane).id, "C_E_1");
  EXPECT_TRUE(w.junction->ego_has_priority);  // link 11 shows 'G'
  r.lights["C"].state[11] = 'r';
  EXPECT_FALSE(p.Build(r, 0.05, 4.0, 1.8, {"W_C", "C_E", "E_X"}).junction->ego_has_priority);
  // Route turning left at C: lane 1 has no connection to C_N (only lane 2 has).
  EXPECT_EQ(p.Build(r, 0.05, 4.0, 1.8, {"W_C", "C_N"}).junction->connection, kNone);
}

TEST_F(PerceptionOnDemo, JunctionAheadOnMinorRoadAndInside) {
  const LaneId es = map_->FindLane("ES_E_0");
  RawStep r;
  const Vec2 front = map_->PointOnLane(es, map_->lane_length(es) - 10.0);
  auto j = FindJunctionAhead(*map_, {"ES_E", "E_C"}, es, front, r);
  ASSERT_TRUE(j);
  EXPECT_EQ(j->type, JunctionType::kPriorityStop);
  EXPECT_NEAR(j->distance_m, 10.0, 1e-9);
  EXPECT_FALSE(j->ego_has_priority);  // the side road yields
  const LaneId inside = map_->FindLane(":C_11_0");
  auto k = FindJunctionAhead(*map_, {"W_C", "C_E"}, inside, map_->PointOnLane(inside, 3.0), r);
  ASSERT_TRUE(k);
  EXPECT_EQ(k->sumo_id, "C");
  EXPECT_DOUBLE_EQ(k->distance_m, 0.0);
  EXPECT_EQ(map_->lane(k->approach_lane).id, "W_C_1");
}

TEST(CollisionAudit, OverlapTouchAndNewContacts) {
  CollisionAudit audit;
  const OrientedBox ego{Vec2(0, 0), 0.0, 4.0, 2.0};
  Neighbor a;
  a.id = "a";
  a.box = OrientedBox{Vec2(4.5, 0), 0.0, 5.0, 2.0};  // x in [2, 7]: touches the ego front at x = 2
  Neighbor b;
  b.id = "b";
  b.type = NeighborType::kPedestrian;
  b.box = OrientedBox{Vec2(0, 1.2), 0.0, 0.3, 0.6};  // y in [0.9, 1.5]: overlaps the left side
  Neighbor c;
  c.id = "c";
  c.box = OrientedBox{Vec2(0, 3.2), 0.3, 4.0, 2.0};  // clear
  auto hits = audit.Check(1.0, ego, 5.0, {a, b, c});
  ASSERT_EQ(hits.size(), 2u);
  EXPECT_EQ(hits[0].other_id, "a");
  EXPECT_EQ(hits[1].other_type, NeighborType::kPedestrian);
  EXPECT_TRUE(hits[0].new_contact);
  hits = audit.Check(1.05, ego, 5.0, {a, c});
  ASSERT_EQ(hits.size(), 1u);
  EXPECT_FALSE(hits[0].new_contact);
  EXPECT_EQ(audit.contacts(), 2);
  EXPECT_TRUE(audit.Check(1.1, ego, 5.0, {c}).empty());
}

}  // namespace
}  // namespace autonovi::bridge
