// Neighbour tracking: measured velocities, jumps, ghosts.
#include "controller/tracking.h"

#include <gtest/gtest.h>

#include "tests/controller/planner_fixtures.h"

namespace autonovi {
namespace {

using testing::MakeNeighbor;

TEST(Tracking, ScriptedMotionGetsItsMeasuredVelocityAndIsPredictedFree) {
  TrackingConfig cfg;
  std::vector<NeighborTrack> tracks;
  // Reports speed 0 (moved by a script) but moves 0.14 m per 0.1 s across.
  std::vector<Neighbor> nbs{MakeNeighbor("p", NeighborType::kPedestrian, Vec2(10.0, 0.0), 0.0, 0.0, 0.5, 0.5, 3)};
  TrackNeighbors(cfg, 0.0, Vec2::Zero(), &nbs, &tracks);
  EXPECT_DOUBLE_EQ(nbs[0].velocity.norm(), 0.0);
  nbs[0].box.center = Vec2(10.0, 0.14);
  TrackNeighbors(cfg, 0.1, Vec2::Zero(), &nbs, &tracks);
  EXPECT_NEAR(nbs[0].velocity.y(), 1.4, 1e-9);
  EXPECT_EQ(nbs[0].lane, kNone);
}

TEST(Tracking, AgreeingVelocityAndJumpsAreLeftAlone) {
  TrackingConfig cfg;
  std::vector<NeighborTrack> tracks;
  std::vector<Neighbor> nbs{MakeNeighbor("c", NeighborType::kVehicle, Vec2(10.0, 0.0), 0.0, 10.0, 4.5, 1.8, 2)};
  TrackNeighbors(cfg, 0.0, Vec2::Zero(), &nbs, &tracks);
  nbs[0].box.center = Vec2(11.0, 0.0);  // 10 m/s, as reported
  TrackNeighbors(cfg, 0.1, Vec2::Zero(), &nbs, &tracks);
  EXPECT_EQ(nbs[0].lane, 2);
  nbs[0].box.center = Vec2(12.0, 3.2);
  TrackNeighbors(cfg, 0.2, Vec2::Zero(), &nbs, &tracks);
  EXPECT_EQ(nbs[0].lane, 2);
  EXPECT_NEAR(nbs[0].velocity.x(), 10.0, 1e-9);
}

TEST(Tracking, MissingNeighbourIsKeptBrieflyAsAGhost) {
  TrackingConfig cfg;
  std::vector<NeighborTrack> tracks;
  std::vector<Neighbor> nbs{MakeNeighbor("c", NeighborType::kVehicle, Vec2(10.0, 0.0), 0.0, 10.0)};
  TrackNeighbors(cfg, 0.0, Vec2::Zero(), &nbs, &tracks);
  std::vector<Neighbor> none;
  TrackNeighbors(cfg, 0.2, Vec2::Zero(), &none, &tracks);
  ASSERT_EQ(none.size(), 1u);
  EXPECT_NEAR(none[0].box.center.x(), 12.0, 1e-9);  // moved on at its last velocity
  none.clear();
  TrackNeighbors(cfg, 1.0, Vec2::Zero(), &none, &tracks);  // older than ghost_keep_s
  EXPECT_TRUE(none.empty());
  EXPECT_TRUE(tracks.empty());
}

}  // namespace
}  // namespace autonovi
