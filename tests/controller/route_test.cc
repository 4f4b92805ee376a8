// Route stage: A* against known shortest routes, maneuvers, WrongLane, lane
// sequences and re-planning after a missed turn, on hand-built maps.
#include "controller/route.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/controller/test_maps.h"

namespace autonovi {
namespace {

using testing::MakeFourWay;
using testing::MakeStraightRoad;
using testing::MapBuilder;

// Two ways from A to B: a straight 1000 m road at 5 m/s (200 s) and a detour
// over M (2 x 640.3 m at 30 m/s, about 42.7 s). The geometrically shorter one
// is the slower one.
struct DetourMap {
  RoadMap map;
  EdgeId start, shortcut, up, down, end;
};

DetourMap MakeDetourMap(double slow_mps = 5.0, double fast_mps = 30.0) {
  MapBuilder b;
  const JunctionId s = b.AddJunction("S", Vec2(-100, 0), JunctionType::kDeadEnd);
  const JunctionId a = b.AddJunction("A", Vec2(0, 0), JunctionType::kPriority);
  const JunctionId m = b.AddJunction("M", Vec2(500, 400), JunctionType::kPriority);
  const JunctionId bj = b.AddJunction("B", Vec2(1000, 0), JunctionType::kPriority);
  const JunctionId e = b.AddJunction("E", Vec2(1100, 0), JunctionType::kDeadEnd);
  b.AddRoad("start", s, a, {Vec2(-100, 0), Vec2(0, 0)}, 1, 10.0);
  b.AddRoad("shortcut", a, bj, {Vec2(0, 0), Vec2(1000, 0)}, 1, slow_mps);
  b.AddRoad("up", a, m, {Vec2(0, 0), Vec2(500, 400)}, 1, fast_mps);
  b.AddRoad("down", m, bj, {Vec2(500, 400), Vec2(1000, 0)}, 1, fast_mps);
  b.AddRoad("end", bj, e, {Vec2(1000, 0), Vec2(1100, 0)}, 1, 10.0);
  b.Connect(b.FindLane("start", 0), b.FindLane("shortcut", 0), TurnDirection::kStraight);
  b.Connect(b.FindLane("start", 0), b.FindLane("up", 0), TurnDirection::kPartialLeft);
  b.Connect(b.FindLane("up", 0), b.FindLane("down", 0), TurnDirection::kRight);
  b.Connect(b.FindLane("down", 0), b.FindLane("end", 0), TurnDirection::kPartialLeft);
  b.Connect(b.FindLane("shortcut", 0), b.FindLane("end", 0), TurnDirection::kStraight);
  DetourMap d;
  d.map = b.Build();
  d.start = d.map.FindEdge("start");
  d.shortcut = d.map.FindEdge("shortcut");
  d.up = d.map.FindEdge("up");
  d.down = d.map.FindEdge("down");
  d.end = d.map.FindEdge("end");
  return d;
}

EgoObservation EgoOn(const RoadMap& map, const std::string& lane, double s_m) {
  EgoObservation ego;
  ego.lane = map.FindLane(lane);
  ego.lane_s_m = s_m;
  ego.box.center = map.PointOnLane(ego.lane, s_m);
  ego.box.heading_rad = map.HeadingOnLane(ego.lane, s_m);
  ego.box.length_m = 4.0;
  ego.box.width_m = 1.8;
  return ego;
}

TEST(Route, PicksTheFasterDetourOverTheShorterSlowRoad) {
  const DetourMap d = MakeDetourMap();
  const Router router(d.map);
  const auto plan = router.Plan(LanePosition{d.map.FindLane("start_0"), 50.0}, RouteGoal::AtEdge(d.end));
  ASSERT_TRUE(plan);
  EXPECT_EQ(plan->edges, (std::vector<EdgeId>{d.start, d.up, d.down, d.end}));
  // Closed form: half of start (5 s) + up + down (2 x 640.31 / 30) + end (10 s)
  // + the short internal lanes of the three connections.
  const double leg = std::hypot(500.0, 400.0);
  double via_s = 0.0, via_m = 0.0;
  for (const RoadTransition& m : plan->maneuvers) {
    for (LaneId v : d.map.ViaChain(m.connections.front())) {
      via_s += router.LaneTime(v);
      via_m += d.map.lane_length(v);
    }
  }
  EXPECT_LT(via_m, 10.0);
  EXPECT_NEAR(plan->travel_time_s, 5.0 + 2.0 * leg / 30.0 + 10.0 + via_s, 1e-6);
  EXPECT_NEAR(plan->length_m, 50.0 + 2.0 * leg + 100.0 + via_m, 1e-6);
  ASSERT_EQ(plan->maneuvers.size(), 3u);
  EXPECT_EQ(plan->maneuvers[1].kind, ManeuverKind::kRight);
}

TEST(Route, PicksTheShorterRoadWhenSpeedsAreEqual) {
  const DetourMap d = MakeDetourMap(30.0, 30.0);
  const Router router(d.map);
  const auto plan = router.Plan(LanePosition{d.map.FindLane("start_0"), 0.0}, RouteGoal::AtEdge(d.end));
  ASSERT_TRUE(plan);
  EXPECT_EQ(plan->edges, (std::vector<EdgeId>{d.start, d.shortcut, d.end}));
  double via_s = 0.0;
  for (const RoadTransition& m : plan->maneuvers) {
    for (LaneId v : d.map.ViaChain(m.connections.front())) via_s += router.LaneTime(v);
  }
  EXPECT_NEAR(plan->travel_time_s, 10.0 + 1000.0 / 30.0 + 10.0 + via_s, 1e-6);
}

TEST(Route, HeuristicIsAdmissible) {
  // h = distance / max speed limit never exceeds the true remaining time.
  const DetourMap d = MakeDetourMap();
  const Router router(d.map);
  EXPECT_DOUBLE_EQ(router.max_speed_limit_mps(), 30.0);
  const auto plan = router.Plan(LanePosition{d.map.FindLane("up_0"), 0.0}, RouteGoal::AtEdge(d.end));
  ASSERT_TRUE(plan);
  const double straight = (Vec2(1000, 0) - Vec2(0, 0)).norm() / 30.0;
  EXPECT_LE(straight, plan->travel_time_s);
}

TEST(Route, UnreachableGoalIsNulloptNotACrash) {
  const RoadMap map = MakeFourWay(JunctionType::kTrafficLight);
  const Router router(map);
  // Nothing leads into W_in (it starts at a dead end).
  EXPECT_FALSE(router.Plan(LanePosition{map.FindLane("E_in_0"), 10.0}, RouteGoal::AtEdge(map.FindEdge("W_in"))));
  // An off-road point goal.
  EXPECT_FALSE(router.Plan(LanePosition{map.FindLane("E_in_0"), 10.0}, RouteGoal::AtPoint(Vec2(500, 500))));
  // Bad input throws with a message.
  EXPECT_THROW(router.Plan(LanePosition{9999, 0.0}, RouteGoal::AtEdge(0)), std::invalid_argument);
  RouteTrackerState st;
  EXPECT_FALSE(StartRoute(router, EgoOn(map, "E_in_0", 10.0), RouteGoal::AtEdge(map.FindEdge("W_in")), st));
  EXPECT_TRUE(st.unreachable);
  const RouteStatus status = UpdateRoute(router, EgoOn(map, "E_in_0", 12.0), st);
  EXPECT_FALSE(status.has_plan);
}

TEST(Route, ManeuverKindsAtAFourWay) {
  const RoadMap map = MakeFourWay(JunctionType::kTrafficLight);
  const Router router(map);
  const LanePosition start{map.FindLane("W_in_0"), 20.0};
  struct Case {
    const char* goal;
    ManeuverKind kind;
    const char* source;
    const char* dest;
  };
  for (const Case& c : {Case{"N_out", ManeuverKind::kLeft, "W_in_1", "N_out_1"},
                        Case{"S_out", ManeuverKind::kRight, "W_in_0", "S_out_0"}}) {
    const auto plan = router.Plan(start, RouteGoal::AtEdge(map.FindEdge(c.goal)));
    ASSERT_TRUE(plan) << c.goal;
    ASSERT_EQ(plan->maneuvers.size(), 1u);
    const RoadTransition& m = plan->maneuvers[0];
    EXPECT_EQ(m.kind, c.kind) << c.goal;
    EXPECT_EQ(m.source_lanes, std::vector<LaneId>{map.FindLane(c.source)});
    EXPECT_EQ(m.dest_lanes, std::vector<LaneId>{map.FindLane(c.dest)});
    EXPECT_EQ(m.junction, map.FindJunction("C"));
    // p_m: the stop line at the junction box edge x = -10.
    EXPECT_NEAR(m.start_point.x(), -10.0, 1e-9);
    EXPECT_NEAR(m.start_s_m, 100.0, 1e-9);
  }
  const auto straight = router.Plan(start, RouteGoal::AtEdge(map.FindEdge("E_out")));
  ASSERT_TRUE(straight);
  EXPECT_EQ(straight->maneuvers[0].kind, ManeuverKind::kStraight);
  EXPECT_EQ(straight->maneuvers[0].source_lanes.size(), 2u);
}

TEST(Route, MergeWhenLanesDrop) {
  const RoadMap map = MakeStraightRoad(3, 200.0, 13.89, 2);
  const Router router(map);
  const auto plan = router.Plan(LanePosition{map.FindLane("in_0"), 0.0}, RouteGoal::AtEdge(map.FindEdge("out")));
  ASSERT_TRUE(plan);
  EXPECT_EQ(plan->maneuvers[0].kind, ManeuverKind::kMerge);
  const RoadMap same = MakeStraightRoad(3);
  const Router r2(same);
  const auto p2 = r2.Plan(LanePosition{same.FindLane("in_0"), 0.0}, RouteGoal::AtEdge(same.FindEdge("out")));
  ASSERT_TRUE(p2);
  EXPECT_EQ(p2->maneuvers[0].kind, ManeuverKind::kStraight);
}

TEST(Route, WrongLaneAndDistanceToManeuver) {
  const RoadMap map = MakeFourWay(JunctionType::kTrafficLight);
  const Router router(map);
  RouteTrackerState st;
  ASSERT_TRUE(StartRoute(router, EgoOn(map, "W_in_0", 30.0), RouteGoal::AtEdge(map.FindEdge("N_out")), st));
  RouteStatus s = UpdateRoute(router, EgoOn(map, "W_in_0", 30.0), st);
  ASSERT_TRUE(s.maneuver);
  EXPECT_EQ(s.maneuver->kind, ManeuverKind::kLeft);
  EXPECT_TRUE(s.wrong_lane);  // a left turn is only possible from lane 1
  EXPECT_NEAR(s.distance_to_maneuver_m, 100.0 - 30.0 - 2.0, 1e-9);  // to the front bumper
  EXPECT_EQ(s.lane_sequence, std::vector<LaneId>{map.FindLane("W_in_0")});  // ends: wrong lane
  s = UpdateRoute(router, EgoOn(map, "W_in_1", 60.0), st);
  EXPECT_FALSE(s.wrong_lane);
  EXPECT_FALSE(s.replanned);  // a lane change is not leaving the route
  ASSERT_EQ(s.lane_sequence.size(), 3u);
  EXPECT_EQ(s.lane_sequence.front(), map.FindLane("W_in_1"));
  EXPECT_TRUE(map.lane(s.lane_sequence[1]).internal);
  EXPECT_EQ(s.lane_sequence.back(), map.FindLane("N_out_1"));
  EXPECT_NEAR(s.distance_to_goal_m, 40.0 + map.lane_length(s.lane_sequence[1]) + 100.0, 1e-6);
  // Inside the junction on the planned turn.
  s = UpdateRoute(router, EgoOn(map, map.lane(s.lane_sequence[1]).id, 3.0), st);
  EXPECT_TRUE(s.in_junction);
  EXPECT_EQ(s.distance_to_maneuver_m, 0.0);
  EXPECT_EQ(s.maneuver->kind, ManeuverKind::kLeft);
  // At the end of the goal edge.
  s = UpdateRoute(router, EgoOn(map, "N_out_1", 99.0), st);
  EXPECT_TRUE(s.goal_reached);
  EXPECT_FALSE(s.maneuver);
  EXPECT_EQ(st.replans, 0);
}

TEST(Route, ReplansAfterAMissedTurn) {
  const RoadMap map = MakeFourWay(JunctionType::kTrafficLight, 2, 100.0, 13.89, /*turnarounds=*/true);
  const Router router(map);
  RouteTrackerState st;
  ASSERT_TRUE(StartRoute(router, EgoOn(map, "W_in_1", 30.0), RouteGoal::AtEdge(map.FindEdge("N_out")), st));
  ASSERT_EQ(st.plan->edges.size(), 2u);
  // The ego goes straight instead of left: first on the straight connection's internal lane.
  const ConnectionId straight = map.FindConnection(map.FindLane("W_in_1"), map.FindLane("E_out_1"));
  ASSERT_NE(straight, kNone);
  const LaneId via = map.connection(straight).via_lane;
  RouteStatus s = UpdateRoute(router, EgoOn(map, map.lane(via).id, 5.0), st);
  EXPECT_TRUE(s.replanned);
  EXPECT_EQ(st.replans, 1);
  ASSERT_TRUE(s.on_route);
  // New plan: W_in -> E_out -> (U-turn) E_in -> right onto N_out.
  const std::vector<EdgeId> expected = {map.FindEdge("W_in"), map.FindEdge("E_out"), map.FindEdge("E_in"),
                                        map.FindEdge("N_out")};
  EXPECT_EQ(st.plan->edges, expected);
  EXPECT_EQ(st.plan->maneuvers[1].kind, ManeuverKind::kTurnaround);
  EXPECT_EQ(st.plan->maneuvers[2].kind, ManeuverKind::kRight);
  // Following the new plan does not re-plan again.
  s = UpdateRoute(router, EgoOn(map, "E_out_1", 50.0), st);
  EXPECT_FALSE(s.replanned);
  EXPECT_EQ(st.replans, 1);
  EXPECT_EQ(s.maneuver->kind, ManeuverKind::kTurnaround);
  // Missing a turn by arriving on a wrong normal edge also re-plans.
  RouteTrackerState st2;
  ASSERT_TRUE(StartRoute(router, EgoOn(map, "W_in_1", 30.0), RouteGoal::AtEdge(map.FindEdge("N_out")), st2));
  s = UpdateRoute(router, EgoOn(map, "S_out_0", 10.0), st2);
  EXPECT_TRUE(s.replanned);
  EXPECT_EQ(st2.replans, 1);
  EXPECT_EQ(st2.plan->edges.front(), map.FindEdge("S_out"));
  EXPECT_EQ(st2.plan->edges.back(), map.FindEdge("N_out"));
}

// A missed lane: on W_in_0 (straight and right only) with the route turning
// left onto N_out from W_in_1. Committed to its lane, the route leaves W_in
// through one of W_in_0's own connections and still reaches N_out.
TEST(Route, CommitToLaneRoutesThroughTheLanesOwnConnection) {
  const RoadMap map = MakeFourWay(JunctionType::kTrafficLight, 2, 100.0, 13.89, /*turnarounds=*/true);
  const Router router(map);
  RouteTrackerState st;
  ASSERT_TRUE(StartRoute(router, EgoOn(map, "W_in_0", 90.0), RouteGoal::AtEdge(map.FindEdge("N_out")), st));
  RouteStatus s = UpdateRoute(router, EgoOn(map, "W_in_0", 95.0), st);
  ASSERT_TRUE(s.wrong_lane);
  ASSERT_TRUE(CommitToLane(router, EgoOn(map, "W_in_0", 95.0), st));
  EXPECT_EQ(st.replans, 1);
  s = UpdateRoute(router, EgoOn(map, "W_in_0", 95.0), st);
  EXPECT_FALSE(s.wrong_lane);
  EXPECT_FALSE(s.replanned);
  ASSERT_TRUE(s.maneuver);
  EXPECT_TRUE(s.maneuver->IsSourceLane(map.FindLane("W_in_0")));
  EXPECT_EQ(st.plan->edges.front(), map.FindEdge("W_in"));
  EXPECT_EQ(st.plan->edges.back(), map.FindEdge("N_out"));
  EXPECT_GT(st.plan->edges.size(), 2u);  // a detour, not the left turn
  EXPECT_GT(s.lane_sequence.size(), 1u);  // the lane leads on now
  // The fastest of the lane's two ways (straight onto E_out, right onto S_out).
  const auto via_e = router.Plan(LanePosition{map.FindLane("E_out_0"), 0.0}, RouteGoal::AtEdge(map.FindEdge("N_out")));
  const auto via_s = router.Plan(LanePosition{map.FindLane("S_out_0"), 0.0}, RouteGoal::AtEdge(map.FindEdge("N_out")));
  ASSERT_TRUE(via_e && via_s);
  EXPECT_EQ(st.plan->edges[1], via_e->travel_time_s < via_s->travel_time_s ? map.FindEdge("E_out") : map.FindEdge("S_out"));
  // A lane none of whose connections leads to the goal keeps the plan.
  const RoadMap dead = MakeFourWay(JunctionType::kTrafficLight);  // no U-turns: N_out only by the left turn
  const Router r2(dead);
  RouteTrackerState st2;
  ASSERT_TRUE(StartRoute(r2, EgoOn(dead, "W_in_0", 90.0), RouteGoal::AtEdge(dead.FindEdge("N_out")), st2));
  EXPECT_FALSE(CommitToLane(r2, EgoOn(dead, "W_in_0", 95.0), st2));
  EXPECT_EQ(st2.replans, 0);
  EXPECT_EQ(st2.plan->edges.size(), 2u);
}

// Turnarounds are a last resort (route.h): lexicographic in (turnarounds,
// travel time). On the block, from "east" to "back", the turnaround at Q and
// back along "west" is the shorter way; the loop Q -> R -> T -> P is taken.
int TurnaroundManeuvers(const RoutePlan& plan) {
  int n = 0;
  for (const RoadTransition& m : plan.maneuvers) n += m.kind == ManeuverKind::kTurnaround ? 1 : 0;
  return n;
}

std::vector<EdgeId> Edges(const RoadMap& map, const std::vector<std::string>& ids) {
  std::vector<EdgeId> out;
  for (const std::string& id : ids) out.push_back(map.FindEdge(id));
  return out;
}

TEST(Route, TakesTheLoopAroundTheBlockOverAShorterTurnaround) {
  const RoadMap map = testing::MakeBlock(/*loop=*/true);
  const Router router(map);
  const auto plan = router.Plan(LanePosition{map.FindLane("east_0"), 0.0}, RouteGoal::AtEdge(map.FindEdge("back")));
  ASSERT_TRUE(plan);
  EXPECT_EQ(plan->edges, Edges(map, {"east", "QR", "RT", "TP", "back"}));
  EXPECT_EQ(plan->turnarounds, 0);
  EXPECT_EQ(TurnaroundManeuvers(*plan), 0);
  // The turnaround way: east, the U-turn at Q, west, straight at P, back. Its
  // time, summed from the same lanes, is shorter than the loop by about 180 m
  // of road (QR + RT + TP instead of west): a time-only search would take it.
  const ConnectionId uturn = map.FindConnection(map.FindLane("east_0"), map.FindLane("west_0"));
  const ConnectionId straight = map.FindConnection(map.FindLane("west_0"), map.FindLane("back_0"));
  ASSERT_NE(uturn, kNone);
  ASSERT_NE(straight, kNone);
  double uturn_s = router.LaneTime(map.FindLane("east_0")) + router.LaneTime(map.FindLane("west_0")) +
                   router.LaneTime(map.FindLane("back_0"));
  for (ConnectionId c : {uturn, straight}) {
    for (LaneId v : map.ViaChain(c)) uturn_s += router.LaneTime(v);
  }
  EXPECT_LT(uturn_s + 150.0 / 13.89, plan->travel_time_s);
  // From "in" the turnaround at P would be shortest of all; the loop again.
  const auto from_in = router.Plan(LanePosition{map.FindLane("in_0"), 10.0}, RouteGoal::AtEdge(map.FindEdge("back")));
  ASSERT_TRUE(from_in);
  EXPECT_EQ(from_in->edges, Edges(map, {"in", "east", "QR", "RT", "TP", "back"}));
  EXPECT_EQ(from_in->turnarounds, 0);
}

TEST(Route, TurnaroundAtADeadEndWhenItIsTheOnlyWay) {
  const RoadMap map = testing::MakeBlock(/*loop=*/false);
  const Router router(map);
  const auto plan = router.Plan(LanePosition{map.FindLane("east_0"), 0.0}, RouteGoal::AtEdge(map.FindEdge("back")));
  ASSERT_TRUE(plan);
  EXPECT_EQ(plan->edges, Edges(map, {"east", "west", "back"}));
  EXPECT_EQ(plan->turnarounds, 1);
  ASSERT_EQ(plan->maneuvers.size(), 2u);
  EXPECT_EQ(plan->maneuvers[0].kind, ManeuverKind::kTurnaround);
  EXPECT_EQ(plan->maneuvers[0].junction, map.FindJunction("Q"));
  // As few as possible: from "in" one turnaround (at P), not two.
  const auto from_in = router.Plan(LanePosition{map.FindLane("in_0"), 10.0}, RouteGoal::AtEdge(map.FindEdge("back")));
  ASSERT_TRUE(from_in);
  EXPECT_EQ(from_in->edges, Edges(map, {"in", "back"}));
  EXPECT_EQ(from_in->turnarounds, 1);
  // Driving the turnaround already (on its internal lane): no longer a choice, not counted.
  const ConnectionId uturn = map.FindConnection(map.FindLane("east_0"), map.FindLane("west_0"));
  ASSERT_NE(uturn, kNone);
  const auto inside = router.Plan(LanePosition{map.connection(uturn).via_lane, 1.0}, RouteGoal::AtEdge(map.FindEdge("back")));
  ASSERT_TRUE(inside);
  EXPECT_EQ(inside->edges, Edges(map, {"east", "west", "back"}));
  EXPECT_EQ(inside->turnarounds, 0);
}

// The re-plan after a missed turn follows the same order: planned straight
// on at Q onto "far", the ego turned left onto "QR". The turnaround at R and
// back to Q would be the shortest way to "far"; the re-plan goes round the block.
TEST(Route, ReplanAfterAMissedTurnGoesRoundTheBlockNotThroughATurnaround) {
  const RoadMap map = testing::MakeBlock(/*loop=*/true);
  const Router router(map);
  RouteTrackerState st;
  ASSERT_TRUE(StartRoute(router, EgoOn(map, "in_0", 10.0), RouteGoal::AtEdge(map.FindEdge("far")), st));
  EXPECT_EQ(st.plan->edges, Edges(map, {"in", "east", "far"}));
  const RouteStatus s = UpdateRoute(router, EgoOn(map, "QR_0", 10.0), st);
  EXPECT_TRUE(s.replanned);
  EXPECT_EQ(st.replans, 1);
  ASSERT_TRUE(st.plan);
  EXPECT_EQ(st.plan->edges, Edges(map, {"QR", "RT", "TP", "east", "far"}));
  EXPECT_EQ(st.plan->turnarounds, 0);
  EXPECT_EQ(TurnaroundManeuvers(*st.plan), 0);
  // The way through the turnaround at R would have been faster.
  const auto via_rq = router.Plan(LanePosition{map.FindLane("RQ_0"), 0.0}, RouteGoal::AtEdge(map.FindEdge("far")));
  ASSERT_TRUE(via_rq);
  EXPECT_EQ(via_rq->turnarounds, 0);
  const ConnectionId uturn = map.FindConnection(map.FindLane("QR_0"), map.FindLane("RQ_0"));
  ASSERT_NE(uturn, kNone);
  double uturn_s = via_rq->travel_time_s + router.LaneTime(map.FindLane("QR_0"));
  for (LaneId v : map.ViaChain(uturn)) uturn_s += router.LaneTime(v);
  EXPECT_LT(uturn_s, st.plan->travel_time_s);
}

// Committed to a lane (CommitToLane -> PlanThroughLane), the lane's own
// connections are ranked the same way, the connection's own turnaround included:
// "east_0" at Q can turn around onto "west" (shortest to "back") or turn left
// onto "QR" (round the block).
TEST(Route, CommitToLanePrefersTheLanesConnectionWithoutATurnaround) {
  const RoadMap map = testing::MakeBlock(/*loop=*/true);
  const Router router(map);
  const auto plan = router.PlanThroughLane(LanePosition{map.FindLane("east_0"), 150.0},
                                           RouteGoal::AtEdge(map.FindEdge("back")));
  ASSERT_TRUE(plan);
  EXPECT_EQ(plan->edges, Edges(map, {"east", "QR", "RT", "TP", "back"}));
  EXPECT_EQ(plan->turnarounds, 0);
  // Without the loop the lane's turnaround is the only way, and it is counted.
  const RoadMap dead = testing::MakeBlock(/*loop=*/false);
  const Router r2(dead);
  const auto forced = r2.PlanThroughLane(LanePosition{dead.FindLane("east_0"), 150.0},
                                         RouteGoal::AtEdge(dead.FindEdge("back")));
  ASSERT_TRUE(forced);
  EXPECT_EQ(forced->edges, Edges(dead, {"east", "west", "back"}));
  EXPECT_EQ(forced->turnarounds, 1);
}

TEST(Route, PointGoalOnTheSameEdgeAheadAndBehind) {
  const RoadMap map = MakeFourWay(JunctionType::kTrafficLight, 2, 100.0, 13.89, true);
  const Router router(map);
  const LaneId l = map.FindLane("W_in_0");
  const Vec2 ahead = map.PointOnLane(l, 80.0);
  auto plan = router.Plan(LanePosition{l, 20.0}, RouteGoal::AtPoint(ahead));
  ASSERT_TRUE(plan);
  EXPECT_EQ(plan->edges.size(), 1u);
  EXPECT_NEAR(plan->length_m, 60.0, 1e-6);
  EXPECT_NEAR(plan->travel_time_s, 60.0 / 13.89, 1e-6);
  // Behind the ego on E_out: must loop around via the U-turn and come back.
  const LaneId eo = map.FindLane("E_out_0");
  plan = router.Plan(LanePosition{eo, 80.0}, RouteGoal::AtPoint(map.PointOnLane(eo, 20.0)));
  ASSERT_TRUE(plan);
  EXPECT_EQ(plan->edges.front(), map.FindEdge("E_out"));
  EXPECT_EQ(plan->edges.back(), map.FindEdge("E_out"));
  EXPECT_GT(plan->edges.size(), 2u);
}

}  // namespace
}  // namespace autonovi
