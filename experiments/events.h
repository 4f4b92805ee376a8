// Scripted events of a scenario (paper, "Experimental Evaluation": a lead
// vehicle's sudden stop, a car entering the roadway, a jaywalking pedestrian).
// Events are declared in the scenario file with their trigger; this module
// decides, SUMO-free, which events fire at a step and computes the poses of
// scripted motions. The runner executes the actions through the bridge.
//
// Trigger semantics (evaluated once per simulation step, each event fires at
// most once, in declaration order):
//   * {"time_s": T}: fires at the first step with time_s >= T.
//   * {"ego_distance_m": D, "to": "actor"}: fires at the first step at which
//     the Euclidean distance between the ego's position (box centre) and the
//     actor's position (box centre) is <= D. An actor not (yet) in the
//     simulation never triggers.
//   * {"ego_distance_m": D, "to": [x, y]}: same, to a fixed network point (m).
//   * {"after": "event_id", "delay_s": D}: fires at the first step at least D
//     seconds after the event `event_id` fired (e.g. a blocker that leaves
//     again after standing for a while).
//   * optional "not_before_s": the trigger is ignored before that time.
//
// Actions (plain data; the runner maps them onto bridge calls):
//   * stop_vehicle {decel_mps2}: the actor brakes at decel_mps2 to a
//     standstill and stays stopped (SUMO: slowDown/setSpeed 0 with
//     setDecel/setEmergencyDecel >= decel, speed mode off).
//   * set_speed {speed_mps, accel_mps2}: the actor changes its speed to
//     speed_mps at |accel_mps2| and keeps it (0 accel = immediately).
//   * insert_vehicle {vtype, route, lane, pos_m, speed_mps, hold}: a new SUMO
//     vehicle `actor` departs on route[0], lane index `lane`, front bumper at
//     pos_m; when hold is true it stays stopped.
//   * move_vehicle {to: [x, y], heading_deg, duration_s}: a scripted motion of
//     an existing vehicle from its pose when the event fires (or `from`) to
//     the target pose, linear in position and heading over duration_s, then
//     held there (speed 0). The runner applies ScriptedPoses() with moveToXY.
//     A later motion of the same actor takes over from an earlier one.
//   * jaywalk {from: [x, y] (optional), to: [x, y], speed_mps}: a scripted
//     walk of a person in a straight line at speed_mps, away from any
//     crossing, then standing at `to`. Also applied through ScriptedPoses().
// Headings in files are degrees counter-clockwise from +x (heading_deg);
// in the structs below they are radians, same convention.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "controller/geometry.h"

namespace autonovi::experiments {

enum class EventType { kStopVehicle, kSetSpeed, kInsertVehicle, kMoveVehicle, kJaywalk };
const char* ToString(EventType t);
// Throws std::invalid_argument listing the valid names.
EventType ParseEventType(const std::string& s);
std::vector<std::string> EventTypeNames();

struct EventTrigger {
  std::optional<double> time_s;          // time trigger
  std::optional<double> ego_distance_m;  // distance trigger ...
  std::string to_actor;                  // ... to this actor, or
  std::optional<Vec2> to_point;          // ... to this point
  double not_before_s = 0.0;
  std::string after_event;               // "after" trigger: this event's id ...
  double delay_s = 0.0;                  // ... plus this delay
};

struct StopVehicleParams { double decel_mps2 = 7.0; };
struct SetSpeedParams { double speed_mps = 0.0; double accel_mps2 = 0.0; };
struct InsertVehicleParams {
  std::string vtype = "DEFAULT_VEHTYPE";
  std::vector<std::string> route;  // edge ids, at least one
  int lane = 0;                    // SUMO lane index on route[0]
  double pos_m = 0.0;              // front bumper position along the lane
  double speed_mps = 0.0;
  bool hold = false;
};
struct MoveParams {  // move_vehicle and jaywalk
  std::optional<Vec2> from;          // default: the actor's pose when fired
  Vec2 to = Vec2::Zero();
  std::optional<double> heading_rad;  // move_vehicle target heading; jaywalk: walk direction
  double duration_s = 0.0;           // move_vehicle
  double speed_mps = 1.4;            // jaywalk
};

struct EventSpec {
  std::string id;     // unique within the scenario (defaults to "<type>#<index>")
  EventType type = EventType::kStopVehicle;
  std::string actor;  // SUMO vehicle or person id
  EventTrigger trigger;
  StopVehicleParams stop;
  SetSpeedParams set_speed;
  InsertVehicleParams insert;
  MoveParams move;
};

// Pose of an actor as the runner reads it from SUMO (centre of its box).
struct ActorPose {
  Vec2 position = Vec2::Zero();
  double heading_rad = 0.0;
};
// nullopt when the actor is not in the simulation.
using ActorLookup = std::function<std::optional<ActorPose>(const std::string& id)>;

// An event that fired this step; `start` is the actor's pose at that time
// (when the lookup knew it).
struct FiredEvent {
  const EventSpec* spec = nullptr;  // points into the scheduler's event list
  double time_s = 0.0;
  std::optional<ActorPose> start;
};

// Target pose of a scripted actor at the current time.
struct ScriptedPose {
  std::string actor;
  EventType type = EventType::kMoveVehicle;
  Vec2 position = Vec2::Zero();
  double heading_rad = 0.0;
  double speed_mps = 0.0;  // along heading; 0 once the motion is finished
  bool finished = false;   // at the target, now holding
};

class EventScheduler {
 public:
  explicit EventScheduler(std::vector<EventSpec> events);

  // Actors whose poses triggers or motions need each step (for the lookup).
  std::vector<std::string> WatchedActors() const;

  // Evaluates every unfired trigger at time_s; returns the events that fire
  // now in declaration order and marks them fired. Motions start here.
  std::vector<FiredEvent> Update(double time_s, const Vec2& ego_position, const ActorLookup& actors);

  // Poses of every started motion at time_s (finished ones hold their target).
  // A motion whose start pose was unknown and has no `from` is skipped.
  std::vector<ScriptedPose> ScriptedPoses(double time_s) const;

  bool fired(size_t index) const { return fired_.at(index); }
  bool AllFired() const;
  const std::vector<EventSpec>& events() const { return events_; }
  // Times at which events fired (NaN when not yet), by index.
  const std::vector<double>& fire_times() const { return fire_time_s_; }

 private:
  bool TriggerHolds(const EventSpec& e, double time_s, const Vec2& ego,
                    const ActorLookup& actors) const;
  struct Motion {
    size_t event = 0;
    double start_time_s = 0.0;
    Vec2 from = Vec2::Zero();
    double from_heading_rad = 0.0;
  };
  std::vector<EventSpec> events_;
  std::vector<bool> fired_;
  std::vector<double> fire_time_s_;
  std::vector<Motion> motions_;
};

// Pose along a motion at time_s (exposed for tests): linear interpolation of
// position and of the wrapped heading difference; jaywalk walks at speed_mps.
ScriptedPose MotionPose(const EventSpec& e, const Vec2& from, double from_heading_rad,
                        double elapsed_s);

}  // namespace autonovi::experiments
