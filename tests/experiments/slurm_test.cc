// Sweeps on a real Slurm (issue 13): the one-node Slurm of
// scripts/slurm-local.sh (munged, slurmctld, slurmd on this machine; the
// ctest fixture slurm_daemons starts it). The runs are real `autonovi run`
// processes with real SUMO, 3 s long.
//
// These tests skip only when Slurm cannot run on this machine, and then say
// why (the reason scripts/slurm-local.sh found: not root, a foreign
// slurm.conf, a daemon that does not start).
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "csv_table.h"
#include "experiments/executor.h"
#include "experiments/sweep.h"

namespace autonovi::experiments {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using test_support::ReadCsv;

const std::string kScript = std::string(AUTONOVI_SOURCE_ROOT_DIR) + "/scripts/slurm-local.sh";

// Empty when Slurm is usable; otherwise why not.
std::string SlurmUnavailable() {
  static const std::string why = [] {
    std::string out;
    if (RunCapture({kScript, "status"}, &out) == 0) return std::string();
    // Not started by the fixture (the test binary run on its own): start it.
    const int rc = RunCapture({kScript, "start"}, &out);
    if (rc == 0) return std::string();
    if (rc == 77) return "Slurm cannot run on this machine: " + out;
    ADD_FAILURE() << kScript << " start failed (exit " << rc << "):\n" << out;
    return "slurm-local.sh start failed: " + out;
  }();
  return why;
}

#define REQUIRE_SLURM()                                              \
  do {                                                               \
    const std::string why = SlurmUnavailable();                      \
    if (!why.empty()) GTEST_SKIP() << why;                           \
  } while (0)

fs::path TmpDir(const std::string& name) {
  const fs::path d = fs::path(AUTONOVI_TEST_TMP_DIR) / fmt::format("slurm_test_{}_{}", name, ::getpid());
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// Six points: three densities x two seeds, 3 s each.
SweepSpec SixPoints(const fs::path& out) {
  SweepSpec s;
  s.scenario = "highway:empty";
  s.vehicles = {"hatchback"};
  s.densities = MakeDensityPoints({5, 15, 25}, {}, {});
  s.seeds = {1, 2};
  s.end_s = 3.0;
  s.jobs = 2;
  s.out = out.string();
  s.run_executable = AUTONOVI_BIN;
  return s;
}

// Waits (polling squeue; the product itself never polls) until none of the
// jobs is queued or running any more.
void WaitForJobs(const std::vector<std::string>& ids, double timeout_s = 240) {
  std::string list;
  for (const auto& id : ids) list += (list.empty() ? "" : ",") + id;
  const auto t0 = std::chrono::steady_clock::now();
  for (;;) {
    std::string out;
    RunCapture({"squeue", "-h", "-r", "-j", list, "-o", "%i %T"}, &out, false);
    if (out.find_first_not_of(" \n") == std::string::npos) return;
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() > timeout_s) {
      std::string q;
      RunCapture({"squeue"}, &q);
      FAIL() << "jobs " << list << " still queued after " << timeout_s << " s:\n" << q;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
  }
}

std::vector<std::string> AllJobs(const SlurmSubmission& s) {
  std::vector<std::string> ids = s.array_job_ids;
  ids.push_back(s.collect_job_id);
  return ids;
}

// Columns that are measured, not computed: the planner's timings, and the
// run directory (a different output directory).
bool TimingColumn(const std::string& c) {
  return c == "run_dir" || c.rfind("total_ms_", 0) == 0 || c == "collision_ms_per_trajectory" ||
         c == "cost_ms_per_candidate" || c.rfind("m.planner_ms.", 0) == 0;
}

// run_id -> column -> cell, without the timing columns.
std::map<std::string, std::map<std::string, std::string>> Aggregate(const fs::path& csv_path) {
  const auto csv = ReadCsv(csv_path);
  std::map<std::string, std::map<std::string, std::string>> out;
  for (const auto& row : csv.rows) {
    auto& r = out[row[0]];
    for (size_t i = 0; i < csv.header.size(); ++i) {
      if (!TimingColumn(csv.header[i])) r[csv.header[i]] = row[i];
    }
  }
  return out;
}

nlohmann::json ReadJson(const fs::path& p) {
  std::ifstream f(p);
  return nlohmann::json::parse(f);
}

std::string Slurp(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

size_t FilesIn(const fs::path& d) {
  size_t n = 0;
  for (const auto& e : fs::directory_iterator(d)) n += e.is_regular_file();
  return n;
}

TEST(SlurmSweep, AggregateEqualsTheLocalExecutors) {
  REQUIRE_SLURM();
  const fs::path base = TmpDir("equal");
  const SweepOutcome local = RunSweep(SixPoints(base / "local"));
  ASSERT_EQ(local.done, 6);

  SweepSpec spec = SixPoints(base / "slurm");
  spec.executor = "slurm";
  spec.slurm.max_parallel = 2;
  spec.slurm.time = "5";
  spec.slurm.max_array_size = 4;  // two arrays (4 + 2), the second after the first
  const SweepOutcome o = RunSweep(spec);
  ASSERT_TRUE(o.submission);
  EXPECT_EQ(o.submitted, 6);
  EXPECT_TRUE(o.csv_path.empty());
  const SlurmSubmission& sub = *o.submission;
  ASSERT_EQ(sub.array_job_ids.size(), 2u);
  EXPECT_THAT(Slurp(sub.array_scripts[0]), HasSubstr("#SBATCH --array=0-3%2"));
  EXPECT_THAT(Slurp(sub.array_scripts[1]), HasSubstr("#SBATCH --array=0-1%2"));
  EXPECT_THAT(Slurp(sub.array_scripts[1]), HasSubstr("--dependency=afterany:" + sub.array_job_ids[0]));
  EXPECT_THAT(Slurp(sub.collect_script),
              HasSubstr(fmt::format("--dependency=afterany:{}:{}", sub.array_job_ids[0], sub.array_job_ids[1])));
  WaitForJobs(AllJobs(sub));

  // The collect job wrote the aggregate; every run ran as an array task here.
  const fs::path out = base / "slurm";
  ASSERT_TRUE(fs::exists(out / "sweep.csv")) << Slurp(fs::path(sub.dir) / "collect.out");
  EXPECT_TRUE(fs::exists(out / "summary.md"));
  const auto a = Aggregate(base / "local" / "sweep.csv");
  const auto b = Aggregate(out / "sweep.csv");
  ASSERT_EQ(a.size(), 6u);
  EXPECT_EQ(a, b);
  for (const auto& [id, row] : b) EXPECT_EQ(row.at("state"), "done") << id;
  for (const auto& r : local.runs) {
    const fs::path run = out / "runs" / r.id;
    const auto exit = ReadJson(run / "task_exit.json");
    EXPECT_EQ(exit["exit_code"], 0) << r.id;
    EXPECT_THAT(exit["slurm_job"].get<std::string>(), testing::MatchesRegex("[0-9]+_[0-9]+")) << r.id;
    EXPECT_TRUE(fs::exists(run / "stdout.log"));
  }
  EXPECT_THAT(StatusReport(out.string()), HasSubstr("6 runs: 6 done, 0 running, 0 failed"));
}

TEST(SlurmSweep, CancelledHalfIsListedAndResubmissionRunsEachPointOnce) {
  REQUIRE_SLURM();
  const fs::path out = TmpDir("cancel");
  SweepSpec spec = SixPoints(out);
  spec.executor = "slurm";
  spec.slurm.max_parallel = 1;  // one at a time: tasks 3-5 are still pending when cancelled
  const SweepOutcome first = RunSweep(spec);
  ASSERT_TRUE(first.submission);
  ASSERT_EQ(first.submission->array_job_ids.size(), 1u);
  const std::string array = first.submission->array_job_ids[0];
  std::string msg;
  ASSERT_EQ(RunCapture({"scancel", array + "_[3-5]"}, &msg), 0) << msg;
  WaitForJobs(AllJobs(*first.submission));

  // Three done, three failed with the reason; the aggregate lists all six.
  const auto csv = ReadCsv(out / "sweep.csv");
  ASSERT_EQ(csv.rows.size(), 6u) << Slurp(fs::path(first.submission->dir) / "collect.out");
  std::set<std::string> done_first;
  for (const auto& row : csv.rows) {
    const std::string state = row[static_cast<size_t>(csv.Col("state"))];
    if (state == "done") {
      done_first.insert(row[0]);
    } else {
      EXPECT_EQ(state, "failed") << row[0];
      EXPECT_THAT(row[static_cast<size_t>(csv.Col("error"))], HasSubstr("cancelled")) << row[0];
    }
  }
  EXPECT_EQ(done_first.size(), 3u);
  EXPECT_THAT(Slurp(out / "summary.md"), HasSubstr("## Failed runs"));
  EXPECT_THAT(StatusReport(out.string()), HasSubstr("6 runs: 3 done"));
  std::map<std::string, fs::file_time_type> stamp;
  for (const auto& id : done_first) stamp[id] = fs::last_write_time(out / "runs" / id / "metrics.json");

  // Resubmitted with the same arguments: only the three cancelled points run.
  const SweepOutcome again = RunSweep(spec);
  ASSERT_TRUE(again.submission);
  EXPECT_EQ(again.skipped, 3);
  EXPECT_EQ(again.submission->tasks, 3u);
  WaitForJobs(AllJobs(*again.submission));
  const auto csv2 = ReadCsv(out / "sweep.csv");
  ASSERT_EQ(csv2.rows.size(), 6u) << Slurp(fs::path(again.submission->dir) / "collect.out");
  for (const auto& row : csv2.rows) {
    const std::string state = row[static_cast<size_t>(csv2.Col("state"))];
    EXPECT_EQ(state, done_first.count(row[0]) ? "skipped" : "done") << row[0];
    const auto exit = ReadJson(out / "runs" / row[0] / "task_exit.json");
    // Each point ran once, in the submission that finished it.
    const std::string job = exit["slurm_job"].get<std::string>();
    const std::string want = done_first.count(row[0]) ? array : again.submission->array_job_ids[0];
    EXPECT_EQ(job.substr(0, job.find('_')), want) << row[0];
  }
  for (const auto& [id, t] : stamp) EXPECT_EQ(fs::last_write_time(out / "runs" / id / "metrics.json"), t) << id;
  // One Slurm log per array task that ran: three in each submission.
  EXPECT_EQ(FilesIn(fs::path(first.submission->dir) / "logs"), 3u);
  EXPECT_EQ(FilesIn(fs::path(again.submission->dir) / "logs"), 3u);
  EXPECT_THAT(StatusReport(out.string()), HasSubstr("6 runs: 6 done"));
}

}  // namespace
}  // namespace autonovi::experiments
