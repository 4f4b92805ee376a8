// Runs child processes N at a time (one SUMO process per run: libsumo is a
// process-wide singleton). Each child's stdout and stderr go to its log file.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace autonovi::experiments {

struct ChildJob {
  std::vector<std::string> argv;  // argv[0] is the executable path
  std::string log_file;           // stdout + stderr of the child
};

struct ChildResult {
  int exit_code = -1;   // -1 when killed by a signal
  int signal = 0;       // the signal that ended it, 0 if none
  double wall_s = 0.0;
};

// Runs every job, at most `jobs` at a time, calling on_done(index, result) as
// each finishes (from the calling thread). Returns results in job order.
std::vector<ChildResult> RunChildren(const std::vector<ChildJob>& jobs, int max_parallel,
                                     const std::function<void(size_t, const ChildResult&)>& on_done);

// Path of the running executable (/proc/self/exe).
std::string SelfExecutable();

}  // namespace autonovi::experiments
