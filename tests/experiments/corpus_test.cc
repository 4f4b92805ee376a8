// The pure parts of the corpus (experiments/corpus.h, corpus_report.h):
// case.json parsing, sub-seeds, header-comment stripping, the headline maths
// (geometric mean, deadlock rule, completion where SUMO completes) on
// hand-made rows, and the report written from hand-made run directories.
#include "experiments/corpus.h"

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "experiments/cli_registry.h"
#include "experiments/corpus_report.h"

namespace autonovi::experiments {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using ::testing::HasSubstr;

fs::path TmpDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / fmt::format("autonovi_corpus_test_{}_{}", name, ::getpid());
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void Write(const fs::path& p, const std::string& s) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << s;
}

std::string Slurp(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

json GoodCase() {
  return json{{"name", "000-grid"}, {"sumocfg", "case.sumocfg"}, {"from", "A0A1"}, {"to", "B1B2"},
              {"depart", 60.0},     {"end", 300.0},             {"vehicle", "suv"}, {"seed", 7},
              {"route_length_m", 512.5}, {"generator", {{"kind", "grid"}, {"density", "low"}}}};
}

std::string ParseError(const json& j, const fs::path& dir) {
  try {
    ParseCaseJson(j, dir.string(), (dir / "case.json").string());
  } catch (const UserError& e) {
    return e.what();
  }
  return "";
}

TEST(CaseJson, ParsesEveryField) {
  const fs::path d = TmpDir("parse");
  Write(d / "case.sumocfg", "<configuration/>");
  Write(d / "case.json", GoodCase().dump());
  const CorpusCase c = ReadCaseJson(d.string());
  EXPECT_EQ(c.name, "000-grid");
  EXPECT_EQ(c.from, "A0A1");
  EXPECT_EQ(c.to, "B1B2");
  EXPECT_DOUBLE_EQ(c.depart_s, 60.0);
  EXPECT_DOUBLE_EQ(c.end_s, 300.0);
  EXPECT_EQ(c.vehicle, "suv");
  EXPECT_EQ(c.seed, 7);
  EXPECT_DOUBLE_EQ(c.route_length_m, 512.5);
  EXPECT_EQ(c.generator.value("kind", ""), "grid");
  EXPECT_EQ(fs::path(c.SumocfgPath()), d / "case.sumocfg");
  // Round trip.
  const CorpusCase again = ParseCaseJson(CaseToJson(c), d.string(), "x");
  EXPECT_EQ(again.from, c.from);
  EXPECT_EQ(again.seed, c.seed);
  EXPECT_DOUBLE_EQ(again.end_s, c.end_s);
}

TEST(CaseJson, RejectsBrokenCasesNamingFileAndProblem) {
  const fs::path d = TmpDir("reject");
  Write(d / "case.sumocfg", "<configuration/>");
  const std::string file = (d / "case.json").string();
  json j = GoodCase();
  j.erase("from");
  EXPECT_THAT(ParseError(j, d), HasSubstr(file + ": missing \"from\""));
  j = GoodCase();
  j["depart"] = "soon";
  EXPECT_THAT(ParseError(j, d), HasSubstr("\"depart\" has the wrong type"));
  j = GoodCase();
  j["end"] = 30.0;
  EXPECT_THAT(ParseError(j, d), HasSubstr("\"end\" (30) must be after \"depart\" (60)"));
  j = GoodCase();
  j["vehicle"] = "tractor";
  EXPECT_THAT(ParseError(j, d), HasSubstr("\"vehicle\""));
  j = GoodCase();
  j["sumocfg"] = "missing.sumocfg";
  EXPECT_THAT(ParseError(j, d), HasSubstr("missing.sumocfg' does not exist"));
  EXPECT_THAT(ParseError(json::array(), d), HasSubstr("not a JSON object"));
  Write(d / "case.json", "{ \"from\": ");
  try {
    ReadCaseJson(d.string());
    ADD_FAILURE() << "malformed JSON accepted";
  } catch (const UserError& e) {
    EXPECT_THAT(e.what(), HasSubstr(file + ": malformed JSON"));
  }
}

TEST(CaseJson, LoadCorpusSortsCasesAndRejectsAnEmptyDirectory) {
  const fs::path d = TmpDir("load");
  for (const char* name : {"001-onramp", "000-grid"}) {
    json j = GoodCase();
    j["name"] = name;
    Write(d / name / "case.sumocfg", "<configuration/>");
    Write(d / name / "case.json", j.dump());
  }
  fs::create_directories(d / "results");  // no case.json: not a case
  const auto cases = LoadCorpus(d.string());
  ASSERT_EQ(cases.size(), 2u);
  EXPECT_EQ(cases[0].name, "000-grid");
  EXPECT_EQ(cases[1].name, "001-onramp");
  EXPECT_THROW(LoadCorpus((d / "results").string()), UserError);
  EXPECT_THROW(LoadCorpus((d / "nope").string()), UserError);
}

TEST(Generation, SubSeedsDifferPerCaseAndAttemptAndRepeat) {
  std::set<uint64_t> seen;
  for (int i = 0; i < 50; ++i) {
    for (int a = 0; a < 4; ++a) seen.insert(CaseSeed(kDefaultCorpusSeed, i, a));
  }
  EXPECT_EQ(seen.size(), 200u);
  EXPECT_EQ(CaseSeed(1, 2, 3), CaseSeed(1, 2, 3));
  EXPECT_NE(CaseSeed(1, 2, 3), CaseSeed(2, 2, 3));
  for (uint64_t s : HeldOutCorpusSeeds()) EXPECT_NE(s, kDefaultCorpusSeed);
}

TEST(Generation, StripsOnlyTheHeaderComments) {
  const std::string xml =
      "<?xml version=\"1.0\"?>\n\n<!-- generated on 2026-12-16 by netgenerate\n<configuration/>\n-->\n\n"
      "<!-- second -->\n<net version=\"1.9\">\n  <!-- kept -->\n</net>\n";
  const std::string out = StripLeadingXmlComments(xml);
  EXPECT_EQ(out, "<?xml version=\"1.0\"?>\n<net version=\"1.9\">\n  <!-- kept -->\n</net>\n");
  EXPECT_EQ(StripLeadingXmlComments(out), out);
  EXPECT_EQ(StripLeadingXmlComments("<routes/>"), "<routes/>");
}

TEST(Generation, RejectsBadOptions) {
  GenerateOptions o;
  o.out = TmpDir("badopt").string();
  o.count = 0;
  EXPECT_THROW(GenerateCorpus(o), UserError);
  o.count = 1;
  o.out = "";
  EXPECT_THROW(GenerateCorpus(o), UserError);
}

// ---------------------------------------------------------- headline ---

// A run's metrics.json: a complete file (every key MetricsToJson writes),
// with the given top-level values.
json MetricsFile(const json& values) {
  json m = MetricsToJson(RunMetrics{});
  m.update(values);
  return m;
}

// A hand-made row; standstill or at-fault unknown stand for a run whose
// metrics lack them (the headline's rules for missing values).
CorpusRun Row(const std::string& c, const std::string& driver, bool completed, double time_s,
              std::optional<double> standstill_s, std::optional<int> at_fault = 0) {
  RunMetrics m;
  m.completed = completed;
  m.travel_time_s = time_s;
  m.collisions = m.collisions_ego_at_fault = at_fault.value_or(0);
  m.max_standstill_s = standstill_s.value_or(0.0);
  m.verdict = Verdict{completed && at_fault.value_or(0) == 0, {}};
  CorpusRun r = CorpusRunFromMetrics(c, driver, "runs/" + c + "-" + driver, m, "done", "");
  r.max_standstill_s = standstill_s;
  r.max_standstill_outside_red_s = standstill_s;
  r.collisions_at_fault = at_fault;
  return r;
}

TEST(Headline, GeometricMeanOfRatios) {
  EXPECT_FALSE(GeometricMean({}).has_value());
  EXPECT_NEAR(*GeometricMean({2.0, 0.5}), 1.0, 1e-12);
  EXPECT_NEAR(*GeometricMean({1.0, 4.0, 2.0}), 2.0, 1e-12);
  EXPECT_NEAR(*GeometricMean({1.5}), 1.5, 1e-12);
  EXPECT_THROW(GeometricMean({1.0, 0.0}), std::invalid_argument);
  EXPECT_THROW(GeometricMean({1.0, std::nan("")}), std::invalid_argument);
}

TEST(Headline, DeadlockNeedsSumoToMoveOn) {
  // AutonoVi stands 45 s; SUMO's driver never stands more than 10 s.
  EXPECT_EQ(IsDeadlock(Row("c", "autonovi", false, 300, 45.0), Row("c", "sumo", true, 90, 10.0)), true);
  // Both stand 45 s (a long red, a jam): waiting, not a deadlock.
  EXPECT_EQ(IsDeadlock(Row("c", "autonovi", true, 200, 45.0), Row("c", "sumo", true, 190, 45.0)), false);
  // Both stand long, but SUMO's driver gets there and AutonoVi does not.
  EXPECT_EQ(IsDeadlock(Row("c", "autonovi", false, 300, 120.0), Row("c", "sumo", true, 250, 45.0)), true);
  // Exactly the threshold is not more than it.
  EXPECT_EQ(IsDeadlock(Row("c", "autonovi", true, 100, kDeadlockStandstillS), Row("c", "sumo", true, 90, 0.0)),
            false);
  // No standstill recorded: unknown.
  EXPECT_FALSE(IsDeadlock(Row("c", "autonovi", false, 300, std::nullopt), Row("c", "sumo", true, 90, 1.0)));
  // AutonoVi stood 45 s, 40 of them at a red light: waiting, not a deadlock.
  CorpusRun at_red = Row("c", "autonovi", true, 200, 45.0);
  at_red.max_standstill_outside_red_s = 5.0;
  EXPECT_EQ(IsDeadlock(at_red, Row("c", "sumo", true, 190, 10.0)), false);
  // A failed run: unknown.
  CorpusRun failed = CorpusRunFromMetrics("c", "sumo", "d", std::nullopt, "failed", "SUMO died");
  EXPECT_FALSE(IsDeadlock(Row("c", "autonovi", false, 300, 60.0), failed).has_value());
}

TEST(Headline, CountsOnHandMadeRows) {
  std::vector<CorpusRun> rows = {
      // a: both complete, AutonoVi twice as slow.
      Row("a", "autonovi", true, 200, 5.0), Row("a", "sumo", true, 100, 3.0),
      // b: both complete, AutonoVi half the time.
      Row("b", "autonovi", true, 50, 0.0), Row("b", "sumo", true, 100, 0.0),
      // c: SUMO completes, AutonoVi stuck for 80 s (deadlock), one at-fault contact.
      Row("c", "autonovi", false, 400, 80.0, 1), Row("c", "sumo", true, 120, 2.0),
      // d: neither completes; both stand long.
      Row("d", "autonovi", false, 400, 90.0), Row("d", "sumo", false, 400, 95.0),
  };
  // e: AutonoVi's run died with SUMO; no metrics.
  rows.push_back(CorpusRunFromMetrics("e", "autonovi", "x", std::nullopt, "failed", "SUMO died"));
  rows.push_back(Row("e", "sumo", true, 60, 0.0));
  const CorpusHeadline h = ComputeHeadline(rows);
  const DriverTotals& av = h.drivers.at("autonovi");
  const DriverTotals& su = h.drivers.at("sumo");
  EXPECT_EQ(av.runs, 5);
  EXPECT_EQ(av.failed, 1);
  EXPECT_EQ(av.at_fault, 1);
  EXPECT_EQ(av.at_fault_known, 4);
  EXPECT_EQ(av.completed, 2);
  EXPECT_EQ(su.completed, 4);
  EXPECT_EQ(av.passed, 2);
  // SUMO completes a, b, c, e; e has no AutonoVi result, so 3 cases count.
  EXPECT_EQ(h.sumo_completed, 3);
  EXPECT_EQ(h.autonovi_completed_where_sumo, 2);
  EXPECT_EQ(h.both_completed, 2);
  ASSERT_TRUE(h.travel_time_ratio.has_value());
  EXPECT_NEAR(*h.travel_time_ratio, 1.0, 1e-12);  // sqrt(2 * 0.5)
  EXPECT_EQ(h.deadlocks, 1);
  EXPECT_EQ(h.deadlock_known, 4);
  EXPECT_THAT(h.deadlock_cases, ::testing::ElementsAre("c"));
  // Every SUMO run above is collision-free: the SUMO-clean figures are the same.
  EXPECT_EQ(h.sumo_clean, 3);
  EXPECT_EQ(h.autonovi_completed_where_clean, 2);
  EXPECT_THAT(h.clean_not_completed, ::testing::ElementsAre("c"));
  ASSERT_TRUE(h.travel_time_ratio_clean.has_value());
  EXPECT_NEAR(*h.travel_time_ratio_clean, 1.0, 1e-12);
}

// SUMO-clean: a case where SUMO's driver collides (at fault or not) leaves
// the SUMO-clean figures, though it stays in the "SUMO's driver completes" ones.
TEST(Headline, SumoCleanLeavesOutCasesWhereSumosDriverCollides) {
  const std::vector<CorpusRun> rows = {
      // a: both complete, AutonoVi 1.2x.
      Row("a", "autonovi", true, 120, 0.0), Row("a", "sumo", true, 100, 0.0),
      // b: SUMO's driver completes after a collision; AutonoVi 3x.
      Row("b", "autonovi", true, 300, 0.0), Row("b", "sumo", true, 100, 0.0, 1),
      // c: SUMO's driver completes with a collision; AutonoVi does not complete.
      Row("c", "autonovi", false, 400, 0.0), Row("c", "sumo", true, 100, 0.0, 1),
  };
  const CorpusHeadline h = ComputeHeadline(rows);
  EXPECT_EQ(h.sumo_completed, 3);
  EXPECT_EQ(h.autonovi_completed_where_sumo, 2);
  ASSERT_TRUE(h.travel_time_ratio.has_value());
  EXPECT_NEAR(*h.travel_time_ratio, std::sqrt(1.2 * 3.0), 1e-12);
  EXPECT_EQ(h.sumo_clean, 1);
  EXPECT_EQ(h.autonovi_completed_where_clean, 1);
  EXPECT_EQ(h.both_completed_clean, 1);
  EXPECT_TRUE(h.clean_not_completed.empty());
  ASSERT_TRUE(h.travel_time_ratio_clean.has_value());
  EXPECT_NEAR(*h.travel_time_ratio_clean, 1.2, 1e-12);
}

TEST(Headline, RunWithoutVerdictHasPassedNotAvailable) {
  RunMetrics m;
  m.completed = true;
  m.travel_time_s = 80.0;
  const CorpusRun r = CorpusRunFromMetrics("a", "autonovi", "d", m, "done", "");
  EXPECT_TRUE(r.has_metrics);
  EXPECT_FALSE(r.passed.has_value());
  EXPECT_EQ(r.collisions_at_fault, 0);
  const CorpusHeadline h = ComputeHeadline({r});
  EXPECT_EQ(h.drivers.at("autonovi").passed_known, 0);
  EXPECT_EQ(h.drivers.at("autonovi").at_fault_known, 1);
}

// A metrics.json the reader rejects (a key missing) makes a failed run that
// says why, not a run with silently missing values.
TEST(Report, MalformedMetricsIsAFailedRunNamingTheKey) {
  const fs::path out = TmpDir("malformed");
  const fs::path d = CorpusRunDir(out.string(), "000-grid", "autonovi");
  json m = MetricsFile({{"completed", true}});
  m.erase("travel_time_s");
  Write(d / "status.json", R"({"state": "done"})");
  Write(d / "metrics.json", m.dump());
  const CorpusRun r = ReadCorpusRun("000-grid", "autonovi", d.string());
  EXPECT_FALSE(r.has_metrics);
  EXPECT_TRUE(r.Failed());
  EXPECT_FALSE(r.completed.has_value());
  EXPECT_THAT(r.error, HasSubstr("metrics.json: travel_time_s: missing"));
}

// ------------------------------------------------------------ report ---

void WriteRun(const fs::path& out, const std::string& c, const std::string& driver, const std::string& state,
              const json& metrics, const std::string& error = "") {
  const fs::path d = CorpusRunDir(out.string(), c, driver);
  json s{{"state", state}};
  if (!error.empty()) s["error"] = error;
  Write(d / "status.json", s.dump());
  if (!metrics.is_null()) Write(d / "metrics.json", MetricsFile(metrics).dump());
}

std::vector<CorpusCase> HandCases(const fs::path& corpus) {
  std::vector<CorpusCase> cases;
  for (const char* name : {"000-grid", "001-onramp", "002-spider"}) {
    CorpusCase c;
    c.name = name;
    c.dir = (corpus / name).string();
    c.vehicle = "hatchback";
    c.route_length_m = 450;
    c.generator = {{"kind", "grid"}, {"density", "low"}};
    cases.push_back(c);
  }
  return cases;
}

TEST(Report, EveryCaseAndDriverWithFailuresAndNa) {
  const fs::path out = TmpDir("report");
  const json full{{"completed", true},          {"travel_time_s", 100.0},  {"collisions", 0},
                  {"collisions_at_fault", 0},   {"passed", true},          {"max_standstill_s", 4.0},
                  {"depart_delay_s", 0.5},      {"verdict", json::array({"reached the goal"})}};
  WriteRun(out, "000-grid", "autonovi", "done", full);
  WriteRun(out, "000-grid", "sumo", "done", full);
  // SUMO died in AutonoVi's run: metrics from what was recorded, "aborted".
  json aborted = full;
  aborted["completed"] = false;
  aborted["aborted"] = "assertion in MSLink::blockedByFoe";
  WriteRun(out, "001-onramp", "autonovi", "failed", aborted, "SUMO died: assertion");
  WriteRun(out, "001-onramp", "sumo", "done", json{{"completed", true}, {"travel_time_s", 50.0}});
  // Bad input: no status.json, only the run's error line.
  Write(fs::path(CorpusRunDir(out.string(), "002-spider", "autonovi")) / "stdout.log",
        "autonovi run: error: case.sumocfg:3: bad\n");
  // 002-spider sumo: never run (no directory).
  const auto cases = HandCases(out / "corpus");
  const CorpusHeadline h = WriteCorpusReport(out.string(), cases, {"autonovi", "sumo"});
  EXPECT_EQ(h.drivers.at("autonovi").failed, 2);
  EXPECT_EQ(h.drivers.at("autonovi").not_run, 0);
  // A case not run is not a failure: a report of a corpus run still under
  // way counts it apart.
  EXPECT_EQ(h.drivers.at("sumo").failed, 0);
  EXPECT_EQ(h.drivers.at("sumo").not_run, 1);
  EXPECT_EQ(h.drivers.at("sumo").runs, 2);

  const std::string csv = Slurp(out / "corpus.csv");
  std::stringstream ss(csv);
  std::string line;
  std::vector<std::string> lines;
  while (std::getline(ss, line)) lines.push_back(line);
  ASSERT_EQ(lines.size(), 7u);  // header + 3 cases x 2 drivers
  EXPECT_THAT(lines[0], HasSubstr("case,kind,vehicle,density,route_length_m,driver,state,error,passed"));
  EXPECT_THAT(lines[0], ::testing::Not(HasSubstr("comfort")));
  EXPECT_THAT(lines[3], HasSubstr("001-onramp,grid,hatchback,low,450,autonovi,failed,SUMO died: assertion"));
  EXPECT_THAT(lines[3], HasSubstr("assertion in MSLink::blockedByFoe"));
  EXPECT_THAT(lines[4], HasSubstr("001-onramp,grid,hatchback,low,450,sumo,done,,n/a,yes,0,0,50.00"));
  EXPECT_THAT(lines[5], HasSubstr("autonovi run: error: case.sumocfg:3: bad"));
  EXPECT_THAT(lines[6], HasSubstr("not run"));

  const std::string md = Slurp(out / "corpus.md");
  for (const auto& c : cases) EXPECT_THAT(md, HasSubstr("| " + c.name + " |"));
  EXPECT_THAT(md, HasSubstr("| failed (SUMO died, bad input) | 2 | 0 |"));
  EXPECT_THAT(md, HasSubstr("| not run (yet) | 0 | 1 |"));
  EXPECT_THAT(md, HasSubstr("AutonoVi completes 1 of the 1 cases SUMO's driver completes"));
  EXPECT_THAT(md, HasSubstr("geometric mean over the 1 cases both complete: 1.000"));
  EXPECT_THAT(md, HasSubstr("## By kind"));
  EXPECT_THAT(md, HasSubstr("| grid | 3 | 1 (of 2 runs with the field) |"));
  EXPECT_THAT(md, HasSubstr("## Failed runs"));
  EXPECT_THAT(md, ::testing::Not(HasSubstr("002-spider SUMO driver: not run")));
  EXPECT_THAT(md, ::testing::ContainsRegex("\\| 002-spider \\|.* not run \\|"));
}

TEST(Report, ComfortColumnsOnlyWhenRunsReportThem) {
  const fs::path out = TmpDir("comfort");
  ComfortReport comfort;
  comfort.lon_jerk.max = 2.5;
  WriteRun(out, "000-grid", "autonovi", "done",
           json{{"completed", true}, {"travel_time_s", 10.0}, {"comfort", ComfortToJson(comfort)}});
  WriteRun(out, "000-grid", "sumo", "done", json{{"completed", true}, {"travel_time_s", 10.0}});
  auto cases = HandCases(out / "corpus");
  cases.resize(1);
  WriteCorpusReport(out.string(), cases, {"autonovi", "sumo"});
  const std::string csv = Slurp(out / "corpus.csv");
  EXPECT_THAT(csv, HasSubstr(",comfort_lon_jerk_mps3.max_abs,"));
  EXPECT_THAT(csv, HasSubstr(",comfort_filter.method,"));
  EXPECT_THAT(csv, HasSubstr(",2.5,"));
}

}  // namespace
}  // namespace autonovi::experiments
