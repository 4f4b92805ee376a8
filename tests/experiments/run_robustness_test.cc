// A run survives what SUMO and the world throw at it (issue "Any SUMO
// network"), against the real SUMO and the real autonovi binary:
//   * the ego enters a busy lane under SUMO's insertion rule, never on top of
//     an actor (both drivers);
//   * SUMO aborting the process (SIGABRT, what a failed assertion raises) or a
//     killed SUMO server (libtraci) ends the run with exit 3, status "failed",
//     a metrics.json with "aborted", and SUMO's XML outputs closed validly.
#include <gtest/gtest.h>

#include "experiments/run_dir.h"
#include <signal.h>
#include <sys/wait.h>
#include <tinyxml2.h>
#include <unistd.h>

#include <fcntl.h>

#include <algorithm>
#include <chrono>
#include <iterator>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "bridge/session_files.h"
#include "csv_table.h"
#include "experiments/cli_registry.h"
#include "experiments/runner.h"
#include "experiments/scenario.h"

namespace autonovi::experiments {
namespace {

namespace fs = std::filesystem;

fs::path TestDir(const std::string& name) {
  const fs::path d = fs::path(AUTONOVI_TEST_TMP_DIR) / "run_robustness" / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

nlohmann::json ReadJson(const fs::path& p) {
  std::ifstream f(p);
  if (!f) return nlohmann::json();
  try {
    return nlohmann::json::parse(f);
  } catch (const std::exception&) {
    return nlohmann::json();
  }
}

// A car standing on the ego's departure spot (hw0 lane 1, 30 m) for 6 s, and a
// flow at 28 m/s from behind in the same lane.
fs::path BusyLaneScenario(const fs::path& dir) {
  std::ofstream r(dir / "busy.rou.xml");
  r << R"(<routes>
  <vType id="car" vClass="passenger" length="4.5" width="1.8" maxSpeed="28" speedDev="0"/>
  <route id="hw" edges="hw0 hw1"/>
  <vehicle id="parked" type="car" route="hw" depart="0" departLane="1" departPos="32" departSpeed="0">
    <stop lane="hw0_1" endPos="32" duration="6"/>
  </vehicle>
  <flow id="from_behind" type="car" route="hw" begin="0" end="60" period="3" departLane="1" departSpeed="max"/>
</routes>
)";
  r.close();
  const std::string net = (fs::path(DataDir()) / "networks/highway/highway.net.xml").string();
  std::ofstream s(dir / "busy.json");
  s << R"({"name": "busy", "network": ")" << net << R"(", "route_files": [")" << (dir / "busy.rou.xml").string()
    << R"("], "end_time_s": 40,
  "ego": {"edge": "hw0", "lane": 1, "pos_m": 30, "speed_mps": 0, "depart_s": 1},
  "goals": [{"edge": "hw1"}]})";
  s.close();
  return dir / "busy.json";
}

void ExpectInsertedWithoutContact(const std::string& driver) {
  const fs::path dir = TestDir("busy_" + driver);
  const Scenario sc = LoadScenario(BusyLaneScenario(dir).string(), DataDir());
  RunOptions o;
  o.driver = ParseDriver(driver);
  o.out_dir = (dir / "run").string();
  o.quiet = true;
  const RunOutcome out = RunScenario(sc, o);
  const RunMetrics& m = out.metrics;
  EXPECT_TRUE(m.departed);
  // The parked car holds the spot for 6 s: the ego cannot have entered earlier.
  EXPECT_GE(m.depart_delay_s, 5.0);
  EXPECT_EQ(m.collisions_at_insertion, 0);
  EXPECT_EQ(m.collisions_ego_at_fault, 0);
  const test_support::Csv trace = test_support::ReadCsv(dir / "run" / "trace.csv");
  ASSERT_FALSE(trace.rows.empty());
  const double gap0 = trace.Num(0, trace.Col("gap_vehicle_m"));
  if (!std::isnan(gap0)) EXPECT_GT(gap0, 0.0) << "touching at the departure instant";
  // The audit's categories are written per contact.
  for (const bridge::AuditHit& h : bridge::ReadCollisionsCsv((dir / "run" / "collisions.csv").string())) {
    EXPECT_NE(h.category, bridge::CollisionCategory::kAtInsertion) << h.other_id << " at t=" << h.time_s;
  }
}

TEST(Insertion, OntoABusyLaneNeverOverlapsAutonovi) { ExpectInsertedWithoutContact("autonovi"); }
TEST(Insertion, OntoABusyLaneNeverOverlapsSumoDriver) { ExpectInsertedWithoutContact("sumo"); }

