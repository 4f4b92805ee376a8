// Behavior FSM: each documented transition, its priority and the parameter
// set of each state.
#include "controller/behavior.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/controller/test_maps.h"

namespace autonovi {
namespace {

class BehaviorFsm : public ::testing::Test {
 protected:
  BehaviorResult Step(const BehaviorInputs& in) { return StepBehavior(config_, in, memory_); }
  BehaviorInputs Cruise(double t, LaneId lane = 0) const {
    BehaviorInputs in;
    in.time_s = t;
    in.ego_lane = lane;
    in.speed_mps = 10.0;
    return in;
  }
  BehaviorConfig config_ = BehaviorConfig::Defaults();
  BehaviorMemory memory_;
};

TEST_F(BehaviorFsm, StartsInLaneFollow) {
  const BehaviorResult r = Step(Cruise(0.0));
  EXPECT_EQ(r.state, BehaviorState::kLaneFollow);
  EXPECT_FALSE(r.changed);
  EXPECT_EQ(memory_.transitions, 0);
}

TEST_F(BehaviorFsm, RouteTurnsStartNearManeuverPointAndEndAfterIt) {
  BehaviorInputs in = Cruise(0.0);
  in.has_maneuver = true;
  in.maneuver = ManeuverKind::kLeft;
  in.distance_to_maneuver_m = 40.0;
  EXPECT_EQ(Step(in).state, BehaviorState::kLaneFollow);
  in.distance_to_maneuver_m = config_.turn_trigger_distance_m - 0.5;
  BehaviorResult r = Step(in);
  EXPECT_EQ(r.state, BehaviorState::kTurnLeft);
  EXPECT_TRUE(r.changed);
  // Tight steering around the centre line, no lane changes in a turn.
  EXPECT_LT(r.params.steer_range_rad, config_.lane_follow.steer_range_rad);
  EXPECT_FALSE(r.params.allow_lane_change);
  EXPECT_GT(r.params.weights.drift, 1.0);
  in.in_junction = true;
  in.distance_to_maneuver_m = 0.0;
  EXPECT_EQ(Step(in).state, BehaviorState::kTurnLeft);
  // On the destination edge the next maneuver is far away: back to following.
  in.in_junction = false;
  in.maneuver = ManeuverKind::kStraight;
  in.distance_to_maneuver_m = 90.0;
  EXPECT_EQ(Step(in).state, BehaviorState::kLaneFollow);
  EXPECT_EQ(memory_.transitions, 2);
}

TEST_F(BehaviorFsm, RightTurnAndStraightOrMergeManeuvers) {
  BehaviorInputs in = Cruise(0.0);
  in.has_maneuver = true;
  in.maneuver = ManeuverKind::kRight;
  in.distance_to_maneuver_m = 5.0;
  EXPECT_EQ(Step(in).state, BehaviorState::kTurnRight);
  in.maneuver = ManeuverKind::kMerge;  // merges come from the optimisation, not the route
  EXPECT_EQ(Step(in).state, BehaviorState::kLaneFollow);
  in.maneuver = ManeuverKind::kTurnaround;
  EXPECT_EQ(Step(in).state, BehaviorState::kTurnLeft);
}

TEST_F(BehaviorFsm, LaneChangeFromTheOptimisationUntilCentredInTargetLane) {
  BehaviorInputs in = Cruise(1.0, /*lane=*/0);
  in.lane_change = LaneChangeDirection::kLeft;
  in.lane_change_target = 1;
  BehaviorResult r = Step(in);
  EXPECT_EQ(r.state, BehaviorState::kChangeLaneLeft);
  EXPECT_EQ(memory_.lane_change_origin, 0);
  EXPECT_EQ(memory_.lane_change_target, 1);
  EXPECT_DOUBLE_EQ(r.params.weights.lane, 0.0);
  // Still on the origin lane, no new crossing reported: keep changing.
  in = Cruise(1.5, 0);
  EXPECT_EQ(Step(in).state, BehaviorState::kChangeLaneLeft);
  // On the target lane but not yet centred.
  in = Cruise(2.0, 1);
  in.lateral_offset_m = -1.0;
  EXPECT_EQ(Step(in).state, BehaviorState::kChangeLaneLeft);
  // Centred and aligned: done.
  in.lateral_offset_m = -0.2;
  in.heading_error_rad = 0.02;
  r = Step(in);
  EXPECT_EQ(r.state, BehaviorState::kLaneFollow);
  EXPECT_STREQ(r.reason, "lane change done: centred in the target lane");
  EXPECT_EQ(memory_.lane_change_target, kNone);
}

TEST_F(BehaviorFsm, LaneChangeRightAbortsOnTimeoutOrForeignLane) {
  BehaviorInputs in = Cruise(0.0, 1);
  in.lane_change = LaneChangeDirection::kRight;
  in.lane_change_target = 0;
  EXPECT_EQ(Step(in).state, BehaviorState::kChangeLaneRight);
  in = Cruise(config_.lane_change_timeout_s + 0.1, 1);
  BehaviorResult r = Step(in);
  EXPECT_EQ(r.state, BehaviorState::kLaneFollow);
  EXPECT_STREQ(r.reason, "lane change timed out");
  in = Cruise(20.0, 1);
  in.lane_change = LaneChangeDirection::kRight;
  in.lane_change_target = 0;
  EXPECT_EQ(Step(in).state, BehaviorState::kChangeLaneRight);
  EXPECT_EQ(Step(Cruise(20.5, 7)).state, BehaviorState::kLaneFollow);
}

// The change begins with the optimiser's choice and ends with it: still on
// the origin lane, a chosen candidate that stays there abandons the change
// (lane following on the origin lane); once on the target lane it does not.
TEST_F(BehaviorFsm, LaneChangeIsAbandonedWhenTheChosenCandidateStays) {
  BehaviorInputs in = Cruise(1.0, /*lane=*/0);
  in.lane_change = LaneChangeDirection::kLeft;
  in.lane_change_target = 1;
  EXPECT_EQ(Step(in).state, BehaviorState::kChangeLaneLeft);
  in = Cruise(1.5, 0);
  in.chose_to_stay = true;
  BehaviorResult r = Step(in);
  EXPECT_EQ(r.state, BehaviorState::kLaneFollow);
  EXPECT_STREQ(r.reason, "lane change abandoned: the chosen candidate stays in the origin lane");
  EXPECT_EQ(memory_.lane_change_target, kNone);
  // On the target lane a candidate staying in it is the change going on.
  in = Cruise(2.0, 0);
  in.lane_change = LaneChangeDirection::kLeft;
  in.lane_change_target = 1;
  EXPECT_EQ(Step(in).state, BehaviorState::kChangeLaneLeft);
  in = Cruise(2.5, 1);
  in.lateral_offset_m = -1.0;
  in.chose_to_stay = true;
  EXPECT_EQ(Step(in).state, BehaviorState::kChangeLaneLeft);
}

TEST_F(BehaviorFsm, NoLaneChangeInsideAJunction) {
  BehaviorInputs in = Cruise(0.0);
  in.in_junction = true;
  in.has_maneuver = true;
  in.maneuver = ManeuverKind::kRight;
  in.lane_change = LaneChangeDirection::kLeft;
  in.lane_change_target = 1;
  EXPECT_EQ(Step(in).state, BehaviorState::kTurnRight);
}

TEST_F(BehaviorFsm, LaneChangeStraightThroughAJunctionOnlyAfterSettling) {
  // Straight through a multi-lane junction after lane following: allowed.
  BehaviorInputs in = Cruise(5.0);
  in.in_junction = true;
  in.lane_change = LaneChangeDirection::kLeft;
  in.lane_change_target = 1;
  EXPECT_EQ(Step(in).state, BehaviorState::kChangeLaneLeft);
  // Still in the junction on a lane that is neither origin nor target: goes on.
  BehaviorInputs on = Cruise(5.5, 7);
  on.in_junction = true;
  EXPECT_EQ(Step(on).state, BehaviorState::kChangeLaneLeft);
}

TEST_F(BehaviorFsm, NoLaneChangeInAJunctionRightAfterATurn) {
  BehaviorInputs in = Cruise(0.0);
  in.in_junction = true;
  in.has_maneuver = true;
  in.maneuver = ManeuverKind::kLeft;
  EXPECT_EQ(Step(in).state, BehaviorState::kTurnLeft);
  // The route stops reporting the turn inside the junction: lane following,
  // and a crossing candidate does not start a lane change before the settle time.
  in = Cruise(0.1);
  in.in_junction = true;
  EXPECT_EQ(Step(in).state, BehaviorState::kLaneFollow);
  in = Cruise(0.2);
  in.in_junction = true;
  in.lane_change = LaneChangeDirection::kRight;
  in.lane_change_target = 0;
  EXPECT_EQ(Step(in).state, BehaviorState::kLaneFollow);
}

TEST_F(BehaviorFsm, StoppingThenWaitingThenResume) {
  BehaviorInputs in = Cruise(0.0);
  in.must_stop = true;
  in.speed_mps = 6.0;
  BehaviorResult r = Step(in);
  EXPECT_EQ(r.state, BehaviorState::kStopping);
  in.speed_mps = 0.05;
  r = Step(in);
  EXPECT_EQ(r.state, BehaviorState::kWaiting);
  EXPECT_FALSE(r.params.allow_lane_change);
  // Held for cross traffic (no stop point, but the rules hold): still waiting.
  in.must_stop = false;
  in.hold = true;
  EXPECT_EQ(Step(in).state, BehaviorState::kWaiting);
  in.hold = false;
  EXPECT_EQ(Step(in).state, BehaviorState::kLaneFollow);
}

TEST_F(BehaviorFsm, WaitingTakesPriorityOverTurning) {
  BehaviorInputs in = Cruise(0.0);
  in.has_maneuver = true;
  in.maneuver = ManeuverKind::kLeft;
  in.distance_to_maneuver_m = 2.0;
  in.must_stop = true;
  in.speed_mps = 0.0;
  EXPECT_EQ(Step(in).state, BehaviorState::kWaiting);
  in.must_stop = false;  // green
  EXPECT_EQ(Step(in).state, BehaviorState::kTurnLeft);
}

TEST_F(BehaviorFsm, EmergencyWhenNoCandidateAndBackWhenOneExists) {
  BehaviorInputs in = Cruise(0.0, 0);
  in.lane_change = LaneChangeDirection::kLeft;
  in.lane_change_target = 1;
  EXPECT_EQ(Step(in).state, BehaviorState::kChangeLaneLeft);
  in = Cruise(0.1, 0);
  in.no_feasible_candidate = true;
  BehaviorResult r = Step(in);
  EXPECT_EQ(r.state, BehaviorState::kEmergency);
  EXPECT_TRUE(r.params.brake_max);
  in.no_feasible_candidate = false;
  EXPECT_EQ(Step(in).state, BehaviorState::kLaneFollow);
}

TEST_F(BehaviorFsm, RejectsNonFiniteInput) {
  BehaviorInputs in = Cruise(0.0);
  in.speed_mps = std::nan("");
  EXPECT_THROW(Step(in), std::invalid_argument);
}

TEST_F(BehaviorFsm, WrongLaneStopKeepsLaneChangesAllowedEvenWhenStopped) {
  BehaviorInputs in = Cruise(0.0);
  in.must_stop = true;
  in.wrong_lane = true;
  BehaviorResult r = Step(in);
  EXPECT_EQ(r.state, BehaviorState::kStopping);
  EXPECT_TRUE(r.params.allow_lane_change);
  EXPECT_DOUBLE_EQ(r.params.weights.mdist, config_.wrong_lane.weights.mdist);
  EXPECT_GT(r.params.weights.mdist, 1.0);
  EXPECT_LT(r.params.weights.lane, 1.0);
  in.speed_mps = 0.0;  // stopped: still not kWaiting (which forbids lane changes)
  r = Step(in);
  EXPECT_EQ(r.state, BehaviorState::kStopping);
  EXPECT_TRUE(r.params.allow_lane_change);
  // A plain stop (red light) stopped: waiting, no lane change.
  in.wrong_lane = false;
  r = Step(in);
  EXPECT_EQ(r.state, BehaviorState::kWaiting);
  EXPECT_FALSE(r.params.allow_lane_change);
  // A hold (cross traffic) wins over the wrong-lane exemption.
  in.wrong_lane = true;
  in.hold = true;
  EXPECT_EQ(Step(in).state, BehaviorState::kWaiting);
}

TEST(CandidateLaneChange, DetectsTheCrossedBoundary) {
  const RoadMap map = testing::MakeStraightRoad(3, 200.0);
  const LaneId l1 = map.FindLane("in_1");  // centre y = 4.8, boundaries at 3.2 and 6.4
  auto line = [](double y0, double y1) {
    std::vector<Vec2> pts;
    for (int i = 0; i <= 10; ++i) pts.emplace_back(50.0 + 3.0 * i, y0 + (y1 - y0) * i / 10.0);
    return pts;
  };
  LaneId target = 123;
  EXPECT_EQ(CandidateLaneChange(map, l1, line(4.8, 5.9), &target), LaneChangeDirection::kNoChange);
  EXPECT_EQ(target, kNone);
  EXPECT_EQ(CandidateLaneChange(map, l1, line(4.8, 7.0), &target), LaneChangeDirection::kLeft);
  EXPECT_EQ(target, map.FindLane("in_2"));
  EXPECT_EQ(CandidateLaneChange(map, l1, line(4.8, 2.0), &target), LaneChangeDirection::kRight);
  EXPECT_EQ(target, map.FindLane("in_0"));
  // Right of the rightmost lane: the road edge, no target lane.
  EXPECT_EQ(CandidateLaneChange(map, map.FindLane("in_0"), line(1.6, -0.5), &target),
            LaneChangeDirection::kRight);
  EXPECT_EQ(target, kNone);
  // Beyond the lane end, straight ahead is not a lane change.
  std::vector<Vec2> ahead = {Vec2(195, 4.8), Vec2(205, 4.8), Vec2(215, 4.9)};
  EXPECT_EQ(CandidateLaneChange(map, l1, ahead, &target), LaneChangeDirection::kNoChange);
  // Starting over the left boundary and moving in (a change onto in_1 that
  // SUMO already counts as done): not a new change to the left...
  EXPECT_EQ(CandidateLaneChange(map, l1, line(6.6, 5.0), &target), LaneChangeDirection::kNoChange);
  // ...but crossing out again after being inside is.
  std::vector<Vec2> back = line(6.6, 4.8);
  for (const Vec2& p : line(4.8, 2.0)) back.push_back(p + Vec2(33.0, 0.0));
  EXPECT_EQ(CandidateLaneChange(map, l1, back, &target), LaneChangeDirection::kRight);
}

}  // namespace
}  // namespace autonovi
