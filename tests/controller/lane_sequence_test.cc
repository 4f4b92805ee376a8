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

// A lane-change target the ego has passed (it is in the junction after it)
// continues as the target's own connection: the track is trimmed to the lane
// alongside the ego, with the ego's arc-length on it.
TEST(LaneSequence, TrackBehindTheEgoIsTrimmedToTheLaneAlongside) {
  const RoadMap map = testing::MakeStraightRoad(2, 200.0);
  std::vector<LaneId> seq;
  FollowLane(map, map.FindLane("in_1"), 199.0, 100.0, &seq);
  ASSERT_GE(seq.size(), 3u);
  const LaneId internal = seq[1];
  const LaneId out = seq[2];
  // Alongside the target lane: nothing is dropped, s is the ego's.
  std::vector<LaneId> along = seq;
  EXPECT_NEAR(TrimTrackBehind(map, Vec2(150.0, 1.6), &along), 150.0, 1e-6);
  EXPECT_EQ(along, seq);
  // Past the target lane's end, beside its internal lane: the track starts there.
  const Vec2 in_junction = map.PointOnLane(internal, 0.5 * map.lane(internal).center.length()) + Vec2(0.0, -3.2);
  std::vector<LaneId> trimmed = seq;
  const double s = TrimTrackBehind(map, in_junction, &trimmed);
  ASSERT_FALSE(trimmed.empty());
  EXPECT_EQ(trimmed.front(), internal);
  EXPECT_NEAR(s, 0.5 * map.lane(internal).center.length(), 1e-6);
  // Beyond the whole junction: the track starts on the edge after it.
  std::vector<LaneId> beyond = seq;
  const double s_out = TrimTrackBehind(map, map.PointOnLane(out, 20.0), &beyond);
  EXPECT_EQ(beyond.front(), out);
  EXPECT_NEAR(s_out, 20.0, 1e-6);
  // The last lane is never dropped, even with p past its end.
  std::vector<LaneId> last{out};
  EXPECT_NEAR(TrimTrackBehind(map, map.PointOnLane(out, map.lane(out).center.length()) + Vec2(50.0, 0.0), &last),
              map.lane(out).center.length(), 1e-6);
  EXPECT_EQ(last.size(), 1u);
}

}  // namespace
}  // namespace autonovi