// Starts `autonovi run ...`; returns its pid.
pid_t Spawn(const std::vector<std::string>& args, const fs::path& log) {
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(fd, STDOUT_FILENO);
    dup2(fd, STDERR_FILENO);
    execv(argv[0], argv.data());
    _exit(127);
  }
  EXPECT_GT(pid, 0);
  return pid;
}

// Waits until status.json names `key` and the ego log has `rows` rows.
long WaitForRunning(const fs::path& dir, const std::string& key, size_t rows) {
  for (int i = 0; i < 600; ++i) {
    const nlohmann::json s = ReadJson(dir / "status.json");
    if (s.is_object() && s.value("state", "") == "running" && s.contains(key)) {
      std::ifstream f(dir / "ego_log.csv");
      size_t n = 0;
      for (std::string line; std::getline(f, line);) ++n;
      if (n > rows) return s[key].get<long>();
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return -1;
}

int WaitExit(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

void ExpectAbortRecorded(const fs::path& dir, const std::string& cause_part) {
  const nlohmann::json status = ReadJson(dir / "status.json");
  EXPECT_EQ(status.value("state", ""), "failed");
  const nlohmann::json m = ReadJson(dir / "metrics.json");
  ASSERT_TRUE(m.is_object()) << "no metrics.json";
  ASSERT_TRUE(m.contains("aborted"));
  EXPECT_NE(m["aborted"].get<std::string>().find(cause_part), std::string::npos) << m["aborted"];
  EXPECT_FALSE(m.value("passed", true));
  EXPECT_FALSE(m.contains("partial"));
  EXPECT_GT(m.value("steps", 0), 10) << "what was recorded before the abort is kept";
  for (const char* xml : {"fcd.xml", "collisions.xml"}) {
    tinyxml2::XMLDocument doc;
    EXPECT_EQ(doc.LoadFile((dir / xml).string().c_str()), tinyxml2::XML_SUCCESS) << xml << " is not closed";
  }
}

TEST(SumoDeath, AnAbortInTheSimulationProcessGivesExit3AndKeepsTheMetrics) {
  const fs::path dir = TestDir("abort");
  const pid_t pid = Spawn({AUTONOVI_BIN, "run", "highway:traffic", "--out", (dir / "run").string()}, dir / "log");
  const long sim_pid = WaitForRunning(dir / "run", "pid", 40);
  ASSERT_GT(sim_pid, 0) << "the run never got going";
  ASSERT_NE(sim_pid, pid) << "SUMO must run in a child of autonovi run";
  kill(static_cast<pid_t>(sim_pid), SIGABRT);
  EXPECT_EQ(WaitExit(pid), kExitSumoDied);
  ExpectAbortRecorded(dir / "run", "signal 6");
}

TEST(SumoDeath, AKilledSumoServerGivesExit3AndKeepsTheMetrics) {
  const fs::path dir = TestDir("killed_server");
  const pid_t pid = Spawn({AUTONOVI_BIN, "run", "highway:traffic", "--backend", "libtraci", "--out",
                           (dir / "run").string()},
                          dir / "log");
  const long sumo_pid = WaitForRunning(dir / "run", "sumo_pid", 40);
  ASSERT_GT(sumo_pid, 0) << "the run never got going";
  kill(static_cast<pid_t>(sumo_pid), SIGKILL);
  EXPECT_EQ(WaitExit(pid), kExitSumoDied);
  ExpectAbortRecorded(dir / "run", "SUMO connection lost");
}

// Ctrl-C (SIGINT to `autonovi run`, which passes it on to the simulation
// process): the run stops at the next step, status.json "interrupted",
// metrics.json holds what was recorded (not a checkpoint), SUMO's XML
// outputs are complete, exit code 130.
void ExpectInterrupted(const fs::path& run) {
  const nlohmann::json status = ReadJson(run / "status.json");
  EXPECT_EQ(status.value("state", ""), "interrupted") << status.dump();
  const nlohmann::json m = ReadJson(run / "metrics.json");
  ASSERT_TRUE(m.is_object()) << "no metrics.json";
  EXPECT_NE(m.value("aborted", "").find("interrupted (SIGINT)"), std::string::npos) << m.dump();
  EXPECT_FALSE(m.value("passed", true));
  EXPECT_FALSE(m.contains("partial")) << "the final metrics, not a checkpoint";
  EXPECT_GT(m.value("steps", 0), 40) << "what was recorded before the interrupt is kept";
  const test_support::Csv trace = test_support::ReadCsv(run / "trace.csv");
  EXPECT_EQ(static_cast<int>(trace.rows.size()), m.value("steps", 0));
  for (const char* xml : {"fcd.xml", "collisions.xml"}) {
    tinyxml2::XMLDocument doc;
    EXPECT_EQ(doc.LoadFile((run / xml).string().c_str()), tinyxml2::XML_SUCCESS) << xml << " is not closed";
  }
}

TEST(Interrupt, CtrlCStopsARunAndKeepsWhatWasRecorded) {
  const fs::path dir = TestDir("interrupt_run");
  const pid_t pid = Spawn({AUTONOVI_BIN, "run", "city", "--out", (dir / "run").string()}, dir / "log");
  ASSERT_GT(WaitForRunning(dir / "run", "pid", 60), 0) << "the run never got going";
  kill(pid, SIGINT);
  EXPECT_EQ(WaitExit(pid), kExitInterrupted);
  ExpectInterrupted(dir / "run");
}

// In a suite the signal is passed on to the running child; no further run starts.
TEST(Interrupt, CtrlCStopsASuiteAndItsRunningRun) {
  const fs::path dir = TestDir("interrupt_suite");
  const pid_t pid = Spawn({AUTONOVI_BIN, "suite", "--only", "city", "--vehicles", "hatchback", "--jobs", "1",
                           "--no-plots", "--out", (dir / "suite").string()},
                          dir / "log");
  const fs::path first = dir / "suite" / "runs" / "city-hatchback-autonovi";
  ASSERT_GT(WaitForRunning(first, "pid", 60), 0) << "the first run never got going";
  kill(pid, SIGINT);
  EXPECT_EQ(WaitExit(pid), kExitInterrupted);
  ExpectInterrupted(first);
  EXPECT_FALSE(fs::exists(dir / "suite" / "runs" / "city-hatchback-sumo" / "status.json"))
      << "a run started after the interrupt";
}

std::string Slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
}

// SUMO's warnings go to sumo.log, not to stderr; their count is in
// metrics.json and stderr has the one summary line. No progress line off a
// terminal. The traffic's vType has a reaction time below the step length, of
// which SUMO warns.
TEST(QuietStderr, SumosWarningsGoToSumoLogAndAreCounted) {
  const fs::path dir = TestDir("quiet");
  std::ofstream(dir / "warn.rou.xml") << R"(<routes>
  <vType id="car" vClass="passenger" length="4.5" width="1.8" maxSpeed="28" speedDev="0" tau="0.01"/>
  <route id="hw" edges="hw0 hw1"/>
  <flow id="from_behind" type="car" route="hw" begin="0" end="60" period="3" departLane="1" departSpeed="max"/>
</routes>
)";
  std::ofstream(dir / "warn.json") << R"({"name": "warn", "network": ")"
                                   << (fs::path(DataDir()) / "networks/highway/highway.net.xml").string()
                                   << R"(", "route_files": [")" << (dir / "warn.rou.xml").string()
                                   << R"("], "end_time_s": 10,
  "ego": {"edge": "hw0", "lane": 0, "pos_m": 30, "speed_mps": 0, "depart_s": 1}, "goals": [{"edge": "hw1"}]})";
  const std::string cmd = std::string(AUTONOVI_BIN) + " run " + (dir / "warn.json").string() + " --out " +
                          (dir / "run").string() + " > " + (dir / "stdout").string() + " 2> " +
                          (dir / "stderr").string();
  const int st = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) != 2) << Slurp(dir / "stderr");
  int in_log = 0, braking = 0;
  {
    std::ifstream f(dir / "run" / "sumo.log");
    for (std::string line; std::getline(f, line);) {
      if (line.rfind("Warning: ", 0) != 0) continue;
      ++in_log;
      if (line.find("emergency braking") != std::string::npos) ++braking;
    }
  }
  const nlohmann::json m = ReadJson(dir / "run" / "metrics.json");
  EXPECT_EQ(m.value("sumo_warnings", -1), in_log);
  EXPECT_EQ(m.value("sumo_emergency_braking_warnings", -1), braking);
  const std::string err = Slurp(dir / "stderr");
  EXPECT_EQ(err.find("Warning"), std::string::npos) << err.substr(0, 2000);
  EXPECT_EQ(err.find("real time"), std::string::npos) << "a progress line off a terminal: " << err;
  ASSERT_GE(in_log, 1) << "SUMO no longer warns of tau < step length; the test needs another warning";
  EXPECT_EQ(err, fmt::format("autonovi run: {} SUMO warning{} ({} of them emergency braking) in {}/sumo.log\n", in_log,
                             in_log == 1 ? "" : "s", braking, (dir / "run").string()));
  const std::string out = Slurp(dir / "stdout");
  EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1) << "one result line: " << out;
}

