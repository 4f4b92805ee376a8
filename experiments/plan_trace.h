// plan_trace.jsonl: the planner's full trace of the updates inside a time
// window (`autonovi run --plan-trace FROM:TO`), one JSON object per update and
// line, flushed per line so that a run that dies keeps what was traced. It is
// the record to read when a run stands still or collides: which stop bound,
// what the guiding path asked for, and why each candidate lost (its fate, the
// neighbour it hits and when, its cost terms). scripts/plan_trace.py prints it.
//
// Each line: {"time_s", "ego": {x_m, y_m, heading_rad, speed_mps, steer_rad},
//   "behavior", "behavior_reason", "emergency", "horizon_used_s",
//   "rule", "stops": [{reason, lane, s_m, distance_m, speed_cap_mps, hold,
//   occupant, release, leave_speed_mps, binding}],
//   "guide": {speed_mps, steer_rad, radius_m, length_m},
//   "chosen": {speed_mps, steer_rad, source},
//   "candidates": [{speed_mps, steer_rad, source, fate, hit, hit_time_s,
//   cost: {vel, drift, prog, accel, yawr, lane, mdist, prox, offroad, total},
//   end: [x, y]}],
//   "neighbors": [{id, type, length_m, width_m, follows_lane,
//   start: [x, y, heading, speed], end: [x, y, heading, speed]}]}
#pragma once

#include <cstdio>
#include <string>

#include "controller/planner.h"

namespace autonovi::experiments {

// A time window [from_s, to_s] of planning updates to trace.
struct PlanTraceWindow {
  double from_s = 0.0;
  double to_s = -1.0;  // < from_s: no window
  bool active() const { return to_s >= from_s; }
  bool contains(double t) const { return active() && t >= from_s - 1e-9 && t <= to_s + 1e-9; }
};

// "FROM:TO" in seconds, 0 <= FROM <= TO; throws std::invalid_argument naming
// `option` and the value otherwise.
PlanTraceWindow ParsePlanTraceWindow(const std::string& option, const std::string& value);

class PlanTraceWriter {
 public:
  PlanTraceWriter() = default;
  PlanTraceWriter(const PlanTraceWriter&) = delete;
  PlanTraceWriter& operator=(const PlanTraceWriter&) = delete;
  ~PlanTraceWriter();
  // Creates (truncates) the file; throws std::runtime_error naming it.
  void Open(const std::string& path);
  bool is_open() const { return f_ != nullptr; }
  // One line for the update at time_s; `plan` must hold a trace.
  void Write(const RoadMap& map, double time_s, const dynamics::KinematicState& ego, const PlanResult& plan);

 private:
  std::FILE* f_ = nullptr;
  std::string path_;
};

}  // namespace autonovi::experiments
