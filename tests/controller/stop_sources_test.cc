// The pedestrian and blocker stop sources on hand-built snapshots.
#include "controller/stop_sources.h"

#include <gtest/gtest.h>

#include "tests/controller/planner_fixtures.h"

namespace autonovi {
namespace {

using testing::MakeNeighbor;

struct Scene {
  RoadMap map = testing::MakeStraightRoad(1, 400.0);
  std::vector<LaneId> lanes;
  StopSourceInput in;
  Scene() {
    lanes = {map.FindLane("in_0")};
    in.map = &map;
    in.lanes = &lanes;
    in.front_s_m = 22.0;  // ego front at x = 22
    in.ego_speed_mps = 10.0;
    in.horizon_s = 3.0;
  }
};

TEST(PedestrianStop, CrossingPedestrianIsAStopGapShortOfHim) {
  Scene s;
  PedestrianStopConfig cfg;
  PedestrianYieldState st;
  StopList stops;
  // Walks across from the curb side at 1.4 m/s, 0.5 m box.
  const std::vector<Neighbor> nbs{MakeNeighbor("p", NeighborType::kPedestrian, Vec2(70.0, -0.5), kPi / 2, 1.4, 0.5, 0.5)};
  ProposePedestrianStop(s.in, cfg, nbs, st, &stops);
  ASSERT_EQ(stops.size(), 1);
  const StopPoint& p = stops[0];
  EXPECT_EQ(p.reason, RuleReason::kPedestrian);
  EXPECT_EQ(p.occupant, StopOccupant::kLine);  // a virtual wall at the point
  EXPECT_NEAR(p.s_m, 70.0 - 0.25 - cfg.gap_m, 1e-6);
  EXPECT_NEAR(p.distance_m, 70.0 - 0.25 - cfg.gap_m - 22.0, 1e-6);
  EXPECT_NEAR(p.speed_cap_mps, BrakingCurve{}.SpeedWithin(p.distance_m), 1e-9);
  EXPECT_EQ(st.id, "p");  // latched
}

TEST(PedestrianStop, PedestrianAlongTheLaneIsNoStop) {
  Scene s;
  PedestrianYieldState st;
  StopList stops;
  // On the curb side, walking along the road: not crossing, not in the corridor.
  const std::vector<Neighbor> nbs{MakeNeighbor("p", NeighborType::kPedestrian, Vec2(70.0, -1.0), 0.0, 1.4, 0.5, 0.5)};
  ProposePedestrianStop(s.in, PedestrianStopConfig{}, nbs, st, &stops);
  EXPECT_TRUE(stops.empty());
  EXPECT_TRUE(st.id.empty());
}

TEST(PedestrianStop, LatchHoldsUntilTheEgoStoppedAndHeLeft) {
  Scene s;
  PedestrianStopConfig cfg;
  PedestrianYieldState st;
  StopList stops;
  std::vector<Neighbor> nbs{MakeNeighbor("p", NeighborType::kPedestrian, Vec2(70.0, 1.6), kPi / 2, 1.4, 0.5, 0.5)};
  ProposePedestrianStop(s.in, cfg, nbs, st, &stops);
  ASSERT_EQ(stops.size(), 1);
  // He has left the corridor but the ego has not stopped yet: the stop stays.
  nbs[0].box.center = Vec2(70.0, 6.0);
  stops.clear();
  ProposePedestrianStop(s.in, cfg, nbs, st, &stops);
  EXPECT_EQ(stops.size(), 1);
  // Stopped: released.
  s.in.ego_speed_mps = 0.0;
  stops.clear();
  ProposePedestrianStop(s.in, cfg, nbs, st, &stops);  // registers the stop
  stops.clear();
  ProposePedestrianStop(s.in, cfg, nbs, st, &stops);
  EXPECT_TRUE(stops.empty());
  EXPECT_TRUE(st.id.empty());
}

// A pedestrian walking along the sidewalk close to its inner edge is within
// the lane's corridor, but off the roadway: no stop, and no latch that pins
// the ego beside a stream of pedestrians passing on the sidewalk. Crossing
// from the sidewalk toward the lane still is a stop.
TEST(PedestrianStop, PedestrianWalkingAlongTheSidewalkIsNoStopEvenWhenLatched) {
  testing::MapBuilder b;
  const JunctionId a = b.AddJunction("A", Vec2(0, 0), JunctionType::kDeadEnd);
  const JunctionId e = b.AddJunction("E", Vec2(400, 0), JunctionType::kDeadEnd);
  const EdgeId eid = b.map().AddEdge(Edge{"road", EdgeFunction::kNormal, a, e, 0, {}});
  auto add_lane = [&](const std::string& id, int index, double y, double w, std::vector<std::string> allow) {
    Lane l;
    l.id = id;
    l.edge = eid;
    l.index = index;
    l.center = Polyline(std::vector<Vec2>{Vec2(0, y), Vec2(400, y)});
    l.length_m = 400.0;
    l.width_m = w;
    l.allow = std::move(allow);
    return b.map().AddLane(std::move(l));
  };
  const LaneId side = add_lane("road_0", 0, 1.0, 2.0, {"pedestrian"});
  const LaneId road = add_lane("road_1", 1, 3.6, 3.2, {});
  RoadMap map = b.Build();
  std::vector<LaneId> lanes{road};
  StopSourceInput in;
  in.map = &map;
  in.lanes = &lanes;
  in.front_s_m = 22.0;
  in.ego_speed_mps = 0.0;
  in.horizon_s = 3.0;
  PedestrianStopConfig cfg;
  // 1.8 m from the lane centre (inside the corridor 1.6 + 0.25 + 0.5), walking along.
  PedestrianYieldState st{"p", true};  // latched from before
  StopList stops;
  std::vector<Neighbor> nbs{MakeNeighbor("p", NeighborType::kPedestrian, Vec2(30.0, 1.8), 0.0, 1.3, 0.5, 0.5, side)};
  ProposePedestrianStop(in, cfg, nbs, st, &stops);
  EXPECT_TRUE(stops.empty());
  EXPECT_TRUE(st.id.empty());  // the latch is released
  // The same spot, walking across toward the lane: a stop.
  nbs[0].box.heading_rad = kPi / 2;
  nbs[0].velocity = 1.3 * HeadingVector(kPi / 2);
  ProposePedestrianStop(in, cfg, nbs, st, &stops);
  EXPECT_EQ(stops.size(), 1);
  // Standing on the roadway though still mapped to the sidewalk lane (SUMO
  // keeps a pedestrian moved off it there): not on the sidewalk, the latch holds.
  nbs[0].box.center = Vec2(30.0, 2.5);
  nbs[0].velocity = Vec2::Zero();
  nbs[0].speed_mps = 0.0;
  stops.clear();
  ProposePedestrianStop(in, cfg, nbs, st, &stops);
  EXPECT_EQ(stops.size(), 1);
  EXPECT_EQ(st.id, "p");
}

TEST(PedestrianStop, PedestrianOnAJunctionLaneIsLeftToTheJunctionRules) {
  Scene s;
  // On a crossing, walking area or internal lane SUMO's right of way governs:
  // only pedestrians on normal lanes or off every lane are jaywalkers.
  LaneId internal = kNone;
  for (size_t i = 0; i < s.map.lanes().size(); ++i) {
    if (s.map.lanes()[i].internal) internal = static_cast<LaneId>(i);
  }
  ASSERT_NE(internal, kNone);
  PedestrianYieldState st;
  StopList stops;
  const std::vector<Neighbor> nbs{
      MakeNeighbor("p", NeighborType::kPedestrian, Vec2(70.0, 1.0), kPi / 2, 1.4, 0.5, 0.5, internal)};
  ProposePedestrianStop(s.in, PedestrianStopConfig{}, nbs, st, &stops);
  EXPECT_TRUE(stops.empty());
}

TEST(BlockerStop, VehicleStandingAcrossTheLaneIsAStopShortOfIt) {
  Scene s;
  BlockerStopConfig cfg;
  StopList stops;
  // A car standing across the lane at x = 80 (its near corners at x = 79.1).
  const std::vector<Neighbor> nbs{MakeNeighbor("car", NeighborType::kVehicle, Vec2(80.0, 1.6), kPi / 2, 0.0)};
  ProposeBlockerStop(s.in, cfg, PredictionConfig{}, nbs, &stops);
  ASSERT_EQ(stops.size(), 1);
  EXPECT_EQ(stops[0].occupant, StopOccupant::kObject);  // no wall short of it
  EXPECT_NEAR(stops[0].s_m, 80.0 - 0.9 - cfg.standoff_m, 1e-6);
}

TEST(BlockerStop, VehicleAlongTheLaneIsTheCollisionChecksCase) {
  Scene s;
  StopList stops;
  const LaneId l = s.map.FindLane("in_0");
  const std::vector<Neighbor> nbs{MakeNeighbor("car", NeighborType::kVehicle, Vec2(80.0, 1.6), 0.0, 0.0, 4.5, 1.8, l)};
  ProposeBlockerStop(s.in, BlockerStopConfig{}, PredictionConfig{}, nbs, &stops);
  EXPECT_TRUE(stops.empty());
}

TEST(BlockerStop, VehiclePullingOutCountsWhereItWouldBlockTheLane) {
  Scene s;
  StopList stops;
  // Off any lane, moving towards the lane at 3 m/s from the curb side: within
  // tau its path crosses the lane, where it may stop.
  const std::vector<Neighbor> nbs{MakeNeighbor("car", NeighborType::kVehicle, Vec2(80.0, -4.0), kPi / 2, 3.0)};
  ProposeBlockerStop(s.in, BlockerStopConfig{}, PredictionConfig{}, nbs, &stops);
  ASSERT_EQ(stops.size(), 1);
  EXPECT_LT(stops[0].s_m, 80.0);
  BlockerStopConfig off;
  off.anticipate_crossing = false;
  stops.clear();
  ProposeBlockerStop(s.in, off, PredictionConfig{}, nbs, &stops);
  EXPECT_TRUE(stops.empty());
}

}  // namespace
}  // namespace autonovi