// A suite started again keeps a finished run only if it ran with the same
// seed (the run directory's name does not hold it).
TEST(SuiteResume, AFinishedRunOfAnotherSeedIsRedone) {
  const fs::path dir = TestDir("suite_seed");
  const fs::path run = dir / "suite" / "runs" / "highway-empty-hatchback-sumo";
  fs::create_directories(run);
  std::ofstream(run / "status.json") << R"({"state": "done"})";
  RunMetrics marker;
  marker.info.scenario = "marker-1";
  const std::string finished = MetricsToJson(marker).dump();
  std::ofstream(run / "metrics.json") << finished;
  std::ofstream(run / "config.json") << R"({"session": {"seed": 42}, "run_info": {"seed": 42}})";
  const std::string suite = std::string(AUTONOVI_BIN) +
                            " suite --only highway:empty --vehicles hatchback --drivers sumo --jobs 1 --no-plots --out " +
                            (dir / "suite").string();
  ASSERT_EQ(std::system((suite + " --seed 42 > " + (dir / "log42").string() + " 2>&1").c_str()), 0)
      << Slurp(dir / "log42");
  EXPECT_NE(Slurp(dir / "log42").find("1 runs, 0 to do"), std::string::npos) << Slurp(dir / "log42");
  EXPECT_EQ(Slurp(run / "metrics.json"), finished);
  std::system((suite + " --seed 7 > " + (dir / "log7").string() + " 2>&1").c_str());
  EXPECT_NE(Slurp(dir / "log7").find("1 runs, 1 to do"), std::string::npos) << Slurp(dir / "log7");
  EXPECT_EQ(ReadJson(run / "config.json")["run_info"].value("seed", -1), 7);
}

