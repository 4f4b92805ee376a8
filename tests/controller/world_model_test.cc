// Virtual obstacles: the binding stop's wall, hesitation copies.
#include "controller/world_model.h"

#include <gtest/gtest.h>

#include "tests/controller/planner_fixtures.h"

namespace autonovi {
namespace {

using testing::MakeNeighbor;

TEST(WorldModel, LineStopGetsAWallAtItsWallPoint) {
  const RoadMap map = testing::MakeStraightRoad(1, 200.0);
  const LaneId l = map.FindLane("in_0");
  StopPoint p = MakeStop(map, l, 150.0, 30.0, BrakingCurve{}, RuleReason::kWrongLane);
  p.wall_s_m = 190.0;  // a wrong-lane stop: the wall at the lane end
  std::vector<Neighbor> nbs;
  std::vector<char> no_prox;
  WorldModelConfig cfg;
  AddVirtualObstacles(map, cfg, PredictionConfig{}, 0.0, &p, &nbs, &no_prox);
  ASSERT_EQ(nbs.size(), 1u);
  EXPECT_EQ(nbs[0].id, kStopWallId);
  EXPECT_EQ(nbs[0].type, NeighborType::kObstruction);
  EXPECT_NEAR(nbs[0].box.center.x(), 190.0 + 0.5 * cfg.wall_depth_m, 1e-9);
  EXPECT_EQ(no_prox, std::vector<char>{1});
}

TEST(WorldModel, ObjectStopAndPassedStopGetNoWall) {
  const RoadMap map = testing::MakeStraightRoad(1, 200.0);
  const LaneId l = map.FindLane("in_0");
  StopPoint p = MakeStop(map, l, 150.0, 30.0, BrakingCurve{}, RuleReason::kBlocked);
  p.occupant = StopOccupant::kObject;
  std::vector<Neighbor> nbs;
  std::vector<char> no_prox;
  AddVirtualObstacles(map, WorldModelConfig{}, PredictionConfig{}, 0.0, &p, &nbs, &no_prox);
  EXPECT_TRUE(nbs.empty());
  StopPoint passed = MakeStop(map, l, 150.0, 0.1, BrakingCurve{}, RuleReason::kRedLight);
  AddVirtualObstacles(map, WorldModelConfig{}, PredictionConfig{}, 0.0, &passed, &nbs, &no_prox);
  EXPECT_TRUE(nbs.empty());
}

TEST(WorldModel, WalkingPedestrianGetsHesitationCopies) {
  const RoadMap map = testing::MakeStraightRoad(1, 200.0);
  std::vector<Neighbor> nbs{MakeNeighbor("p", NeighborType::kPedestrian, Vec2(50.0, -1.0), kPi / 2, 1.4, 0.5, 0.5),
                            MakeNeighbor("c", NeighborType::kVehicle, Vec2(80.0, 1.6), 0.0, 10.0)};
  std::vector<char> no_prox;
  WorldModelConfig cfg;
  AddVirtualObstacles(map, cfg, PredictionConfig{}, 0.0, nullptr, &nbs, &no_prox);
  ASSERT_EQ(nbs.size(), 2u + cfg.hesitation_speed_fractions.size());
  EXPECT_EQ(nbs[2].id, "p");
  EXPECT_NEAR(nbs[2].velocity.norm(), 1.4 * cfg.hesitation_speed_fractions[0], 1e-9);
  EXPECT_EQ(no_prox, (std::vector<char>{0, 0, 1, 1}));
}

}  // namespace
}  // namespace autonovi
