// `autonovi suite`: every scenario variant x every vehicle x both drivers
// (AutonoVi and SUMO's own driver), one SUMO process per run, --jobs at a
// time. Finished runs (status.json "done" with a metrics.json) are kept, so an
// interrupted suite started again redoes only the rest. Writes
//   OUT/runs/<scenario>-<vehicle>-<driver>/   one run directory each
//   OUT/results.csv                           one row per run
//   OUT/report.md                             results table, AutonoVi | SUMO side by side
//   OUT/*.png                                 speed profiles, ego paths, gaps (scripts/plot_runs.py)
#include <filesystem>
#include <memory>
#include <thread>

#include <fmt/format.h>

#include "dynamics/vehicle_params.h"
#include "experiments/cli_registry.h"
#include "experiments/process_pool.h"
#include "experiments/scenario.h"
#include "experiments/suite_report.h"

namespace autonovi::experiments {
namespace {

namespace fs = std::filesystem;

struct SuiteArgs {
  std::string out = "out/suite";
  int jobs = 0;
  std::vector<std::string> vehicles = dynamics::VehicleNames();
  std::vector<std::string> drivers = {"autonovi", "sumo"};
  std::vector<std::string> only;  // scenario names (prefix match on the full name)
  int seed = 42;
  bool no_plots = false;
};

bool Selected(const std::vector<std::string>& only, const std::string& full_name) {
  if (only.empty()) return true;
  for (const auto& o : only) {
    if (full_name == o || full_name.rfind(o + ":", 0) == 0) return true;
  }
  return false;
}

int Suite(const SuiteArgs& a) {
  std::vector<SuiteRun> runs;
  for (const Scenario& sc : LoadAllScenarios(DataDir())) {
    if (!Selected(a.only, sc.FullName())) continue;
    for (const auto& v : a.vehicles) {
      dynamics::VehicleByName(v);
      for (const auto& d : a.drivers) {
        SuiteRun r;
        r.scenario = sc.FullName();
        r.vehicle = v;
        r.driver = d;
        r.seed = a.seed;
        r.run_dir = (fs::path(a.out) / "runs" / fmt::format("{}-{}-{}", sc.RunId(), v, d)).string();
        runs.push_back(r);
      }
    }
  }
  if (runs.empty()) throw UserError("no scenario matches the selection");
  fs::create_directories(fs::path(a.out) / "runs");
  const int jobs = a.jobs > 0 ? a.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::vector<ChildJob> todo;
  std::vector<size_t> todo_index;
  for (size_t i = 0; i < runs.size(); ++i) {
    if (RunFinished(runs[i].run_dir)) continue;
    fs::create_directories(runs[i].run_dir);
    todo.push_back({{SelfExecutable(), "run", runs[i].scenario, "--vehicle", runs[i].vehicle, "--driver",
                     runs[i].driver, "--seed", std::to_string(runs[i].seed), "--out", runs[i].run_dir},
                    (fs::path(runs[i].run_dir) / "stdout.log").string()});
    todo_index.push_back(i);
  }
  fmt::print("suite: {} runs, {} to do, {} in parallel -> {}\n", runs.size(), todo.size(), jobs, a.out);
  std::fflush(stdout);
  size_t done = 0;
  int failed = 0;
  RunChildren(todo, jobs, [&](size_t k, const ChildResult& r) {
    ++done;
    const SuiteRun& run = runs[todo_index[k]];
    const bool ok = r.exit_code == 0;
    if (!ok) ++failed;
    fmt::print("[{}/{}] {} {} {}: {} ({:.1f} s)\n", done, todo.size(), run.scenario, run.vehicle,
               run.driver, ok ? "ok" : fmt::format("FAILED (exit {}, signal {})", r.exit_code, r.signal),
               r.wall_s);
    std::fflush(stdout);
  });
  const SuiteSummary summary = WriteSuiteReport(a.out, runs, !a.no_plots);
  for (const auto& [driver, pd] : summary.passed_by_driver) {
    fmt::print("suite: {}: {} of {} runs passed their declared outcome\n", driver, pd.first, pd.second);
  }
  fmt::print("suite: {} runs, {} without metrics, {} AutonoVi collisions; report {}\n", runs.size(),
             summary.failed, summary.collisions, (fs::path(a.out) / "report.md").string());
  return summary.failed > 0 ? 1 : 0;
}

const CommandRegistrar kRegistrar(
    "suite", "Run every scenario variant for every vehicle and both drivers; write a report",
    [](CLI::App& app) -> CommandAction {
      auto a = std::make_shared<SuiteArgs>();
      app.add_option("--out", a->out, "Output directory")->capture_default_str();
      app.add_option("--jobs", a->jobs, "Runs in parallel (default: number of cores)");
      app.add_option("--vehicles", a->vehicles, "Vehicles")->capture_default_str();
      app.add_option("--drivers", a->drivers, "Drivers: autonovi, sumo")->capture_default_str();
      app.add_option("--only", a->only, "Only these scenarios (name or name:variant)");
      app.add_option("--seed", a->seed, "SUMO seed of every run")->capture_default_str();
      app.add_flag("--no-plots", a->no_plots, "Skip the PNG plots");
      return [a] { return Suite(*a); };
    });

}  // namespace
}  // namespace autonovi::experiments
