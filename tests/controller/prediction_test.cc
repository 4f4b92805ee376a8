#include "controller/prediction.h"

#include <cmath>

#include <gtest/gtest.h>

#include "tests/controller/planner_fixtures.h"

namespace autonovi {
namespace {

using testing::MakeCurvedRoad;
using testing::MakeNeighbor;

TEST(TravelledDistance, ClampsSpeedAtZero) {
  EXPECT_NEAR(TravelledDistance(10.0, 2.0, 3.0), 39.0, 1e-12);
  EXPECT_NEAR(TravelledDistance(10.0, -2.0, 3.0), 21.0, 1e-12);
  EXPECT_NEAR(TravelledDistance(10.0, -5.0, 3.0), 10.0, 1e-12);  // stops at t = 2 s
  EXPECT_NEAR(TravelledDistance(0.0, -5.0, 3.0), 0.0, 1e-12);
}

TEST(NeighborPrediction, FollowsACurvedLaneAtSpeedAndAcceleration) {
  const double R = 60.0, rc = R - 1.6;
  const RoadMap map = MakeCurvedRoad(R, kPi / 2);
  const LaneId lane = map.FindLane("curve_0");
  const double a0 = -kPi / 2 + 0.1;
  Neighbor nb = MakeNeighbor("car", NeighborType::kVehicle, Vec2(rc * std::cos(a0), rc * std::sin(a0)),
                             a0 + kPi / 2, 8.0, 4.5, 1.8, lane);
  nb.accel_mps2 = 1.0;
  NeighborPrediction pred;
  pred.Predict(map, {nb}, 0.1, 30);
  ASSERT_EQ(pred.num_samples(), 31);
  EXPECT_TRUE(pred.follows_lane(0));
  const double s0 = map.Project(lane, nb.box.center).s_m;
  for (int i = 0; i <= 30; ++i) {
    const PredictedPose& q = pred.pose(0, i);
    const Vec2 p(q.x_m, q.y_m);
    const double t = 0.1 * i;
    // On the centre line (radius rc within the polyline chord error) ...
    EXPECT_NEAR(p.norm(), rc, 0.02) << i;
    // ... at arc length s0 + v t + a t^2 / 2 ...
    EXPECT_NEAR(map.Project(lane, p).s_m - s0, 8.0 * t + 0.5 * t * t, 0.05) << i;
    // ... heading along the tangent.
    const double ang = std::atan2(p.y(), p.x());
    EXPECT_NEAR(WrapAngle(q.heading_rad - (ang + kPi / 2)), 0.0, 0.03) << i;
  }
}

TEST(NeighborPrediction, ContinuesOntoTheSuccessorLane) {
  const RoadMap map = MakeCurvedRoad(60.0, kPi / 2);
  const LaneId lane = map.FindLane("curve_0");
  const double len = map.lane_length(lane);
  const Vec2 c = map.PointOnLane(lane, len - 5.0);
  const Neighbor nb = MakeNeighbor("car", NeighborType::kVehicle, c, map.HeadingOnLane(lane, len - 5.0),
                                   10.0, 4.5, 1.8, lane);
  NeighborPrediction pred;
  pred.Predict(map, {nb}, 0.1, 30);
  // 30 m travelled: 5 m to the lane end, the internal lane, then "next".
  const PredictedPose& q = pred.pose(0, 30);
  const LaneId next = map.FindLane("next_0");
  const LanePosition lp = map.Project(next, Vec2(q.x_m, q.y_m));
  EXPECT_LT(lp.distance_m, 0.05);
  EXPECT_GT(lp.s_m, 15.0);
}

// SUMO reports the lane of the front bumper: a car whose front is 1 m into
// a turnaround (an internal lane at a right angle to it here) still lies on
// the lane it comes from. It is predicted from that lane on through the
// turnaround it has entered and back along E_in, not straight on off the end
// of E_out (the free prediction of a box across its reported lane).
TEST(NeighborPrediction, AVehicleJustIntoATurnIsPredictedAlongThatTurn) {
  const RoadMap map = testing::MakeFourWay(JunctionType::kPriority, 2, 100.0, 13.89, /*turnarounds=*/true);
  const LaneId out = map.FindLane("E_out_1"), back = map.FindLane("E_in_1");
  const ConnectionId uturn = map.FindConnection(out, back);
  ASSERT_NE(uturn, kNone);
  const LaneId via = map.connection(uturn).via_lane;
  ASSERT_NE(via, kNone);
  const double len = map.lane_length(out);
  const Vec2 c = map.PointOnLane(out, len - 1.25);  // front 1 m past the lane end
  const Neighbor nb =
      MakeNeighbor("car", NeighborType::kVehicle, c, map.HeadingOnLane(out, len - 1.25), 4.0, 4.5, 1.8, via);
  const PredictedLanes track = LaneToFollow(map, nb, PredictionConfig{});
  EXPECT_EQ(track.first, out);
  EXPECT_EQ(track.next, via);
  NeighborPrediction pred;
  pred.Predict(map, {nb}, 0.1, 30);
  EXPECT_TRUE(pred.follows_lane(0));
  // 12 m travelled: 1.25 m to the end of E_out, across the turnaround, then back along E_in.
  const PredictedPose& q = pred.pose(0, 30);
  const LanePosition lp = map.Project(back, Vec2(q.x_m, q.y_m));
  EXPECT_LT(lp.distance_m, 0.05);
  EXPECT_NEAR(WrapAngle(q.heading_rad - map.HeadingOnLane(back, lp.s_m)), 0.0, 1e-6);
}

TEST(NeighborPrediction, FreeMotionWithTurnRateFollowsACircle) {
  const RoadMap map;
  Neighbor nb = MakeNeighbor("v", NeighborType::kVehicle, Vec2(0, 0), 0.0, 5.0);
  nb.yaw_rate_radps = 0.5;  // radius 10 m, centre (0, 10)
  NeighborPrediction pred;
  pred.Predict(map, {nb}, 0.1, 30);
  for (int i = 0; i <= 30; ++i) {
    const PredictedPose& q = pred.pose(0, i);
    EXPECT_NEAR(std::hypot(q.x_m, q.y_m - 10.0), 10.0, 1e-3) << i;
    EXPECT_NEAR(q.heading_rad, 0.05 * i, 1e-12);
  }
  // Deceleration stops it; it never reverses.
  nb.yaw_rate_radps = 0.0;
  nb.accel_mps2 = -5.0;
  pred.Predict(map, {nb}, 0.1, 30);
  EXPECT_NEAR(pred.pose(0, 30).x_m, 2.5, 1e-9);
  EXPECT_NEAR(pred.pose(0, 30).speed_mps, 0.0, 1e-12);
}

TEST(NeighborPrediction, PedestrianWalksStraight) {
  const RoadMap map;
  Neighbor nb = MakeNeighbor("ped", NeighborType::kPedestrian, Vec2(1, 2), kPi / 2, 1.5, 0.5, 0.5);
  nb.yaw_rate_radps = 1.0;  // ignored: straight line, constant velocity
  nb.accel_mps2 = 1.0;
  NeighborPrediction pred;
  pred.Predict(map, {nb}, 0.1, 30);
  EXPECT_NEAR(pred.pose(0, 30).x_m, 1.0, 1e-9);
  EXPECT_NEAR(pred.pose(0, 30).y_m, 2.0 + 4.5, 1e-9);
  const Aabb& b = pred.swept_bounds(0);
  // Footprint bounds: heading pi/2, so the half extents are W/2 along x, L/2 along y.
  EXPECT_NEAR(b.max_y, 6.5 + 0.25, 1e-9);
  EXPECT_NEAR(b.min_y, 2.0 - 0.25, 1e-9);
  EXPECT_NEAR(b.max_x, 1.0 + 0.25, 1e-9);
  EXPECT_NEAR(pred.pose(0, 0).half_x_m, 0.25, 1e-9);
}

TEST(NeighborPrediction, RejectsNonFiniteState) {
  const RoadMap map;
  Neighbor nb = MakeNeighbor("bad", NeighborType::kVehicle, Vec2(0, 0), 0.0, NAN);
  NeighborPrediction pred;
  EXPECT_THROW(pred.Predict(map, {nb}, 0.1, 30), std::invalid_argument);
}

}  // namespace
}  // namespace autonovi
