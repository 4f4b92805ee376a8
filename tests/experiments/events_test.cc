// Trigger evaluation and scripted motions (experiments/events.h).
#include "experiments/events.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

namespace autonovi::experiments {
namespace {

EventSpec TimeEvent(const std::string& id, double t) {
  EventSpec e;
  e.id = id;
  e.type = EventType::kStopVehicle;
  e.actor = "lead";
  e.trigger.time_s = t;
  return e;
}

EventSpec DistanceEvent(const std::string& id, double d, const std::string& to) {
  EventSpec e;
  e.id = id;
  e.type = EventType::kStopVehicle;
  e.actor = to;
  e.trigger.ego_distance_m = d;
  e.trigger.to_actor = to;
  return e;
}

ActorLookup MapLookup(const std::map<std::string, ActorPose>* poses) {
  return [poses](const std::string& id) -> std::optional<ActorPose> {
    auto it = poses->find(id);
    if (it == poses->end()) return std::nullopt;
    return it->second;
  };
}

TEST(EventsTest, TimeTriggerFiresOnceAtFirstStepAtOrAfterT) {
  EventScheduler s({TimeEvent("a", 1.0), TimeEvent("b", 2.0)});
  const Vec2 ego(0, 0);
  EXPECT_TRUE(s.Update(0.95, ego, nullptr).empty());
  auto f = s.Update(1.0, ego, nullptr);
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].spec->id, "a");
  EXPECT_DOUBLE_EQ(f[0].time_s, 1.0);
  EXPECT_TRUE(s.Update(1.05, ego, nullptr).empty());  // fires once
  EXPECT_FALSE(s.AllFired());
  // A late step fires the overdue event.
  f = s.Update(5.0, ego, nullptr);
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].spec->id, "b");
  EXPECT_TRUE(s.AllFired());
  EXPECT_DOUBLE_EQ(s.fire_times()[1], 5.0);
}

TEST(EventsTest, SeveralEventsFiringTogetherComeInDeclarationOrder) {
  EventScheduler s({TimeEvent("z", 1.0), TimeEvent("y", 0.5)});
  auto f = s.Update(2.0, Vec2::Zero(), nullptr);
  ASSERT_EQ(f.size(), 2u);
  EXPECT_EQ(f[0].spec->id, "z");
  EXPECT_EQ(f[1].spec->id, "y");
}

TEST(EventsTest, DistanceToActorUsesEuclideanCentreDistance) {
  std::map<std::string, ActorPose> poses;
  EventScheduler s({DistanceEvent("near", 10.0, "lead")});
  const auto lookup = MapLookup(&poses);
  EXPECT_EQ(s.WatchedActors(), std::vector<std::string>{"lead"});
  EXPECT_TRUE(s.Update(0.0, Vec2(0, 0), lookup).empty());  // actor absent: never fires
  poses["lead"] = {Vec2(6.0, 8.0001), 0.0};                 // 10.0001 m away
  EXPECT_TRUE(s.Update(0.1, Vec2(0, 0), lookup).empty());
  poses["lead"] = {Vec2(6.0, 8.0), 0.3};  // exactly 10 m: fires (<=)
  auto f = s.Update(0.2, Vec2(0, 0), lookup);
  ASSERT_EQ(f.size(), 1u);
  ASSERT_TRUE(f[0].start);
  EXPECT_DOUBLE_EQ(f[0].start->heading_rad, 0.3);
  EXPECT_TRUE(s.Update(0.3, Vec2(0, 0), lookup).empty());
}

TEST(EventsTest, DistanceToPointAndNotBefore) {
  EventSpec e = TimeEvent("p", 0.0);
  e.trigger.time_s.reset();
  e.trigger.ego_distance_m = 5.0;
  e.trigger.to_point = Vec2(100, 0);
  e.trigger.not_before_s = 3.0;
  EventScheduler s({e});
  EXPECT_TRUE(s.Update(1.0, Vec2(96, 0), nullptr).empty());  // close but too early
  EXPECT_EQ(s.Update(3.0, Vec2(96, 0), nullptr).size(), 1u);
}

