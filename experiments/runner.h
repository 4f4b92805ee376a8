// The closed loop of one run (DESIGN.md, "What runs, each simulation step"):
//
//   SUMO step -> bridge snapshot -> planner (v', phi') -> speed and steering PIDs
//   -> the ego's own physics model -> bridge places the SUMO ego at the
//   integrated pose -> audit, metrics, logs.
//
// With Driver::kSumo the same scenario, route, traffic and seed run with the
// ego driven by SUMO's own car-following and lane-change models (the
// baseline); the same metrics are computed from what SUMO reports.
//
// Run directory (RunOptions::out_dir): everything the bridge writes
// (config.json, ego_log.csv, fcd.xml, collisions, sumo.log, ssm.xml), plus
//   metrics.json   the run's metrics (experiments/metrics.h), written last
//   trace.csv      per-step metrics trace (speed, accelerations, gaps, TTC)
//   planner.csv    per-update planner counts and stage timings (autonovi driver)
//   status.json    {"state": "running" | "done" | "failed" | "interrupted", "error": ...},
//                  rewritten atomically when the state changes
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "dynamics/vehicle_params.h"
#include "experiments/metrics.h"
#include "experiments/plan_trace.h"
#include "experiments/scenario.h"

namespace autonovi::experiments {

enum class Driver { kAutonovi, kSumo };
// "autonovi" / "sumo"; throws std::invalid_argument otherwise.
Driver ParseDriver(const std::string& s);
const char* ToString(Driver d);

struct RunOptions {
  std::string vehicle = "hatchback";
  int seed = 42;
  Driver driver = Driver::kAutonovi;
  std::string out_dir;           // required
  bool gui = false;              // sumo-gui over libtraci (needs a display)
  std::string backend = "libsumo";
  std::optional<double> end_time_s;  // overrides the scenario's
  bool trace_planner = false;    // keep the full planner trace of the last update
  // Updates inside this window are traced in full and written to plan_trace.jsonl.
  PlanTraceWindow plan_trace;
  // A progress line on stderr, rewritten at most once a second (sim time,
  // distance to the goal, real-time factor); the caller sets it when stderr
  // is a terminal. `quiet` overrides it.
  bool progress = false;
  bool quiet = false;
  int control_substeps = 5;      // PID + physics updates per SUMO step
  int candidates = 0;            // candidate controls C per update; <= 0: the planner's default
  // Cost and check every candidate (PlannerConfig::prune_candidates off): the
  // paper's per-update work, for timing experiments. The choice is the same.
  bool full_evaluation = false;
  // The ride envelope (dynamics::kRideAccelMps2, issue "Comfortable
  // driving"): the ego speeds up at no more than 2.2 m/s^2 instead of its
  // whole throttle envelope. Off by default: on the corpus it costs travel
  // time (README "Ride envelope").
  bool ride = false;
  // planner.csv's stage times in the planner thread's CPU time
  // (controller/stage_clock.h) instead of wall-clock time; config.json's
  // "planner_clock" says which. Sweeps set it: their timing figures should not
  // count the time other processes held the core.
  bool cpu_timing = false;
  // SUMO's SSM device on the ego (ssm.xml, ssm_min_ttc_s). On by default: it is
  // the independent cross-check of the TTC metric. When SUMO aborts inside it,
  // RunScenarioSupervised keeps that attempt and repeats the run without it.
  bool ssm = true;
  // Lines added to metrics.json's bridge_warnings (what the supervisor did
  // before this run: a repeat without SSM names the abort it survived).
  std::vector<std::string> notes;
  // SUMO's floating-car data (fcd.xml, what replay shows). On by default; off
  // only to measure what it costs (the step-loop timing experiment).
  bool fcd = true;
  // When set, the wall time of each part of the step loop is written to this
  // JSON file after the run (bridge/step_profile.h; scripts/bench_cosim.sh).
  std::string step_profile_path;
};

struct RunOutcome {
  RunMetrics metrics;
  std::string run_dir;
  bool completed = false;
  std::string aborted;  // SUMO's cause of death, or "interrupted (SIGINT)" ("" when the run ended normally)
  bool interrupted = false;  // SIGINT or SIGTERM ended it early (status.json "interrupted")
  int replans = 0;
  double wall_s = 0.0;
};

// Runs one scenario variant. Throws on bad input (unknown vehicle, unreachable
// goal, SUMO failing to start); status.json then says "failed" with the
// message. When SUMO dies mid-run (bridge::SumoDied: a fatal libsumo error, a
// killed or lost server) nothing is thrown: the outcome's `aborted` names the
// cause, metrics.json is written from what was recorded with "aborted", and
// status.json says "failed". metrics.json is also checkpointed once per
// simulated second ("partial": true) while the run goes on. A SIGINT or
// SIGTERM ends the run at the next step: SUMO is closed normally (its XML
// outputs complete), metrics.json holds what was recorded with "aborted":
// "interrupted (SIGINT)", status.json says "interrupted"; a second signal
// ends the process at once.
// metrics.json's "passed"/"verdict" judge the run by scenario.expect.
RunOutcome RunScenario(const Scenario& scenario, const RunOptions& options);

// After the process that ran `run_dir`'s simulation died without finishing
// (SUMO aborted it, a signal killed it): metrics.json is rewritten from its
// last checkpoint (or, without one, from the run's identity alone) with
// "aborted": cause, "passed": false, and status.json set to `state`
// ("failed" or "interrupted") with the cause.
void RecordAbnormalEnd(const std::string& run_dir, const RunInfo& info, const std::string& cause,
                       const std::string& state);

// SUMO's warnings. SUMO writes each one both to stderr and to its --log file
// (MsgHandler::initOutputOptions: --no-warnings would drop them from both), so
// RunScenarioSupervised does not relay the child's stderr lines that begin
// with kSumoWarningPrefix: they are in the run directory's sumo.log, counted
// in metrics.json (sumo_warnings, sumo_emergency_braking_warnings).
constexpr const char* kSumoWarningPrefix = "Warning: ";
struct SumoWarnings {
  int total = 0;
  int emergency_braking = 0;  // "Vehicle '...' performs emergency braking ..."
};
SumoWarnings CountSumoWarnings(const std::string& sumo_log);

// `autonovi run`'s exit codes.
constexpr int kExitBadInput = 2;
constexpr int kExitSumoDied = 3;
constexpr int kExitInterrupted = 130;

// The folder, inside a run directory, that keeps the attempt SUMO's SSM
// device aborted (RunScenarioSupervised).
constexpr const char* kSsmAbortAttemptDir = "attempt-1-ssm-abort";

// RunScenario in a child process (experiments/process_pool.h RunSupervised),
// so that nothing is lost when SUMO aborts the process: returns 0 when the run
// ended normally (report() was called in the child with its outcome),
// kExitBadInput for bad input, kExitSumoDied when SUMO died (in the child, or
// the child was killed by a signal: RecordAbnormalEnd), kExitInterrupted on
// SIGINT or SIGTERM (passed on to the child: the run stops gracefully; a
// second one kills it and RecordAbnormalEnd keeps the last checkpoint).
// SUMO 1.15's SSM device can abort the process on an ego placed by moveToXY
// (assertions in MSDevice_SSM::determinePET and determineConflictPoint). The
// SSM is a cross-check of the bridge's own TTC and does not act on the
// traffic, so such a run is repeated once with ssm off: the aborted attempt's
// files, recorded as failed, are copied to kSsmAbortAttemptDir inside the run
// directory; the repeat's metrics.json names the abort in bridge_warnings.
int RunScenarioSupervised(const Scenario& scenario, const RunOptions& options,
                          const std::function<void(const RunOutcome&)>& report);

// A scenario built from a user's own SUMO configuration (experiments/sumocfg.h:
// any form SUMO accepts): the ego departs on `from_edge` at `depart_s`
// (default: the configuration's begin) on the rightmost lane that allows
// passenger cars, and drives to the end of `to_edge`. End time: `end_s`, else
// the configuration's end, else a default the runner derives from the route
// (RunScenario prints it and records it in config.json). The configuration's
// step-length, if different, is overridden by the controller's (recorded).
struct SumocfgRequest {
  std::string sumocfg, from_edge, to_edge;
  std::optional<double> depart_s, end_s;
  std::string scratch_dir;  // where SUMO writes the normalized copy (the run directory)
};
Scenario ScenarioFromSumocfg(const SumocfgRequest& request);

// The ego's start for a scenario with ego.auto_lane_and_pos (a --sumocfg
// run): the departure lane as SUMO's departLane="best" picks it, the
// rightmost lane allowing passenger cars from which the route to the first
// goal goes on without a lane change (the rightmost allowed lane when none
// does), and the front bumper one vehicle length (plus 0.5 m) into it.
// Throws UserError naming the edge when it is unknown, internal or has no
// lane for passenger cars.
void ResolveAutoStart(const RoadMap& map, const dynamics::VehicleParams& vehicle, Scenario* scenario);

}  // namespace autonovi::experiments
