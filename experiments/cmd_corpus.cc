// `autonovi corpus`: networks nobody tuned the planner on (issue 10).
//
//   autonovi corpus generate --out DIR [--seed S] [--count N]
//   autonovi corpus run DIR [--jobs N] [--out OUT] [--drivers autonovi,sumo] [--cases N] [--no-fcd] [--ride]
//                   [--executor local|slurm] [--slurm-partition P] [--slurm-time T] ...
//   autonovi corpus report OUT
//
// `run` drives every case with each driver on the same traffic, seed and
// route, one `autonovi run --sumocfg ...` child process per run, and writes
//   OUT/runs/<case>-<driver>/   one run directory each (stdout.log: its output)
//   OUT/corpus.csv, OUT/corpus.md
//   OUT/corpus_run.json         the corpus directory and drivers (for `report`)
// Finished runs (status.json "done" with a metrics.json) are kept, so an
// interrupted corpus started again redoes only the rest. A run that fails
// (SUMO died: exit 3; bad input: exit 2) is recorded with its error and the
// corpus goes on. With --executor slurm the runs go to a Slurm job array
// (experiments/executor.h) and a collect job runs `autonovi corpus report OUT`.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <thread>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "experiments/cli_registry.h"
#include "experiments/corpus.h"
#include "experiments/corpus_report.h"
#include "experiments/executor.h"
#include "experiments/process_pool.h"
#include "experiments/suite_report.h"

