// Traffic rules on hand-built four-way junctions: red / yellow / green,
// stop sign, all-way stop queue, yield on permissive turns.
#include "controller/traffic_rules.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/controller/test_maps.h"

namespace autonovi {
namespace {

constexpr double kEgoLength = 4.0;

class Rules : public ::testing::Test {
 protected:
  void UseMap(JunctionType type) { map_ = testing::MakeFourWay(type); }

  // Ego on `lane` with its centre at arc length s, heading along the lane.
  WorldSnapshot Snap(const std::string& lane, double s_m, double speed_mps, double t_s) const {
    WorldSnapshot w;
    w.time_s = t_s;
    w.ego.lane = map_.FindLane(lane);
    w.ego.lane_s_m = s_m;
    w.ego.speed_mps = speed_mps;
    w.ego.box = OrientedBox{map_.PointOnLane(w.ego.lane, s_m), map_.HeadingOnLane(w.ego.lane, s_m), kEgoLength, 1.8};
    return w;
  }
  double FrontToLine(const WorldSnapshot& w) const {
    return map_.lane_length(w.ego.lane) - (w.ego.lane_s_m + 0.5 * kEgoLength);
  }
  void AddSignal(WorldSnapshot& w, SignalState s) const {
    w.signal = SignalAhead{"C", 0, s, 5.0, FrontToLine(w), w.ego.lane, ""};
  }
  void AddJunction(WorldSnapshot& w, const std::string& to_lane, bool priority) const {
    JunctionAhead j;
    j.junction = map_.FindJunction("C");
    j.sumo_id = "C";
    j.type = map_.junction(j.junction).type;
    j.distance_m = FrontToLine(w);
    j.approach_lane = w.ego.lane;
    j.connection = map_.FindConnection(w.ego.lane, map_.FindLane(to_lane));
    j.ego_has_priority = priority;
    w.junction = j;
  }
  Neighbor Car(const std::string& id, const std::string& lane, double s_m, double speed_mps) const {
    Neighbor n;
    n.id = id;
    n.lane = map_.FindLane(lane);
    n.sumo_lane = lane;
    n.lane_s_m = s_m;
    n.speed_mps = speed_mps;
    n.box = OrientedBox{map_.PointOnLane(n.lane, s_m), map_.HeadingOnLane(n.lane, s_m), 4.5, 1.8};
    n.velocity = HeadingVector(n.box.heading_rad) * speed_mps;
    return n;
  }
  // The internal lane of the connection from `from` to `to`.
  std::string Via(const std::string& from, const std::string& to) const {
    const ConnectionId c = map_.FindConnection(map_.FindLane(from), map_.FindLane(to));
    return map_.lane(map_.connection(c).via_lane).id;
  }
  TrafficRuleResult Apply(const WorldSnapshot& w, bool path_clear = false) {
    TrafficRuleInputs in;
    in.path_clear = path_clear;
    in.grid = grid_;
    return ApplyTrafficRules(map_, cfg_, w, in, state_);
  }

