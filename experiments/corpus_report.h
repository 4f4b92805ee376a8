// Results of a corpus run (experiments/corpus.h): one row per case and
// driver, the headline comparing AutonoVi with SUMO's own driver, and the
// files OUT/corpus.csv and OUT/corpus.md.
//
// The report only reads run directories (OUT/runs/<case>-<driver>/), so it
// can be rewritten without running anything (`autonovi corpus report OUT`,
// or a collect job after runs spread over a cluster). metrics.json is read
// by ReadMetricsJson (experiments/run_dir.h); a run without a readable one
// has none of its fields: "n/a".
//
// Headline (issue 10):
//   * per driver: runs, failed runs (SUMO died or bad input), passed,
//     collisions and at-fault collisions (summed), completed;
//   * completion where SUMO's driver completes: of the cases SUMO's driver
//     completes, how many AutonoVi completes;
//   * travel-time ratio AutonoVi / SUMO: geometric mean over the cases both
//     complete (a ratio's mean: 2x slower and 2x faster average to 1);
//   * deadlocks: cases where AutonoVi stands still longer than
//     kDeadlockStandstillS while SUMO's driver moves on (see IsDeadlock).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "experiments/corpus.h"
#include "experiments/run_dir.h"

namespace autonovi::experiments {

// The threshold for standing still, applied to the standstill less
// the time a red signal held it (Metrics::max_standstill_outside_red_s).
// That still does not separate waiting in a queue from being stuck, so a
// deadlock also needs SUMO's driver to move on in the same case (IsDeadlock).
inline constexpr double kDeadlockStandstillS = 30.0;

// The metrics.json object whose values are corpus.csv's comfort_* columns.
inline constexpr char kComfortPrefix[] = "comfort.";

// One run: a case driven by one driver.
struct CorpusRun {
  std::string case_name;
  std::string driver;  // "autonovi" or "sumo"
  std::string run_dir;
  std::string state;   // status.json "state" ("done", "failed", "running"), "missing" when absent
  std::string error;   // why the run failed (status.json error, or the run's last error line)
  bool has_metrics = false;
  std::optional<bool> passed, completed;
  std::optional<int> collisions, collisions_at_fault;
  std::optional<double> travel_time_s, depart_delay_s, max_standstill_s;
  // metrics.json max_standstill_outside_red_s; what IsDeadlock reads (its
  // max_standstill_s when a run directory predates it).
  std::optional<double> max_standstill_outside_red_s;
  std::string aborted;                       // metrics.json "aborted" (SUMO died), empty if none
  std::vector<std::string> verdict;          // metrics.json "verdict"
  // metrics.json "comfort" values, keys without the "comfort." prefix
  // ("lon_accel_mps2.max"); empty when the run has none.
  std::vector<MetricColumn> comfort;

  // Not run (yet): no run directory. Neither a failure nor a result; a
  // report of a corpus run still under way, or cut short, shows these apart.
  bool NotRun() const { return state == "missing" && error == "not run"; }
  bool Failed() const { return !NotRun() && (state != "done" || !has_metrics); }
};

// The row of a run from its metrics (nullopt: none) and status. Pure, for tests.
CorpusRun CorpusRunFromMetrics(const std::string& case_name, const std::string& driver, const std::string& run_dir,
                               const std::optional<RunMetrics>& metrics, const std::string& state,
                               const std::string& error);
// Reads OUT/runs/<case>-<driver>/ (metrics.json, status.json, stdout.log).
CorpusRun ReadCorpusRun(const std::string& case_name, const std::string& driver, const std::string& run_dir);

std::string CorpusRunDir(const std::string& out_dir, const std::string& case_name, const std::string& driver);

// Geometric mean of positive finite values; nullopt for an empty list.
// Throws std::invalid_argument on a value <= 0 or non-finite.
std::optional<double> GeometricMean(const std::vector<double>& values);

// AutonoVi deadlocked in a case: it stood still longer than
// kDeadlockStandstillS and SUMO's driver in the same case did not (its
// longest standstill is at most that), or SUMO's driver completed and
// AutonoVi did not. nullopt when the fields needed are missing.
std::optional<bool> IsDeadlock(const CorpusRun& autonovi, const CorpusRun& sumo);

struct DriverTotals {
  int runs = 0;     // runs started (a run directory exists)
  int not_run = 0;  // cases without a run directory for this driver
  int failed = 0;
  int passed = 0, passed_known = 0;
  int collisions = 0, collisions_known = 0;
  int at_fault = 0, at_fault_known = 0;
  int completed = 0, completed_known = 0;
};

struct CorpusHeadline {
  std::map<std::string, DriverTotals> drivers;
  int sumo_completed = 0;                 // cases SUMO's driver completes (AutonoVi run present)
  int autonovi_completed_where_sumo = 0;  // ... of which AutonoVi completes too
  int both_completed = 0;
  std::optional<double> travel_time_ratio;  // geometric mean AutonoVi / SUMO
  // The same over the SUMO-clean cases: SUMO's driver completes them with no
  // collision at all (the reference a planner is held to: a case SUMO's own
  // driver cannot finish cleanly asks nothing of it).
  int sumo_clean = 0;                          // (AutonoVi run present)
  int autonovi_completed_where_clean = 0;
  int both_completed_clean = 0;
  std::optional<double> travel_time_ratio_clean;
  std::vector<std::string> clean_not_completed;  // SUMO-clean cases AutonoVi does not complete
  int deadlocks = 0, deadlock_known = 0;
  std::vector<std::string> deadlock_cases;
};

// Headline over rows of any order (paired by case name).
CorpusHeadline ComputeHeadline(const std::vector<CorpusRun>& runs);

// Writes OUT/corpus.csv and OUT/corpus.md for the cases and drivers from
// their run directories; returns the headline.
CorpusHeadline WriteCorpusReport(const std::string& out_dir, const std::vector<CorpusCase>& cases,
                                 const std::vector<std::string>& drivers);

}  // namespace autonovi::experiments
