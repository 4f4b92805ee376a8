// Declared outcomes (experiments/outcome.h): the verdict of hand-made metrics,
// and every shipped variant passing its declaration with AutonoVi for all
// three vehicles (the real SUMO, through `autonovi suite`).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "experiments/cli_registry.h"
#include "experiments/outcome.h"
#include "experiments/scenario.h"

namespace autonovi::experiments {
namespace {

namespace fs = std::filesystem;

RunMetrics Good() {
  RunMetrics m;
  m.completed = true;
  m.travel_time_s = 30.0;
  return m;
}

TEST(Judge, AFinishedCleanRunPasses) {
  const Verdict v = Judge(Expectation{}, Good(), "", 60.0);
  EXPECT_TRUE(v.passed);
  for (const auto& r : v.reasons) EXPECT_EQ(r.rfind("ok: ", 0), 0u) << r;
}

TEST(Judge, EachDeclaredCheckCanFail) {
  RunMetrics m = Good();
  m.completed = false;
  EXPECT_FALSE(Judge(Expectation{}, m, "", 60.0).passed);
  Expectation no_goal;
  no_goal.reach_goals = false;
  EXPECT_TRUE(Judge(no_goal, m, "", 60.0).passed);

  m = Good();
  m.collisions = 1;
  m.collisions_rear_ended = 1;
  EXPECT_TRUE(Judge(Expectation{}, m, "", 60.0).passed) << "struck from behind is not the ego's fault";
  Expectation no_contact;
  no_contact.max_collisions = 0;
  EXPECT_FALSE(Judge(no_contact, m, "", 60.0).passed);
  m.collisions_ego_at_fault = 1;
  EXPECT_FALSE(Judge(Expectation{}, m, "", 60.0).passed);

  m = Good();
  m.red_light_violations = 1;
  EXPECT_FALSE(Judge(Expectation{}, m, "", 60.0).passed);
  m = Good();
  m.departed = false;
  EXPECT_FALSE(Judge(Expectation{}, m, "", 60.0).passed);
  EXPECT_FALSE(Judge(Expectation{}, Good(), "SUMO connection lost", 60.0).passed);
}

TEST(Expect, IsParsedAndValidated) {
  const fs::path d = fs::path(AUTONOVI_TEST_TMP_DIR) / "outcome";
  fs::create_directories(d);
  const std::string net = (fs::path(DataDir()) / "networks/bicycle/bicycle.net.xml").string();
  auto write = [&](const std::string& expect) {
    std::ofstream(d / "x.json") << R"({"name": "x", "network": ")" << net
                                << R"(", "ego": {"edge": "e0"}, "goals": [{"edge": "e0"}], "expect": )"
                                << expect << "}";
    return (d / "x.json").string();
  };
  const Scenario sc = LoadScenario(write(R"({"reach_goals": false, "max_collisions": 0})"), DataDir());
  EXPECT_FALSE(sc.expect.reach_goals);
  EXPECT_EQ(sc.expect.max_collisions, 0);
  EXPECT_THROW(LoadScenario(write(R"({"reach_goal": true})"), DataDir()), ScenarioError);
  EXPECT_THROW(LoadScenario(write(R"({"max_collisions_at_fault": 0.5})"), DataDir()), ScenarioError);
}

// All 15 shipped variants x 3 vehicles with AutonoVi meet their declaration.
TEST(ShippedVariants, AllPassTheirDeclaredOutcomeWithAutonovi) {
  const fs::path out = fs::path(AUTONOVI_TEST_TMP_DIR) / "outcome" / "suite";
  fs::remove_all(out);
  const std::string cmd = std::string(AUTONOVI_BIN) + " suite --drivers autonovi --jobs 2 --no-plots --out '" +
                          out.string() + "' > '" + out.string() + ".log' 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << "see " << out << ".log";
  int runs = 0;
  for (const auto& e : fs::directory_iterator(out / "runs")) {
    std::ifstream f(e.path() / "metrics.json");
    ASSERT_TRUE(f) << e.path();
    const nlohmann::json m = nlohmann::json::parse(f);
    EXPECT_TRUE(m.value("passed", false)) << e.path().filename() << ": " << m.value("verdict", nlohmann::json()).dump();
    ++runs;
  }
  EXPECT_EQ(runs, 45);
}

}  // namespace
}  // namespace autonovi::experiments
