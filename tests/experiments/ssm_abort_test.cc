// A SUMO abort inside its SSM device is survived (experiments/runner.h,
// RunScenarioSupervised): the aborted attempt is kept, recorded as failed,
// and the run is repeated without SSM, which does not act on the traffic.
//
// The scene is corpus case 046-grid (seed 20261216), where SUMO 1.15 aborts
// the process with an assertion in MSDevice_SSM::determineConflictPoint about
// 60 s after the ego departs. Real SUMO, real planner: if a SUMO version stops
// aborting here, the test says so and is skipped (the mechanism is then not
// exercised by this scene).
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "experiments/runner.h"

namespace autonovi::experiments {
namespace {

namespace fs = std::filesystem;

nlohmann::json ReadJson(const fs::path& p) {
  std::ifstream in(p);
  EXPECT_TRUE(in.good()) << p;
  return nlohmann::json::parse(in);
}

TEST(SsmAbort, AttemptKeptAndRunRepeatedWithoutSsm) {
  const fs::path data = fs::path(AUTONOVI_DATA_DIR) / "tests/experiments/data/ssm_abort";
  const fs::path out = fs::path(AUTONOVI_TEST_TMP_DIR) / "ssm_abort_run";
  fs::remove_all(out);
  fs::create_directories(out);
  SumocfgRequest req;
  req.sumocfg = (data / "case.sumocfg").string();
  req.from_edge = "A1B1";
  req.to_edge = "D2C2";
  req.depart_s = 120.0;
  req.end_s = 320.0;
  req.scratch_dir = out.string();
  const Scenario sc = ScenarioFromSumocfg(req);
  RunOptions o;
  o.vehicle = "sports";
  o.seed = 745828165;
  o.out_dir = out.string();
  o.quiet = true;
  const int rc = RunScenarioSupervised(sc, o, [](const RunOutcome&) {});
  const fs::path kept = out / kSsmAbortAttemptDir;
  if (!fs::exists(kept)) {
    GTEST_SKIP() << "SUMO did not abort in its SSM device on this scene (rc " << rc
                 << "): the repeat is not exercised";
  }
  EXPECT_EQ(rc, 0);
  // The aborted attempt: all its files, recorded as failed with SUMO's cause.
  for (const char* f : {"config.json", "ego_log.csv", "fcd.xml", "ssm.xml", "sumo.log"}) {
    EXPECT_TRUE(fs::exists(kept / f)) << f;
  }
  EXPECT_EQ(ReadJson(kept / "status.json").at("state"), "failed");
  const nlohmann::json first = ReadJson(kept / "metrics.json");
  EXPECT_NE(first.at("aborted").get<std::string>().find("MSDevice_SSM"), std::string::npos) << first.at("aborted");
  EXPECT_EQ(ReadJson(kept / "config.json").at("session").at("ssm_for_ego"), true);
  // The repeat: done, without SSM, and saying why.
  EXPECT_EQ(ReadJson(out / "status.json").at("state"), "done");
  EXPECT_FALSE(fs::exists(out / "ssm.xml"));
  EXPECT_EQ(ReadJson(out / "config.json").at("session").at("ssm_for_ego"), false);
  const nlohmann::json m = ReadJson(out / "metrics.json");
  EXPECT_FALSE(m.contains("aborted")) << m.value("aborted", "");
  ASSERT_FALSE(m.at("bridge_warnings").empty());
  const std::string note = m.at("bridge_warnings").front();
  EXPECT_NE(note.find("SSM device aborted the first attempt"), std::string::npos) << note;
  EXPECT_NE(note.find(kSsmAbortAttemptDir), std::string::npos) << note;
  // The repeat drives the same scene: the ego departs and moves.
  EXPECT_TRUE(m.at("departed").get<bool>());
  EXPECT_GT(m.at("distance_m").get<double>(), 100.0);
}

}  // namespace
}  // namespace autonovi::experiments
