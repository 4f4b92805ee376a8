// Collision categories (bridge/collision_audit.h ClassifyContact) on hand-made
// contacts: who moved into whom along the contact normal, after nuPlan's
// at-fault rules.
#include <gtest/gtest.h>

#include <cmath>

#include "bridge/collision_audit.h"

namespace autonovi::bridge {
namespace {

// A car-sized box at (x, y) with heading h (rad).
OrientedBox Car(double x, double y, double h = 0.0) { return OrientedBox{Vec2(x, y), h, 4.5, 1.8}; }
Vec2 V(double vx, double vy) { return Vec2(vx, vy); }

TEST(ClassifyContact, EgoFrontIntoAStandingCarIsAtFault) {
  // Ego heading +x at 5 m/s, its front touching the standing car's rear.
  EXPECT_EQ(ClassifyContact(Car(0, 0), V(5, 0), Car(4.45, 0), V(0, 0), false, 0.0), CollisionCategory::kEgoAtFault);
}

TEST(ClassifyContact, EgoFrontIntoASlowerLeaderIsAtFault) {
  EXPECT_EQ(ClassifyContact(Car(0, 0), V(10, 0), Car(4.45, 0), V(6, 0), false, 0.0), CollisionCategory::kEgoAtFault);
}

TEST(ClassifyContact, StruckFromBehindWhileStoppedIsRearEnded) {
  EXPECT_EQ(ClassifyContact(Car(0, 0), V(0, 0), Car(-4.45, 0), V(8, 0), false, 0.0), CollisionCategory::kRearEnded);
}

TEST(ClassifyContact, StruckFromBehindWhileSlowerIsRearEnded) {
  EXPECT_EQ(ClassifyContact(Car(0, 0), V(3, 0), Car(-4.45, 0), V(9, 0), false, 0.0), CollisionCategory::kRearEnded);
}

TEST(ClassifyContact, SideSwipedByACarChangingLanesIsNotAtFault) {
  // The other, alongside on the left, moves right into the ego, which keeps its lane.
  const OrientedBox other = Car(0.5, 1.75, -0.15);
  const Vec2 v_other = 12.0 * Vec2(std::cos(-0.15), std::sin(-0.15));
  EXPECT_EQ(ClassifyContact(Car(0, 0), V(12, 0), other, v_other, false, 0.0), CollisionCategory::kOther);
}

TEST(ClassifyContact, EgoChangingLanesIntoACarIsAtFault) {
  // The ego, heading a little left, moves into a car that keeps its lane.
  const double h = 0.15;
  EXPECT_EQ(ClassifyContact(Car(0, 0, h), 12.0 * Vec2(std::cos(h), std::sin(h)), Car(0.5, 1.85), V(12, 0), false, 0.0),
            CollisionCategory::kEgoAtFault);
}

// A car making a tight left U-turn alongside on the left, rotating at
// 2 rad/s about its front (as SUMO moves it), swings its tail into the ego,
// which keeps its lane at 4 m/s. Its centre moves away from the ego; the
// touching tail moves into it at ~3.8 m/s: not the ego's fault. Without the
// earlier poses (centre velocities only) the same contact reads as the ego's.
TEST(ClassifyContact, ATailSwingingIntoTheEgoIsNotItsFault) {
  const double len = 5.0, h1 = 0.83, h0 = 0.73, dt = 0.05;
  const Vec2 tail(0.5, 0.7);
  const Vec2 front = tail + len * HeadingVector(h1);
  const OrientedBox other{front - 0.5 * len * HeadingVector(h1), h1, len, 1.8};
  const Vec2 front0 = front - 0.2 * HeadingVector(0.5 * (h0 + h1));
  const OrientedBox other0{front0 - 0.5 * len * HeadingVector(h0), h0, len, 1.8};
  const OrientedBox ego = Car(0, 0), ego0 = Car(-0.2, 0);
  ASSERT_TRUE(BoxesOverlap(ego, other));
  const Vec2 v_other = 4.0 * HeadingVector(h1);
  EXPECT_EQ(ClassifyContact(ego, V(4, 0), other, v_other, false, 0.0), CollisionCategory::kEgoAtFault);
  const BodyMotion ego_m{ego0, dt}, other_m{other0, dt};
  EXPECT_EQ(ClassifyContact(ego, V(4, 0), other, v_other, false, 0.0, &ego_m, &other_m), CollisionCategory::kOther);
  // Translation only: the point velocities are the centre velocities.
  const BodyMotion still{Car(-0.2, 0), dt};
  EXPECT_NEAR((PointVelocity(ego, still, Vec2(1.0, 0.5)) - V(4, 0)).norm(), 0.0, 1e-9);
}

TEST(ClassifyContact, APedestrianWalkingIntoAStandingEgoIsNotAtFault) {
  const OrientedBox ped{Vec2(0.0, 1.1), -M_PI / 2, 0.3, 0.5};
  EXPECT_EQ(ClassifyContact(Car(0, 0), V(0, 0), ped, V(0, -1.4), false, 0.0), CollisionCategory::kOther);
}

TEST(ClassifyContact, TheEgoDrivingIntoAPedestrianIsAtFault) {
  const OrientedBox ped{Vec2(2.35, 0.0), M_PI / 2, 0.3, 0.5};
  EXPECT_EQ(ClassifyContact(Car(0, 0), V(4, 0), ped, V(0, 1.2), false, 0.0), CollisionCategory::kEgoAtFault);
}

TEST(ClassifyContact, AContactAtTheFirstStepIsAtInsertion) {
  EXPECT_EQ(ClassifyContact(Car(0, 0), V(0, 0), Car(4.0, 0), V(10, 0), true, 0.0), CollisionCategory::kAtInsertion);
}

TEST(CollisionAudit, TheCategoryIsKeptForTheWholeContact) {
  CollisionAudit audit;
  Neighbor n;
  n.id = "lead";
  n.box = Car(4.45, 0);
  auto hits = audit.Check(1.0, Car(0, 0), 5.0, {n});
  ASSERT_EQ(hits.size(), 1u);
  EXPECT_TRUE(hits[0].new_contact);
  EXPECT_EQ(hits[0].category, CollisionCategory::kEgoAtFault);
  // Next step the ego has stopped; the contact goes on with its first category.
  hits = audit.Check(1.05, Car(0.1, 0), 0.0, {n});
  ASSERT_EQ(hits.size(), 1u);
  EXPECT_FALSE(hits[0].new_contact);
  EXPECT_EQ(hits[0].category, CollisionCategory::kEgoAtFault);
  EXPECT_EQ(audit.contacts(), 1);
}

// The corpus case: the ego, turned 90 degrees off the exit lane (heading +y),
// creeps at 0.5 m/s with its front over the start of that lane, where SUMO
// inserts a car that drives off along the lane (+x) at 12.7 m/s. Its box
// overlaps the ego's front in the step it appears.
struct InsertedInsideTheEgo {
  OrientedBox ego = Car(0.0, 0.0, M_PI / 2);
  OrientedBox car = Car(1.5, 2.8);
  double road_heading_rad = 0.0;  // the exit lane, which the ego is matched to
  Neighbor Other(const OrientedBox& box) const {
    Neighbor n;
    n.id = "car404";
    n.box = box;
    n.speed_mps = 12.7;
    n.velocity = V(12.7, 0.0);
    return n;
  }
};

TEST(CollisionAudit, AContactWithAnActorInsertedThisStepIsAtInsertion) {
  const InsertedInsideTheEgo c;
  ASSERT_TRUE(BoxesOverlap(c.ego, c.car));
  CollisionAudit audit;
  const auto hits = audit.Check(249.35, c.ego, 0.5, {c.Other(c.car)}, EnteredThisStep{false, {"car9", "car404"}},
                                c.road_heading_rad);
  ASSERT_EQ(hits.size(), 1u);
  EXPECT_TRUE(hits[0].new_contact);
  EXPECT_EQ(hits[0].category, CollisionCategory::kAtInsertion);
}

TEST(CollisionAudit, TheSameContactWithAnActorNotInsertedThisStepIsTheEgos) {
  // As when the car had been there the step before: only SUMO's departed
  // list of this step decides, per actor (another car departed this step).
  const InsertedInsideTheEgo c;
  CollisionAudit audit;
  const auto hits = audit.Check(249.35, c.ego, 0.5, {c.Other(c.car)}, EnteredThisStep{false, {"car9"}},
                                c.road_heading_rad);
  ASSERT_EQ(hits.size(), 1u);
  EXPECT_EQ(hits[0].category, CollisionCategory::kEgoAtFault);
  EXPECT_EQ(audit.Check(249.35, c.ego, 0.5, {c.Other(c.car)}, {}, c.road_heading_rad)[0].category,
            CollisionCategory::kEgoAtFault);
}

// An actor counts as appearing for one reaction time after it is first among
// the neighbours; leaving the sensing range and coming back does not renew it.
TEST(FirstSeen, AnActorAppearsForOneReactionTimeAfterItIsFirstSeen) {
  FirstSeen seen;
  Neighbor a;
  a.id = "car346";
  Neighbor b;
  b.id = "car1";
  EXPECT_TRUE(seen.AppearedWithin("car346", 210.0, kAppearanceReactionS));  // never seen
  seen.Observe(200.0, {b});
  seen.Observe(210.2, {a, b});
  EXPECT_TRUE(seen.AppearedWithin("car346", 210.5, kAppearanceReactionS));
  EXPECT_TRUE(seen.AppearedWithin("car346", 211.15, kAppearanceReactionS));
  EXPECT_FALSE(seen.AppearedWithin("car346", 211.25, kAppearanceReactionS));
  EXPECT_FALSE(seen.AppearedWithin("car1", 210.5, kAppearanceReactionS));
  seen.Observe(215.0, {a});  // gone and back: still first seen at 210.2
  EXPECT_FALSE(seen.AppearedWithin("car346", 215.0, kAppearanceReactionS));
}

// A car that moves more than its speed allows between two steps (SUMO's lane
// change: a lane width sideways within one step) appears where it lands; one
// that drives on at its speed does not.
TEST(FirstSeen, AJumpOfALaneWidthIsAnAppearance) {
  FirstSeen seen;
  Neighbor car;
  car.id = "car72";
  car.speed_mps = 8.85;
  car.box = OrientedBox{Vec2(349.0, 302.0), -1.3, 5.0, 1.8};
  seen.Observe(180.0, {car});
  for (int i = 1; i <= 30; ++i) {  // 1.5 s of driving at 8.85 m/s along -y
    car.box.center.y() -= 8.85 * 0.05;
    seen.Observe(180.0 + 0.05 * i, {car});
  }
  EXPECT_FALSE(seen.AppearedWithin("car72", 181.5, kAppearanceReactionS));
  car.box.center.x() -= 3.2;  // the lane change
  car.box.center.y() -= 8.85 * 0.05;
  seen.Observe(181.55, {car});
  EXPECT_TRUE(seen.AppearedWithin("car72", 181.65, kAppearanceReactionS));
  EXPECT_FALSE(seen.AppearedWithin("car72", 182.6, kAppearanceReactionS));
}

TEST(ContactAtInsertion, TheEgoOrTheOtherEnteredThisStep) {
  EXPECT_TRUE(ContactAtInsertion(EnteredThisStep{true, {}}, "car1"));
  EXPECT_TRUE(ContactAtInsertion(EnteredThisStep{false, {"car0", "car1"}}, "car1"));
  EXPECT_FALSE(ContactAtInsertion(EnteredThisStep{false, {"car0"}}, "car1"));
  EXPECT_FALSE(ContactAtInsertion(EnteredThisStep{}, "car1"));
}

}  // namespace
}  // namespace autonovi::bridge
