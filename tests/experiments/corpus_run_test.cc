// A small corpus generated with SUMO's real tools and run with both drivers
// against the real SUMO (`autonovi corpus generate`, `corpus run`, `corpus
// report`): every case is an ordinary configuration, generation is
// deterministic, every run directory is complete, the report has every case,
// and a second `corpus run` redoes nothing.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "experiments/corpus.h"

namespace autonovi::experiments {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

constexpr int kCases = 6;         // one of each kind: grid, onramp, spider, roundabout, rand, offramp
constexpr uint64_t kSeed = 11;    // a test corpus, not the default one nor a held-out one

std::string Slurp(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// Runs the autonovi binary; returns its exit code, output in `log`.
int Autonovi(const std::string& args, const fs::path& log) {
  const std::string cmd = fmt::format("'{}' {} > '{}' 2>&1", AUTONOVI_BIN, args, log.string());
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

// One test (ctest runs each TEST in its own process): the steps share the
// generated corpus and its runs.
TEST(CorpusEndToEnd, GenerateRunReportResume) {
  const fs::path root = fs::path(AUTONOVI_TEST_TMP_DIR) / "corpus_run_test";
  fs::remove_all(root);
  fs::create_directories(root);
  const fs::path corpus = root / "corpus", out = root / "out";

  // Generation: every kind, each an ordinary configuration.
  ASSERT_EQ(Autonovi(fmt::format("corpus generate --out '{}' --count {} --seed {}", corpus.string(), kCases, kSeed),
                     root / "generate.log"),
            0)
      << Slurp(root / "generate.log");
  const auto cases = LoadCorpus(corpus.string());
  ASSERT_EQ(cases.size(), static_cast<size_t>(kCases));
  std::set<std::string> kinds;
  for (const CorpusCase& c : cases) {
    SCOPED_TRACE(c.name);
    kinds.insert(c.generator.value("kind", ""));
    EXPECT_GE(c.route_length_m, kMinEgoRouteM);
    EXPECT_GT(c.end_s, c.depart_s);
    const std::string cfg = Slurp(c.SumocfgPath());
    EXPECT_THAT(cfg, HasSubstr("<net-file value=\"net.net.xml\"/>"));
    EXPECT_THAT(cfg, HasSubstr("cars.rou.xml"));
    EXPECT_TRUE(fs::exists(fs::path(c.dir) / "net.net.xml"));
    EXPECT_TRUE(c.generator.contains("commands"));
  }
  EXPECT_EQ(kinds, (std::set<std::string>{"grid", "onramp", "spider", "roundabout", "rand", "offramp"}));

  // Determinism: the same seed gives the same files.
  {
    const fs::path again = root / "again";
    ASSERT_EQ(Autonovi(fmt::format("corpus generate --out '{}' --count 2 --seed {}", again.string(), kSeed),
                       root / "again.log"),
              0)
        << Slurp(root / "again.log");
    int compared = 0;
    for (const auto& e : fs::recursive_directory_iterator(again)) {
      if (!e.is_regular_file() || e.path().extension() == ".log") continue;
      const fs::path rel = fs::relative(e.path(), again);
      if (rel == "corpus.json") continue;  // lists the count
      EXPECT_EQ(Slurp(e.path()), Slurp(corpus / rel)) << rel;
      ++compared;
    }
    EXPECT_GE(compared, 10);
  }

  // Both drivers on every case: each run directory complete, the report has
  // every case.
  const int run_rc = Autonovi(fmt::format("corpus run '{}' --jobs 2 --out '{}'", corpus.string(), out.string()),
                              root / "run.log");
  ASSERT_TRUE(run_rc == 0 || run_rc == 1) << Slurp(root / "run.log");
  const std::string csv = Slurp(out / "corpus.csv");
  const std::string md = Slurp(out / "corpus.md");
  for (const CorpusCase& c : cases) {
    EXPECT_THAT(md, HasSubstr("| " + c.name + " |"));
    for (const char* driver : {"autonovi", "sumo"}) {
      SCOPED_TRACE(fmt::format("{} {}", c.name, driver));
      const fs::path d = out / "runs" / fmt::format("{}-{}", c.name, driver);
      ASSERT_TRUE(fs::exists(d / "status.json")) << Slurp(d / "stdout.log");
      const auto status = nlohmann::json::parse(Slurp(d / "status.json"));
      EXPECT_EQ(status.value("state", ""), "done") << status.dump() << "\n" << Slurp(d / "stdout.log");
      ASSERT_TRUE(fs::exists(d / "metrics.json"));
      const auto m = nlohmann::json::parse(Slurp(d / "metrics.json"));
      EXPECT_TRUE(m.contains("completed"));
      EXPECT_TRUE(m.contains("travel_time_s"));
      for (const char* f : {"config.json", "stdout.log", "exit.json", "ego_log.csv"}) {
        EXPECT_TRUE(fs::exists(d / f)) << f;
      }
      EXPECT_THAT(csv, HasSubstr(fmt::format("{},{},", c.name, c.generator.value("kind", ""))));
    }
  }
  EXPECT_THAT(md, HasSubstr("## Headline"));
  EXPECT_THAT(md, HasSubstr(fmt::format("| runs | {} | {} |", kCases, kCases)));

  // Resumable: a second run redoes nothing; `corpus report` rewrites the
  // same report from the run directories alone.
  EXPECT_EQ(Autonovi(fmt::format("corpus run '{}' --jobs 2 --out '{}'", corpus.string(), out.string()),
                     root / "rerun.log"),
            run_rc);
  EXPECT_THAT(Slurp(root / "rerun.log"), HasSubstr("0 runs to do"));
  fs::remove(out / "corpus.md");
  EXPECT_EQ(Autonovi(fmt::format("corpus report '{}'", out.string()), root / "report.log"), 0)
      << Slurp(root / "report.log");
  EXPECT_EQ(Slurp(out / "corpus.md"), md);

  // --no-fcd: the runs write no fcd.xml (SUMO's floating-car data, the
  // largest output), and drive the same: the first case's metrics match.
  const fs::path lean = root / "lean";
  const int lean_rc = Autonovi(fmt::format("corpus run '{}' --cases 1 --drivers autonovi --no-fcd --out '{}'",
                                           corpus.string(), lean.string()),
                               root / "lean.log");
  ASSERT_TRUE(lean_rc == 0 || lean_rc == 1) << Slurp(root / "lean.log");
  const std::string first = fmt::format("{}-autonovi", cases.front().name);
  EXPECT_FALSE(fs::exists(lean / "runs" / first / "fcd.xml"));
  EXPECT_TRUE(fs::exists(out / "runs" / first / "fcd.xml"));
  const auto with = nlohmann::json::parse(Slurp(out / "runs" / first / "metrics.json"));
  const auto without = nlohmann::json::parse(Slurp(lean / "runs" / first / "metrics.json"));
  EXPECT_EQ(without.value("completed", false), with.value("completed", false));
  EXPECT_EQ(without.value("travel_time_s", -1.0), with.value("travel_time_s", -1.0));
  EXPECT_EQ(without.value("collisions", -1), with.value("collisions", -1));
}

}  // namespace
}  // namespace autonovi::experiments
