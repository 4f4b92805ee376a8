// Suite bookkeeping and report: which runs finished, results.csv and the
// Markdown report with AutonoVi and SUMO's driver side by side.
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace autonovi::experiments {

struct SuiteRun {
  std::string scenario;  // full name
  std::string vehicle;
  std::string driver;
  int seed = 42;
  std::string run_dir;
};

// True when the run directory holds status.json {"state": "done"} and a
// metrics.json that ReadMetricsJson (experiments/run_dir.h) reads.
bool RunFinished(const std::string& run_dir);

struct SuiteSummary {
  struct DriverTotals {
    int runs = 0;
    int passed = 0;      // met the declared outcome
    int not_passed = 0;  // judged and not met
    int no_metrics = 0;  // no metrics.json (SUMO died, bad input)
    int collisions = 0, collisions_at_fault = 0;
  };
  int runs = 0;
  int failed = 0;  // no metrics.json
  std::map<std::string, DriverTotals> by_driver;
};

// Writes OUT/results.csv and OUT/report.md; with plots, runs
// scripts/plot_runs.py OUT to draw the PNGs (a plotting failure is reported
// in the Markdown, not fatal).
SuiteSummary WriteSuiteReport(const std::string& out_dir, const std::vector<SuiteRun>& runs, bool plots);

}  // namespace autonovi::experiments
