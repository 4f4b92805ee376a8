// Lane sequences: locating the ego, following the lane through junctions.
#include "controller/lane_sequence.h"

#include <gtest/gtest.h>

#include "tests/controller/planner_fixtures.h"

namespace autonovi {
namespace {

TEST(LaneSequence, FollowsStraightThroughTheJunction) {
  const RoadMap map = testing::MakeStraightRoad(2, 200.0);
  std::vector<LaneId> seq;
  FollowLane(map, map.FindLane("in_1"), 150.0, 100.0, &seq);
  ASSERT_GE(seq.size(), 3u);
  EXPECT_EQ(seq.front(), map.FindLane("in_1"));
  EXPECT_TRUE(map.lane(seq[1]).internal);
  EXPECT_EQ(seq[2], map.FindLane("out_1"));
  // Short of the lane end: the lane alone.
  FollowLane(map, map.FindLane("in_1"), 0.0, 100.0, &seq);
  EXPECT_EQ(seq.size(), 1u);
}

TEST(LaneSequence, LocatesTheEgoFromTheSnapshotOrItsPose) {
  const RoadMap map = testing::MakeStraightRoad(2, 200.0);
  WorldSnapshot snap;
  snap.ego.lane = map.FindLane("in_0");
  const dynamics::KinematicState ego = testing::MakeEgo(50.0, 4.8, 0.0, 10.0);
  EXPECT_EQ(LocateEgoLane(map, snap, ego, "passenger"), map.FindLane("in_0"));
  snap.ego.lane = kNone;
  EXPECT_EQ(LocateEgoLane(map, snap, ego, "passenger"), map.FindLane("in_1"));
  const dynamics::KinematicState far = testing::MakeEgo(50.0, 40.0, 0.0, 10.0);
  EXPECT_EQ(LocateEgoLane(map, snap, far, "passenger"), kNone);
}

}  // namespace
}  // namespace autonovi
