// Batch density sweeps (issue 6): scenario x vehicles x densities x seeds,
// one `autonovi run` child process per run (libsumo is one simulation per
// process), N at a time (experiments/process_pool.h).
//
// Each run gets its own directory OUT/runs/<run id>/ holding, before the run
// starts (all written atomically: temporary file + rename):
//   demand.rou.xml     background demand for the density (experiments/demand.h)
//   <scenario>.json    the scenario file with route_files extended by (or,
//                      with replace_routes, replaced by) demand.rou.xml; the
//                      child runs `autonovi run RUN_DIR/<scenario>.json[:variant]`
//   sweep_run.json     the run's sweep parameters and the demand summary
// and afterwards everything `autonovi run` writes (status.json, metrics.json,
// planner.csv, ...; experiments/runner.h) plus stdout.log (the child's output).
//
// Resume contract: a run counts as finished when RunFinished(run_dir)
// (status.json "done" + readable metrics.json) and its sweep_run.json, when
// present, has the same parameters. Started again with the same arguments, a
// sweep skips finished runs and redoes the others (interrupted, killed,
// crashed, failed). A run directory locked by a still-running child of an
// earlier sweep (the child holds an flock on RUN_DIR/.sweep.lock for its whole
// life) is not started twice: it is reported as busy.
//
// Executors (experiments/executor.h): with executor "local" (the default)
// the runs are child processes here; with "slurm" RunSweep prepares the same
// run directories, writes the grid (sweep.json) and the task list into a
// submission directory OUT/slurm/<n>/, submits a job array and a collect job
// `autonovi sweep collect OUT --submission OUT/slurm/<n>` and returns; the
// collect job (CollectSweep) classifies every run from its directory by the
// same rules and writes the same sweep.csv, summary.md and plots.
//
// Results: OUT/sweep.csv (one row per run: parameters, status, error, demand,
// planner timing statistics from planner.csv, every scalar of metrics.json)
// and OUT/summary.md (per vehicle and density, averaged over seeds; failed
// runs listed with their error).
#pragma once

#include <functional>

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "experiments/demand.h"
#include "experiments/executor.h"

