// Right of way from the junction's logic on hand-made four-way junctions
// (priority, right-before-left, signal with permissive turns, stop sign) and
// the gap acceptance on the foes' arrival times.
#include "controller/right_of_way.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "controller/traffic_rules.h"
#include "tests/controller/test_maps.h"

namespace autonovi {
namespace {

constexpr double kEgoLength = 4.0;

std::string ArmOf(const RoadMap& map, ConnectionId c) {
  return map.edge(map.lane(map.connection(c).from_lane).edge).id.substr(0, 1);
}
Vec2 DirectionIn(const RoadMap& map, ConnectionId c) {
  const LaneId l = map.connection(c).from_lane;
  return HeadingVector(map.HeadingOnLane(l, map.lane_length(l)));
}
bool Major(const std::string& arm) { return arm == "W" || arm == "E"; }

// Priority: the minor road (S, N) yields to the major one (W, E); on the same
// road a left turn yields to the oncoming traffic.
bool PriorityYields(const RoadMap& map, ConnectionId ego, ConnectionId foe) {
  const bool me = Major(ArmOf(map, ego)), mf = Major(ArmOf(map, foe));
  if (me != mf) return mf;
  return map.connection(ego).dir == TurnDirection::kLeft && map.connection(foe).dir != TurnDirection::kLeft;
}
// Right before left: yield to the foe approaching from the right.
bool RightBeforeLeftYields(const RoadMap& map, ConnectionId ego, ConnectionId foe) {
  return Cross(DirectionIn(map, ego), DirectionIn(map, foe)) > 0.5;
}

class RightOfWay : public ::testing::Test {
 protected:
  void UseMap(JunctionType type, bool (*rule)(const RoadMap&, ConnectionId, ConnectionId)) {
    map_ = testing::MakeFourWay(type);
    testing::AddJunctionLogic(&map_, "C", [&](ConnectionId a, ConnectionId b) { return rule(map_, a, b); });
  }
  ConnectionId Con(const std::string& from, const std::string& to) const {
    return map_.FindConnection(map_.FindLane(from), map_.FindLane(to));
  }
  WorldSnapshot Snap(const std::string& lane, double s_m, double speed_mps, double t_s) const {
    WorldSnapshot w;
    w.time_s = t_s;
    w.ego.lane = map_.FindLane(lane);
    w.ego.lane_s_m = s_m;
    w.ego.speed_mps = speed_mps;
    w.ego.box = OrientedBox{map_.PointOnLane(w.ego.lane, s_m), map_.HeadingOnLane(w.ego.lane, s_m), kEgoLength, 1.8};
    return w;
  }
  void AddJunction(WorldSnapshot& w, const std::string& to_lane) const {
    JunctionAhead j;
    j.junction = map_.FindJunction("C");
    j.sumo_id = "C";
    j.type = map_.junction(j.junction).type;
    j.distance_m = map_.lane_length(w.ego.lane) - (w.ego.lane_s_m + 0.5 * kEgoLength);
    j.approach_lane = w.ego.lane;
    j.connection = map_.FindConnection(w.ego.lane, map_.FindLane(to_lane));
    w.junction = j;
  }
  Neighbor Car(const std::string& id, const std::string& lane, double s_m, double speed_mps) const {
    Neighbor n;
    n.id = id;
    n.lane = map_.FindLane(lane);
    n.lane_s_m = s_m;
    n.speed_mps = speed_mps;
    n.box = OrientedBox{map_.PointOnLane(n.lane, s_m), map_.HeadingOnLane(n.lane, s_m), 4.5, 1.8};
    n.velocity = HeadingVector(n.box.heading_rad) * speed_mps;
    return n;
  }
  TrafficRuleResult Apply(const WorldSnapshot& w, bool path_clear = false) {
    TrafficRuleInputs in;
    in.path_clear = path_clear;
    return ApplyTrafficRules(map_, cfg_, w, in, state_);
  }
  RoadMap map_;
  TrafficRuleConfig cfg_;
  TrafficRuleState state_;
};

TEST_F(RightOfWay, PriorityMinorRoadYieldsToTheMajorRoadOnly) {
  UseMap(JunctionType::kPriority, PriorityYields);
  const ConnectionId minor = Con("S_in_0", "N_out_0");
  ASSERT_TRUE(HasJunctionLogic(map_, minor));
  const std::vector<FoePath> foes = YieldFoes(map_, minor);
  ASSERT_FALSE(foes.empty());
  for (const FoePath& f : foes) EXPECT_TRUE(Major(ArmOf(map_, f.connection))) << ArmOf(map_, f.connection);
  // The major road's straight has no one to yield to: no yield request, no stop.
  EXPECT_TRUE(map_.MustYieldTo(Con("W_in_0", "E_out_0")).empty());
  WorldSnapshot w = Snap("W_in_0", 60.0, 10.0, 0.0);
  AddJunction(w, "E_out_0");
  const TrafficRuleResult r = Apply(w);
  EXPECT_FALSE(r.has_yield);
  EXPECT_FALSE(r.must_stop);
}

TEST_F(RightOfWay, PriorityLeftTurnYieldsToOncomingTraffic) {
  UseMap(JunctionType::kPriority, PriorityYields);
  WorldSnapshot w = Snap("W_in_1", 60.0, 10.0, 0.0);
  AddJunction(w, "N_out_1");
  const TrafficRuleResult r = Apply(w);
  ASSERT_TRUE(r.has_yield);
  for (const FoePath& f : r.yield.foes) EXPECT_EQ(ArmOf(map_, f.connection), "E");
  EXPECT_TRUE(r.must_stop);  // not yet clear: the stop at the line
  EXPECT_EQ(r.reason, RuleReason::kYield);
}

TEST_F(RightOfWay, RightBeforeLeftYieldsToTheRightOnly) {
  UseMap(JunctionType::kRightBeforeLeft, RightBeforeLeftYields);
  WorldSnapshot w = Snap("W_in_0", 60.0, 10.0, 0.0);
  AddJunction(w, "E_out_0");
  const TrafficRuleResult r = Apply(w);
  ASSERT_TRUE(r.has_yield);
  ASSERT_FALSE(r.yield.foes.empty());
  for (const FoePath& f : r.yield.foes) EXPECT_EQ(ArmOf(map_, f.connection), "S");
  // Traffic from the left (N) is no foe to yield to: the gap is accepted with
  // it close, and refused with a car from the right at the same distance.
  EgoAtJunction ego{r.yield.ego_line_distance_m, 10.0, kEgoLength};
  EXPECT_TRUE(GapAccepted(map_, cfg_.gap, r.yield, {Car("left", "N_in_0", 90.0, 8.0)}, ego));
  EXPECT_FALSE(GapAccepted(map_, cfg_.gap, r.yield, {Car("right", "S_in_0", 90.0, 8.0)}, ego));
}

TEST_F(RightOfWay, SignalMajorGreenIsOpenMinorGreenYields) {
  UseMap(JunctionType::kTrafficLight, PriorityYields);
  WorldSnapshot w = Snap("W_in_1", 60.0, 10.0, 0.0);
  AddJunction(w, "N_out_1");
  const double line = map_.lane_length(w.ego.lane) - (60.0 + 0.5 * kEgoLength);
  w.signal = SignalAhead{"C", 0, SignalState::kGreenPriority, 5.0, line, w.ego.lane, ""};
  TrafficRuleResult r = Apply(w);
  EXPECT_FALSE(r.has_yield);  // 'G': the link has priority
  EXPECT_FALSE(r.must_stop);
  w.signal->state = SignalState::kGreenMinor;
  r = Apply(w);
  ASSERT_TRUE(r.has_yield);  // 'g': yields to the foes its logic names
  for (const FoePath& f : r.yield.foes) EXPECT_EQ(ArmOf(map_, f.connection), "E");
  EXPECT_TRUE(r.must_stop);
}

// A minor-green left turn yields to oncoming traffic, which at a signal may
// face red (a protected phase ending, or a program giving 'g' against red):
// a foe that can stop for its red at 3 m/s^2 does not come, one that cannot
// (too close and fast) still does, and a red ending before the ego clears
// protects nothing.
TEST_F(RightOfWay, AFoeThatStopsForItsRedLeavesTheGapOpen) {
  UseMap(JunctionType::kTrafficLight, PriorityYields);
  WorldSnapshot w = Snap("W_in_1", 60.0, 0.0, 0.0);
  AddJunction(w, "N_out_1");
  const double line = map_.lane_length(w.ego.lane) - (60.0 + 0.5 * kEgoLength);
  const ConnectionId oncoming = Con("E_in_0", "W_out_0");
  std::string lights(map_.connections().size(), 'r');
  lights[static_cast<size_t>(map_.connection(Con("W_in_1", "N_out_1")).link_index)] = 'g';
  w.signal = SignalAhead{"C", map_.connection(Con("W_in_1", "N_out_1")).link_index, SignalState::kGreenMinor,
                         30.0, line, w.ego.lane, lights};
  const TrafficRuleResult r = Apply(w);
  ASSERT_TRUE(r.has_yield);
  const FoePath* f = nullptr;
  for (const FoePath& p : r.yield.foes) {
    if (p.connection == oncoming) f = &p;
  }
  ASSERT_NE(f, nullptr);
  EXPECT_DOUBLE_EQ(f->closed_for_s, 30.0);
  EXPECT_DOUBLE_EQ(ClosedFor(map_, oncoming, *w.signal), 30.0);
  const EgoAtJunction ego{r.yield.ego_line_distance_m, 0.0, kEgoLength};
  const double len = map_.lane_length(map_.FindLane("E_in_0"));
  // 30 m before its line at 12 m/s: stops within 24 m at 3 m/s^2.
  const Neighbor stops = Car("stops", "E_in_0", len - 30.0 - 2.25, 12.0);
  EXPECT_TRUE(GapAccepted(map_, cfg_.gap, r.yield, {stops}, ego));
  // 15 m before it at 12 m/s: needs 4.8 m/s^2, so it is taken to run the red.
  const Neighbor runs = Car("runs", "E_in_0", len - 15.0 - 2.25, 12.0);
  EXPECT_FALSE(GapAccepted(map_, cfg_.gap, r.yield, {runs}, ego));
  // The same foe that stops, but the red ends in 1 s: it comes on green.
  YieldRequest short_red = r.yield;
  for (FoePath& p : short_red.foes) p.closed_for_s = std::min(p.closed_for_s, 1.0);
  EXPECT_FALSE(GapAccepted(map_, cfg_.gap, short_red, {stops}, ego));
  // Open (green) for the foe: the ego yields as before.
  lights[static_cast<size_t>(map_.connection(oncoming).link_index)] = 'G';
  w.signal->program_state = lights;
  EXPECT_DOUBLE_EQ(ClosedFor(map_, oncoming, *w.signal), 0.0);
}

TEST_F(RightOfWay, StopSignWaitsForAGapInTheMajorRoad) {
  UseMap(JunctionType::kPriorityStop, PriorityYields);
  WorldSnapshot w = Snap("S_in_0", 100.0 - 0.5 * kEgoLength - 1.2, 0.0, 10.0);
  AddJunction(w, "N_out_0");
  TrafficRuleResult r = Apply(w, false);
  ASSERT_TRUE(r.has_yield);
  EXPECT_TRUE(r.hold);
  for (const FoePath& f : r.yield.foes) EXPECT_TRUE(Major(ArmOf(map_, f.connection)));
  EgoAtJunction ego{r.yield.ego_line_distance_m, 0.0, kEgoLength};
  EXPECT_FALSE(GapAccepted(map_, cfg_.gap, r.yield, {Car("major", "W_in_0", 80.0, 13.0)}, ego));
  EXPECT_TRUE(GapAccepted(map_, cfg_.gap, r.yield, {Car("major", "W_in_0", 5.0, 13.0)}, ego));
}

TEST(GapAcceptance, TimeToClearIsTheStartFromRest) {
  GapAcceptanceConfig cfg;
  // From rest: d = a t^2 / 2.
  const EgoAtJunction ego{2.0, 0.0, 4.0};
  EXPECT_NEAR(TimeToClear(cfg, ego, 10.0, 3.2), std::sqrt(2.0 * (2.0 + 10.0 + 4.0 + 1.6) / cfg.ego_accel_mps2), 1e-9);
  // Moving: faster.
  const EgoAtJunction moving{2.0, 8.0, 4.0};
  EXPECT_LT(TimeToClear(cfg, moving, 10.0, 3.2), TimeToClear(cfg, ego, 10.0, 3.2));
}

// The ego is not credited with an approach speed it will shed for the turn:
// it covers d_e no faster than its through speed v_j.
TEST(GapAcceptance, TimeToClearHoldsTheThroughSpeed) {
  GapAcceptanceConfig cfg;
  const double d = 2.0 + 10.0 + 4.0 + 1.6;
  // At 17 m/s, through at 7 m/s: d / 7, not the ~1 s of keeping 17 m/s.
  EgoAtJunction fast{2.0, 17.0, 4.0};
  const double unbounded = TimeToClear(cfg, fast, 10.0, 3.2);
  fast.through_speed_mps = 7.0;
  EXPECT_NEAR(TimeToClear(cfg, fast, 10.0, 3.2), d / 7.0, 1e-9);
  EXPECT_GT(TimeToClear(cfg, fast, 10.0, 3.2), 2.0 * unbounded);
  // From rest, through at 5 m/s: accelerate to 5 m/s (6.25 m at 2 m/s^2), then hold it.
  EgoAtJunction rest{2.0, 0.0, 4.0};
  rest.through_speed_mps = 5.0;
  const double d_up = 25.0 / (2.0 * cfg.ego_accel_mps2);
  EXPECT_NEAR(TimeToClear(cfg, rest, 10.0, 3.2), 5.0 / cfg.ego_accel_mps2 + (d - d_up) / 5.0, 1e-9);
  // A bound above the speed reached in d_e changes nothing.
  rest.through_speed_mps = 50.0;
  EXPECT_NEAR(TimeToClear(cfg, rest, 10.0, 3.2), std::sqrt(2.0 * d / cfg.ego_accel_mps2), 1e-9);
}

// v_j: the internal lane's limit on a straight, the curve speed sqrt(a_lat r)
// where the turn's radius binds (it scales with sqrt(a_lat)).
TEST_F(RightOfWay, ThroughSpeedIsTheLimitOrTheCurveSpeed) {
  UseMap(JunctionType::kPriority, PriorityYields);
  const ConnectionId straight = Con("W_in_0", "E_out_0");
  EXPECT_DOUBLE_EQ(ThroughSpeed(map_, straight, 4.0), map_.lane(map_.connection(straight).via_lane).speed_limit_mps);
  const ConnectionId left = Con("W_in_1", "N_out_1");
  const double limit = map_.lane(map_.connection(left).via_lane).speed_limit_mps;
  const double v1 = ThroughSpeed(map_, left, 0.5);
  EXPECT_LT(v1, 0.5 * limit);
  EXPECT_NEAR(ThroughSpeed(map_, left, 2.0), std::min(limit, 2.0 * v1), 1e-9);
  EXPECT_DOUBLE_EQ(ThroughSpeed(map_, left, 1000.0), limit);
}

TEST_F(RightOfWay, GapIsTheClearingTimePlusTheReactionTime) {
  UseMap(JunctionType::kRightBeforeLeft, RightBeforeLeftYields);
  WorldSnapshot w = Snap("W_in_0", 100.0 - 0.5 * kEgoLength - 1.0, 0.0, 0.0);
  AddJunction(w, "E_out_0");
  const TrafficRuleResult r = Apply(w);
  ASSERT_TRUE(r.has_yield);
  const EgoAtJunction ego{r.yield.ego_line_distance_m, 0.0, kEgoLength};
  // The nearest conflict with the foe from the right (S_in_0 -> N_out_0).
  const FoePath* f = nullptr;
  for (const FoePath& p : r.yield.foes) {
    if (map_.connection(p.connection).from_lane == map_.FindLane("S_in_0") &&
        map_.connection(p.connection).to_lane == map_.FindLane("N_out_0"))
      f = &p;
  }
  ASSERT_NE(f, nullptr);
  YieldRequest one = r.yield;
  one.foes = {*f};
  const double t_need =
      TimeToClear(cfg_.gap, ego, f->ego_conflict_s_m, map_.lane(f->via.front()).width_m) + cfg_.gap.reaction_time_s;
  const double v = 10.0;
  const double len = map_.lane_length(map_.FindLane("S_in_0"));
  auto foe_arriving_in = [&](double t) {  // front at distance v t from the conflict point
    const double s_front = len + f->conflict_s_m - v * t;
    return Car("foe", "S_in_0", s_front - 2.25, v);
  };
  EXPECT_TRUE(GapAccepted(map_, cfg_.gap, one, {foe_arriving_in(t_need + 0.3)}, ego));
  GapRefusal why;
  EXPECT_FALSE(GapAccepted(map_, cfg_.gap, one, {foe_arriving_in(t_need - 0.3)}, ego, &why));
  // The refusal names the foe, its arrival and the gap it had to leave.
  EXPECT_EQ(why.neighbor, "foe");
  EXPECT_EQ(why.foe_lane, f->via.front());
  EXPECT_NEAR(why.arrival_s, t_need - 0.3, 1e-6);
  EXPECT_NEAR(why.needed_s, t_need, 1e-9);
  // A foe in the conflict area now: no gap.
  Neighbor inside = Car("in", map_.lane(f->via.front()).id, f->conflict_s_m - 1.0, 0.0);
  EXPECT_FALSE(GapAccepted(map_, cfg_.gap, one, {inside}, ego, &why));
  EXPECT_EQ(why.neighbor, "in");
  EXPECT_LT(why.arrival_s, 0.0);
}

}  // namespace
}  // namespace autonovi
