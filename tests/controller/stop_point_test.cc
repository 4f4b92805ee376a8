// The stop arbiter: the lowest speed cap binds, then the nearer point.
#include "controller/stop_point.h"

#include <gtest/gtest.h>

#include "tests/controller/test_maps.h"

namespace autonovi {
namespace {

TEST(StopPoint, BrakingCurveHoldsOneStepThenBrakesAtB) {
  const BrakingCurve c{2.5, 0.1};
  // v t_r + v^2 / (2 b) = d.
  for (double d : {0.01, 0.5, 3.0, 30.0, 200.0}) {
    const double v = c.SpeedWithin(d);
    EXPECT_NEAR(v * 0.1 + v * v / 5.0, d, 1e-9 * d) << d;
  }
  EXPECT_DOUBLE_EQ(c.SpeedWithin(0.0), 0.0);
  EXPECT_DOUBLE_EQ(c.SpeedWithin(-2.0), 0.0);
  // Without reaction it is sqrt(2 b d).
  EXPECT_NEAR((BrakingCurve{2.5, 0.0}.SpeedWithin(10.0)), std::sqrt(50.0), 1e-12);
  EXPECT_THROW((BrakingCurve{0.0, 0.1}.SpeedWithin(1.0)), std::invalid_argument);
  EXPECT_THROW(c.SpeedWithin(std::nan("")), std::invalid_argument);
  // Applied at every step of t_r, it never passes the point and arrives:
  // the last metres close at the step rate, not exponentially in tau.
  double d = 20.0, t = 0.0;
  while (c.SpeedWithin(d) > 0.1 && t < 60.0) {
    d -= c.SpeedWithin(d) * 0.1;
    t += 0.1;
    ASSERT_GE(d, 0.0);
  }
  EXPECT_LT(t, 5.0);  // v / b = 4 s from the 10 m/s this d allows, plus the last 10 cm
  EXPECT_LT(d, 0.02);
}

TEST(StopPoint, MakeStopCapsAtTheBrakingCurve) {
  const RoadMap map = testing::MakeStraightRoad(1, 200.0);
  const LaneId l = map.FindLane("in_0");
  const StopPoint p = MakeStop(map, l, 150.0, 30.0, BrakingCurve{}, RuleReason::kRedLight);
  EXPECT_DOUBLE_EQ(p.speed_cap_mps, BrakingCurve{}.SpeedWithin(30.0));
  EXPECT_DOUBLE_EQ(p.wall_s_m, 150.0);
  EXPECT_NEAR(p.point.x(), 150.0, 1e-9);
  EXPECT_DOUBLE_EQ(p.WallDistance(), 30.0);
  // Past it: cap 0, never negative.
  EXPECT_DOUBLE_EQ(MakeStop(map, l, 150.0, -2.0, BrakingCurve{}, RuleReason::kRedLight).speed_cap_mps, 0.0);
}

TEST(StopPoint, ArbiterPicksTheLowestCapThenTheNearest) {
  const RoadMap map = testing::MakeStraightRoad(1, 200.0);
  const LaneId l = map.FindLane("in_0");
  StopList stops;
  EXPECT_EQ(Arbitrate(stops), nullptr);
  stops.push_back(MakeStop(map, l, 150.0, 30.0, BrakingCurve{}, RuleReason::kRedLight));
  stops.push_back(MakeStop(map, l, 130.0, 10.0, BrakingCurve{}, RuleReason::kPedestrian));
  ASSERT_NE(Arbitrate(stops), nullptr);
  EXPECT_EQ(Arbitrate(stops)->reason, RuleReason::kPedestrian);  // nearer: lower cap
  // A hold (cap 0) binds over a nearer stop still asking for motion.
  StopPoint hold = MakeStop(map, l, 160.0, 40.0, BrakingCurve{}, RuleReason::kStopSign);
  hold.speed_cap_mps = 0.0;
  hold.hold = true;
  stops.push_back(hold);
  EXPECT_EQ(Arbitrate(stops)->reason, RuleReason::kStopSign);
  // Equal caps: the nearer one.
  StopPoint passed = MakeStop(map, l, 119.0, -1.0, BrakingCurve{}, RuleReason::kBlocked);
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