  BrakingCurve Curve() const { return BrakingCurve{cfg_.stop_decel_mps2, grid_.dt_s}; }
  RoadMap map_;
  TrafficRuleConfig cfg_;
  PlanningGrid grid_;
  TrafficRuleState state_;
};

TEST_F(Rules, ClosedFormHelpers) {
  EXPECT_DOUBLE_EQ(RequiredDecel(10.0, 25.0), 2.0);
  EXPECT_TRUE(std::isinf(RequiredDecel(1.0, 0.0)));
}

TEST_F(Rules, RedStopsBeforeTheLineOnTheBrakingCurve) {
  UseMap(JunctionType::kTrafficLight);
  WorldSnapshot w = Snap("W_in_0", 50.0, 10.0, 0.0);
  AddSignal(w, SignalState::kRed);
  TrafficRuleResult r = Apply(w);
  ASSERT_TRUE(r.must_stop);
  EXPECT_EQ(r.reason, RuleReason::kRedLight);
  const double d = 100.0 - 52.0 - cfg_.stop_margin_m;  // front bumper to the stop point
  EXPECT_NEAR(r.stop_distance_m, d, 1e-9);
  EXPECT_NEAR(r.v_rule_mps, Curve().SpeedWithin(d), 1e-9);  // brakes at b to the stop point
  EXPECT_NEAR(r.stop_point.x(), -10.0 - cfg_.stop_margin_m, 1e-9);
  // Closed loop with perfect speed tracking: the front never passes the stop
  // point and the ego ends up stopped just before it.
  // Once braking it arrives in about v / b (5.6 s from 13.89 m/s at
  // 2.5 m/s^2), where the paper's d / tau took tau ln(v / 0.1), 15 s, to
  // reach the full stop.
  double s = 50.0, v = 10.0;
  int arrived = -1, braking = -1;
  for (int k = 0; k < 200; ++k) {
    w = Snap("W_in_0", s, v, grid_.dt_s * k);
    AddSignal(w, SignalState::kRed);
    r = Apply(w);
    v = std::min(13.89, r.v_rule_mps);
    s += v * grid_.dt_s;
    ASSERT_LE(s + 0.5 * kEgoLength, 100.0 - cfg_.stop_margin_m + 1e-9);
    if (braking < 0 && v < 13.89) braking = k;
    if (arrived < 0 && v < cfg_.stopped_speed_mps) arrived = k;
  }
  EXPECT_LT(v, cfg_.stopped_speed_mps);
  ASSERT_GE(braking, 0);
  const double brake_s = (arrived - braking) * grid_.dt_s;
  EXPECT_GT(brake_s, 13.89 / cfg_.stop_decel_mps2 - 0.5);
  EXPECT_LT(brake_s, 13.89 / cfg_.stop_decel_mps2 + 1.0);
  EXPECT_NEAR(s + 0.5 * kEgoLength, 100.0 - cfg_.stop_margin_m, 0.3);
  // Green: the cap is gone.
  w = Snap("W_in_0", s, v, 60.0);
  AddSignal(w, SignalState::kGreenPriority);
  r = Apply(w);
  EXPECT_FALSE(r.must_stop);
  EXPECT_TRUE(std::isinf(r.v_rule_mps));
  EXPECT_EQ(r.reason, RuleReason::kGreen);
}

TEST_F(Rules, YellowStopsWhenComfortableElseProceeds) {
  UseMap(JunctionType::kTrafficLight);
  // 10 m/s, 47 m to the stop point: needs 1.06 m/s^2 <= 3: stop.
  WorldSnapshot w = Snap("W_in_0", 50.0, 10.0, 0.0);
  AddSignal(w, SignalState::kYellow);
  TrafficRuleResult r = Apply(w);
  EXPECT_TRUE(r.must_stop);
  EXPECT_EQ(r.reason, RuleReason::kYellowStop);
  EXPECT_NEAR(r.v_rule_mps, Curve().SpeedWithin(47.0), 1e-9);
  // Light changes to red and back to yellow at another approach later: fresh decision.
  w = Snap("W_in_0", 50.0, 10.0, 0.1);
  AddSignal(w, SignalState::kRed);
  Apply(w);
  // 15 m/s, 19 m to the stop point: needs 5.9 m/s^2 > 3: proceed, no cap.
  w = Snap("W_in_0", 77.0, 15.0, 0.2);
  AddSignal(w, SignalState::kYellow);
  r = Apply(w);
  EXPECT_FALSE(r.must_stop);
  EXPECT_EQ(r.reason, RuleReason::kYellowGo);
  EXPECT_TRUE(std::isinf(r.v_rule_mps));
  // Latched: slower and closer the next step, still proceeding.
  w = Snap("W_in_0", 80.0, 12.0, 0.3);
  AddSignal(w, SignalState::kYellow);
  EXPECT_FALSE(Apply(w).must_stop);
}

// Going on yellow is lawful only while the line is crossed before red. At
// 21 m/s, 40 m from the line (5.7 m/s^2 to stop: more than comfortable), a
// straight through at speed crosses in 1.9 s, inside a 3 s yellow: go. The
// same approach to a left turn taken at 4 m/s arrives after 3.2 s, on red:
// stop (and the brake is harder than comfortable).
TEST_F(Rules, YellowGoesOnlyWhenTheLineIsReachedBeforeRed) {
  UseMap(JunctionType::kTrafficLight);
  const double len = map_.lane_length(map_.FindLane("W_in_1"));
  auto decide = [&](const std::string& to, double through_speed, double t) {
    WorldSnapshot w = Snap("W_in_1", len - 40.0 - 0.5 * kEgoLength, 21.0, t);
    w.signal = SignalAhead{"C", 0, SignalState::kYellow, 3.0, FrontToLine(w), w.ego.lane, ""};
    TrafficRuleInputs in;
    in.grid = grid_;
    in.connection = map_.FindConnection(w.ego.lane, map_.FindLane(to));
    in.through_speed_mps = through_speed;
    TrafficRuleState fresh;
    return ApplyTrafficRules(map_, cfg_, w, in, fresh);
  };
  EXPECT_NEAR(YellowArrival(21.0, 40.0, 4.0, 2.5), 80.0 / 25.0, 1e-12);
  EXPECT_NEAR(YellowArrival(21.0, 40.0, 1e9, 2.5), 40.0 / 21.0, 1e-12);
  EXPECT_NEAR(YellowArrival(10.0, 100.0, 4.0, 2.5), (100.0 - 16.8) / 10.0 + 6.0 / 2.5, 1e-12);
  const TrafficRuleResult straight = decide("E_out_1", std::numeric_limits<double>::infinity(), 0.0);
  EXPECT_FALSE(straight.must_stop);
  EXPECT_EQ(straight.reason, RuleReason::kYellowGo);
  const TrafficRuleResult left = decide("N_out_1", 4.0, 0.0);
  EXPECT_TRUE(left.must_stop);
  EXPECT_EQ(left.reason, RuleReason::kYellowStop);
}

TEST_F(Rules, StopSignFullStopThenGoWhenClear) {
  UseMap(JunctionType::kPriorityStop);
  auto at = [&](double s, double v, double t) {
    WorldSnapshot w = Snap("S_in_0", s, v, t);
    AddJunction(w, "N_out_0", /*priority=*/false);
    return w;
  };
  TrafficRuleResult r = Apply(at(60.0, 8.0, 0.0), true);
  EXPECT_TRUE(r.must_stop);
  EXPECT_EQ(r.reason, RuleReason::kStopSign);
  EXPECT_NEAR(r.v_rule_mps, Curve().SpeedWithin(100.0 - 62.0 - 1.0), 1e-9);
  // Rolling slowly over the stop point is not a full stop, even with a clear path.
  r = Apply(at(96.8, 0.5, 5.0), true);
  EXPECT_TRUE(r.must_stop);
  EXPECT_FALSE(state_.full_stop_done);
  // Stopped in a queue 10 m before the line: not the full stop at the line either.
  r = Apply(at(85.0, 0.0, 6.0), true);
  EXPECT_FALSE(state_.full_stop_done);
  // Full stop at the line; a major-road car is about to cross: not clear, hold.
  WorldSnapshot w = at(96.8, 0.05, 10.0);
  w.neighbors = {Car("major", "W_in_0", 75.0, 13.0)};
  r = Apply(w, false);
  ASSERT_TRUE(r.has_yield);  // the crossing traffic to check
  EXPECT_TRUE(FoeArrivesWithin(map_, r.yield, w.neighbors, 4.0));
  EXPECT_TRUE(state_.full_stop_done);
  EXPECT_TRUE(r.hold);
  EXPECT_DOUBLE_EQ(r.v_rule_mps, 0.0);
  // Once it has crossed, the foes are clear.
  EXPECT_FALSE(FoeArrivesWithin(map_, r.yield, {Car("major", "E_out_0", 20.0, 13.0)}, 4.0));
  // The collision check says clear: go, and stay going.
  r = Apply(at(96.8, 0.0, 11.0), true);
  EXPECT_FALSE(r.must_stop);
  EXPECT_TRUE(std::isinf(r.v_rule_mps));
  r = Apply(at(97.5, 2.0, 11.5), false);
  EXPECT_FALSE(r.must_stop);
  // The major road does not stop.
  TrafficRuleState fresh;
  state_ = fresh;
  WorldSnapshot major = Snap("W_in_0", 60.0, 10.0, 0.0);
  AddJunction(major, "E_out_0", true);
  r = Apply(major);
  EXPECT_FALSE(r.must_stop);
  EXPECT_FALSE(r.has_yield);
}

// Front past the line, whatever the rule remembers (here: nothing, as after
// a junction change of one update): no stop point is left inside the
// junction, the ego clears it. For the stop sign and the all-way stop as for
// the yield.
TEST_F(Rules, NoStopPointOncePastTheLine) {
  for (JunctionType type : {JunctionType::kPriorityStop, JunctionType::kAllwayStop}) {
    UseMap(type);
    state_ = TrafficRuleState{};
    const double len = map_.lane_length(map_.FindLane("S_in_0"));
    WorldSnapshot w = Snap("S_in_0", len - 0.5 * kEgoLength + 1.0, 2.0, 50.0);
    AddJunction(w, "N_out_0", /*priority=*/false);
    ASSERT_NEAR(w.junction->distance_m, -1.0, 1e-9);
    const TrafficRuleResult r = Apply(w, false);
    EXPECT_FALSE(r.must_stop) << ToString(type);
    EXPECT_TRUE(state_.go) << ToString(type);
    // Short of the line the same ego still stops (the rule is not off).
    state_ = TrafficRuleState{};
    WorldSnapshot before = Snap("S_in_0", len - 0.5 * kEgoLength - 20.0, 8.0, 60.0);
    AddJunction(before, "N_out_0", false);
    EXPECT_TRUE(Apply(before, false).must_stop) << ToString(type);
  }
}

TEST_F(Rules, AllWayStopQueueByArrivalOrder) {
  UseMap(JunctionType::kAllwayStop);
  auto ego_at = [&](double s, double v, double t) {
    WorldSnapshot w = Snap("W_in_0", s, v, t);
    AddJunction(w, "E_out_0", false);
    return w;
  };
  // n1 waits at the south line first (t = 0); the ego is still approaching.
  WorldSnapshot w = ego_at(70.0, 6.0, 0.0);
  w.neighbors = {Car("n1", "S_in_0", 97.0, 0.0)};
  TrafficRuleResult r = Apply(w);
  EXPECT_TRUE(r.must_stop);
  ASSERT_EQ(state_.arrivals.size(), 1u);
  // The ego stops at its line at t = 1, n2 arrives at the north line later.
  w = ego_at(96.8, 0.0, 1.0);
  w.neighbors = {Car("n1", "S_in_0", 97.0, 0.0)};
  r = Apply(w);
  EXPECT_TRUE(r.hold);
  EXPECT_EQ(r.queue_position, 1);
  w = ego_at(96.8, 0.0, 1.5);
  w.neighbors = {Car("n1", "S_in_0", 97.0, 0.0), Car("n2", "N_in_0", 97.0, 0.0)};
  r = Apply(w);
  EXPECT_TRUE(r.hold);
  EXPECT_EQ(r.queue_position, 1);  // n2 came after the ego
  // n1 goes (its turn) and drives through the junction: the ego still waits.
  w = ego_at(96.8, 0.0, 2.0);
  w.neighbors = {Car("n1", Via("S_in_0", "N_out_0"), 5.0, 3.0), Car("n2", "N_in_0", 97.0, 0.0)};
  r = Apply(w);
  EXPECT_TRUE(r.hold);
  EXPECT_EQ(r.queue_position, 0);
  // n1 has left: the ego is first and goes before n2.
  w = ego_at(96.8, 0.0, 4.0);
  w.neighbors = {Car("n1", "N_out_0", 10.0, 6.0), Car("n2", "N_in_0", 97.0, 0.0)};
  r = Apply(w);
  EXPECT_FALSE(r.must_stop);
  EXPECT_EQ(r.reason, RuleReason::kAllWayStop);
  EXPECT_TRUE(state_.go);
}

// A turn is kept only while it is used (the header): n1 arrived first but
// stands at its line with the junction empty. 2 s (allway_forfeit_s) after the
// ego's full stop it goes; n1 starting to move before that keeps its turn.
TEST_F(Rules, AllWayStopTakesATurnAnEarlierArrivalDoesNotUse) {
  UseMap(JunctionType::kAllwayStop);
  auto ego_at = [&](double t, double n1_speed) {
    WorldSnapshot w = Snap("W_in_0", 96.8, 0.0, t);
    AddJunction(w, "E_out_0", false);
    w.neighbors = {Car("n1", "S_in_0", 97.0, n1_speed)};
    return w;
  };
  EXPECT_TRUE(Apply(ego_at(0.0, 0.0)).hold);  // n1 arrives first (the ego's stop is at 0 too: a tie defers)
  EXPECT_EQ(state_.arrivals.size(), 1u);
  EXPECT_TRUE(Apply(ego_at(1.0, 0.0)).hold);
  TrafficRuleResult r = Apply(ego_at(1.9, 0.0));
  EXPECT_TRUE(r.hold);
  EXPECT_EQ(r.queue_position, 1);
  // n1 starts at 1.95 s: its turn, the wait starts again once it stands.
  EXPECT_TRUE(Apply(ego_at(1.95, 0.6)).hold);
  EXPECT_TRUE(Apply(ego_at(2.0, 0.0)).hold);
  EXPECT_TRUE(Apply(ego_at(3.9, 0.0)).hold);
  r = Apply(ego_at(4.0, 0.0));  // 2 s of a free turn unused
  EXPECT_FALSE(r.must_stop);
  EXPECT_EQ(r.reason, RuleReason::kAllWayStop);
  EXPECT_TRUE(state_.go);
}

TEST_F(Rules, AllWayStopDefersToADriverGoingOutOfTurn) {
  UseMap(JunctionType::kAllwayStop);
  auto ego_at = [&](double t) {
    WorldSnapshot w = Snap("W_in_0", 96.8, 0.0, t);
    AddJunction(w, "E_out_0", false);
    return w;
  };
  // The ego stops first (t = 0) while n0 still crosses the junction: wait.
  WorldSnapshot w = ego_at(0.0);
  w.neighbors = {Car("n0", Via("S_in_0", "N_out_0"), 8.0, 5.0)};
  TrafficRuleResult r = Apply(w);
  EXPECT_TRUE(r.hold);
  EXPECT_EQ(r.queue_position, 0);
  // n3 stops at the east line after the ego.
  w = ego_at(0.5);
  w.neighbors = {Car("n0", Via("S_in_0", "N_out_0"), 14.0, 5.0), Car("n3", "E_in_0", 97.0, 0.0)};
  r = Apply(w);
  EXPECT_TRUE(r.hold);
  EXPECT_EQ(r.queue_position, 0);
  ASSERT_EQ(state_.arrivals.size(), 1u);
  EXPECT_EQ(state_.arrivals[0].id, "n3");
  // n0 has left, but n3 goes out of turn: the ego, first in the queue, defers.
  w = ego_at(1.0);
  w.neighbors = {Car("n0", "N_out_0", 10.0, 6.0), Car("n3", Via("E_in_0", "W_out_0"), 2.0, 3.0)};
  r = Apply(w);
  EXPECT_EQ(r.queue_position, 0);
  EXPECT_TRUE(r.hold);
  EXPECT_FALSE(state_.go);
  // n3 has cleared the junction: the ego goes.
  w = ego_at(3.0);
  w.neighbors = {Car("n3", "W_out_0", 8.0, 6.0)};
  r = Apply(w);
  EXPECT_FALSE(r.must_stop);
  EXPECT_TRUE(state_.go);
}

TEST_F(Rules, FoePathsOfALeftTurn) {
  UseMap(JunctionType::kPriority);
  const ConnectionId left = map_.FindConnection(map_.FindLane("W_in_1"), map_.FindLane("N_out_1"));
  const std::vector<FoePath> foes = FindFoePaths(map_, left);
  bool oncoming_straight = false;
  for (const FoePath& f : foes) {
    EXPECT_NE(map_.lane(f.approach_lane).edge, map_.FindEdge("W_in"));
    if (f.approach_lane == map_.FindLane("E_in_1") &&
        map_.connection(f.connection).to_lane == map_.FindLane("W_out_1")) {
      oncoming_straight = true;
      EXPECT_NEAR(f.conflict_point.y(), 1.6, 1e-6);  // on the oncoming lane's centre line
      EXPECT_GT(f.conflict_s_m, 0.0);
      EXPECT_LT(f.conflict_s_m, 20.0);
    }
  }
  EXPECT_TRUE(oncoming_straight);
  // The right turn W_in_0 -> S_out_0 (a small arc in the south-west corner)
  // crosses nobody; it merges with the north arm's straight N_in_0 -> S_out_0.
  const ConnectionId right = map_.FindConnection(map_.FindLane("W_in_0"), map_.FindLane("S_out_0"));
  const std::vector<FoePath> rf = FindFoePaths(map_, right);
  ASSERT_EQ(rf.size(), 1u);
  EXPECT_TRUE(rf[0].merge);
  EXPECT_EQ(rf[0].approach_lane, map_.FindLane("N_in_0"));
}

TEST_F(Rules, YieldHoldsWhileOncomingTrafficIsNearAndReleasesAfter) {
  UseMap(JunctionType::kPriority);  // W/E left turns are 'm'
  auto at = [&](double s, double v, double t) {
    WorldSnapshot w = Snap("W_in_1", s, v, t);
    AddJunction(w, "N_out_1", true);
    return w;
  };
  const Neighbor oncoming = Car("onc", "E_in_1", 80.0, 12.0);  // ~16 m to its line at 12 m/s
  WorldSnapshot w = at(70.0, 8.0, 0.0);
  w.neighbors = {oncoming};
  TrafficRuleResult r = Apply(w);
  ASSERT_TRUE(r.has_yield);
  EXPECT_FALSE(r.yield.foes.empty());
  auto has = [&](const std::string& l) {
    return std::find(r.yield.foe_lanes.begin(), r.yield.foe_lanes.end(), map_.FindLane(l)) != r.yield.foe_lanes.end();
  };
  EXPECT_TRUE(has("E_in_1"));
  EXPECT_TRUE(has("E_in_0"));
  EXPECT_FALSE(has("W_in_0"));
  // The planner's check: the oncoming car reaches the conflict within the gap.
  bool clear = !FoeArrivesWithin(map_, r.yield, w.neighbors, 4.0);
  EXPECT_FALSE(clear);
  r = Apply(w, clear);
  EXPECT_TRUE(r.must_stop);
  EXPECT_EQ(r.reason, RuleReason::kYield);
  EXPECT_NEAR(r.yield.max_speed_mps, r.v_rule_mps, 1e-12);
  EXPECT_NEAR(r.v_rule_mps, Curve().SpeedWithin(100.0 - 72.0 - 1.0), 1e-9);
  // Stopped at the line, oncoming car inside the junction: hold.
  w = at(96.8, 0.0, 3.0);
  w.neighbors = {Car("onc", Via("E_in_1", "W_out_1"), 6.0, 12.0)};
  clear = !FoeArrivesWithin(map_, r.yield, w.neighbors, 4.0);
  EXPECT_FALSE(clear);
  r = Apply(w, clear);
  EXPECT_TRUE(r.hold);
  EXPECT_DOUBLE_EQ(r.v_rule_mps, 0.0);
  // It has passed (now on W_out) and another car is far away: clear, go.
  w = at(96.8, 0.0, 5.0);
  w.neighbors = {Car("onc", "W_out_1", 20.0, 12.0), Car("far", "E_in_1", 5.0, 10.0)};
  clear = !FoeArrivesWithin(map_, r.yield, w.neighbors, 4.0);
  EXPECT_TRUE(clear);
  r = Apply(w, clear);
  EXPECT_FALSE(r.must_stop);
  EXPECT_TRUE(std::isinf(r.v_rule_mps));
  EXPECT_TRUE(r.yield.committed);  // at the line: cannot stop any more, go
  // A car stopped at the oncoming line does not hold the ego.
  EXPECT_FALSE(FoeArrivesWithin(map_, r.yield, {Car("stopped", "E_in_1", 97.0, 0.0)}, 4.0));
}

// A yielding ego whose front is already past the line (it crept or slid over
// it) is in the junction: no stop point is left there, so it commits and
// clears the junction even with a foe coming (the collision check still
// avoids the foe); it never gets a stop behind its front that pins it inside.
TEST_F(Rules, YieldPastTheLineCommitsInsteadOfStoppingInTheJunction) {
  UseMap(JunctionType::kPriority);  // W/E left turns are 'm'
  WorldSnapshot w = Snap("W_in_1", 99.0, 0.5, 0.0);  // front 1 m past the line
  AddJunction(w, "N_out_1", true);
  ASSERT_LT(w.junction->distance_m, 0.0);
  w.neighbors = {Car("onc", "E_in_1", 80.0, 12.0)};
  TrafficRuleResult r = Apply(w, /*path_clear=*/false);
  ASSERT_TRUE(r.has_yield);
  EXPECT_FALSE(r.must_stop);
  EXPECT_TRUE(r.yield.committed);
  // Short of the line with the same foe: it still stops at the line.
  state_ = TrafficRuleState{};
  WorldSnapshot before = Snap("W_in_1", 96.5, 0.5, 0.0);
  AddJunction(before, "N_out_1", true);
  before.neighbors = w.neighbors;
  r = Apply(before, false);
  EXPECT_TRUE(r.must_stop);
  EXPECT_EQ(r.reason, RuleReason::kYield);
}

// Nobody yields at an unregulated junction, so the ego does: straight across
// with a car coming straight from the left it waits at the line until the
// path is clear. The same approach on the major road of a priority junction
// ("M") yields to nobody.
TEST_F(Rules, UnregulatedJunctionYieldsToEveryFoe) {
  auto approach = [&](JunctionType type, bool clear) {
    UseMap(type);
    state_ = TrafficRuleState{};
    WorldSnapshot w = Snap("W_in_0", 70.0, 8.0, 0.0);
    AddJunction(w, "E_out_0", false);
    w.neighbors = {Car("left", "S_in_0", 80.0, 12.0)};
    return Apply(w, clear);
  };
  TrafficRuleResult r = approach(JunctionType::kUnregulated, false);
  ASSERT_EQ(map_.connection(map_.FindConnection(map_.FindLane("W_in_0"), map_.FindLane("E_out_0"))).state, "M");
  ASSERT_TRUE(r.has_yield);
  EXPECT_FALSE(r.yield.foes.empty());
  EXPECT_TRUE(r.must_stop);
  EXPECT_EQ(r.reason, RuleReason::kYield);
  EXPECT_FALSE(approach(JunctionType::kUnregulated, true).must_stop);
  r = approach(JunctionType::kPriority, false);
  EXPECT_FALSE(r.has_yield);
  EXPECT_FALSE(r.must_stop);
}

TEST_F(Rules, GreenMinorSignalIsAYield) {
  UseMap(JunctionType::kTrafficLight);
  WorldSnapshot w = Snap("W_in_1", 70.0, 8.0, 0.0);
  AddSignal(w, SignalState::kGreenMinor);
  AddJunction(w, "N_out_1", false);
  TrafficRuleResult r = Apply(w, false);
  EXPECT_TRUE(r.has_yield);
  EXPECT_TRUE(r.must_stop);
  r = Apply(w, true);
  EXPECT_FALSE(r.must_stop);
  // Protected green: no yield.
  AddSignal(w, SignalState::kGreenPriority);
  r = Apply(w, false);
  EXPECT_FALSE(r.has_yield);
  EXPECT_FALSE(r.must_stop);
}

TEST_F(Rules, WrongLaneStopsShortWithMergeRoomThenCreepsOnKeepingRoomToMerge) {
  UseMap(JunctionType::kPriority);
  // Route: right turn W -> S, only from W_in_0; the ego is on W_in_1.
  TrafficRuleInputs in;
  in.connection = map_.FindConnection(map_.FindLane("W_in_0"), map_.FindLane("S_out_0"));
  auto apply = [&](const WorldSnapshot& w) { return ApplyTrafficRules(map_, cfg_, w, in, state_); };
  const double len = map_.lane_length(map_.FindLane("W_in_1"));
  // Far: the hold point is more than wrong_lane_activation_m away.
  EXPECT_FALSE(apply(Snap("W_in_1", 10.0, 13.0, 0.0)).must_stop);
  // Within reach: stop wrong_lane_merge_room_m before the end, v' reaches it at tau.
  WorldSnapshot w = Snap("W_in_1", 50.0, 13.0, 1.0);
  TrafficRuleResult r = apply(w);
  const double hold = FrontToLine(w) - cfg_.wrong_lane_merge_room_m - cfg_.stop_margin_m;
  EXPECT_TRUE(r.must_stop);
  EXPECT_FALSE(r.hold);
  EXPECT_EQ(r.reason, RuleReason::kWrongLane);
  EXPECT_NEAR(r.v_rule_mps, Curve().SpeedWithin(hold), 1e-9);
  EXPECT_NEAR(r.stop_distance_m, hold, 1e-9);
  EXPECT_NEAR(r.stop_s_m, 50.0 + 0.5 * kEgoLength + hold, 1e-9);
  EXPECT_EQ(r.stop_lane, map_.FindLane("W_in_1"));
  // At the hold point with nothing else active: creep on, at most at the creep
  // speed, to wrong_lane_min_room_m before the lane end (room to steer across).
  w = Snap("W_in_1", len - cfg_.wrong_lane_merge_room_m - 0.5 * kEgoLength - 1.5, 0.0, 2.0);
  r = apply(w);
  const double line_s = map_.StopLineS(map_.FindLane("W_in_1"));
  EXPECT_EQ(r.reason, RuleReason::kWrongLane);
  EXPECT_TRUE(r.must_stop);
  EXPECT_NEAR(r.v_rule_mps, cfg_.wrong_lane_creep_speed_mps, 1e-9);
  EXPECT_NEAR(r.stop_s_m, line_s - cfg_.wrong_lane_min_room_m - cfg_.stop_margin_m, 1e-9);
  // Closer than that to the lane end: stop where it is (going on loses room).
  TrafficRuleResult near = apply(Snap("W_in_1", line_s - 0.5 * kEgoLength - 5.0, 1.0, 2.5));
  EXPECT_EQ(near.reason, RuleReason::kWrongLane);
  EXPECT_NEAR(near.v_rule_mps, 0.0, 1e-9);
  EXPECT_NEAR(near.stop_s_m, line_s - 5.0, 1e-9);
  // ...but not while a red light holds it: it stays at the hold point.
  AddSignal(w, SignalState::kRed);
  r = apply(w);
  EXPECT_TRUE(r.must_stop);
  EXPECT_EQ(r.reason, RuleReason::kWrongLane);
  EXPECT_LT(r.stop_distance_m, 1.5);  // the hold point, not the creep point 12 m on
  EXPECT_NEAR(r.v_rule_mps, Curve().SpeedWithin(r.stop_distance_m), 1e-9);
  // Near the lane end: the stop point is the lane end, never the junction.
  w = Snap("W_in_1", len - 6.0, 1.0, 3.0);
  r = apply(w);
  EXPECT_TRUE(r.must_stop);
  EXPECT_LE(r.v_rule_mps, Curve().SpeedWithin(FrontToLine(w) - cfg_.stop_margin_m) + 1e-9);
  // On a source lane, or with the rule off: nothing.
  EXPECT_FALSE(apply(Snap("W_in_0", 50.0, 13.0, 4.0)).must_stop);
  cfg_.wrong_lane_rule = false;
  EXPECT_FALSE(apply(Snap("W_in_1", 50.0, 13.0, 5.0)).must_stop);
  EXPECT_STREQ(ToString(RuleReason::kWrongLane), "wrong_lane");
}

// The wrong-lane stop activates at the normal stopping distance from the
// ego's speed when that exceeds wrong_lane_activation_m: at 25 m/s on a
// 300 m approach the hold point 120 m ahead binds (625 / 4 = 156 m), at
// 10 m/s it does not yet (25 m < 60 m).
TEST_F(Rules, WrongLaneActivatesAtTheNormalStoppingDistance) {
  map_ = testing::MakeFourWay(JunctionType::kPriority, 2, 300.0);
  TrafficRuleInputs in;
  in.connection = map_.FindConnection(map_.FindLane("W_in_0"), map_.FindLane("S_out_0"));
  auto apply = [&](const WorldSnapshot& w) { return ApplyTrafficRules(map_, cfg_, w, in, state_); };
  const double len = map_.lane_length(map_.FindLane("W_in_1"));
  // Hold point 120 m ahead of the front.
  const double s = len - cfg_.wrong_lane_merge_room_m - 0.5 * kEgoLength - 120.0 - cfg_.stop_margin_m;
  ASSERT_GT(120.0, cfg_.wrong_lane_activation_m);
  ASSERT_LT(120.0, 25.0 * 25.0 / (2.0 * cfg_.wrong_lane_activation_decel_mps2));
  TrafficRuleResult fast = apply(Snap("W_in_1", s, 25.0, 1.0));
  EXPECT_TRUE(fast.must_stop);
  EXPECT_EQ(fast.reason, RuleReason::kWrongLane);
  EXPECT_NEAR(fast.stop_distance_m, 120.0, 1e-6);
  EXPECT_FALSE(apply(Snap("W_in_1", s, 10.0, 2.0)).must_stop);
}

// Standing at the wrong-lane stop point starts the patience clock; it is
// exhausted after wrong_lane_patience_s, restarts when the ego moves, and
// does not run while the ego stands in a queue short of the point.
TEST_F(Rules, WrongLaneWaitEndsAfterPatience) {
  UseMap(JunctionType::kPriority);
  TrafficRuleInputs in;
  in.connection = map_.FindConnection(map_.FindLane("W_in_0"), map_.FindLane("S_out_0"));
  auto apply = [&](const WorldSnapshot& w) { return ApplyTrafficRules(map_, cfg_, w, in, state_); };
  const double line_s = map_.StopLineS(map_.FindLane("W_in_1"));
  // Front at the creep's end: wrong_lane_min_room_m + stop margin before the line.
  const double at_stop = line_s - cfg_.wrong_lane_min_room_m - cfg_.stop_margin_m - 0.5 * kEgoLength;
  const double p = cfg_.wrong_lane_patience_s;
  apply(Snap("W_in_1", at_stop, 0.0, 100.0));
  EXPECT_FALSE(WrongLaneWaitExhausted(cfg_, state_, 100.0));
  apply(Snap("W_in_1", at_stop, 0.0, 100.0 + 0.5 * p));
  EXPECT_FALSE(WrongLaneWaitExhausted(cfg_, state_, 100.0 + 0.5 * p));
  apply(Snap("W_in_1", at_stop, 0.0, 100.0 + p));
  EXPECT_TRUE(WrongLaneWaitExhausted(cfg_, state_, 100.0 + p));
  // Moving: the clock stops and starts afresh.
  apply(Snap("W_in_1", at_stop, 1.0, 100.0 + p + 1.0));
  EXPECT_FALSE(WrongLaneWaitExhausted(cfg_, state_, 100.0 + p + 1.0));
  apply(Snap("W_in_1", at_stop, 0.0, 200.0));
  EXPECT_FALSE(WrongLaneWaitExhausted(cfg_, state_, 200.0 + 0.5 * p));
  // Standing in a queue 30 m short of the hold point: no clock.
  TrafficRuleState queue;
  const double short_s = line_s - cfg_.wrong_lane_merge_room_m - cfg_.stop_margin_m - 0.5 * kEgoLength - 30.0;
  ApplyTrafficRules(map_, cfg_, Snap("W_in_1", short_s, 0.0, 300.0), in, queue);
  ApplyTrafficRules(map_, cfg_, Snap("W_in_1", short_s, 0.0, 300.0 + 2.0 * p), in, queue);
  EXPECT_FALSE(WrongLaneWaitExhausted(cfg_, queue, 300.0 + 2.0 * p));
}

// Two lanes to cross (a left turn from lane 2, the ego on lane 0): each lane
// after the first needs its own merge room, so the hold point and the creep's
// end lie one merge room earlier; the least room to leave the lane grows alike.
TEST_F(Rules, WrongLaneTwoLanesAwayStopsOneMergeRoomEarlier) {
  map_ = testing::MakeFourWay(JunctionType::kPriority, 3);
  TrafficRuleInputs in;
  in.connection = map_.FindConnection(map_.FindLane("W_in_2"), map_.FindLane("N_out_2"));
  ASSERT_NE(in.connection, kNone);
  EXPECT_EQ(LanesToCross(map_, map_.FindLane("W_in_0"), in.connection), 2);
  EXPECT_EQ(LanesToCross(map_, map_.FindLane("W_in_1"), in.connection), 1);
  EXPECT_EQ(LanesToCross(map_, map_.FindLane("W_in_2"), in.connection), 0);
  EXPECT_DOUBLE_EQ(LeastRoomToLeaveWrongLane(cfg_, 1), cfg_.wrong_lane_min_room_m);
  EXPECT_DOUBLE_EQ(LeastRoomToLeaveWrongLane(cfg_, 2), cfg_.wrong_lane_min_room_m + cfg_.wrong_lane_merge_room_m);
  auto apply = [&](const WorldSnapshot& w) { return ApplyTrafficRules(map_, cfg_, w, in, state_); };
  WorldSnapshot w = Snap("W_in_0", 30.0, 13.0, 1.0);
  TrafficRuleResult r = apply(w);
  const double hold = FrontToLine(w) - 2.0 * cfg_.wrong_lane_merge_room_m - cfg_.stop_margin_m;
  EXPECT_EQ(r.reason, RuleReason::kWrongLane);
  EXPECT_NEAR(r.stop_distance_m, hold, 1e-9);
  // At the hold point: creep on to the least room to leave it.
  const double len = map_.lane_length(map_.FindLane("W_in_0"));
  w = Snap("W_in_0", len - 2.0 * cfg_.wrong_lane_merge_room_m - 0.5 * kEgoLength - 1.5, 0.0, 2.0);
  r = apply(w);
  EXPECT_NEAR(r.v_rule_mps, cfg_.wrong_lane_creep_speed_mps, 1e-9);
  EXPECT_NEAR(r.stop_s_m, map_.StopLineS(map_.FindLane("W_in_0")) - LeastRoomToLeaveWrongLane(cfg_, 2) - cfg_.stop_margin_m,
              1e-9);
}

TEST_F(Rules, WrongLaneStopIsLeftAtTheSpeedOfTheTrafficMergedInto) {
  UseMap(JunctionType::kPriority);
  TrafficRuleInputs in;
  in.connection = map_.FindConnection(map_.FindLane("W_in_0"), map_.FindLane("S_out_0"));
  WorldSnapshot w = Snap("W_in_1", 50.0, 13.0, 1.0);
  TrafficRuleResult r = ApplyTrafficRules(map_, cfg_, w, in, state_);
  const StopPoint* stop = Arbitrate(r.stops);
  ASSERT_NE(stop, nullptr);
  EXPECT_EQ(stop->release, StopRelease::kLaneChange);  // behaviour keeps lane changes open
  EXPECT_DOUBLE_EQ(stop->leave_speed_mps, cfg_.wrong_lane_creep_speed_mps);  // nobody to match
  EXPECT_GT(stop->wall_s_m, stop->s_m);  // the wall at the lane end keeps the merge room
  // A queue in the source lane at 5.5 m/s: a merge may match it.
  w.neighbors = {Car("q", "W_in_0", 45.0, 5.5), Car("same", "W_in_1", 80.0, 9.0)};
  r = ApplyTrafficRules(map_, cfg_, w, in, state_);
  EXPECT_DOUBLE_EQ(Arbitrate(r.stops)->leave_speed_mps, 5.5);
}

TEST_F(Rules, RejectsBadInput) {
  UseMap(JunctionType::kTrafficLight);
  WorldSnapshot w = Snap("W_in_0", 50.0, 10.0, 0.0);
  grid_.horizon_s = 0.0;
  EXPECT_THROW(Apply(w), std::invalid_argument);
  grid_.horizon_s = 3.0;
  w.ego.speed_mps = std::nan("");
  EXPECT_THROW(Apply(w), std::invalid_argument);
}

}  // namespace
}  // namespace autonovi
