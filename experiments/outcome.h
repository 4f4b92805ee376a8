// Declared outcomes: what passing a run means, declared per scenario variant
// ("expect" in the scenario JSON, experiments/scenario.h), and the verdict
// that metrics.json records ("passed", "verdict").
//
//   "expect": {
//     "reach_goals": true,            every goal reached before the end time
//     "max_collisions_at_fault": 0,   ego_at_fault contacts allowed (metrics.h)
//     "max_collisions": 0,            contacts of any category allowed (optional)
//     "obey_signals": true,           no red-light violation
//     "obey_stop_signs": true,        no stop-sign / all-way-stop violation
//     "must_depart": true             the ego is inserted before the end time
//   }
// Every key is optional; the defaults above are also what a run from a user's
// .sumocfg is judged by. A run SUMO aborted never passes.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "experiments/metrics.h"

namespace autonovi::experiments {

struct Expectation {
  bool reach_goals = true;
  int max_collisions_at_fault = 0;
  std::optional<int> max_collisions;
  bool obey_signals = true;
  bool obey_stop_signs = true;
  bool must_depart = true;
};

// `aborted`: SUMO's cause of death, "" when the run ended normally.
// `end_time_s`: the run's end (for the message of a missed goal).
Verdict Judge(const Expectation& e, const RunMetrics& m, const std::string& aborted, double end_time_s);

}  // namespace autonovi::experiments
