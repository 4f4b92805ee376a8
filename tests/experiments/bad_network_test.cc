// `autonovi run` on broken copies of a shipped network (issue 16): SUMO used
// to crash on some of them (an assertion or SIGSEGV while loading) and take
// the run with it, leaving status.json "running". Now the network is rejected
// before SUMO loads it: exit 2, status.json "failed" with an error naming the
// file. Runs the real autonovi binary and SUMO.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const fs::path kData = AUTONOVI_DATA_DIR;

std::string Slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

class BadNetwork : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(AUTONOVI_TEST_TMP_DIR) / "bad_network" /
           ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    net_ = Slurp(kData / "networks/dense_turn/dense_turn.net.xml");
    ASSERT_FALSE(net_.empty());
  }
  // Writes the network and a copy of the dense_turn scenario using it, runs
  // `autonovi run` on it; returns the exit status (-1 when killed by a signal).
  int Run(const std::string& net_text) {
    const fs::path net = dir_ / "broken.net.xml";
    std::ofstream(net, std::ios::binary) << net_text;
    nlohmann::json sc = nlohmann::json::parse(Slurp(kData / "experiments/scenarios/dense_turn.json"));
    sc["name"] = "broken";
    sc["network"] = net.string();
    sc["route_files"] = {(kData / "routes/dense_turn.rou.xml").string()};
    std::ofstream(dir_ / "broken.json") << sc.dump();
    const std::string cmd = std::string(AUTONOVI_BIN) + " run " + (dir_ / "broken.json").string() +
                            " --end 2 --out " + (dir_ / "run").string() + " > " + (dir_ / "out.log").string() +
                            " 2>&1";
    const int st = std::system(cmd.c_str());
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  }
  nlohmann::json Status() { return nlohmann::json::parse(Slurp(dir_ / "run" / "status.json")); }
  std::string Output() { return Slurp(dir_ / "out.log"); }
  std::string NetPath() const { return (dir_ / "broken.net.xml").string(); }
  // The text without the line holding `needle`.
  std::string WithoutLineContaining(const std::string& needle) const {
    const size_t at = net_.find(needle);
    EXPECT_NE(at, std::string::npos) << needle;
    const size_t b = net_.rfind('\n', at) + 1;
    const size_t e = net_.find('\n', at) + 1;
    return net_.substr(0, b) + net_.substr(e);
  }
  fs::path dir_;
  std::string net_;
};

TEST_F(BadNetwork, IntactCopyRuns) {
  EXPECT_EQ(Run(net_), 0) << Output();
  EXPECT_EQ(Status()["state"], "done");
}

// A deleted <request> of the signalised junction: SUMO 1.15 aborted loading it
// (assertion in NLJunctionControlBuilder::addLogicItem).
TEST_F(BadNetwork, NetworkSumoAbortsOnIsRejectedBeforeTheRun) {
  EXPECT_EQ(Run(WithoutLineContaining("<request index=\"8\"")), 2) << Output();
  EXPECT_THAT(Output(), HasSubstr(NetPath() + ":0: SUMO crashed loading the network"));
  EXPECT_EQ(Status()["state"], "failed");
  EXPECT_THAT(Status()["error"].get<std::string>(), HasSubstr("SUMO crashed loading the network"));
}

// A deleted <connection> of an approach: SUMO 1.15 crashed (SIGSEGV) loading it.
TEST_F(BadNetwork, NetworkSumoCrashesOnIsRejectedBeforeTheRun) {
  EXPECT_EQ(Run(WithoutLineContaining("<connection from=\"sc\" to=\"cn\" fromLane=\"0\"")), 2) << Output();
  EXPECT_THAT(Output(), HasSubstr(NetPath() + ":0: SUMO crashed loading the network"));
  EXPECT_EQ(Status()["state"], "failed");
}

// Schema violation (a negative request index): rejected with SUMO's line.
TEST_F(BadNetwork, SchemaViolationNamesTheLine) {
  std::string text = net_;
  const size_t at = text.find("<request index=\"13\"");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 19, "<request index=\"-1e9\"");
  EXPECT_EQ(Run(text), 2) << Output();
  EXPECT_THAT(Output(), HasSubstr("SUMO rejects the network"));
  EXPECT_THAT(Output(), ::testing::ContainsRegex("broken\\.net\\.xml:[1-9][0-9]*: SUMO rejects"));
  EXPECT_EQ(Status()["state"], "failed");
}

// Fuzz-style finding: a byte flip made a shape hold invalid UTF-8; the
// reader's error quoting it could not be written to status.json (a JSON
// exception replaced the error, status stayed "running").
TEST_F(BadNetwork, InvalidUtf8InAnAttributeIsReportedAndRecorded) {
  std::string text = net_;
  const size_t at = text.find("-10.40,4.80\"");
  ASSERT_NE(at, std::string::npos);
  text.replace(at + 6, 0, "\xac");
  EXPECT_EQ(Run(text), 2) << Output();
  EXPECT_THAT(Output(), HasSubstr(NetPath() + ":"));
  const nlohmann::json st = Status();
  EXPECT_EQ(st["state"], "failed");
  EXPECT_THAT(st["error"].get<std::string>(), HasSubstr("broken.net.xml:"));
}

}  // namespace
