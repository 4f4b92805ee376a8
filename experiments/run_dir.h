// The run directory: the files one `autonovi run` writes (and the suite,
// sweep, corpus and Slurm executors add), who writes each and what it holds,
// and the readers of a saved run (replay, reports).
//
// This list is the contract between the runner, the reports, the plotting
// scripts and replay. README.md's run-directory table is checked against it
// (tests/experiments/run_dir_test.cc), and so is the column schema the Python
// plots read (experiments/run_dir_schema.json).
//
// Each file the project writes has one writer and one reader (a file the
// program does not consume itself is read through its reader by the tests,
// or by the plotting scripts):
//   config.json          bridge::RunConfigToJson (session) / ReadRunConfig
//   status.json          WriteRunStatus (runner) / ReadRunStatus
//   metrics.json         WriteMetricsJson (runner) / ReadMetricsJson
//   ego_log.csv          Session (bridge::EgoLogBaseColumns + EgoLogExtraCells) / LoadRunRecording (behavior)
//   planner.csv          PlannerCsvWriter / ReadPlannerCsv
//   plan_overlay.csv     PlanOverlayWriter / ReadPlanOverlay
//   trace.csv            WriteTraceCsv (experiments/metrics.h) / scripts/plot_runs.py
//   collisions.csv       CollisionsCsvCells (session) / ReadCollisionsCsv
//   sumo_collisions.csv  SumoCollisionsCsvCells (session) / ReadSumoCollisionsCsv
//   summary.json         WriteSessionSummary (session) / ReadSessionSummary
//                        (these three in bridge/session_files.h; the tests read them)
//   sweep_run.json       WriteSweepRun / ReadSweepRun (experiments/sweep.h)
//   exit.json, task_exit.json
//                        WriteTaskExit / ReadTaskExit (experiments/executor.h)
// The names the Python scripts read (CSV columns, metrics.json and
// sweep_run.json keys, sweep.csv's columns) are repeated in
// experiments/run_dir_schema.json, which a test compares with this module.
// The JSON files are structs:
// config.json is bridge::RunConfig (bridge/run_config.h, because the session
// in bridge/ writes it), status.json RunStatus and metrics.json RunMetrics
// (below), each with its (de)serialisation in one place.
//
// The layout's version is config.json "schema_version"
// (bridge::kRunDirSchemaVersion, raised whenever a file gains a key; the
// versions are listed there). Readers take every version up to it, a key
// added later than the directory's version reading as unknown, and reject
// any other with an error naming the file (bridge::CheckRunDirSchemaVersion). The
// primitives every writer and reader uses (WriteFileAtomically, SplitCsvLine,
// CsvWriter) are in bridge/run_output.h, because the session in bridge/ writes
// four of the files.
//
// Failure contract of the readers: a missing, empty, truncated or malformed
// required file throws RunDirError whose message starts with the file's path
// (and line); a truncated fcd.xml (a run killed while SUMO wrote it) is an
// error unless allow_truncated, which keeps its complete steps. Missing
// optional files become warnings. SUMO-free.
#pragma once

#include <cstdio>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "bridge/run_config.h"
#include "bridge/run_output.h"
#include "controller/geometry.h"
#include "controller/planner.h"  // PlanTiming
#include "experiments/metrics.h"  // RunMetrics

