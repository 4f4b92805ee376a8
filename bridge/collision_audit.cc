#include "bridge/collision_audit.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace autonovi::bridge {

const char* ToString(CollisionCategory c) {
  switch (c) {
    case CollisionCategory::kEgoAtFault: return "ego_at_fault";
    case CollisionCategory::kRearEnded: return "rear_ended";
    case CollisionCategory::kAtInsertion: return "at_insertion";
    case CollisionCategory::kOther: return "other";
  }
  return "other";
}

namespace {

// Overlap of the two boxes' projections on axis `ax`.
double Overlap(const OrientedBox& a, const OrientedBox& b, const Vec2& ax) {
  double amin = std::numeric_limits<double>::infinity(), amax = -amin, bmin = amin, bmax = -amin;
  for (const Vec2& p : a.Corners()) {
    amin = std::min(amin, p.dot(ax));
    amax = std::max(amax, p.dot(ax));
  }
  for (const Vec2& p : b.Corners()) {
    bmin = std::min(bmin, p.dot(ax));
    bmax = std::max(bmax, p.dot(ax));
  }
  return std::min(amax, bmax) - std::max(amin, bmin);
}

bool Inside(const OrientedBox& b, const Vec2& p) {
  const Vec2 d = p - b.center;
  const Vec2 u = HeadingVector(b.heading_rad);
  return std::fabs(d.dot(u)) <= 0.5 * b.length_m && std::fabs(Cross(u, d)) <= 0.5 * b.width_m;
}

}  // namespace

Vec2 ContactPoint(const OrientedBox& a, const OrientedBox& b) {
  Vec2 sum = Vec2::Zero();
  int n = 0;
  for (const Vec2& p : a.Corners()) {
    if (Inside(b, p)) sum += p, ++n;
  }
  for (const Vec2& p : b.Corners()) {
    if (Inside(a, p)) sum += p, ++n;
  }
  return n > 0 ? Vec2(sum / n) : Vec2(0.5 * (a.center + b.center));
}

Vec2 PointVelocity(const OrientedBox& now, const BodyMotion& m, const Vec2& p) {
  const Vec2 d = p - now.center;
  const Vec2 u = HeadingVector(now.heading_rad);
  const double along = d.dot(u), left = Cross(u, d);  // body frame
  const Vec2 ub = HeadingVector(m.before.heading_rad);
  const Vec2 before = m.before.center + along * ub + left * HeadingVector(m.before.heading_rad + M_PI / 2);
  return (p - before) / m.dt_s;
}

bool ContactAtInsertion(const EnteredThisStep& entered, const std::string& other_id) {
  return entered.ego || std::find(entered.ids.begin(), entered.ids.end(), other_id) != entered.ids.end();
}

void FirstSeen::Observe(double time_s, const std::vector<Neighbor>& neighbors) {
  for (const Neighbor& n : neighbors) {
    const auto [it, inserted] = seen_.try_emplace(n.id, Seen{time_s, time_s, n.box.center, n.speed_mps});
    Seen& s = it->second;
    if (!inserted) {
      const double reach = std::max(s.last_speed_mps, n.speed_mps) * (time_s - s.last_s);
      if ((n.box.center - s.last_position).norm() > reach + kJumpM) s.appeared_s = time_s;
      s.last_s = time_s;
      s.last_position = n.box.center;
      s.last_speed_mps = n.speed_mps;
    }
  }
}

bool FirstSeen::AppearedWithin(const std::string& id, double time_s, double window_s) const {
  const auto it = seen_.find(id);
  return it == seen_.end() || time_s - it->second.appeared_s < window_s;
}