TEST(EventsTest, MoveVehicleInterpolatesFromFiringPoseAndHolds) {
  EventSpec e;
  e.id = "enter";
  e.type = EventType::kMoveVehicle;
  e.actor = "blocker";
  e.trigger.time_s = 2.0;
  e.move.to = Vec2(10, 4);
  e.move.heading_rad = 0.0;
  e.move.duration_s = 2.0;
  std::map<std::string, ActorPose> poses{{"blocker", {Vec2(10, -6), kPi / 2}}};
  EventScheduler s({e});
  EXPECT_TRUE(s.ScriptedPoses(1.0).empty());  // not started
  ASSERT_EQ(s.Update(2.0, Vec2::Zero(), MapLookup(&poses)).size(), 1u);
  auto p = s.ScriptedPoses(3.0);  // half way
  ASSERT_EQ(p.size(), 1u);
  EXPECT_NEAR(p[0].position.x(), 10.0, 1e-12);
  EXPECT_NEAR(p[0].position.y(), -1.0, 1e-12);
  EXPECT_NEAR(p[0].heading_rad, kPi / 4, 1e-12);
  EXPECT_NEAR(p[0].speed_mps, 5.0, 1e-12);  // 10 m in 2 s
  EXPECT_FALSE(p[0].finished);
  p = s.ScriptedPoses(10.0);
  EXPECT_TRUE(p[0].finished);
  EXPECT_NEAR(p[0].position.y(), 4.0, 1e-12);
  EXPECT_DOUBLE_EQ(p[0].speed_mps, 0.0);
  EXPECT_NEAR(p[0].heading_rad, 0.0, 1e-12);
}

TEST(EventsTest, JaywalkWalksAtItsSpeedFromExplicitStart) {
  EventSpec e;
  e.id = "jay";
  e.type = EventType::kJaywalk;
  e.actor = "ped";
  e.trigger.time_s = 0.0;
  e.move.from = Vec2(180, -7.4);
  e.move.to = Vec2(180, 7.4);
  e.move.speed_mps = 1.48;  // 14.8 m in 10 s
  EventScheduler s({e});
  EXPECT_TRUE(s.WatchedActors().empty());  // nothing to look up
  ASSERT_EQ(s.Update(1.0, Vec2::Zero(), nullptr).size(), 1u);
  auto p = s.ScriptedPoses(6.0);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_NEAR(p[0].position.y(), -7.4 + 1.48 * 5.0, 1e-9);
  EXPECT_NEAR(p[0].heading_rad, kPi / 2, 1e-12);  // walking north
  EXPECT_NEAR(p[0].speed_mps, 1.48, 1e-12);
  EXPECT_TRUE(s.ScriptedPoses(11.0)[0].finished);
  EXPECT_FALSE(s.ScriptedPoses(10.9)[0].finished);
}

TEST(EventsTest, MotionWithoutKnownStartIsSkipped) {
  EventSpec e;
  e.type = EventType::kMoveVehicle;
  e.actor = "ghost";
  e.trigger.time_s = 0.0;
  e.move.duration_s = 1.0;
  EventScheduler s({e});
  EXPECT_EQ(s.Update(0.0, Vec2::Zero(), [](const std::string&) { return std::nullopt; }).size(), 1u);
  EXPECT_TRUE(s.ScriptedPoses(0.5).empty());
}

TEST(EventsTest, TypeNamesRoundTripAndUnknownListsValid) {
  for (const auto& n : EventTypeNames()) EXPECT_EQ(ToString(ParseEventType(n)), n);
  try {
    ParseEventType("boom");
    FAIL();
  } catch (const std::invalid_argument& ex) {
    EXPECT_NE(std::string(ex.what()).find("jaywalk"), std::string::npos);
  }
}

// "after" triggers fire a delay after another event; a later motion of the
// same actor takes over from the earlier one (a blocker that leaves again).
TEST(EventsTest, AfterTriggerAndALaterMotionTakesOver) {
  EventSpec enter;
  enter.id = "enter";
  enter.type = EventType::kMoveVehicle;
  enter.actor = "blocker";
  enter.trigger.time_s = 1.0;
  enter.move.from = Vec2(0, -6);
  enter.move.to = Vec2(0, 0);
  enter.move.heading_rad = kPi / 2;
  enter.move.duration_s = 1.0;
  EventSpec leave = enter;
  leave.id = "leave";
  leave.trigger = EventTrigger{};
  leave.trigger.after_event = "enter";
  leave.trigger.delay_s = 5.0;
  leave.move.from.reset();
  leave.move.to = Vec2(0, 12);
  leave.move.duration_s = 2.0;
  std::map<std::string, ActorPose> poses{{"blocker", {Vec2(0, 0), kPi / 2}}};
  EventScheduler s({enter, leave});
  EXPECT_EQ(s.Update(1.0, Vec2::Zero(), MapLookup(&poses)).size(), 1u);
  EXPECT_TRUE(s.Update(5.95, Vec2::Zero(), MapLookup(&poses)).empty());
  const auto fired = s.Update(6.0, Vec2::Zero(), MapLookup(&poses));
  ASSERT_EQ(fired.size(), 1u);
  EXPECT_EQ(fired[0].spec->id, "leave");
  const auto p = s.ScriptedPoses(7.0);
  ASSERT_EQ(p.size(), 1u) << "one pose per actor";
  EXPECT_NEAR(p[0].position.y(), 6.0, 1e-12);
  EXPECT_GT(p[0].speed_mps, 0.0);
}

}  // namespace
}  // namespace autonovi::experiments
