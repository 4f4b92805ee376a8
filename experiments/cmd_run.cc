// `autonovi run`: one scenario variant, one vehicle, one driver.
//
//   autonovi run SCENARIO --vehicle hatchback|sports|suv [--seed N] [--out DIR]
//                [--driver autonovi|sumo] [--gui]
//   autonovi run --sumocfg FILE.sumocfg --from EDGE --to EDGE [--depart T] ...
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "dynamics/vehicle_params.h"
#include "bridge/run_output.h"
#include "experiments/cli_registry.h"
#include "experiments/run_dir.h"
#include "experiments/runner.h"
#include "experiments/scenario.h"

namespace autonovi::experiments {
namespace {

struct RunArgs {
  std::string scenario;
  std::string vehicle = "hatchback";
  int seed = 42;
  std::string out;
  std::string driver = "autonovi";
  bool gui = false;
  std::string backend = "libsumo";
  std::string sumocfg, from, to;
  std::optional<double> depart_s;
  std::optional<double> end_s;
  bool no_ssm = false;
  bool no_fcd = false;
  std::string step_profile;
  int control_substeps = 5;
  std::optional<int> candidates;  // default: the planner's
  bool full_evaluation = false;
  bool ride = false;
  std::string plan_trace;  // FROM:TO
  bool cpu_timing = false;
  bool force = false;
};

// Every check of the arguments that needs no file and no SUMO: run before
// anything is read, started or written.
void ValidateArgs(const RunArgs& a) {
  RequireAtLeast("--seed", a.seed, 0);
  if (!a.step_profile.empty()) {
    const std::filesystem::path dir = std::filesystem::absolute(a.step_profile).parent_path();
    if (!bridge::IsDirectoryPath(dir.string())) {
      throw BadArgument("--step-profile", a.step_profile, "its directory does not exist");
    }
  }
  try {
    dynamics::VehicleByName(a.vehicle);
  } catch (const std::invalid_argument&) {
    throw BadArgument("--vehicle", a.vehicle,
                      fmt::format("unknown vehicle (valid: {})", fmt::join(dynamics::VehicleNames(), ", ")));
  }
  RequireOneOf("--driver", a.driver, {"autonovi", "sumo"});
  RequireOneOf("--backend", a.backend, {"libsumo", "libtraci"});
  RequireAtLeast("--control-substeps", a.control_substeps, 1);
  if (a.candidates) RequireAtLeast("--candidates", *a.candidates, 1);
  if (!a.plan_trace.empty()) {
    try {
      ParsePlanTraceWindow("--plan-trace", a.plan_trace);
    } catch (const std::invalid_argument& e) {
      throw BadArgument("--plan-trace", a.plan_trace, "expected FROM:TO in seconds with 0 <= FROM <= TO");
    }
  }
  if (a.end_s) RequirePositive("--end", *a.end_s);
  if (a.depart_s) RequireNonNegative("--depart", *a.depart_s);
  if (a.depart_s && a.end_s && !(*a.end_s > *a.depart_s)) {
    throw BadArgument("--end", fmt::format("{}", *a.end_s), fmt::format("is not after --depart {}", *a.depart_s));
  }
  if (a.sumocfg.empty()) {
    // Without a configuration the scenario fixes the ego's start, goal and departure.
    const std::string why = a.scenario.empty()
                                ? "only with --sumocfg FILE"
                                : fmt::format("only with --sumocfg (scenario '{}' sets the ego's start, goal "
                                              "and departure)", a.scenario);
    if (!a.from.empty()) throw BadArgument("--from", a.from, why);
    if (!a.to.empty()) throw BadArgument("--to", a.to, why);
    if (a.depart_s) throw BadArgument("--depart", fmt::format("{}", *a.depart_s), why);
    return;
  }
  if (!a.scenario.empty()) {
    throw BadArgument("--sumocfg", a.sumocfg,
                      fmt::format("give either SCENARIO ('{}') or --sumocfg, not both", a.scenario));
  }
  if (a.from.empty()) throw BadArgument("--from", "", "--sumocfg needs --from EDGE (the ego's departure edge)");
  if (a.to.empty()) throw BadArgument("--to", "", "--sumocfg needs --to EDGE (the ego's destination edge)");
  // SUMO names the edges inside junctions ':<junction>_<n>'; a route runs
  // between normal edges.
  const char* kInternal = "is an internal (junction) edge; give a normal edge";
  if (a.from.front() == ':') throw BadArgument("--from", a.from, kInternal);
  if (a.to.front() == ':') throw BadArgument("--to", a.to, kInternal);
  // The goal counts as reached once the ego is on the destination edge: on
  // the departure edge that is at once.
  if (a.from == a.to) throw BadArgument("--to", a.to, "is the departure edge (--from); give another edge");
}

// --out, or out/<run id>-<vehicle>-<driver>-s<seed>.
std::string OutDir(const RunArgs& a, const std::string& run_id) {
  return !a.out.empty() ? a.out : fmt::format("out/{}-{}-{}-s{}", run_id, a.vehicle, a.driver, a.seed);
}

// An earlier run's directory is kept unless --force; with --force its
// status.json and metrics.json go first, so that a finished earlier run does
// not pass for this one should this one fail early.
void PrepareOutDir(const RunArgs& a, const std::string& dir) {
  RefuseExistingOutput("--out", dir, a.force);
  if (!a.force) return;
  for (const char* stale : {"status.json", "metrics.json"}) std::filesystem::remove(std::filesystem::path(dir) / stale);
}

// The one line about SUMO's warnings (in sumo.log, counted in metrics.json),
// printed here, after the simulation process ended, so that it always follows
// the result line.
void PrintSumoWarnings(const std::string& run_dir) {
  // A run that ended before writing metrics.json said why on its own.
  const std::optional<RunMetrics> m = ReadMetricsJson(run_dir);
  if (!m || m->sumo_warnings.value_or(0) == 0) return;
  const int n = *m->sumo_warnings;
  fmt::print(stderr, "autonovi run: {} SUMO warning{} ({} of them emergency braking) in {}/sumo.log\n", n,
             n == 1 ? "" : "s", m->sumo_emergency_braking_warnings.value_or(0), run_dir);
}

int Run(const RunArgs& a) {
  ValidateArgs(a);
  Scenario sc;
  if (!a.sumocfg.empty()) {
    SumocfgRequest req;
    req.sumocfg = a.sumocfg;
    req.from_edge = a.from;
    req.to_edge = a.to;
    req.depart_s = a.depart_s;
    req.end_s = a.end_s;
    req.scratch_dir = OutDir(a, std::filesystem::path(a.sumocfg).stem().string());
    PrepareOutDir(a, req.scratch_dir);
    sc = ScenarioFromSumocfg(req);
  } else {
    if (a.scenario.empty()) {
      throw UserError(fmt::format("no scenario given (valid: {})", fmt::join(ScenarioNames(DataDir()), ", ")));
    }
    try {
      sc = LoadScenario(a.scenario, DataDir());
    } catch (const ScenarioError& e) {
      throw UserError(e.what());
    }
    if (a.end_s && !(*a.end_s > sc.ego.depart_s)) {
      throw BadArgument("--end", fmt::format("{}", *a.end_s),
                        fmt::format("is not after the ego's departure at {} s ({})", sc.ego.depart_s, sc.source_file));
    }
    PrepareOutDir(a, OutDir(a, sc.RunId()));
  }
  RunOptions o;
  o.vehicle = a.vehicle;
  o.seed = a.seed;
  o.driver = ParseDriver(a.driver);
  o.gui = a.gui;
  o.backend = a.gui ? "libtraci" : a.backend;
  o.control_substeps = a.control_substeps;
  o.candidates = a.candidates.value_or(0);
  o.full_evaluation = a.full_evaluation;
  o.ride = a.ride;
  if (!a.plan_trace.empty()) o.plan_trace = ParsePlanTraceWindow("--plan-trace", a.plan_trace);
  o.cpu_timing = a.cpu_timing;
  if (a.end_s) o.end_time_s = *a.end_s;
  o.ssm = !a.no_ssm;
  o.fcd = !a.no_fcd;
  o.step_profile_path = a.step_profile;
  // Decided here: the simulation process's stderr is a pipe to this one.
  o.progress = ::isatty(STDERR_FILENO) != 0;
  o.out_dir = OutDir(a, !a.sumocfg.empty() ? std::filesystem::path(a.sumocfg).stem().string() : sc.RunId());
  const int rc = RunScenarioSupervised(sc, o, [&](const RunOutcome& r) {
    const RunMetrics& m = r.metrics;
    fmt::print("{} {} {} seed {}: {} in {:.1f} s sim ({:.1f} s wall), {:.0f} m, collisions {} ({} at fault), "
               "min gap vehicle {}, planner p50 {} ms, {} -> {}\n",
               sc.FullName(), a.vehicle, a.driver, a.seed, m.completed ? "completed" : "NOT completed",
               m.travel_time_s, r.wall_s, m.distance_m, m.collisions, m.collisions_ego_at_fault,
               m.min_gap_vehicle_m ? fmt::format("{:.2f} m", *m.min_gap_vehicle_m) : "-",
               m.planner_ms ? fmt::format("{:.3f}", m.planner_ms->p50) : "-",
               !r.aborted.empty() ? "ABORTED: " + r.aborted
                                  : (m.verdict && m.verdict->passed ? std::string("passed") : std::string("FAILED")),
               r.run_dir);
  });
  PrintSumoWarnings(o.out_dir);
  return rc;
}

const CommandRegistrar kRegistrar(
    "run", "Run one scenario variant with one ego vehicle (writes a run directory)",
    [](CLI::App& app) -> CommandAction {
      auto a = std::make_shared<RunArgs>();
      app.add_option("scenario", a->scenario, "Scenario name (e.g. bicycle, car_entering:30mph_both) or .json file");
      app.add_option("--vehicle", a->vehicle, "Ego vehicle: hatchback, sports, suv")->capture_default_str();
      app.add_option("--seed", a->seed, "SUMO random seed")->capture_default_str();
      app.add_option("--out", a->out, "Run directory (default out/<scenario>-<vehicle>-<driver>-s<seed>)");
      app.add_flag("--force", a->force, "Write into an existing, non-empty run directory (its run's files are replaced)");
      app.add_option("--driver", a->driver, "Who drives the ego: autonovi or sumo (SUMO's own models)")
          ->capture_default_str();
      app.add_flag("--gui", a->gui, "Show the run in sumo-gui (libtraci)");
      app.add_option("--backend", a->backend, "libsumo (in-process) or libtraci")->capture_default_str();
      app.add_option("--sumocfg", a->sumocfg, "Drive the ego in your own SUMO configuration");
      app.add_option("--from", a->from, "With --sumocfg: the ego's departure edge");
      app.add_option("--to", a->to, "With --sumocfg: the ego's destination edge");
      app.add_option("--depart", a->depart_s, "With --sumocfg: departure time (s; default: the configuration's begin)");
      app.add_option("--end", a->end_s,
                     "End time (s); default: the scenario's, or the configuration's end, or (neither) a "
                     "default derived from the route, printed and recorded in config.json");
      app.add_flag("--no-ssm", a->no_ssm, "Switch SUMO's SSM device (ssm.xml, the TTC cross-check) off");
      app.add_flag("--no-fcd", a->no_fcd,
                   "Switch SUMO's floating-car data (fcd.xml, what replay shows) off: to measure its cost or save disk");
      app.add_option("--step-profile", a->step_profile,
                     "Write the wall time of each part of the step loop to this JSON file (scripts/bench_cosim.sh)");
      app.add_option("--candidates", a->candidates,
                     "Candidate controls per planning update (default: the planner's, 150)");
      app.add_flag("--ride", a->ride,
                   "Speed up at no more than 2.2 m/s^2 (the ride envelope, within nuPlan's comfort bound) "
                   "instead of the vehicle's whole throttle envelope");
      app.add_flag("--full-evaluation", a->full_evaluation,
                   "Check and cost every candidate each update (no branch and bound; same choice, "
                   "the paper's per-update work for timing)");
      app.add_option("--plan-trace", a->plan_trace,
                     "Write the planner's full trace (route, stops, guide, every candidate's fate and cost, "
                     "predictions) of the updates in FROM:TO seconds to plan_trace.jsonl "
                     "(scripts/plan_trace.py prints it)");
      app.add_flag("--cpu-timing", a->cpu_timing,
                   "planner.csv's stage times in the planner thread's CPU time, not wall-clock time "
                   "(a few microseconds more per update; sweeps set it)");
      app.add_option("--control-substeps", a->control_substeps, "PID/physics updates per SUMO step")
          ->capture_default_str();
      return [a] { return Run(*a); };
    });

}  // namespace
}  // namespace autonovi::experiments