namespace autonovi::experiments {
namespace {

namespace fs = std::filesystem;

struct CorpusArgs {
  // generate
  std::string gen_out;
  uint64_t seed = kDefaultCorpusSeed;
  int count = kDefaultCorpusCount;
  int attempts = 4;
  // run
  std::string dir;
  std::string out;
  int jobs = 1;
  int first_cases = 0;
  std::vector<std::string> drivers = {"autonovi", "sumo"};
  bool no_fcd = false;
  bool ride = false;
  ExecutorOptions executor;
  // report
  std::string report_out;
  bool force = false;
};

void PrintHeadline(const CorpusHeadline& h, const std::vector<std::string>& drivers, const std::string& md) {
  for (const auto& d : drivers) {
    const auto it = h.drivers.find(d);
    if (it == h.drivers.end()) continue;
    const DriverTotals& t = it->second;
    fmt::print("corpus: {:8s} runs {}, failed {}, passed {}, at-fault collisions {}, completed {}\n", d, t.runs,
               t.failed, t.passed_known ? std::to_string(t.passed) : "n/a",
               t.at_fault_known ? std::to_string(t.at_fault) : "n/a",
               t.completed_known ? std::to_string(t.completed) : "n/a");
  }
  fmt::print("corpus: AutonoVi completes {}/{} where SUMO's driver completes; travel-time ratio {} over {} cases; "
             "deadlocks {}; report {}\n",
             h.autonovi_completed_where_sumo, h.sumo_completed,
             h.travel_time_ratio ? fmt::format("{:.3f}", *h.travel_time_ratio) : "n/a", h.both_completed,
             h.deadlock_known ? std::to_string(h.deadlocks) : "n/a", md);
  if (h.sumo_clean > 0) {
    fmt::print("corpus: SUMO-clean cases: AutonoVi completes {}/{}; travel-time ratio {} over {} cases\n",
               h.autonovi_completed_where_clean, h.sumo_clean,
               h.travel_time_ratio_clean ? fmt::format("{:.3f}", *h.travel_time_ratio_clean) : "n/a",
               h.both_completed_clean);
  }
}

int Generate(const CorpusArgs& a) {
  // An earlier corpus is regenerated case by case (its results/ stay).
  RefuseExistingOutput("--out", a.gen_out, a.force, [](const std::string& d) {
    return fs::exists(fs::path(d) / "corpus.json");
  }, "`autonovi corpus generate`");
  RequireAtLeast("--count", a.count, 1);
  RequireAtLeast("--attempts", a.attempts, 1);
  GenerateOptions o;
  o.out = a.gen_out;
  o.seed = a.seed;
  o.count = a.count;
  o.attempts = a.attempts;
  const GenerateSummary s = GenerateCorpus(o);
  fmt::print("corpus: {} cases in {} (seed {}), {} failed\n", s.generated.size(), a.gen_out, a.seed,
             s.failures.size());
  for (const auto& f : s.failures) fmt::print("corpus: failed: {}\n", f);
  return s.failures.empty() ? 0 : 1;
}

void Progress(bool tty, size_t done, size_t total, int failed, const std::string& what) {
  if (tty) {
    const int width = 30;
    const int filled = total > 0 ? static_cast<int>(width * done / total) : width;
    fmt::print("\r[{}{}] {}/{} failed {} | {:<40.40s}", std::string(static_cast<size_t>(filled), '#'),
               std::string(static_cast<size_t>(width - filled), '.'), done, total, failed, what);
    if (done == total) fmt::print("\n");
  } else {
    fmt::print("[{}/{}] {}\n", done, total, what);
  }
  std::fflush(stdout);
}

int Run(const CorpusArgs& a) {
  RequireAtLeast("--jobs", a.jobs, 1);
  RequireAtLeast("--cases", a.first_cases, 0);
  for (const auto& d : a.drivers) RequireOneOf("--drivers", d, {"autonovi", "sumo"});
  std::vector<CorpusCase> cases = LoadCorpus(a.dir);
  if (a.first_cases > 0 && static_cast<size_t>(a.first_cases) < cases.size()) {
    cases.resize(static_cast<size_t>(a.first_cases));
  }
  ValidateExecutor(a.executor);
  const bool slurm = a.executor.kind == "slurm";
  std::string out = a.out.empty() ? (fs::path(a.dir) / "results").string() : a.out;
  // A corpus run's own earlier output is resumed.
  RefuseExistingOutput("--out", out, a.force, [](const std::string& d) {
    return fs::exists(fs::path(d) / "corpus_run.json");
  }, "`autonovi corpus run`");
  // Every node sees the shared filesystem from its own working directory.
  if (slurm) out = fs::absolute(out).lexically_normal().string();
  fs::create_directories(fs::path(out) / "runs");
  {
    nlohmann::json j;
    j["corpus"] = fs::absolute(a.dir).lexically_normal().string();
    j["drivers"] = a.drivers;
    j["cases"] = nlohmann::json::array();
    for (const auto& c : cases) j["cases"].push_back(c.name);
    std::ofstream(fs::path(out) / "corpus_run.json") << j.dump(2) << "\n";
  }
  std::vector<ChildJob> todo;
  std::vector<std::string> what, dirs;
  for (const CorpusCase& c : cases) {
    for (const auto& d : a.drivers) {
      const std::string run_dir = CorpusRunDir(out, c.name, d);
      if (RunFinished(run_dir)) continue;
      fs::remove_all(run_dir);  // a failed or interrupted attempt leaves nothing behind
      fs::create_directories(run_dir);
      todo.push_back({{SelfExecutable(), "run", "--sumocfg", fs::absolute(c.SumocfgPath()).string(), "--from",
                       c.from, "--to", c.to, "--depart", fmt::format("{}", c.depart_s), "--end",
                       fmt::format("{}", c.end_s), "--vehicle", c.vehicle, "--driver", d, "--seed",
                       std::to_string(c.seed), "--out", run_dir, "--force"},
                      (fs::path(run_dir) / "stdout.log").string()});
      if (a.no_fcd) todo.back().argv.push_back("--no-fcd");
      if (a.ride && d == "autonovi") todo.back().argv.push_back("--ride");
      what.push_back(fmt::format("{} {}", c.name, d));
      dirs.push_back(run_dir);
    }
  }
  if (slurm) {
    std::vector<Task> tasks;
    for (size_t k = 0; k < todo.size(); ++k) {
      tasks.push_back({what[k], todo[k].argv, dirs[k], todo[k].log_file, (fs::path(dirs[k]) / "exit.json").string()});
    }
    const std::string sub_dir = NewSubmissionDir(out);
    SlurmOptions so = a.executor.slurm;
    if (so.job_name == "autonovi") so.job_name = "autonovi-corpus";
    const SlurmSubmission sub = SubmitToSlurm(sub_dir, tasks, {SelfExecutable(), "corpus", "report", out}, so);
    std::string arrays;
    for (const auto& id : sub.array_job_ids) arrays += (arrays.empty() ? "" : ",") + id;
    fmt::print("corpus: {} cases x {} drivers, {} runs submitted (job array {}); collect job {} writes {}/corpus.md\n"
               "  scripts: {}\n  progress: autonovi status {}\n",
               cases.size(), a.drivers.size(), tasks.size(), arrays.empty() ? "none" : arrays, sub.collect_job_id,
               out, sub.dir, out);
    return 0;
  }
  fmt::print("corpus: {} cases x {} drivers, {} runs to do, {} in parallel -> {}\n", cases.size(),
             a.drivers.size(), todo.size(), a.jobs, out);
  std::fflush(stdout);
  const bool tty = ::isatty(STDOUT_FILENO) != 0;
  size_t done = 0;
  int failed = 0;
  RunChildren(todo, a.jobs, [&](size_t k, const ChildResult& r) {
    ++done;
    const bool ok = r.exit_code == 0;
    if (!ok) ++failed;
    TaskExit record;
    record.result = r;
    WriteTaskExit((fs::path(dirs[k]) / "exit.json").string(), record);
    Progress(tty, done, todo.size(), failed,
             fmt::format("{}: {} ({:.1f} s)", what[k],
                         ok ? "ok" : fmt::format("FAILED exit {}{}", r.exit_code,
                                                 r.signal ? fmt::format(" signal {}", r.signal) : ""),
                         r.wall_s));
  });
  if (InterruptedBy() != 0) {
    if (tty) fmt::print("\n");
    fmt::print("corpus: interrupted; {} of {} runs finished; started again it redoes only the rest\n", done,
               todo.size());
    return 130;
  }
  const std::string md = (fs::path(out) / "corpus.md").string();
  const CorpusHeadline h = WriteCorpusReport(out, cases, a.drivers);
  PrintHeadline(h, a.drivers, md);
  int total_failed = 0;
  for (const auto& [d, t] : h.drivers) total_failed += t.failed;
  return total_failed > 0 ? 1 : 0;
}

int Report(const CorpusArgs& a) {
  const fs::path meta = fs::path(a.report_out) / "corpus_run.json";
  std::ifstream f(meta);
  if (!f) throw UserError(fmt::format("{}: cannot open (not the output of `autonovi corpus run`)", meta.string()));
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(f);
  } catch (const nlohmann::json::exception& e) {
    throw UserError(fmt::format("{}: malformed JSON: {}", meta.string(), e.what()));
  }
  if (!j.contains("corpus") || !j.contains("drivers") || !j.contains("cases")) {
    throw UserError(fmt::format("{}: needs \"corpus\", \"drivers\" and \"cases\"", meta.string()));
  }
  const std::vector<CorpusCase> all = LoadCorpus(j["corpus"].get<std::string>());
  std::vector<CorpusCase> cases;
  for (const auto& name : j["cases"]) {
    bool found = false;
    for (const auto& c : all) {
      if (c.name == name.get<std::string>()) {
        cases.push_back(c);
        found = true;
      }
    }
    if (!found) throw UserError(fmt::format("{}: case '{}' is not in the corpus", meta.string(), name.dump()));
  }
  const auto drivers = j["drivers"].get<std::vector<std::string>>();
  const CorpusHeadline h = WriteCorpusReport(a.report_out, cases, drivers);
  PrintHeadline(h, drivers, (fs::path(a.report_out) / "corpus.md").string());
  return 0;
}

const CommandRegistrar kRegistrar(
    "corpus", "Generate networks nobody tuned for (SUMO's tools) and run them with AutonoVi and SUMO's driver",
    [](CLI::App& app) -> CommandAction {
      auto a = std::make_shared<CorpusArgs>();
      app.require_subcommand(1);
      CLI::App* gen = app.add_subcommand("generate", "Build a corpus of cases with netgenerate/netconvert/randomTrips");
      gen->add_option("--out", a->gen_out, "Corpus directory")->required();
      gen->add_option("--seed", a->seed, "Corpus seed (everything is drawn from it)")->capture_default_str();
      gen->add_option("--count", a->count, "Number of cases")->capture_default_str();
      gen->add_option("--attempts", a->attempts, "Sub-seeds tried per case before it is reported failed")
          ->capture_default_str();
      gen->add_flag("--force", a->force, "Write into an existing directory that is not a corpus");
      CLI::App* run = app.add_subcommand("run", "Run every case with each driver; write corpus.csv and corpus.md");
      run->add_option("dir", a->dir, "Corpus directory")->required();
      run->add_option("--out", a->out, "Output directory (default DIR/results)");
      run->add_option("--jobs", a->jobs, "Runs in parallel")->capture_default_str();
      run->add_option("--drivers", a->drivers, "Drivers: autonovi, sumo")->delimiter(',')->capture_default_str();
      run->add_option("--cases", a->first_cases, "Only the first N cases (default all)");
      run->add_flag("--force", a->force, "Write into an existing directory that is not a corpus run's output");
      run->add_flag("--no-fcd", a->no_fcd,
                    "No fcd.xml in the runs (up to some 100 MB each; the corpus report does not read it, "
                    "replay does)");
      run->add_flag("--ride", a->ride, "AutonoVi runs with the ride envelope (autonovi run --ride)");
      AddExecutorOptions(*run, &a->executor);
      CLI::App* rep = app.add_subcommand("report", "Rewrite corpus.csv and corpus.md from the run directories");
      rep->add_option("out", a->report_out, "Output directory of `corpus run`")->required();
      return [a, gen, run, rep] {
        if (gen->parsed()) return Generate(*a);
        if (run->parsed()) return Run(*a);
        if (rep->parsed()) return Report(*a);
        throw UserError("give generate, run or report");
      };
    });

}  // namespace
}  // namespace autonovi::experiments
