// Geometric collision audit of the ego, independent of SUMO's own (gap based)
// collision detection: each step the ego's footprint box is tested against
// every neighbour's box with the separating-axis test (controller/geometry.h
// BoxesOverlap; touching counts as contact).
//
// Each new contact gets a category (ClassifyContact), after nuPlan's at-fault
// rules (no_ego_at_fault_collisions: front and side contacts are the ego's
// fault when the ego moves into the other, rear and stopped-ego contacts are
// not). "Moves into" is decided in the road frame, so that a lane change is
// seen as lateral motion: the touched face of the ego is the one of its two
// axes with the least overlap (the separating-axis test's minimum
// translation, restricted to the ego's axes); n is the road direction (front
// and rear faces) or its normal (sides), pointing from the ego to the other;
// each party's closing speed along n is c_ego = v_ego . n, c_other = -v_other . n,
// with v the velocity of the contact point on that party's body when its pose
// one step earlier is known (BodyMotion): a body that turns moves its ends
// sideways, and what moves into the other is the point that touches it (a car
// making a tight U-turn swings its tail across the next lane while its centre
// moves away from it). The contact point is the mean of the corners of either
// box inside the other; its velocity is that of the body point there, from
// the earlier pose to the current one (rigid motion). Without the earlier
// pose, v is the centre's velocity.
//   at_insertion  the contact exists at the step in which either party entered
//                 the simulation: the ego's first step, or the step SUMO
//                 inserted the other (its departed lists, Session::entered_ids).
//                 No driving avoids an actor that appears inside it: SUMO's
//                 insertion check (MSLane::isInsertionSuccess) looks along the
//                 lane only, so it inserts a car at the start of a lane that the
//                 ego's body covers while the ego, turned off that lane, is
//                 behind the new car's lane position. Nor does it avoid one
//                 that appeared next to it less than a perception-reaction
//                 time (kAppearanceReactionS = 1 s, the gap acceptance's t_r)
//                 before the contact (FirstSeen): the other was first seen
//                 within that time, or it jumped there, moving more than its
//                 speed allows between two steps by over kJumpM = 1 m (SUMO
//                 changes lanes by moving a car a lane width, >= 2.5 m, within
//                 one step; a body at speed v moves v dt, and 1 m is well
//                 above the reported positions' rounding). SUMO inserts a car
//                 into a lane the ego's body straddles while SUMO places the
//                 ego on the lane of its centre (a car at 23 m/s inserted 8 m
//                 behind an ego that is changing lanes), and moves a car on a
//                 junction's internal lane sideways onto the lane next to the
//                 ego's, beside it (a two-lane roundabout entry); nothing can
//                 enter the 100 m sensing radius and reach the ego within 1 s.
//                 Every actor around the ego at the ego's own first step is
//                 first seen there, so a contact within the ego's first
//                 second is at_insertion too: the ego, inserted into running
//                 traffic, has had no reaction time either;
//   rear_ended    the ego's rear face is struck while the ego is stopped or
//                 closes slower than the other (c_ego <= c_other);
//   ego_at_fault  the ego is moving and c_ego > c_other (a standing other is
//                 always this);
//   other         the other moved into the ego (side or front), or the ego was
//                 stopped (v <= 0.05 m/s, nuPlan's stopped threshold).
// Only ego_at_fault counts against the ego.
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "controller/geometry.h"
#include "controller/world_snapshot.h"

namespace autonovi::bridge {

enum class CollisionCategory { kEgoAtFault, kRearEnded, kAtInsertion, kOther };
// "ego_at_fault", "rear_ended", "at_insertion", "other".
const char* ToString(CollisionCategory c);

// Who entered the simulation in the step being audited: the ego itself, or the
// actors with these ids.
struct EnteredThisStep {
  bool ego = false;
  std::vector<std::string> ids;
};
// The at_insertion rule, the one place it is decided (the audit and
// experiments/metrics both ask it): the ego or `other_id` entered this step.
bool ContactAtInsertion(const EnteredThisStep& entered, const std::string& other_id);

// See the header's at_insertion.
constexpr double kAppearanceReactionS = 1.0;
constexpr double kJumpM = 1.0;

// When each actor last appeared among the ego's neighbours: first seen, or
// moved more than its speed allows (the header's at_insertion).
class FirstSeen {
 public:
  // Records the neighbours of the step at time_s: new ones, and those that
  // jumped since they were last seen.
  void Observe(double time_s, const std::vector<Neighbor>& neighbors);
  // True when `id` appeared less than window_s before time_s (or was never seen).
  bool AppearedWithin(const std::string& id, double time_s, double window_s) const;

 private:
  struct Seen {
    double appeared_s = 0.0;
    double last_s = 0.0;
    Vec2 last_position = Vec2::Zero();
    double last_speed_mps = 0.0;
  };
  std::unordered_map<std::string, Seen> seen_;
};

// Category of a contact between the ego (box, velocity) and another actor.
// at_insertion: ContactAtInsertion for this pair.
// road_heading_rad: the direction of the ego's lane at its position (the
// ego's heading when it is off any lane).
// The pose of a body one step (dt_s) before the contact.
struct BodyMotion {
  OrientedBox before;
  double dt_s = 0.0;
};
CollisionCategory ClassifyContact(const OrientedBox& ego, const Vec2& ego_velocity, const OrientedBox& other,
                                  const Vec2& other_velocity, bool at_insertion, double road_heading_rad,
                                  const BodyMotion* ego_motion = nullptr, const BodyMotion* other_motion = nullptr);

// Where two overlapping boxes touch: the mean of the corners of either box
// inside the other (the midpoint of the centres when no corner is inside).
Vec2 ContactPoint(const OrientedBox& a, const OrientedBox& b);
// Velocity of the point of `now` at world position p, the body having moved
// rigidly from motion.before over motion.dt_s.
Vec2 PointVelocity(const OrientedBox& now, const BodyMotion& motion, const Vec2& p);

struct AuditHit {
  double time_s = 0.0;
  std::string other_id;
  NeighborType other_type = NeighborType::kVehicle;
  bool new_contact = true;  // false when the pair already overlapped the step before
  double ego_speed_mps = 0.0;
  double other_speed_mps = 0.0;
  CollisionCategory category = CollisionCategory::kOther;  // of the contact's first step
};

class CollisionAudit {
 public:
  // Every neighbour whose box overlaps `ego` at time_s.
  // `entered`: who entered the simulation this step (ContactAtInsertion).
  std::vector<AuditHit> Check(double time_s, const OrientedBox& ego, double ego_speed_mps,
                              const std::vector<Neighbor>& neighbors, const EnteredThisStep& entered = {},
                              std::optional<double> road_heading_rad = std::nullopt);
  // Number of distinct contacts so far (a contact lasting several steps counts once).
  long contacts() const { return contacts_; }

 private:
  std::unordered_map<std::string, CollisionCategory> in_contact_;
  std::unordered_map<std::string, OrientedBox> last_boxes_;  // the neighbours' boxes at last_time_s_
  OrientedBox last_ego_;
  double last_time_s_ = std::numeric_limits<double>::quiet_NaN();
  long contacts_ = 0;
};

}  // namespace autonovi::bridge
