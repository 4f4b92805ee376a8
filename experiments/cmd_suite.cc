// `autonovi suite`: every scenario variant x every vehicle x both drivers
// (AutonoVi and SUMO's own driver), one SUMO process per run, --jobs at a
// time. Finished runs (status.json "done" with a metrics.json) are kept, so an
// interrupted suite started again redoes only the rest. Writes
//   OUT/runs/<scenario>-<vehicle>-<driver>/   one run directory each
//   OUT/results.csv                           one row per run
//   OUT/report.md                             results table, AutonoVi | SUMO side by side
//   OUT/*.png                                 speed profiles, ego paths, gaps (scripts/plot_runs.py)
// With --executor slurm the runs go to a Slurm job array instead
// (experiments/executor.h) and the collect job `autonovi suite collect OUT`
// writes the same results.csv, report.md and plots from the run directories.
#include <signal.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <thread>

#include <fmt/format.h>

#include "dynamics/vehicle_params.h"
#include "bridge/run_output.h"
#include "experiments/cli_registry.h"
#include "experiments/executor.h"
#include "experiments/process_pool.h"
#include "experiments/run_dir.h"
#include "experiments/scenario.h"
#include "experiments/suite_report.h"

namespace autonovi::experiments {
namespace {

namespace fs = std::filesystem;

struct SuiteArgs {
  std::string out = "out/suite";
  int jobs = 0;  // 0: the number of cores
  bool jobs_given = false;
  bool force = false;
  std::vector<std::string> vehicles = dynamics::VehicleNames();
  std::vector<std::string> drivers = {"autonovi", "sumo"};
  std::vector<std::string> only;  // scenario names (prefix match on the full name)
  int seed = 42;
  bool no_plots = false;
  ExecutorOptions executor;
  std::string collect_out, collect_submission;
};

// DIR/suite.json: what the collect job needs (the runs, in report order).
nlohmann::json SuiteJson(const std::vector<SuiteRun>& runs, const std::string& out, bool plots) {
  nlohmann::json r = nlohmann::json::array();
  for (const auto& x : runs) {
    r.push_back({{"scenario", x.scenario}, {"vehicle", x.vehicle}, {"driver", x.driver}, {"seed", x.seed},
                 {"run_dir", x.run_dir}});
  }
  return {{"out", out}, {"plots", plots}, {"runs", r}};
}

int Collect(const SuiteArgs& a) {
  std::string dir = a.collect_submission;
  if (dir.empty()) {
    const auto subs = SubmissionDirs(a.collect_out);
    if (subs.empty()) throw UserError(fmt::format("{}: no Slurm submission (no slurm/<n>/tasks.jsonl)", a.collect_out));
    dir = subs.back();
  }
  const fs::path file = fs::path(dir) / "suite.json";
  std::ifstream f(file);
  if (!f) throw UserError(fmt::format("{}: cannot open", file.string()));
  std::vector<SuiteRun> runs;
  std::string out;
  bool plots = false;
  try {
    const nlohmann::json j = nlohmann::json::parse(f);
    out = j.at("out").get<std::string>();
    plots = j.at("plots").get<bool>();
    for (const auto& r : j.at("runs")) {
      runs.push_back({r.at("scenario").get<std::string>(), r.at("vehicle").get<std::string>(),
                      r.at("driver").get<std::string>(), r.at("seed").get<int>(), r.at("run_dir").get<std::string>()});
    }
  } catch (const nlohmann::json::exception& e) {
    throw UserError(fmt::format("{}: {}", file.string(), e.what()));
  }
  const SuiteSummary summary = WriteSuiteReport(out, runs, plots);
  fmt::print("suite: {} runs, {} failed; report {}\n", runs.size(), summary.failed,
             (fs::path(out) / "report.md").string());
  return summary.failed > 0 ? 1 : 0;
}

// The seed a finished run was run with (config.json run_info.seed), -1 if unknown:
// a run directory's name does not hold the seed, so a suite with another
// --seed redoes the run instead of keeping it.
int RunSeed(const std::string& run_dir) {
  try {
    return ReadRunConfig(run_dir).session.seed;
  } catch (const RunDirError&) {
    return -1;
  }
}

bool Selected(const std::vector<std::string>& only, const std::string& full_name) {
  if (only.empty()) return true;
  for (const auto& o : only) {
    if (full_name == o || full_name.rfind(o + ":", 0) == 0) return true;
  }
  return false;
}

int Suite(const SuiteArgs& args, const CLI::App* collect) {
  if (collect->parsed()) return Collect(args);
  if (args.jobs_given) RequireAtLeast("--jobs", args.jobs, 1);
  RequireAtLeast("--seed", args.seed, 0);
  for (const auto& v : args.vehicles) RequireOneOf("--vehicles", v, dynamics::VehicleNames());
  for (const auto& d : args.drivers) RequireOneOf("--drivers", d, {"autonovi", "sumo"});
  ValidateExecutor(args.executor);
  SuiteArgs a = args;
  const bool slurm = a.executor.kind == "slurm";
  // Every node sees the shared filesystem from its own working directory.
  if (slurm) a.out = fs::absolute(a.out).lexically_normal().string();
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
  // A suite's own earlier output is resumed.
  RefuseExistingOutput("--out", a.out, a.force, [](const std::string& d) {
    return fs::is_directory(fs::path(d) / "runs") || fs::exists(fs::path(d) / "results.csv");
  }, "`autonovi suite`");
  fs::create_directories(fs::path(a.out) / "runs");
  const int jobs = a.jobs > 0 ? a.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::vector<Task> todo;
  std::vector<size_t> todo_index;
  for (size_t i = 0; i < runs.size(); ++i) {
    if (RunFinished(runs[i].run_dir) && RunSeed(runs[i].run_dir) == runs[i].seed) continue;
    fs::create_directories(runs[i].run_dir);
    todo.push_back({fs::path(runs[i].run_dir).filename().string(),
                    {SelfExecutable(), "run", runs[i].scenario, "--vehicle", runs[i].vehicle, "--driver",
                     runs[i].driver, "--seed", std::to_string(runs[i].seed), "--out", runs[i].run_dir, "--force"},
                    runs[i].run_dir,
                    (fs::path(runs[i].run_dir) / "stdout.log").string(), ""});
    todo_index.push_back(i);
  }
  if (slurm) {
    const std::string dir = NewSubmissionDir(a.out);
    bridge::WriteJsonFile((fs::path(dir) / "suite.json").string(), SuiteJson(runs, a.out, !a.no_plots));
    SlurmOptions so = a.executor.slurm;
    if (so.job_name == "autonovi") so.job_name = "autonovi-suite";
    const SlurmSubmission sub =
        SubmitToSlurm(dir, todo, {SelfExecutable(), "suite", "collect", a.out, "--submission", dir}, so);
    std::string arrays;
    for (const auto& id : sub.array_job_ids) arrays += (arrays.empty() ? "" : ",") + id;
    fmt::print("suite: {} runs, {} finished earlier, {} submitted (job array {}); collect job {} writes {}/report.md\n"
               "  scripts: {}\n  progress: autonovi status {}\n",
               runs.size(), runs.size() - todo.size(), todo.size(), arrays.empty() ? "none" : arrays,
               sub.collect_job_id, a.out, sub.dir, a.out);
    return 0;
  }
  fmt::print("suite: {} runs, {} to do, {} in parallel -> {}\n", runs.size(), todo.size(), jobs, a.out);
  std::fflush(stdout);
  size_t done = 0;
  int failed = 0;
  RunTasksLocally(todo, jobs, [&](size_t k, const ChildResult& r) {
    ++done;
    const SuiteRun& run = runs[todo_index[k]];
    const bool ok = r.exit_code == 0;
    if (!ok) ++failed;
    fmt::print("[{}/{}] {} {} {}: {} ({:.1f} s)\n", done, todo.size(), run.scenario, run.vehicle,
               run.driver,
               ok                        ? "ok"
               : r.exit_code == 130      ? std::string("interrupted")
                                         : fmt::format("FAILED (exit {}, signal {})", r.exit_code, r.signal),
               r.wall_s);
    std::fflush(stdout);
  });
  if (const int sig = InterruptedBy(); sig != 0) {
    int finished = 0;
    for (const SuiteRun& r : runs) finished += RunFinished(r.run_dir) ? 1 : 0;
    fmt::print("suite: interrupted ({}); {} of {} runs finished; started again it redoes only the rest\n",
               sig == SIGINT ? "SIGINT" : "SIGTERM", finished, runs.size());
    return 130;
  }
  const SuiteSummary summary = WriteSuiteReport(a.out, runs, !a.no_plots);
  for (const auto& [driver, t] : summary.by_driver) {
    fmt::print("suite: {}: {} of {} runs passed their declared outcome, {} collisions ({} at fault)\n", driver,
               t.passed, t.runs, t.collisions, t.collisions_at_fault);
  }
  fmt::print("suite: {} runs, {} without metrics; report {}\n", runs.size(), summary.failed,
             (fs::path(a.out) / "report.md").string());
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
      app.add_flag("--force", a->force, "Write into an existing directory that is not a suite's output");
      AddExecutorOptions(app, &a->executor);
      CLI::App* collect = app.add_subcommand(
          "collect", "Write results.csv, report.md and plots of a Slurm suite from its run directories");
      collect->add_option("out", a->collect_out, "The suite's output directory")->required();
      collect->add_option("--submission", a->collect_submission,
                          "Submission directory OUT/slurm/<n> (default: the latest)");
      CLI::Option* jobs = app.get_option("--jobs");
      return [a, collect, jobs] {
        a->jobs_given = jobs->count() > 0;
        return Suite(*a, collect);
      };
    });

}  // namespace
}  // namespace autonovi::experiments
