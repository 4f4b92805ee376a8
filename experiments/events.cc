#include "experiments/events.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace autonovi::experiments {
namespace {

struct TypeName {
  EventType type;
  const char* name;
};
constexpr TypeName kTypeNames[] = {
    {EventType::kStopVehicle, "stop_vehicle"},   {EventType::kSetSpeed, "set_speed"},
    {EventType::kInsertVehicle, "insert_vehicle"}, {EventType::kMoveVehicle, "move_vehicle"},
    {EventType::kJaywalk, "jaywalk"},
};

bool IsMotion(EventType t) { return t == EventType::kMoveVehicle || t == EventType::kJaywalk; }

}  // namespace

const char* ToString(EventType t) {
  for (const auto& tn : kTypeNames) {
    if (tn.type == t) return tn.name;
  }
  return "unknown";
}

std::vector<std::string> EventTypeNames() {
  std::vector<std::string> names;
  for (const auto& tn : kTypeNames) names.emplace_back(tn.name);
  return names;
}

EventType ParseEventType(const std::string& s) {
  for (const auto& tn : kTypeNames) {
    if (s == tn.name) return tn.type;
  }
  std::string valid;
  for (const auto& n : EventTypeNames()) valid += (valid.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown event type '" + s + "' (valid: " + valid + ")");
}

EventScheduler::EventScheduler(std::vector<EventSpec> events)
    : events_(std::move(events)),
      fired_(events_.size(), false),
      fire_time_s_(events_.size(), std::numeric_limits<double>::quiet_NaN()) {}

std::vector<std::string> EventScheduler::WatchedActors() const {
  std::vector<std::string> ids;
  auto add = [&ids](const std::string& id) {
    if (id.empty()) return;
    for (const auto& x : ids) {
      if (x == id) return;
    }
    ids.push_back(id);
  };
  for (const auto& e : events_) {
    add(e.trigger.to_actor);
    if (IsMotion(e.type) && !e.move.from) add(e.actor);
  }
  return ids;
}

bool EventScheduler::TriggerHolds(const EventSpec& e, double time_s, const Vec2& ego,
                                  const ActorLookup& actors) const {
  const EventTrigger& t = e.trigger;
  if (time_s < t.not_before_s) return false;
  if (t.time_s) return time_s >= *t.time_s;
  if (!t.after_event.empty()) {
    for (size_t k = 0; k < events_.size(); ++k) {
      if (events_[k].id == t.after_event) return fired_[k] && time_s >= fire_time_s_[k] + t.delay_s - 1e-9;
    }
    return false;
  }
  if (!t.ego_distance_m) return false;
  Vec2 target;
  if (t.to_point) {
    target = *t.to_point;
  } else {
    const std::optional<ActorPose> pose = actors ? actors(t.to_actor) : std::nullopt;
    if (!pose) return false;
    target = pose->position;
  }
  return (target - ego).norm() <= *t.ego_distance_m;
}

std::vector<FiredEvent> EventScheduler::Update(double time_s, const Vec2& ego_position,
                                               const ActorLookup& actors) {
  std::vector<FiredEvent> out;
  for (size_t i = 0; i < events_.size(); ++i) {
    if (fired_[i] || !TriggerHolds(events_[i], time_s, ego_position, actors)) continue;
    fired_[i] = true;
    fire_time_s_[i] = time_s;
    FiredEvent f;
    f.spec = &events_[i];
    f.time_s = time_s;
    if (actors && !events_[i].actor.empty()) f.start = actors(events_[i].actor);
    if (IsMotion(events_[i].type)) {
      const MoveParams& m = events_[i].move;
      if (m.from || f.start) {
        Motion mo;
        mo.event = i;
        mo.start_time_s = time_s;
        mo.from = m.from ? *m.from : f.start->position;
        const Vec2 d = m.to - mo.from;
        mo.from_heading_rad = f.start ? f.start->heading_rad : std::atan2(d.y(), d.x());
        motions_.push_back(mo);
      }
    }
    out.push_back(f);
  }
  return out;
}

std::vector<ScriptedPose> EventScheduler::ScriptedPoses(double time_s) const {
  // The latest motion of an actor overrides its earlier ones.
  std::vector<ScriptedPose> out;
  for (auto it = motions_.rbegin(); it != motions_.rend(); ++it) {
    const std::string& actor = events_[it->event].actor;
    bool seen = false;
    for (const ScriptedPose& p : out) seen = seen || p.actor == actor;
    if (seen) continue;
    out.push_back(MotionPose(events_[it->event], it->from, it->from_heading_rad, time_s - it->start_time_s));
  }
  std::reverse(out.begin(), out.end());
  return out;
}

bool EventScheduler::AllFired() const {
  for (bool f : fired_) {
    if (!f) return false;
  }
  return true;
}

ScriptedPose MotionPose(const EventSpec& e, const Vec2& from, double from_heading_rad,
                        double elapsed_s) {
  ScriptedPose p;
  p.actor = e.actor;
  p.type = e.type;
  const Vec2 d = e.move.to - from;
  const double length_m = d.norm();
  const double walk_heading = length_m > 1e-9 ? std::atan2(d.y(), d.x()) : from_heading_rad;
  double duration_s = e.move.duration_s;
  if (e.type == EventType::kJaywalk) {
    duration_s = e.move.speed_mps > 0.0 ? length_m / e.move.speed_mps : 0.0;
  }
  const double frac = duration_s > 0.0 ? std::clamp(elapsed_s / duration_s, 0.0, 1.0) : 1.0;
  p.position = from + frac * d;
  p.finished = frac >= 1.0;
  p.speed_mps = p.finished || duration_s <= 0.0 ? 0.0 : length_m / duration_s;
  if (e.type == EventType::kJaywalk) {
    p.heading_rad = e.move.heading_rad.value_or(walk_heading);
  } else {
    const double target = e.move.heading_rad.value_or(walk_heading);
    p.heading_rad = WrapAngle(from_heading_rad + frac * WrapAngle(target - from_heading_rad));
  }
  return p;
}

}  // namespace autonovi::experiments