namespace autonovi::experiments {

// One point of the density axis.
struct DensityPoint {
  double vehicles_per_km_lane = 0.0;
  double pedestrians_per_hour = 0.0;
  double cyclists_per_hour = 0.0;
  // "d10", "d10-p200-c30" (zero rates omitted).
  std::string Label() const;
};

struct SweepSpec {
  std::string scenario;                       // name[:variant] or .json path
  std::vector<std::string> vehicles = {"hatchback"};
  std::vector<DensityPoint> densities;
  std::vector<int> seeds = {1};
  // Candidate controls per planning update (the x axis of the paper's cost
  // timing plot); 0 = the planner's default.
  std::vector<int> candidates = {0};
  std::string driver = "autonovi";
  std::optional<double> end_s;                // overrides the scenario's end time
  bool replace_routes = false;                // drop the scenario's own route files
  bool full_evaluation = false;               // `run --full-evaluation` (no pruning)
  int jobs = 0;                               // <= 0: number of cores
  std::string out = "out/sweep";
  std::string run_executable;                 // the autonovi binary; "" -> this executable
  bool plots = false;                         // run scripts/plot_timing.py afterwards
  std::string executor = "local";             // "local" or "slurm" (experiments/executor.h)
  SlurmOptions slurm;
};

// The sweep file of a spec (the keys ReadSweepFile reads; densities as objects).
nlohmann::json SweepSpecJson(const SweepSpec& spec);

// Reads a sweep file (JSON) with the keys of SweepSpec: "scenario",
// "vehicles", "densities" (numbers = vehicles/km/lane, or objects with
// "vehicles_per_km_lane", "pedestrians_per_hour", "cyclists_per_hour"),
// "pedestrians_per_hour" / "cyclists_per_hour" (one value, or one per
// density), "seeds", "candidates", "driver", "end_s", "replace_routes", "full_evaluation", "jobs", "out",
// "plots". Throws std::runtime_error "<file>: <key>: <problem>".
SweepSpec ReadSweepFile(const std::string& path);

// Pairs pedestrian / cyclist rates with densities: an empty list means 0, one
// value applies to every density, otherwise one value per density.
std::vector<DensityPoint> MakeDensityPoints(const std::vector<double>& vehicles_per_km_lane,
                                            const std::vector<double>& pedestrians_per_hour,
                                            const std::vector<double>& cyclists_per_hour);

struct SweepRunResult {
  std::string id;
  std::string vehicle;
  DensityPoint density;
  int seed = 0;
  int candidates = 0;  // 0: the planner's default
  std::string run_dir;
  std::string state;   // "done", "skipped" (finished earlier), "failed", "busy",
                       // "submitted" (to Slurm; the collect job classifies it)
  std::string error;   // for failed / busy
};

struct SweepOutcome {
  std::vector<SweepRunResult> runs;
  int done = 0, skipped = 0, failed = 0, busy = 0;
  int submitted = 0;
  std::string csv_path, summary_path;  // empty when submitted to Slurm
  std::optional<SlurmSubmission> submission;
};

// Runs the sweep; progress goes to stdout (a bar on a terminal, lines
// otherwise). Throws UserError for bad input (unknown scenario or vehicle,
// empty grid, negative density).
// With executor "slurm" it returns once the jobs are submitted.
SweepOutcome RunSweep(const SweepSpec& spec);

// `autonovi sweep collect OUT [--submission DIR]` (the collect job of a Slurm
// sweep; DIR defaults to OUT's latest submission): classifies every run of
// DIR/sweep.json's grid from its run directory (finished -> "done" when the
// submission ran it, "skipped" when it was finished before; else the
// task_exit.json of its task, else "failed: never ran") and writes sweep.csv,
// summary.md and the plots as the local executor does.
SweepOutcome CollectSweep(const std::string& out_dir, const std::string& submission_dir);

// RUN_DIR/sweep_run.json, written by the sweep before the run starts and read
// when a sweep starts again (the same params keep a finished run) and when it
// collects (sweep.csv's demand columns). The demand's numbers are rounded by
// unit (bridge::RoundByUnit); the params, the run's inputs, are written as
// they are.
struct SweepRunRecord {
  nlohmann::json params;  // the run's grid point (SweepRunKeys: "params.*")
  std::optional<DemandSummary> demand;
};
void WriteSweepRun(const std::string& run_dir, const SweepRunRecord& record);
// nullopt when RUN_DIR/sweep_run.json does not exist; throws RunDirError
// (experiments/run_dir.h) naming the file when it is not JSON, has no
// "params" object or a demand value of the wrong type.
std::optional<SweepRunRecord> ReadSweepRun(const std::string& run_dir);
// Every key WriteSweepRun writes, nested keys joined with '.', sorted (the
// "sweep_run" list of experiments/run_dir_schema.json).
std::vector<std::string> SweepRunKeys();
// sweep.csv's columns before its metric columns, which are "m." + a
// metrics.json key (MetricColumns), in the order the runs report them.
const std::vector<std::string>& SweepCsvColumns();

// Planner timing statistics of one planner.csv (per planning update).
struct PlannerStats {
  int updates = 0;
  double total_ms_p50 = 0, total_ms_p99 = 0, total_ms_mean = 0, total_ms_max = 0;
  double collision_ms_per_trajectory = 0;  // sum collision_ms / sum collision_checked
  double cost_ms_per_candidate = 0;        // sum cost_ms / sum costed
  double neighbors_mean = 0, neighbors_max = 0;
  double candidates_mean = 0, costed_mean = 0, collision_checked_mean = 0;
};
// Throws std::runtime_error naming the file when it is missing or malformed
// (an incomplete last line is ignored).
PlannerStats ReadPlannerStats(const std::string& planner_csv);

// Writes OUT/sweep.csv and OUT/summary.md for the given runs (reads their
// directories); returns the two paths.
std::pair<std::string, std::string> WriteSweepResults(const std::string& out_dir,
                                                      const std::vector<SweepRunResult>& runs);

// The hidden `autonovi sweep-child RUN_DIR -- CMD...`: takes the run
// directory's lock and execs CMD holding it; exit code 75 when the directory
// is locked by another process.
constexpr int kRunBusyExitCode = 75;
int SweepChild(const std::string& run_dir, const std::vector<std::string>& command);

}  // namespace autonovi::experiments