CollisionCategory ClassifyContact(const OrientedBox& ego, const Vec2& ego_velocity_centre, const OrientedBox& other,
                                  const Vec2& other_velocity_centre, bool at_insertion, double road_heading_rad,
                                  const BodyMotion* ego_motion, const BodyMotion* other_motion) {
  if (at_insertion) return CollisionCategory::kAtInsertion;
  constexpr double kStoppedMps = 0.05;  // nuPlan's stopped_speed_threshold
  const Vec2 along = HeadingVector(ego.heading_rad);
  const Vec2 across = HeadingVector(ego.heading_rad + M_PI / 2);
  // Per unit length of the box: a thin contact on the long side is a side contact.
  const bool end_face = Overlap(ego, other, along) < Overlap(ego, other, across);
  const Vec2 to_other = other.center - ego.center;
  const Vec2 road = HeadingVector(road_heading_rad);
  const Vec2 road_normal = HeadingVector(road_heading_rad + M_PI / 2);
  Vec2 n = end_face ? road : road_normal;
  if (n.dot(end_face ? along : across) * to_other.dot(end_face ? along : across) < 0.0) n = -n;
  const Vec2 p = ContactPoint(ego, other);
  const bool ego_known = ego_motion != nullptr && ego_motion->dt_s > 0.0;
  const bool other_known = other_motion != nullptr && other_motion->dt_s > 0.0;
  const Vec2 ego_velocity = ego_known ? PointVelocity(ego, *ego_motion, p) : ego_velocity_centre;
  const Vec2 other_velocity = other_known ? PointVelocity(other, *other_motion, p) : other_velocity_centre;
  const double c_ego = ego_velocity.dot(n);
  const double c_other = -other_velocity.dot(n);
  const bool rear_face = end_face && to_other.dot(along) < 0.0;
  const bool ego_stopped = ego_velocity_centre.norm() <= kStoppedMps;
  if (rear_face && (ego_stopped || c_ego <= c_other)) return CollisionCategory::kRearEnded;
  if (ego_stopped) return CollisionCategory::kOther;
  return c_ego > c_other ? CollisionCategory::kEgoAtFault : CollisionCategory::kOther;
}

std::vector<AuditHit> CollisionAudit::Check(double time_s, const OrientedBox& ego, double ego_speed_mps,
                                            const std::vector<Neighbor>& neighbors,
                                            const EnteredThisStep& entered,
                                            std::optional<double> road_heading_rad) {
  std::vector<AuditHit> hits;
  std::unordered_map<std::string, CollisionCategory> now;
  const Vec2 ego_v = ego_speed_mps * HeadingVector(ego.heading_rad);
  for (const Neighbor& n : neighbors) {
    if (!BoxesOverlap(ego, n.box)) continue;
    AuditHit h;
    h.time_s = time_s;
    h.other_id = n.id;
    h.other_type = n.type;
    const auto it = in_contact_.find(n.id);
    h.new_contact = it == in_contact_.end();
    h.ego_speed_mps = ego_speed_mps;
    h.other_speed_mps = n.speed_mps;
    if (h.new_contact) {
      const double dt = time_s - last_time_s_;  // NaN before the first step: no earlier pose
      const auto before = last_boxes_.find(n.id);
      const BodyMotion ego_m{last_ego_, dt > 0.0 ? dt : 0.0};
      const BodyMotion other_m{before != last_boxes_.end() ? before->second : n.box,
                               dt > 0.0 && before != last_boxes_.end() ? dt : 0.0};
      h.category = ClassifyContact(ego, ego_v, n.box, n.velocity, ContactAtInsertion(entered, n.id),
                                   road_heading_rad.value_or(ego.heading_rad), &ego_m, &other_m);
    } else {
      h.category = it->second;
    }
    if (h.new_contact) ++contacts_;
    now.emplace(n.id, h.category);
    hits.push_back(std::move(h));
  }
  in_contact_.swap(now);
  last_boxes_.clear();
  for (const Neighbor& n : neighbors) last_boxes_.emplace(n.id, n.box);
  last_ego_ = ego;
  last_time_s_ = time_s;
  return hits;
}

}  // namespace autonovi::bridge
