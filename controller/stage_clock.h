// The clock of the planner's stage timings (PlanTiming, planner.csv).
//
// kThreadCpu reads the calling thread's CPU time (CLOCK_THREAD_CPUTIME_ID):
// the planner's own work, whatever else the machine runs. A preempted
// update is not stretched by the other process's time slice, so the timing
// figures of a sweep on a shared machine measure the algorithm. The read is
// a system call (no vDSO path for the thread CPU clock on Linux): about
// 3 us here against about 60 ns for steady_clock, so the planner reads it at
// stage boundaries only, a handful of times per update (planner.h,
// PlanTiming), never per candidate of a full evaluation.
//
// kWall (steady_clock) is the default: cheap enough to time every on-demand
// collision check of the pruned selection, but it counts the time the thread
// waits for a core.
#pragma once

#include <cstdint>

namespace autonovi {

enum class StageClock : std::uint8_t { kWall, kThreadCpu };
const char* ToString(StageClock c);  // "wall", "thread_cpu"

// Nanoseconds on clock `c` (an arbitrary origin: only differences count).
std::int64_t StageClockNs(StageClock c);

inline double StageMs(std::int64_t from_ns, std::int64_t to_ns) {
  return static_cast<double>(to_ns - from_ns) * 1e-6;
}

// The stage laps of one planning update on one clock: Lap() is the time
// since the previous lap (or the start), Total() the time since the start.
class StageTimer {
 public:
  explicit StageTimer(StageClock c) : clock_(c), start_ns_(StageClockNs(c)), last_ns_(start_ns_) {}
  double Lap() {
    const std::int64_t now = StageClockNs(clock_);
    const double ms = StageMs(last_ns_, now);
    last_ns_ = now;
    return ms;
  }
  double Total() const { return StageMs(start_ns_, StageClockNs(clock_)); }
  StageClock clock() const { return clock_; }

 private:
  StageClock clock_;
  std::int64_t start_ns_;
  std::int64_t last_ns_;
};

}  // namespace autonovi