namespace autonovi::experiments {

struct RunDirFile {
  const char* name;     // file name inside the run directory
  const char* writer;   // the source file that writes it ("SUMO" for SUMO's own outputs)
  const char* when;     // "always", or the kind of run that has it
  const char* purpose;  // what it holds (one line, as in README.md)
};

// Every file of a run directory, in README order.
const std::vector<RunDirFile>& RunDirFiles();

// The entry named `name`, nullptr when the run directory has no such file.
const RunDirFile* FindRunDirFile(const std::string& name);

class RunDirError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The header of each CSV file of a run directory (ego_log.csv: with the
// runner's extra columns). Throws std::invalid_argument for a name that is
// not one. experiments/run_dir_schema.json holds the same lists for the
// Python scripts (a test compares them).
const std::vector<std::string>& CsvColumns(const std::string& file);
// The CSV files CsvColumns knows.
std::vector<std::string> CsvFiles();

// trace.csv's header (written by experiments/metrics.cc WriteTraceCsv).
const std::vector<std::string>& TraceCsvColumns();

// ------------------------------------------------------------ planner.csv --

// One planning update: counts and stage timings, the decision
// (route_rules_fsm_ms is not logged).
struct PlannerRow {
  double time_s = 0.0;
  PlanTiming timing;
  std::string behavior;
  double target_speed_mps = 0.0, target_steer_rad = 0.0, horizon_used_s = 0.0;
  bool emergency = false;
};

// Header on open, one flushed row per Write.
class PlannerCsvWriter {
 public:
  explicit PlannerCsvWriter(const std::string& path);
  void Write(const PlannerRow& row);

 private:
  bridge::CsvWriter csv_;
};

// Every complete row (columns found by name; an incomplete last line, a run
// killed while writing, is dropped). Throws std::runtime_error naming the
// file (and line) when it is missing, empty, lacks a column or a row has the
// wrong number of fields.
std::vector<PlannerRow> ReadPlannerCsv(const std::string& path);

// ------------------------------------------------------------ ego_log.csv --

// The runner's extra columns of ego_log.csv (after bridge::EgoLogBaseColumns).
const std::vector<std::string>& EgoLogExtraColumns();

// What the runner logs per step beyond the session's columns. Without a plan
// (SUMO's driver) the plan fields are empty cells.
struct EgoLogExtra {
  bool planned = false;  // false: SUMO drives, the plan columns stay empty
  double target_speed_mps = 0.0, target_steer_rad = 0.0, u_t = 0.0, u_phi = 0.0;
  std::string rule;
  bool emergency = false;
  int goal_index = 0;
};
// Its cells, in EgoLogExtraColumns() order.
std::vector<std::string> EgoLogExtraCells(const EgoLogExtra& e);

// ------------------------------------------------------------ status.json --

// Where a run is. Written by the runner (replaced atomically at each change),
// read by the suite, sweep, corpus and Slurm executors.
struct RunStatus {
  std::string state;  // "running", "done", "failed" or "interrupted"
  std::string error;  // why it failed ("" otherwise)
  long pid = -1;      // running: the process that runs the simulation (-1: not written)
  int sumo_pid = -1;  // running with libtraci: the SUMO server process (-1: not written)
};

void WriteRunStatus(const std::string& run_dir, const RunStatus& status);

// status.json of `run_dir`; nullopt when it is missing or not a JSON object.
// A field of the wrong type reads as its default.
std::optional<RunStatus> ReadRunStatus(const std::string& run_dir);

// ------------------------------------------------------------ config.json --

// RUN_DIR/config.json (bridge::RunConfig, bridge/run_config.h). Throws
// RunDirError naming the file when it is missing, not JSON, nested absurdly
// deep, of an unknown schema_version or has a value of the wrong type.
bridge::RunConfig ReadRunConfig(const std::string& run_dir);

// ----------------------------------------------------------- metrics.json --

// metrics.json is RunMetrics (experiments/metrics.h), written and read here
// only. Keys: every field of RunMetrics (MetricsToJson lists them; absent
// values are null; numbers rounded by their unit, bridge::RoundByUnit); "aborted" only when SUMO ended the run, "passed" and
// "verdict" only with a declared outcome, "partial": true only in the
// runner's once-a-second checkpoint of a run still going.

// The JSON object (the one serialisation: the file and the tables below).
nlohmann::json MetricsToJson(const RunMetrics& m);
// Writes `path` (metrics.json) atomically; throws std::runtime_error naming
// the path on failure.
void WriteMetricsJson(const std::string& path, const RunMetrics& m);

// The inverse of MetricsToJson, for a file of run-directory schema version
// `schema_version` (bridge/run_output.h). A key MetricsToJson always writes
// that is missing, or a value of the wrong type, throws RunDirError
// "<path>: <key>: <problem>"; keys it does not know are ignored. A key added
// after `schema_version` may be missing: its field is unknown (nullopt, n/a
// in the tables).
RunMetrics MetricsFromJson(const nlohmann::json& j, const std::string& path,
                           int schema_version = bridge::kRunDirSchemaVersion);

// RUN_DIR/config.json's schema_version (bridge::CheckRunDirSchemaVersion);
// kRunDirSchemaVersion when the directory has no config.json. Throws
// RunDirError naming config.json when it is not JSON or of a version this
// build does not know.
int ReadRunDirSchemaVersion(const std::string& run_dir);

// RUN_DIR/metrics.json, read as of the directory's schema version; nullopt
// when it is missing, not JSON or malformed, or config.json's version is not
// known, with `error` (when given) set to why: the file's problem, or the
// status.json error of a run that failed before writing it.
std::optional<RunMetrics> ReadMetricsJson(const std::string& run_dir, std::string* error = nullptr);

// One scalar of metrics.json for the suite, sweep and corpus tables: nested
// objects' keys joined with '.' ("min_gap_m.vehicle", "planner_ms.p50",
// "comfort.lon_accel_mps2.max"); value is a boolean, integer, number, string
// or null. Arrays (collided_with, verdict, ...) are not columns.
struct MetricColumn {
  std::string key;
  nlohmann::json value;
};
// Every scalar of MetricsToJson(m), in key order.
std::vector<MetricColumn> MetricColumns(const RunMetrics& m);
// The value of `key` in `columns`, nullptr when there is none.
const nlohmann::json* FindMetric(const std::vector<MetricColumn>& columns, const std::string& key);

// ---------------------------------------------------------------- fcd.xml --

enum class FcdKind { kVehicle, kPerson };

// One actor of one FCD timestep, as SUMO wrote it.
struct FcdActor {
  std::string id;
  FcdKind kind = FcdKind::kVehicle;
  double x_m = 0.0;        // front-bumper centre (vehicles), centre (persons)
  double y_m = 0.0;
  double angle_deg = 0.0;  // SUMO angle: degrees clockwise from north
  double speed_mps = 0.0;
  std::string type;        // vType id ("" when not recorded)
  std::string lane;        // vehicles: lane id
  std::string edge;        // persons: edge id
};

struct FcdFrame {
  double time_s = 0.0;
  std::vector<FcdActor> actors;
};

struct FcdData {
  std::vector<FcdFrame> frames;  // in file order (increasing time)
  bool truncated = false;        // the file ended inside the document
};

// Reads the timesteps of an FCD file with from_s <= time <= to_s.
FcdData ReadFcd(const std::string& path, bool allow_truncated = false,
                double from_s = -std::numeric_limits<double>::infinity(),
                double to_s = std::numeric_limits<double>::infinity());

// ------------------------------------------------------- plan_overlay.csv --

// One row: the planner's guiding arc and chosen trajectory at one update.
struct OverlayFrame {
  double time_s = 0.0;
  std::string behavior;
  std::vector<Vec2> guide;       // guiding arc, world metres
  std::vector<Vec2> trajectory;  // chosen trajectory, world metres
};

// The writer: header on open, one flushed row per Write (times %.3f, points
// "x y;x y;..." in centimetres).
class PlanOverlayWriter {
 public:
  explicit PlanOverlayWriter(const std::string& path);
  void Write(const OverlayFrame& row);

 private:
  bridge::CsvWriter csv_;
};

// The reader. A last line without a newline (a run killed while writing) is
// dropped with a warning; any other malformed row throws.
std::vector<OverlayFrame> ReadPlanOverlay(const std::string& path, std::vector<std::string>* warnings);

// ------------------------------------------------------------ a saved run --

// A vType the recorded actors used (from the run's route files).
struct RecordedVType {
  std::string id;
  std::string vclass = "passenger";
  double length_m = -1.0;  // < 0: SUMO default
  double width_m = -1.0;
};

// What replay needs of a run directory: config.json (network, step, ego),
// fcd.xml, plan_overlay.csv (optional) and ego_log.csv's behavior column.
struct RunRecording {
  std::string run_dir;
  std::string net_file;   // absolute
  double step_s = 0.05;
  std::string ego_id = "ego";
  double ego_length_m = 4.5;
  double ego_width_m = 1.8;
  std::vector<RecordedVType> vtypes;
  FcdData fcd;
  std::vector<OverlayFrame> overlay;  // may be empty
  std::vector<std::pair<double, std::string>> behaviors;  // (time, state) from ego_log.csv
  std::vector<std::string> warnings;
};

struct LoadOptions {
  bool allow_truncated = false;
  double from_s = -std::numeric_limits<double>::infinity();
  double to_s = std::numeric_limits<double>::infinity();
};

RunRecording LoadRunRecording(const std::string& run_dir, const LoadOptions& options = {});

}  // namespace autonovi::experiments