// On a terminal (a pseudo-terminal from script(1)) the run shows a progress
// line, rewritten at most once a second.
TEST(Progress, OnATerminalAtMostOnceASecond) {
  const fs::path dir = TestDir("progress");
  const std::string run = std::string(AUTONOVI_BIN) + " run city --out " + (dir / "run").string();
  const std::string cmd = "script -qec '" + run + "' /dev/null > " + (dir / "tty").string() + " 2>&1";
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_EQ(std::system(cmd.c_str()), 0) << Slurp(dir / "tty");
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::string tty = Slurp(dir / "tty");
  int lines = 0;
  for (size_t at = tty.find(" x real time"); at != std::string::npos; at = tty.find(" x real time", at + 1)) ++lines;
  // The first line comes after a second, then one a second.
  if (wall_s > 2.0) {
    EXPECT_GE(lines, 1) << tty.substr(0, 2000);
  }
  EXPECT_LE(lines, static_cast<int>(wall_s)) << "more than once a second";
  if (lines > 0) {
    EXPECT_NE(tty.find("city: t "), std::string::npos) << tty.substr(0, 2000);
    EXPECT_NE(tty.find(" away, "), std::string::npos) << tty.substr(0, 2000);
  }
}

// --step-profile: every part of the step loop is timed, the parts add up to
// no more than the loop's wall time, and FCD can be switched off for the
// measurement (no fcd.xml then).
TEST(StepProfile, PartsAccountForTheLoopAndFcdCanBeSwitchedOff) {
  const fs::path dir = TestDir("step_profile");
  const std::string cmd = std::string(AUTONOVI_BIN) + " run highway:empty --end 8 --no-fcd --no-ssm --force --out " +
                          (dir / "run").string() + " --step-profile " + (dir / "p.json").string() + " > " +
                          (dir / "log").string() + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << Slurp(dir / "log");
  const nlohmann::json p = ReadJson(dir / "p.json");
  EXPECT_FALSE(fs::exists(dir / "run" / "fcd.xml"));
  EXPECT_GT(p.at("steps").get<long>(), 0);
  EXPECT_GT(p.at("sim_s").get<double>(), 0.0);
  double sum = 0.0;
  for (const char* part : {"sumo_step", "perception", "ego_placement", "outputs", "checkpoint", "metrics", "planner",
                           "control"}) {
    ASSERT_TRUE(p.at("parts").contains(part)) << part;
    const double s = p["parts"][part].at("total_s").get<double>();
    EXPECT_GT(s, 0.0) << part;
    sum += s;
  }
  EXPECT_LE(sum, p.at("loop_wall_s").get<double>() * (1.0 + 1e-9));
  EXPECT_GT(sum, 0.5 * p.at("loop_wall_s").get<double>()) << "the parts leave most of the loop unaccounted";
}

}  // namespace
}  // namespace autonovi::experiments
