#include "controller/stage_clock.h"

#include <time.h>

#include <chrono>

namespace autonovi {

const char* ToString(StageClock c) { return c == StageClock::kThreadCpu ? "thread_cpu" : "wall"; }

std::int64_t StageClockNs(StageClock c) {
  if (c == StageClock::kThreadCpu) {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<std::int64_t>(ts.tv_sec) * 1000000000 + ts.tv_nsec;
  }
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

}  // namespace autonovi
