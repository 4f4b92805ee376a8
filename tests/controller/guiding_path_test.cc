#include "controller/guiding_path.h"

#include <cmath>

#include <gtest/gtest.h>

#include "tests/controller/planner_fixtures.h"

namespace autonovi {
namespace {

using testing::MakeCurvedRoad;
using testing::MakeFourWay;
using testing::MakeStraightRoad;
using testing::TestProfile;

TEST(ArcThroughPoints, RecoversKnownCircle) {
  const Vec2 c(3.0, -2.0);
  const double r = 7.5;
  auto on = [&](double a) { return Vec2(c + r * Vec2(std::cos(a), std::sin(a))); };
  const GuidingArc arc = ArcThroughPoints(on(0.1), on(0.6), on(1.3));
  ASSERT_FALSE(arc.straight);
  EXPECT_NEAR(arc.center.x(), c.x(), 1e-9);
  EXPECT_NEAR(arc.center.y(), c.y(), 1e-9);
  EXPECT_NEAR(arc.radius_m, r, 1e-9);
  EXPECT_NEAR(arc.curvature_1pm, 1.0 / r, 1e-12);  // counter-clockwise: left turn
  EXPECT_NEAR(arc.sweep_rad, 1.2, 1e-9);
  EXPECT_NEAR(arc.length_m, 1.2 * r, 1e-9);
  EXPECT_NEAR((arc.PointAt(0.5 * r) - on(0.6)).norm(), 0.0, 1e-9);
  // Tangent at the start is perpendicular to the radius, pointing CCW.
  EXPECT_NEAR(arc.StartTangent().dot(on(0.1) - c), 0.0, 1e-9);
  EXPECT_GT(Cross(on(0.1) - c, arc.StartTangent()), 0.0);
  // Clockwise traversal: negative curvature and sweep.
  const GuidingArc cw = ArcThroughPoints(on(1.3), on(0.6), on(0.1));
  EXPECT_NEAR(cw.curvature_1pm, -1.0 / r, 1e-12);
  EXPECT_NEAR(cw.sweep_rad, -1.2, 1e-9);
}

TEST(ArcThroughPoints, CollinearIsStraight) {
  const GuidingArc arc = ArcThroughPoints(Vec2(0, 0), Vec2(5, 5), Vec2(10, 10));
  EXPECT_TRUE(arc.straight);
  EXPECT_EQ(arc.curvature_1pm, 0.0);
  EXPECT_NEAR(arc.length_m, std::sqrt(200.0), 1e-12);
  EXPECT_NEAR((arc.PointAt(std::sqrt(2.0)) - Vec2(1, 1)).norm(), 0.0, 1e-12);
}

TEST(GuidingArc, ReflectionAboutChord) {
  EXPECT_NEAR((ReflectAboutLine(Vec2(1, 1), Vec2(0, 0), Vec2(2, 0)) - Vec2(1, -1)).norm(), 0, 1e-12);
  EXPECT_NEAR((ReflectAboutLine(Vec2(0, 2), Vec2(0, 0), Vec2(1, 1)) - Vec2(2, 0)).norm(), 0, 1e-12);
  // Ego at the origin heading +x, far left of the centre line (y = -6): the
  // middle point lies well below the chord p -> w_k, so the plain arc's initial
  // tangent points backwards and the arc bulges behind the ego. Reflecting the
  // middle point about the chord mirrors the tangent ahead.
  const Vec2 p(0, 0), mid(2.0, -7.0), end(10.0, -6.0);
  const GuidingArc plain = ArcThroughPoints(p, mid, end);
  ASSERT_TRUE(ArcLeavesFrontHalf(plain, 0.0));
  const GuidingArc g = GuidingArcFor(p, 0.0, mid, end);
  EXPECT_TRUE(g.reflected);
  EXPECT_FALSE(ArcLeavesFrontHalf(g, 0.0));
  EXPECT_NEAR((g.mid - ReflectAboutLine(mid, p, end)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(g.radius_m, plain.radius_m, 1e-9);  // mirror image: same circle size
  // A well-behaved arc is left alone.
  const GuidingArc ok = GuidingArcFor(p, 0.0, Vec2(10, 1), Vec2(20, 4));
  EXPECT_FALSE(ok.reflected);
}

TEST(ComputeGuidingPath, StraightLaneFromStandstill) {
  const RoadMap map = MakeStraightRoad(3, 200.0, 13.89);
  const auto prof = TestProfile();
  std::vector<LaneId> seq{map.FindLane("in_1")};
  GuidingPathInput in;
  in.position = Vec2(20.0, 4.8);
  in.heading_rad = 0.0;
  in.speed_mps = 0.0;
  in.departure = LaneTrack{&seq, 20.0};
  GuidingPath gp;
  ComputeGuidingPath(map, in, prof, GuidingPathConfig{}, &gp);
  ASSERT_EQ(gp.waypoints.size(), 30u);
  // Minimum look-ahead 4 m/s: w_30 12 m ahead on the centre line.
  EXPECT_NEAR(gp.waypoints.back().x(), 32.0, 1e-9);
  EXPECT_NEAR(gp.waypoints.back().y(), 4.8, 1e-9);
  EXPECT_TRUE(gp.arc.straight);
  EXPECT_NEAR(gp.target_steer_rad, 0.0, 1e-12);
  EXPECT_NEAR(gp.target_speed_mps, 13.89, 1e-9);
  // Rule cap wins when lower.
  in.rule_speed_cap_mps = 3.0;
  ComputeGuidingPath(map, in, prof, GuidingPathConfig{}, &gp);
  EXPECT_NEAR(gp.target_speed_mps, 3.0, 1e-12);
}

TEST(ComputeGuidingPath, CurveGivesRadiusSteerAndSlipSpeed) {
  const double R = 60.0;
  const RoadMap map = MakeCurvedRoad(R, kPi / 2, 30.0);
  const auto prof = TestProfile();
  const LaneId lane = map.FindLane("curve_0");
  std::vector<LaneId> seq{lane};
  const double rc = R - 1.6;  // lane centre radius
  GuidingPathInput in;
  const double a = -kPi / 2 + 0.2;
  in.position = Vec2(rc * std::cos(a), rc * std::sin(a));
  in.heading_rad = a + kPi / 2;
  in.speed_mps = 10.0;
  in.departure = LaneTrack{&seq, map.Project(lane, in.position).s_m};
  GuidingPath gp;
  ComputeGuidingPath(map, in, prof, GuidingPathConfig{}, &gp);
  ASSERT_FALSE(gp.arc.straight);
  EXPECT_NEAR(gp.arc.radius_m, rc, 0.3);
  // Aligned with the lane: the steering circle is the guiding arc.
  EXPECT_NEAR(gp.steer_curvature_1pm, gp.arc.curvature_1pm, 2e-4);
  EXPECT_NEAR(gp.target_steer_rad, std::atan(prof.wheelbase_m * gp.steer_curvature_1pm), 1e-12);
  EXPECT_NEAR(gp.target_steer_rad, std::atan(prof.wheelbase_m / rc), 2e-3);
  EXPECT_GT(gp.target_steer_rad, 0.0);  // left curve
  EXPECT_NEAR(gp.curve_speed_mps, prof.MaxSpeedForRadius(rc), 0.1);
  EXPECT_NEAR(gp.target_speed_mps, std::min(30.0, gp.curve_speed_mps), 1e-12);
  EXPECT_LT(gp.target_speed_mps, 30.0);  // sqrt(mu r g) < 30 m/s on r = 58 m
}

TEST(ComputeGuidingPath, OffCentreSteersBackTowardsTheCentreLine) {
  const RoadMap map = MakeStraightRoad(3, 200.0, 13.89);
  std::vector<LaneId> seq{map.FindLane("in_1")};
  GuidingPathInput in;
  in.position = Vec2(20.0, 4.8 + 1.0);  // 1 m left of the centre, heading along it
  in.speed_mps = 10.0;
  in.departure = LaneTrack{&seq, 20.0};
  GuidingPath gp;
  ComputeGuidingPath(map, in, TestProfile(), GuidingPathConfig{}, &gp);
  // The three-point arc turns left (CCW) here, but the ego must steer right.
  EXPECT_GT(gp.arc.curvature_1pm, 0.0);
  EXPECT_LT(gp.target_steer_rad, 0.0);
  // kappa = 2 y / d^2 through the steering point w_8 (0.8 s at 10 m/s) = (28, 4.8):
  // y = -1, d^2 = 8^2 + 1.
  EXPECT_NEAR(gp.steer_curvature_1pm, -2.0 / 65.0, 1e-12);
  // With the look-ahead at tau / 2 it is the paper's w_{k/2} = w_15 = (35, 4.8).
  GuidingPathConfig paper;
  paper.steer_lookahead_s = 1.5;
  ComputeGuidingPath(map, in, TestProfile(), paper, &gp);
  EXPECT_NEAR(gp.steer_curvature_1pm, -2.0 / 226.0, 1e-12);
}

namespace {

// W_in lane 0 -> right turn -> S_out lane 0 of the four-way test map.
std::vector<LaneId> RightTurnSequence(const RoadMap& map) {
  const LaneId from = map.FindLane("W_in_0"), to = map.FindLane("S_out_0");
  std::vector<LaneId> seq{from};
  for (LaneId v : map.ViaChain(map.FindConnection(from, to))) seq.push_back(v);
  seq.push_back(to);
  return seq;
}

}  // namespace

TEST(CurvePreview, StraightRoadHasNoCap) {
  const RoadMap map = MakeStraightRoad(3, 400.0, 30.0);
  std::vector<LaneId> seq{map.FindLane("in_1")};
  double r = 0.0;
  const double v = CurvePreviewSpeed(map, LaneTrack{&seq, 10.0}, 25.0, TestProfile(), {}, &r);
  EXPECT_TRUE(std::isinf(v));
  EXPECT_TRUE(std::isinf(r));
}

TEST(CurvePreview, BrakesAheadOfATurnAndMatchesTheTurnAtIt) {
  const RoadMap map = MakeFourWay(JunctionType::kPriority, 2, 100.0);
  const std::vector<LaneId> seq = RightTurnSequence(map);
  const auto prof = TestProfile();
  const GuidingPathConfig cfg;
  const double len = map.lane_length(seq.front());
  // 40 m before the junction at 14 m/s: the turn is within the preview.
  double r_min = 0.0;
  const double v_far = CurvePreviewSpeed(map, LaneTrack{&seq, len - 40.0}, 14.0, prof, cfg, &r_min);
  ASSERT_TRUE(std::isfinite(r_min));
  EXPECT_LT(r_min, 20.0);  // a right-turn arc of the 10 m junction box
  const double vc = prof.MaxSpeedForRadius(r_min);
  // The cap is the curve speed plus what braking at b over the distance gives:
  // above the curve speed, at most sqrt(vc^2 + 2 b (40 m + turn length)).
  EXPECT_GT(v_far, vc);
  EXPECT_LT(v_far, std::sqrt(vc * vc + 2.0 * cfg.preview_decel_mps2 * 60.0));
  // Closer: lower; at the junction entry within a little of the curve speed.
  const double v_near = CurvePreviewSpeed(map, LaneTrack{&seq, len - 10.0}, 8.0, prof, cfg);
  EXPECT_LT(v_near, v_far);
  const double v_at = CurvePreviewSpeed(map, LaneTrack{&seq, len}, 6.0, prof, cfg);
  EXPECT_LT(v_at, vc * 1.3);
  // The guiding path takes it into v'.
  GuidingPathInput in;
  in.departure = LaneTrack{&seq, len - 40.0};
  in.position = map.PointOnLane(seq.front(), len - 40.0);
  in.heading_rad = map.HeadingOnLane(seq.front(), len - 40.0);
  in.speed_mps = 14.0;
  GuidingPath gp;
  ComputeGuidingPath(map, in, prof, cfg, &gp);
  const double v_limits = LimitPreviewSpeed(map, LaneTrack{&seq, len - 40.0}, 14.0, prof, cfg);
  EXPECT_NEAR(gp.preview_speed_mps, std::min(v_far, v_limits), 1e-9);
  EXPECT_LE(gp.target_speed_mps, v_far + 1e-9);
  // Disabled: no cap.
  GuidingPathConfig off = cfg;
  off.curve_preview = false;
  EXPECT_TRUE(std::isinf(CurvePreviewSpeed(map, LaneTrack{&seq, len - 40.0}, 14.0, prof, off)));
}

TEST(CurvePreview, LowerLateralGripGivesALowerCap) {
  const RoadMap map = MakeFourWay(JunctionType::kPriority, 2, 100.0);
  const std::vector<LaneId> seq = RightTurnSequence(map);
  auto grippy = TestProfile();
  auto tall = grippy;
  tall.lateral_grip = 0.7 * grippy.lateral_grip;  // e.g. an SUV's rollover-limited grip
  const double s0 = map.lane_length(seq.front()) - 5.0;
  const double v_grippy = CurvePreviewSpeed(map, LaneTrack{&seq, s0}, 8.0, grippy, {});
  const double v_tall = CurvePreviewSpeed(map, LaneTrack{&seq, s0}, 8.0, tall, {});
  EXPECT_LT(v_tall, v_grippy - 0.3);
}

// A lane's speed limit holds from its start: 40 m before the turn's internal
// lane (6 m/s in the test maps) at 14 m/s the cap is sqrt(6^2 + 2 b 40).
TEST(LimitPreview, ReachesALowerLimitAtTheStartOfItsLane) {
  const RoadMap map = MakeFourWay(JunctionType::kPriority, 2, 100.0);
  const std::vector<LaneId> seq = RightTurnSequence(map);
  const auto prof = TestProfile();
  const GuidingPathConfig cfg;
  const double len = map.lane_length(seq.front());
  const double lim = map.lane(seq[1]).speed_limit_mps;
  ASSERT_LT(lim, map.lane(seq.front()).speed_limit_mps);
  const double b = cfg.preview_decel_mps2;
  EXPECT_NEAR(LimitPreviewSpeed(map, LaneTrack{&seq, len - 40.0}, 14.0, prof, cfg),
              std::sqrt(lim * lim + 2.0 * b * 40.0), 1e-9);
  EXPECT_NEAR(LimitPreviewSpeed(map, LaneTrack{&seq, len - 10.0}, 9.0, prof, cfg),
              std::sqrt(lim * lim + 2.0 * b * 10.0), 1e-9);
  // Beyond the preview's reach (v tau + v^2 / 2b + margin) nothing binds.
  EXPECT_TRUE(std::isinf(LimitPreviewSpeed(map, LaneTrack{&seq, 0.0}, 5.0, prof, cfg)));
  // Disabled with the curve preview.
  GuidingPathConfig off = cfg;
  off.curve_preview = false;
  EXPECT_TRUE(std::isinf(LimitPreviewSpeed(map, LaneTrack{&seq, len - 40.0}, 14.0, prof, off)));
}

// A track ending in a lane with no outgoing connection is a dead end: the ego
// must be able to stop its front before it, unless the run's goal is there.
// A track merely cut at its look-ahead length (its last lane goes on) is not.
TEST(LimitPreview, StopsBeforeADeadEndUnlessTheGoalIsThere) {
  const RoadMap map = MakeStraightRoad(1, 100.0, 20.0);
  const auto prof = TestProfile();
  const GuidingPathConfig cfg;
  const std::vector<LaneId> dead{map.FindLane("out_0")};
  ASSERT_TRUE(map.lane(dead.front()).outgoing.empty());
  const double s0 = map.lane_length(dead.front()) - 50.0;
  const double b = cfg.preview_decel_mps2;
  EXPECT_NEAR(LimitPreviewSpeed(map, LaneTrack{&dead, s0}, 15.0, prof, cfg),
              std::sqrt(2.0 * b * (50.0 - 0.5 * prof.length_m)), 1e-9);
  EXPECT_TRUE(std::isinf(LimitPreviewSpeed(map, LaneTrack{&dead, s0, 50.0}, 15.0, prof, cfg)));
  EXPECT_NEAR(LimitPreviewSpeed(map, LaneTrack{&dead, s0, 80.0}, 15.0, prof, cfg),
              std::sqrt(2.0 * b * (50.0 - 0.5 * prof.length_m)), 1e-9);  // the goal lies beyond
  const std::vector<LaneId> cut{map.FindLane("in_0")};
  ASSERT_FALSE(map.lane(cut.front()).outgoing.empty());
  EXPECT_TRUE(std::isinf(
      LimitPreviewSpeed(map, LaneTrack{&cut, map.lane_length(cut.front()) - 50.0}, 15.0, prof, cfg)));
}

TEST(ComputeGuidingPath, LaneChangeBlendsDepartureAndDestination) {
  const RoadMap map = MakeStraightRoad(3, 200.0, 13.89);
  const auto prof = TestProfile();
  std::vector<LaneId> dep{map.FindLane("in_0")}, dst{map.FindLane("in_1")};
  GuidingPathInput in;
  in.position = Vec2(50.0, 1.6);  // on the departure centre line
  in.speed_mps = 10.0;
  in.departure = LaneTrack{&dep, 50.0};
  in.destination = LaneTrack{&dst, 50.0};
  GuidingPath gp;
  ComputeGuidingPath(map, in, prof, GuidingPathConfig{}, &gp);
  EXPECT_NEAR(gp.lane_change_progress, 0.0, 1e-9);
  // a_j = j / k: waypoint j at y = 1.6 + 3.2 j / 30.
  for (size_t j = 0; j < gp.waypoints.size(); ++j) {
    EXPECT_NEAR(gp.waypoints[j].y(), 1.6 + 3.2 * (j + 1) / 30.0, 1e-9);
  }
  EXPECT_GT(gp.target_steer_rad, 0.0);  // towards the left lane
  // Half-way across, the blend starts at the ego.
  in.position = Vec2(50.0, 3.2);
  ComputeGuidingPath(map, in, prof, GuidingPathConfig{}, &gp);
  EXPECT_NEAR(gp.lane_change_progress, 0.5, 1e-9);
  EXPECT_NEAR(gp.waypoints.back().y(), 4.8, 1e-9);
}

TEST(ComputeGuidingPath, RejectsEmptyTrack) {
  const RoadMap map = MakeStraightRoad(1);
  GuidingPath gp;
  EXPECT_THROW(ComputeGuidingPath(map, GuidingPathInput{}, TestProfile(), {}, &gp),
               std::invalid_argument);
}

}  // namespace
}  // namespace autonovi
