// report.md and results.csv of a suite (experiments/suite_report.h) on
// hand-made run directories: a headline per driver, one table per group of
// metrics with units and definitions, n/a for what does not apply, failed
// runs marked, collisions counted for both drivers.
#include "experiments/suite_report.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "experiments/run_dir.h"

namespace autonovi::experiments {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;
using ::testing::HasSubstr;
using ::testing::Not;

fs::path Scratch(const std::string& name) {
  const fs::path d = fs::path(AUTONOVI_TEST_TMP_DIR) / "suite_report" / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string Slurp(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// A run directory with status.json done and metrics.json from m.
SuiteRun MakeRun(const fs::path& out, const std::string& driver, const RunMetrics& m) {
  const fs::path d = out / ("runs/highway-hatchback-" + driver);
  fs::create_directories(d);
  std::ofstream(d / "metrics.json") << MetricsToJson(m).dump();
  std::ofstream(d / "status.json") << R"({"state": "done"})";
  return {"highway", "hatchback", driver, 42, d.string()};
}

TEST(SuiteReport, HeadlinePerDriverGroupsWithUnitsAndNa) {
  const fs::path out = Scratch("groups");
  RunMetrics av;
  av.completed = true;
  av.travel_time_s = 42.5;
  av.collisions = 1;
  av.collisions_rear_ended = 1;
  av.verdict = Verdict{true, {"ok: reached the goal"}};
  RunMetrics su;
  su.collisions = 2;
  su.collisions_ego_at_fault = 1;
  su.collisions_other = 1;
  su.verdict = Verdict{false, {"failed: did not reach the goal"}};
  std::vector<SuiteRun> runs = {MakeRun(out, "autonovi", av), MakeRun(out, "sumo", su)};
  const SuiteSummary s = WriteSuiteReport(out.string(), runs, false);
  EXPECT_EQ(s.by_driver.at("autonovi").passed, 1);
  EXPECT_EQ(s.by_driver.at("sumo").not_passed, 1);
  EXPECT_EQ(s.by_driver.at("sumo").collisions, 2);
  EXPECT_EQ(s.by_driver.at("sumo").collisions_at_fault, 1);
  const std::string md = Slurp(out / "report.md");
  EXPECT_THAT(md, HasSubstr("| | AutonoVi | SUMO driver | \n"));
  EXPECT_THAT(md, HasSubstr("| passed | 1 | 0 | \n"));
  EXPECT_THAT(md, HasSubstr("| failed (declared outcome not met) | 0 | 1 | \n"));
  EXPECT_THAT(md, HasSubstr("| collisions (geometric) | 1 | 2 | \n"));
  EXPECT_THAT(md, HasSubstr("| collisions, ego at fault | 0 | 1 | \n"));
  for (const char* group : {"## Outcome", "## Safety", "## Rules of the road", "## Comfort", "## Planner timing"}) {
    EXPECT_THAT(md, HasSubstr(group)) << group;
  }
  EXPECT_THAT(md, HasSubstr("| highway | hatchback | AutonoVi | yes | yes | 42.5 |"));
  // Each metric has its unit (in its column's header too) and definition.
  EXPECT_THAT(md, HasSubstr("| travel time (s) |"));
  EXPECT_THAT(md, HasSubstr("- **travel time** (s), `travel_time_s`: "));
  EXPECT_THAT(md, HasSubstr("- **peak jerk** (m/s^3), `max_abs_jerk_mps3`: "));
  // No gap to a pedestrian was recorded: n/a, never an empty cell.
  EXPECT_THAT(md, HasSubstr("| n/a |"));
  EXPECT_THAT(md, Not(HasSubstr("|  |")));
  EXPECT_THAT(md, Not(HasSubstr("\\|")));
  // The planner's timings are AutonoVi's only.
  const std::string timing = md.substr(md.find("## Planner timing"));
  EXPECT_THAT(timing, Not(HasSubstr("SUMO driver |")));
  EXPECT_THAT(md, HasSubstr("## Runs that did not meet their declared outcome"));
  EXPECT_THAT(md, HasSubstr("- highway hatchback sumo: did not reach the goal"));
}

TEST(SuiteReport, ARunWithoutMetricsIsFailedInEveryGroup) {
  const fs::path out = Scratch("failed");
  RunMetrics av;
  av.completed = true;
  std::vector<SuiteRun> runs = {MakeRun(out, "autonovi", av)};
  const fs::path dead = out / "runs/highway-hatchback-sumo";
  fs::create_directories(dead);
  std::ofstream(dead / "status.json") << R"({"state": "failed", "error": "SUMO died"})";
  runs.push_back({"highway", "hatchback", "sumo", 42, dead.string()});
  const SuiteSummary s = WriteSuiteReport(out.string(), runs, false);
  EXPECT_EQ(s.failed, 1);
  EXPECT_EQ(s.by_driver.at("sumo").no_metrics, 1);
  const std::string md = Slurp(out / "report.md");
  EXPECT_THAT(md, HasSubstr("| failed (no metrics: SUMO died, bad input) | 0 | 1 | \n"));
  EXPECT_THAT(md, HasSubstr("| highway | hatchback | SUMO driver | FAILED |"));
  EXPECT_THAT(md, HasSubstr("## Failed runs"));
}

}  // namespace
}  // namespace autonovi::experiments
