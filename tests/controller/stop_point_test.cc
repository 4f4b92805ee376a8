// The stop arbiter: the lowest speed cap binds, then the nearer point.
#include "controller/stop_point.h"

#include <gtest/gtest.h>

#include "tests/controller/test_maps.h"

namespace autonovi {
namespace {

TEST(StopPoint, MakeStopCapsAtDistanceOverTau) {
  const RoadMap map = testing::MakeStraightRoad(1, 200.0);
  const LaneId l = map.FindLane("in_0");
  const StopPoint p = MakeStop(map, l, 150.0, 30.0, 3.0, RuleReason::kRedLight);
  EXPECT_DOUBLE_EQ(p.speed_cap_mps, 10.0);
  EXPECT_DOUBLE_EQ(p.wall_s_m, 150.0);
  EXPECT_NEAR(p.point.x(), 150.0, 1e-9);
  EXPECT_DOUBLE_EQ(p.WallDistance(), 30.0);
  // Past it: cap 0, never negative.
  EXPECT_DOUBLE_EQ(MakeStop(map, l, 150.0, -2.0, 3.0, RuleReason::kRedLight).speed_cap_mps, 0.0);
}

TEST(StopPoint, ArbiterPicksTheLowestCapThenTheNearest) {
  const RoadMap map = testing::MakeStraightRoad(1, 200.0);
  const LaneId l = map.FindLane("in_0");
  StopList stops;
  EXPECT_EQ(Arbitrate(stops), nullptr);
  stops.push_back(MakeStop(map, l, 150.0, 30.0, 3.0, RuleReason::kRedLight));
  stops.push_back(MakeStop(map, l, 130.0, 10.0, 3.0, RuleReason::kPedestrian));
  ASSERT_NE(Arbitrate(stops), nullptr);
  EXPECT_EQ(Arbitrate(stops)->reason, RuleReason::kPedestrian);  // nearer: lower cap
  // A hold (cap 0) binds over a nearer stop still asking for motion.
  StopPoint hold = MakeStop(map, l, 160.0, 40.0, 3.0, RuleReason::kStopSign);
  hold.speed_cap_mps = 0.0;
  hold.hold = true;
  stops.push_back(hold);
  EXPECT_EQ(Arbitrate(stops)->reason, RuleReason::kStopSign);
  // Equal caps: the nearer one.
  StopPoint passed = MakeStop(map, l, 119.0, -1.0, 3.0, RuleReason::kBlocked);
  stops.push_back(passed);
  EXPECT_EQ(Arbitrate(stops)->reason, RuleReason::kBlocked);
}

TEST(StopPoint, ListKeepsItsCapacity) {
  StopList stops;
  for (int i = 0; i < StopList::kCapacity + 3; ++i) stops.push_back(StopPoint{});
  EXPECT_EQ(stops.size(), StopList::kCapacity);
  stops.clear();
  EXPECT_TRUE(stops.empty());
}

TEST(StopPoint, ReasonNames) {
  EXPECT_STREQ(ToString(RuleReason::kPedestrian), "pedestrian");
  EXPECT_STREQ(ToString(RuleReason::kBlocked), "blocked");
  EXPECT_STREQ(ToString(RuleReason::kWrongLane), "wrong_lane");
}

}  // namespace
}  // namespace autonovi
