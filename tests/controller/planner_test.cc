// Behavioural tests of the planning update on hand-built snapshots, closed
// loop: each step the planner's command drives the ego through q
// (EvolveToward) and the neighbours move by their own simple models.
#include "controller/planner.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "tests/controller/planner_fixtures.h"

namespace autonovi {
namespace {

using testing::MakeEgo;
using testing::MakeNeighbor;
using testing::MakeStraightRoad;
using testing::TestProfile;

struct Sim {
  RoadMap map;
  dynamics::DynamicsProfile profile = TestProfile();
  std::unique_ptr<Planner> planner;
  PlannerState state;
  WorldSnapshot snap;
  dynamics::KinematicState ego;
  PlanResult last;
  double min_gap_m = 1e9;  // smallest ego-neighbour box distance seen

  explicit Sim(RoadMap m, PlannerConfig cfg = {}) : map(std::move(m)) {
    planner = std::make_unique<Planner>(map, profile, cfg);
  }
  OrientedBox EgoBox() const {
    return OrientedBox{Vec2(ego.x_m, ego.y_m), ego.heading_rad, profile.length_m, profile.width_m};
  }
  void SyncEgo() {
    snap.ego.box = EgoBox();
    snap.ego.speed_mps = ego.speed_mps;
    const auto lp = map.LaneAt(Vec2(ego.x_m, ego.y_m), ego.heading_rad);
    snap.ego.lane = lp ? lp->lane : kNone;
    snap.ego.lane_s_m = lp ? lp->s_m : 0.0;
  }
  // One 0.1 s step: plan, move the ego, move the neighbours (constant velocity).
  void Step() {
    SyncEgo();
    last = planner->Plan(snap, ego, state, false);
    for (int k = 0; k < 2; ++k)
      ego = dynamics::EvolveToward(ego, last.target_speed_mps, last.target_steer_rad, 0.05, profile);
    snap.time_s += 0.1;
    for (Neighbor& n : snap.neighbors) {
      n.box.center += 0.1 * n.velocity;
      if (n.lane != kNone) n.lane_s_m = map.Project(n.lane, n.box.center).s_m;
    }
    for (const Neighbor& n : snap.neighbors) min_gap_m = std::min(min_gap_m, BoxDistance(EgoBox(), n.box));
  }
};

Neighbor StoppedCar(const RoadMap& map, const std::string& id, const std::string& lane, double x) {
  const LaneId l = map.FindLane(lane);
  return MakeNeighbor(id, NeighborType::kVehicle, Vec2(x, map.PointOnLane(l, x).y()), 0.0, 0.0, 4.5,
                      1.8, l);
}

TEST(Planner, StoppedCarAheadFreeNextLaneChangesLane) {
  Sim sim(MakeStraightRoad(2, 400.0, 13.89));
  sim.ego = MakeEgo(20.0, 1.6, 0.0, 10.0);
  sim.snap.neighbors.push_back(StoppedCar(sim.map, "stopped", "in_0", 80.0));
  bool changed = false;
  for (int i = 0; i < 150; ++i) {
    sim.Step();
    changed |= sim.ego.y_m > 3.2;
  }
  EXPECT_GT(sim.min_gap_m, 0.0);  // never touched it
  EXPECT_TRUE(changed);          // went around in the free lane ...
  EXPECT_GT(sim.ego.x_m, 90.0);  // ... and past the stopped car
}

TEST(Planner, StoppedCarAheadBlockedNextLaneBrakesInLane) {
  Sim sim(MakeStraightRoad(2, 400.0, 13.89));
  sim.ego = MakeEgo(20.0, 1.6, 0.0, 10.0);
  sim.snap.neighbors.push_back(StoppedCar(sim.map, "stopped", "in_0", 80.0));
  for (int k = 0; k < 14; ++k)  // a queue in the left lane from x = 20 to 124
    sim.snap.neighbors.push_back(StoppedCar(sim.map, "q" + std::to_string(k), "in_1", 20.0 + 8.0 * k));
  double max_y = 0.0;
  for (int i = 0; i < 150; ++i) {
    sim.Step();
    max_y = std::max(max_y, sim.ego.y_m);
  }
  EXPECT_GT(sim.min_gap_m, 0.0);
  EXPECT_LT(max_y, 3.2);                    // stayed in its lane
  EXPECT_LT(sim.ego.speed_mps, 0.3);        // stopped ...
  EXPECT_LT(sim.ego.x_m + 0.5 * sim.profile.length_m, 80.0 - 2.25);  // ... behind the car
}

TEST(Planner, PedestrianSteppingIntoTheLaneStopsShort) {
  Sim sim(MakeStraightRoad(1, 400.0, 13.89));
  sim.ego = MakeEgo(20.0, 1.6, 0.0, 10.0);
  // Steps off the curb side at 1.2 m/s and stops in the middle of the lane.
  sim.snap.neighbors.push_back(
      MakeNeighbor("ped", NeighborType::kPedestrian, Vec2(60.0, -1.5), kPi / 2, 1.2, 0.5, 0.5));
  for (int i = 0; i < 120; ++i) {
    sim.Step();
    Neighbor& ped = sim.snap.neighbors[0];
    if (ped.box.center.y() >= 1.6) {
      ped.velocity = Vec2::Zero();
      ped.speed_mps = 0.0;
    }
    if (ped.box.center.y() > 0.0) {  // while the pedestrian is in the lane
      ASSERT_LT(sim.ego.x_m + 0.5 * sim.profile.length_m, 60.0 - 0.25) << "step " << i;
    }
  }
  EXPECT_GT(sim.min_gap_m, 0.5);
  EXPECT_LT(sim.ego.speed_mps, 0.3);  // stopped short of them
}

TEST(Planner, JaywalkerIsYieldedToUntilHeHasLeftTheLane) {
  // Lane in_0 spans y in [0, 3.2]; he crosses it at 1.4 m/s from y = -1.
  Sim sim(MakeStraightRoad(1, 400.0, 13.89));
  sim.ego = MakeEgo(20.0, 1.6, 0.0, 12.0);
  sim.snap.neighbors.push_back(
      MakeNeighbor("jay", NeighborType::kPedestrian, Vec2(70.0, -1.0), kPi / 2, 1.4, 0.3, 0.5));
  bool stopped = false, went = false;
  double y_at_go = -1e9;
  for (int i = 0; i < 200 && !went; ++i) {
    sim.Step();
    if (sim.last.rule == RuleReason::kPedestrian) {
      EXPECT_LE(sim.ego.x_m + 0.5 * sim.profile.length_m, 70.0 - 0.25 - 2.0) << "step " << i;
    }
    if (sim.ego.speed_mps < 0.3) stopped = true;
    if (stopped && sim.ego.speed_mps > 1.0) {
      went = true;
      y_at_go = sim.snap.neighbors[0].box.center.y();
    }
  }
  EXPECT_TRUE(stopped) << "never stopped for the jaywalker";
  EXPECT_TRUE(went) << "never moved off again";
  EXPECT_GT(y_at_go, 3.2) << "moved off with him still in the lane";
  EXPECT_GE(sim.min_gap_m, 2.0);
}

TEST(Planner, RedLightStopsBeforeTheLineGreenMovesOff) {
  Sim sim(MakeStraightRoad(1, 200.0, 13.89));
  sim.ego = MakeEgo(100.0, 1.6, 0.0, 12.0);
  const LaneId lane = sim.map.FindLane("in_0");
  auto set_signal = [&](SignalState st) {
    SignalAhead s;
    s.tls_id = "J";
    s.link_index = 0;
    s.state = st;
    s.lane = lane;
    s.distance_m = 200.0 - (sim.ego.x_m + 0.5 * sim.profile.length_m);
    sim.snap.signal = s;
  };
  for (int i = 0; i < 200; ++i) {
    set_signal(SignalState::kRed);
    sim.Step();
    ASSERT_LT(sim.ego.x_m + 0.5 * sim.profile.length_m, 200.0) << "crossed the line at step " << i;
  }
  EXPECT_LT(sim.ego.speed_mps, 0.2);
  EXPECT_GT(sim.ego.x_m + 0.5 * sim.profile.length_m, 190.0);  // stopped close to the line
  for (int i = 0; i < 50; ++i) {
    set_signal(SignalState::kGreenPriority);
    sim.Step();
  }
  EXPECT_GT(sim.ego.speed_mps, 2.0);
}

// A stop is made on the braking curve (stop_point.h): the ego keeps its speed
// until the curve asks it to brake, brakes at about b and stands at the line
// within about v / b. The paper's d / tau cap took tau ln(v / 0.1), 14 s
// from 12 m/s, for the same stop, and the last 2 m alone about 10 s.
TEST(Planner, RedLightStopIsMadeOnTheBrakingCurveNotByCreeping) {
  Sim sim(MakeStraightRoad(1, 300.0, 13.89));
  sim.ego = MakeEgo(140.0, 1.6, 0.0, 12.0);
  const LaneId lane = sim.map.FindLane("in_0");
  int braking = -1, stopped = -1;
  for (int i = 0; i < 250 && stopped < 0; ++i) {
    SignalAhead s;
    s.tls_id = "J";
    s.lane = lane;
    s.state = SignalState::kRed;
    s.distance_m = 300.0 - (sim.ego.x_m + 0.5 * sim.profile.length_m);
    sim.snap.signal = s;
    const double v = sim.ego.speed_mps;
    sim.Step();
    ASSERT_LT(sim.ego.x_m + 0.5 * sim.profile.length_m, 300.0) << "crossed the line at step " << i;
    if (braking < 0 && sim.ego.speed_mps < v - 0.05) braking = i;
    if (sim.ego.speed_mps < 0.1) stopped = i;
  }
  ASSERT_GE(braking, 0);
  ASSERT_GE(stopped, 0) << "no full stop in 25 s";
  const double brake_s = 0.1 * (stopped - braking);
  EXPECT_LT(brake_s, 13.89 / 2.5 + 1.5);  // at most v / b from the top speed, plus the last metres
  // At rest just short of the line: the stop margin (1 m), the collision
  // check's clearance from the virtual wall and the planner's slack.
  EXPECT_GT(sim.ego.x_m + 0.5 * sim.profile.length_m, 300.0 - 1.6);
}

// Standing at the end of a wrong lane with less road left than it takes to
// steer out of it (traffic_rules.h, wrong_lane_min_room_m): the lane change
// can no longer release the wrong-lane stop, so the ego drives on through its
// own lane's connection and re-routes (it would otherwise stand for ever).
TEST(Planner, StandingAtTheEndOfAWrongLaneDrivesOnThroughItsOwnLane) {
  Sim sim(testing::MakeFourWay(JunctionType::kPriority, 2, 100.0, 13.89, /*turnarounds=*/true));
  const double room = 0.5 * PlannerConfig{}.rules.wrong_lane_min_room_m;
  sim.ego = MakeEgo(-10.0 - room - 0.5 * sim.profile.length_m, -4.8, 0.0, 0.0);
  sim.SyncEgo();
  ASSERT_EQ(sim.snap.ego.lane, sim.map.FindLane("W_in_0"));
  ASSERT_TRUE(sim.planner->SetGoal(sim.snap, RouteGoal::AtEdge(sim.map.FindEdge("N_out")), sim.state));
  const LaneId w_in_0 = sim.map.FindLane("W_in_0");
  for (int i = 0; i < 100 && sim.snap.ego.lane == w_in_0; ++i) {
    sim.Step();
    ASSERT_NE(sim.last.rule, RuleReason::kWrongLane) << "step " << i;
    ASSERT_LT(std::abs(sim.ego.y_m + 4.8), 0.5) << "step " << i;  // stays in its lane
    sim.SyncEgo();
  }
  EXPECT_EQ(sim.state.route.replans, 1);
  EXPECT_GT(sim.ego.x_m, -10.0);  // into the junction through W_in_0's own connection
  // With room enough to steer out, the same lane keeps the wrong-lane stop.
  Sim far(testing::MakeFourWay(JunctionType::kPriority, 2, 100.0, 13.89, /*turnarounds=*/true));
  far.ego = MakeEgo(-10.0 - 3.0 * room - 0.5 * far.profile.length_m, -4.8, 0.0, 0.0);
  far.SyncEgo();
  ASSERT_TRUE(far.planner->SetGoal(far.snap, RouteGoal::AtEdge(far.map.FindEdge("N_out")), far.state));
  far.Step();
  EXPECT_EQ(far.last.rule, RuleReason::kWrongLane);
  EXPECT_EQ(far.state.route.replans, 0);
}

// A yield is released by the guiding path, probed at the speed the ego will
// drive it (planner.h, "Path clear"), not at the stop's own braking curve:
// there the guide runs into the stop's wall, so the path never came clear
// while the stop bound and an ego that met the yield's cap 30 m before an
// empty minor junction came to a full stop at the line (it crept the last
// metres for seconds, as at a roundabout exit in the corpus).
TEST(Planner, AnEmptyMinorJunctionIsCrossedWithoutStopping) {
  Sim sim(testing::MakeFourWay(JunctionType::kPriority, 2, 100.0, 13.89, /*turnarounds=*/true));
  const RoadMap& map = sim.map;
  const LaneId s_in = map.FindLane("S_in_0");
  sim.ego = MakeEgo(4.8, -40.0 - 0.5 * sim.profile.length_m, kPi / 2, 8.0);
  sim.SyncEgo();
  ASSERT_EQ(sim.snap.ego.lane, s_in);
  ASSERT_TRUE(sim.planner->SetGoal(sim.snap, RouteGoal::AtEdge(map.FindEdge("N_out")), sim.state));
  bool yielded = false;
  double v_min = 1e9;
  for (int i = 0; i < 150 && sim.ego.y_m < 15.0; ++i) {
    sim.SyncEgo();
    sim.snap.junction.reset();
    if (sim.snap.ego.lane == s_in) {  // the junction ahead, as the bridge reports it
      JunctionAhead j;
      j.junction = map.FindJunction("C");
      j.type = JunctionType::kPriority;
      j.distance_m = map.lane_length(s_in) - (sim.snap.ego.lane_s_m + 0.5 * sim.profile.length_m);
      j.approach_lane = s_in;
      j.connection = map.FindConnection(s_in, map.FindLane("N_out_0"));
      j.ego_has_priority = false;
      sim.snap.junction = j;
    }
    sim.Step();
    yielded = yielded || sim.last.rule == RuleReason::kYield;
    v_min = std::min(v_min, sim.ego.speed_mps);
  }
  EXPECT_TRUE(yielded);  // the minor link's rule applied
  EXPECT_GT(sim.ego.y_m, 15.0) << "not through the junction in 15 s";
  EXPECT_GT(v_min, 4.0);
}

// Two lane changes to the turn's lane: the left turn leaves W_in from its
// left lane (2) only, and the ego comes in on lane 0, 50 m before the
// junction. Changing into lane 1 ends in another wrong lane, but one lane
// change nearer the turn: it ranks as a merge (selection.h, tier 3), so the
// ego goes on to lane 2 and turns without re-routing.
TEST(Planner, TwoLaneChangesToTheTurnLaneAreMadeOneByOne) {
  Sim sim(testing::MakeFourWay(JunctionType::kPriority, 3, 100.0, 13.89, /*turnarounds=*/true));
  sim.ego = MakeEgo(-60.0, -8.0, 0.0, 6.0);
  sim.SyncEgo();
  ASSERT_EQ(sim.snap.ego.lane, sim.map.FindLane("W_in_0"));
  ASSERT_TRUE(sim.planner->SetGoal(sim.snap, RouteGoal::AtEdge(sim.map.FindEdge("N_out")), sim.state));
  const LaneId w_in_2 = sim.map.FindLane("W_in_2");
  bool reached = false;
  for (int i = 0; i < 300 && sim.ego.x_m < -10.0; ++i) {
    sim.Step();
    sim.SyncEgo();
    reached = reached || sim.snap.ego.lane == w_in_2;
  }
  EXPECT_TRUE(reached) << "never reached the turn lane W_in_2";
  EXPECT_EQ(sim.state.route.replans, 0);
}

// Inside a junction SUMO may map the ego onto another connection's internal
// lane (here: the straight one while it turns right). The ego keeps driving
// the connection of its route and leaves the junction on the right turn's
// destination lane, neither following the foreign lane nor re-routing.
TEST(Planner, MisMappedInsideTheJunctionKeepsDrivingItsOwnConnection) {
  Sim sim(testing::MakeFourWay(JunctionType::kPriority, 2, 100.0, 13.89, /*turnarounds=*/true));
  const RoadMap& map = sim.map;
  const ConnectionId right = map.FindConnection(map.FindLane("W_in_0"), map.FindLane("S_out_0"));
  const ConnectionId straight = map.FindConnection(map.FindLane("W_in_0"), map.FindLane("E_out_0"));
  ASSERT_NE(right, kNone);
  ASSERT_NE(straight, kNone);
  const LaneId right_via = map.connection(right).via_lane, straight_via = map.connection(straight).via_lane;
  sim.ego = MakeEgo(-20.0, -4.8, 0.0, 4.0);
  sim.SyncEgo();
  ASSERT_TRUE(sim.planner->SetGoal(sim.snap, RouteGoal::AtEdge(map.FindEdge("S_out")), sim.state));
  bool mis_mapped = false;
  for (int i = 0; i < 150; ++i) {
    sim.SyncEgo();
    if (sim.snap.ego.lane == right_via) {  // SUMO's mapping by the front bumper
      sim.snap.ego.lane = straight_via;
      sim.snap.ego.lane_s_m = map.Project(straight_via, Vec2(sim.ego.x_m, sim.ego.y_m)).s_m;
      mis_mapped = true;
    }
    sim.last = sim.planner->Plan(sim.snap, sim.ego, sim.state, false);
    for (int k = 0; k < 2; ++k)
      sim.ego = dynamics::EvolveToward(sim.ego, sim.last.target_speed_mps, sim.last.target_steer_rad, 0.05, sim.profile);
    sim.snap.time_s += 0.1;
  }
  EXPECT_TRUE(mis_mapped);
  sim.SyncEgo();
  EXPECT_EQ(sim.snap.ego.lane, map.FindLane("S_out_0"));
  EXPECT_EQ(sim.state.route.replans, 0);
}

// Passes a slow neighbour of `type` (same 1.8 x 0.8 m box) and returns the
// smallest lateral clearance while alongside.
double PassingClearance(NeighborType type) {
  Sim sim(MakeStraightRoad(2, 600.0, 13.89));
  sim.ego = MakeEgo(20.0, 1.6, 0.0, 12.0);
  const LaneId l0 = sim.map.FindLane("in_0");
  sim.snap.neighbors.push_back(MakeNeighbor("slow", type, Vec2(60.0, 1.0), 0.0, 3.0, 1.8, 0.8, l0));
  double clearance = 1e9;
  for (int i = 0; i < 250; ++i) {
    sim.Step();
    const OrientedBox& nb = sim.snap.neighbors[0].box;
    if (std::abs(sim.ego.x_m - nb.center.x()) < 3.0) clearance = std::min(clearance, BoxDistance(sim.EgoBox(), nb));
  }
  EXPECT_GT(sim.ego.x_m, sim.snap.neighbors[0].box.center.x() + 10.0) << ToString(type);  // passed
  return clearance;
}

TEST(Planner, CyclistIsPassedWithMoreRoomThanACar) {
  const double car = PassingClearance(NeighborType::kVehicle);
  const double cyclist = PassingClearance(NeighborType::kCyclist);
  EXPECT_GT(cyclist, car + 0.1) << "car " << car << " cyclist " << cyclist;
}

TEST(Planner, ChosenCandidateNeverCollidesWithPredictedNeighbours) {
  const RoadMap map = MakeStraightRoad(3, 400.0, 13.89);
  const auto profile = TestProfile();
  Planner planner(map, profile);
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> dx(-30.0, 60.0), v(0.0, 14.0), dy(-0.6, 0.6), h(-0.1, 0.1);
  std::uniform_int_distribution<int> lane(0, 2), count(1, 20);
  int emergencies = 0;
  for (int trial = 0; trial < 200; ++trial) {
    WorldSnapshot snap;
    const dynamics::KinematicState ego = MakeEgo(100.0, 4.8 + dy(rng), h(rng), v(rng));
    snap.ego.box = OrientedBox{Vec2(ego.x_m, ego.y_m), ego.heading_rad, profile.length_m, profile.width_m};
    snap.ego.speed_mps = ego.speed_mps;
    snap.ego.lane = map.FindLane("in_1");
    const int n = count(rng);
    for (int k = 0; k < n; ++k) {
      const int l = lane(rng);
      const Vec2 c(100.0 + dx(rng), 1.6 + 3.2 * l + dy(rng));
      Neighbor nb = MakeNeighbor("n" + std::to_string(k), NeighborType::kVehicle, c, h(rng), v(rng), 4.5,
                                 1.8, map.FindLane("in_" + std::to_string(l)));
      if (BoxDistance(nb.box, snap.ego.box) < 1.0) continue;  // not already touching
      snap.neighbors.push_back(nb);
    }
    PlannerState st;
    const PlanResult r = planner.Plan(snap, ego, st, true);
    if (r.emergency) {
      ++emergencies;
      continue;
    }
    NeighborPrediction pred;
    pred.Predict(map, snap.neighbors, 0.1, 30);
    for (size_t i = 1; i < r.trajectory.size() && (i - 1) * 0.1 < r.horizon_used_s; ++i) {
      const OrientedBox eb{Vec2(r.trajectory[i].x_m, r.trajectory[i].y_m), r.trajectory[i].heading_rad,
                           profile.length_m, profile.width_m};
      for (int k = 0; k < pred.num_neighbors(); ++k) {
        ASSERT_FALSE(BoxesOverlap(eb, pred.Box(k, static_cast<int>(i))))
            << "trial " << trial << " sample " << i << " neighbour " << k;
      }
    }
    // The trace accounts for every candidate.
    ASSERT_EQ(static_cast<int>(r.trace.candidates.size()), r.timing.candidates);
  }
  EXPECT_LT(emergencies, 40);
}

// The emergency stop (off every lane: nothing to follow) brakes as hard as
// the vehicle can: its feed-forward is the profile's A(v, -1), not the speed
// PID's kp v alone (3 m/s^2 at 2 m/s); standing, there is nothing to brake.
TEST(Planner, TheEmergencyStopBrakesWithTheWholeEnvelope) {
  const RoadMap map = MakeStraightRoad(1);
  const auto profile = TestProfile();
  Planner planner(map, profile);
  for (const double v : {2.0, 8.0, 0.0}) {
    PlannerState st;
    WorldSnapshot snap;
    const dynamics::KinematicState ego = MakeEgo(100.0, 60.0, 0.0, v);  // 60 m off the road
    snap.ego.box = OrientedBox{Vec2(ego.x_m, ego.y_m), ego.heading_rad, profile.length_m, profile.width_m};
    snap.ego.speed_mps = v;
    const PlanResult r = planner.Plan(snap, ego, st);
    ASSERT_TRUE(r.emergency) << v;
    EXPECT_LT(r.target_speed_mps, v + 1e-9);
    if (v > 0.0) {
      EXPECT_DOUBLE_EQ(r.target_accel_mps2, profile.A(v, -1.0)) << v;
      EXPECT_LT(r.target_accel_mps2, -4.05) << "beyond the comfort bound: an emergency";
    } else {
      EXPECT_EQ(r.target_accel_mps2, 0.0);
    }
  }
}

TEST(Planner, RejectsNonFiniteEgo) {
  const RoadMap map = MakeStraightRoad(1);
  Planner planner(map, TestProfile());
  PlannerState st;
  WorldSnapshot snap;
  EXPECT_THROW(planner.Plan(snap, MakeEgo(NAN, 0, 0, 0), st), std::invalid_argument);
  PlannerConfig bad;
  bad.grid.horizon_s = 3.05;
  EXPECT_THROW(Planner(map, TestProfile(), bad), std::invalid_argument);
}

}  // namespace
}  // namespace autonovi
