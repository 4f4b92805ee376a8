// experiments/runner.h without SUMO: the ego's departure lane.
#include "experiments/runner.h"

#include <gtest/gtest.h>

#include "experiments/cli_registry.h"
#include "dynamics/vehicle_params.h"
#include "tests/controller/test_maps.h"

namespace autonovi::experiments {
namespace {

Scenario From(const std::string& from, const std::string& to) {
  Scenario sc;
  sc.ego.edge = from;
  sc.ego.auto_lane_and_pos = true;
  Goal g;
  g.edge = to;
  sc.goals.push_back(g);
  return sc;
}

// As SUMO's departLane="best": the rightmost lane from which the route goes
// on without a lane change. On the two-lane four-way map the left turn leaves
// from lane 1 only; straight on, both lanes go on and the rightmost is taken;
// the right turn leaves from lane 0.
TEST(DepartureLane, RightmostLaneFromWhichTheRouteGoesOn) {
  const RoadMap map = testing::MakeFourWay(JunctionType::kPriority, 2);
  const dynamics::VehicleParams& car = dynamics::Hatchback();
  Scenario left = From("W_in", "N_out");
  ResolveAutoStart(map, car, &left);
  EXPECT_EQ(left.ego.lane, 1);
  Scenario straight = From("W_in", "E_out");
  ResolveAutoStart(map, car, &straight);
  EXPECT_EQ(straight.ego.lane, 0);
  Scenario right = From("W_in", "S_out");
  ResolveAutoStart(map, car, &right);
  EXPECT_EQ(right.ego.lane, 0);
  EXPECT_DOUBLE_EQ(right.ego.pos_m, car.length_m + 0.5);  // the footprint on the lane
}

// A dead-end edge is left by its turnaround, from its leftmost lane: the ego
// departs there, not on a lane with no way on.
TEST(DepartureLane, DeadEndLeftByTheTurnaroundLane) {
  const RoadMap map = testing::MakeFourWay(JunctionType::kPriority, 2, 100.0, 13.89, /*turnarounds=*/true);
  Scenario back = From("W_out", "E_out");
  ResolveAutoStart(map, dynamics::Hatchback(), &back);
  EXPECT_EQ(back.ego.lane, 1);
  // The goal on the departure edge itself: no maneuver, the rightmost lane.
  Scenario here = From("W_in", "W_in");
  ResolveAutoStart(map, dynamics::Hatchback(), &here);
  EXPECT_EQ(here.ego.lane, 0);
}

TEST(DepartureLane, UnknownOrInternalEdgeIsAUserError) {
  const RoadMap map = testing::MakeFourWay(JunctionType::kPriority, 2);
  Scenario none = From("nowhere", "E_out");
  EXPECT_THROW(ResolveAutoStart(map, dynamics::Hatchback(), &none), UserError);
}

}  // namespace
}  // namespace autonovi::experiments
