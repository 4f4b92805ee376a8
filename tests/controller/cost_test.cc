// The cost stage (controller/cost.h) on a hand-made map: c_road.
#include "controller/cost.h"

#include <gtest/gtest.h>

#include "tests/controller/test_maps.h"

namespace autonovi {
namespace {

// One-lane road W -> C -> E along +x, with junction C spanning x in [0, 12]
// (its polygon `shape`, 7 m either side of the road axis, when given).
RoadMap StraightThroughJunction(bool with_shape) {
  testing::MapBuilder b;
  Junction jw;
  jw.id = "W_end";
  jw.position = Vec2(-100.0, 0.0);
  const JunctionId w = b.map().AddJunction(jw);
  Junction jc;
  jc.id = "C";
  jc.type = JunctionType::kPriority;
  jc.position = Vec2(6.0, 0.0);
  if (with_shape) jc.shape = {Vec2(0.0, -7.0), Vec2(12.0, -7.0), Vec2(12.0, 7.0), Vec2(0.0, 7.0)};
  const JunctionId c = b.map().AddJunction(jc);
  Junction je;
  je.id = "E_end";
  je.position = Vec2(112.0, 0.0);
  const JunctionId e = b.map().AddJunction(je);
  b.AddRoad("in", w, c, {Vec2(-100.0, -1.6), Vec2(0.0, -1.6)}, 1, 13.9);
  b.AddRoad("out", c, e, {Vec2(12.0, -1.6), Vec2(112.0, -1.6)}, 1, 13.9);
  b.Connect(b.FindLane("in", 0), b.FindLane("out", 0), TurnDirection::kStraight);
  return b.Build();
}

// c_road of a two-sample trajectory whose second sample is at `p`, the lane
// reference built from the ego at x = -10 on "in".
double OffroadAt(const RoadMap& map, const Vec2& p) {
  const LaneId in = map.FindLane("in_0");
  std::vector<LaneId> seq{in};
  seq.push_back(map.connection(map.lane(in).outgoing.front()).via_lane);
  seq.push_back(map.FindLane("out_0"));
  LaneReference ref;
  BuildLaneReference(map, seq, 90.0, 5.0, 60.0, 1.0, "passenger", &ref);
  CostContext cx;
  cx.lanes = &ref;
  cx.ego = EgoShape{4.5, 1.8, 0.0};
  cx.dt_s = 0.1;
  dynamics::KinematicState traj[2];
  traj[0].x_m = -10.0;
  traj[1].x_m = p.x();
  traj[1].y_m = p.y();
  return EvaluateCostWithoutProximity(cx, traj, 2).offroad;
}

// A sample 4.5 m beside the lane centre is off the road on the approach and
// on the exit, but on the road inside the junction's polygon; without a
// polygon the junction is no road either.
TEST(Cost, JunctionAreaIsRoad) {
  const RoadMap paved = StraightThroughJunction(true);
  const double w = CostWeights{}.offroad;
  EXPECT_DOUBLE_EQ(OffroadAt(paved, Vec2(6.0, 4.5)), 0.0);
  EXPECT_DOUBLE_EQ(OffroadAt(paved, Vec2(-5.0, 4.5)), w);
  EXPECT_DOUBLE_EQ(OffroadAt(paved, Vec2(20.0, 4.5)), w);
  EXPECT_DOUBLE_EQ(OffroadAt(paved, Vec2(6.0, 0.0)), 0.0);  // in the lane
  EXPECT_DOUBLE_EQ(OffroadAt(paved, Vec2(6.0, 8.0)), w);    // beyond the polygon
  const RoadMap bare = StraightThroughJunction(false);
  EXPECT_DOUBLE_EQ(OffroadAt(bare, Vec2(6.0, 4.5)), w);
}

}  // namespace
}  // namespace autonovi
