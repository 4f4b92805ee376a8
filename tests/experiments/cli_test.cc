// The autonovi command line rejects bad arguments (issue 14): each case runs
// the real binary and expects exit code 2, one line
// "autonovi <cmd>: error: <option> <value>: <why>" on stderr naming the
// option, and nothing started or written: the --out directory given to it is
// never created (every command creates it before SUMO starts).
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <iterator>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace {

namespace fs = std::filesystem;

const fs::path kData = AUTONOVI_DATA_DIR;

std::string Slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

fs::path Scratch() {
  const fs::path d = fs::path(AUTONOVI_TEST_TMP_DIR) / "cli";
  fs::create_directories(d);
  return d;
}

// A valid configuration on the highway network (edges hw0, hw1), so that the
// argument under test is the only thing wrong.
std::string HighwayConfig() {
  const fs::path cfg = Scratch() / "highway.sumocfg";
  std::ofstream(cfg) << "<configuration>\n  <input>\n    <net-file value=\""
                     << (kData / "networks/highway/highway.net.xml").string()
                     << "\"/>\n  </input>\n  <time>\n    <begin value=\"0\"/>\n    <end value=\"60\"/>\n"
                        "  </time>\n</configuration>\n";
  return cfg.string();
}

struct Case {
  std::string name;        // also the --out directory's name
  std::string command;     // the sub-command
  std::string args;        // the rest of the command line (no --out)
  std::string option;      // the option the message must name ("" for none)
  bool takes_out = true;   // the sub-command has --out
};

void PrintTo(const Case& c, std::ostream* os) { *os << "autonovi " << c.command << " " << c.args; }

struct Result {
  int exit_code = -1;
  std::string err;
  fs::path out;
};

Result RunCli(const Case& c) {
  Result r;
  r.out = Scratch() / c.name;
  fs::remove_all(r.out);
  const fs::path err = Scratch() / (c.name + ".err");
  std::string cmd = std::string(AUTONOVI_BIN) + " " + c.command + " " + c.args;
  if (c.takes_out) cmd += " --out " + r.out.string();
  cmd += " > /dev/null 2> " + err.string();
  const int st = std::system(cmd.c_str());
  r.exit_code = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  r.err = Slurp(err);
  return r;
}

void ExpectRejected(const Case& c) {
  SCOPED_TRACE(c.name + ": autonovi " + c.command + " " + c.args);
  const Result r = RunCli(c);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  const std::string prefix = "autonovi" + (c.command.empty() ? "" : " " + c.command.substr(0, c.command.find(' '))) +
                             ": error: ";
  EXPECT_EQ(r.err.rfind(prefix, 0), 0u) << r.err;
  ASSERT_FALSE(r.err.empty());
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
  if (!c.option.empty()) {
    EXPECT_EQ(r.err.find(prefix + c.option + " "), 0u) << r.err;
  }
  EXPECT_FALSE(fs::exists(r.out)) << "a run directory was created: something started";
}

class BadArgument : public ::testing::TestWithParam<Case> {};

TEST_P(BadArgument, ExitsTwoNamingTheOptionBeforeAnythingStarts) { ExpectRejected(GetParam()); }

std::vector<Case> Cases() {
  const std::string cfg = HighwayConfig();
  const std::string sweep = "sweep --scenario highway --densities 5 --seeds 1";
  return {
      {"sweep_jobs_0", sweep, "--jobs 0", "--jobs"},
      {"sweep_jobs_minus_1", sweep, "--jobs -1", "--jobs"},
      {"suite_jobs_0", "suite", "--only highway --jobs 0", "--jobs"},
      {"suite_jobs_minus_1", "suite", "--only highway --jobs -1", "--jobs"},
      {"run_seed_minus_5", "run", "highway --seed -5", "--seed"},
      {"suite_seed_minus_5", "suite", "--only highway --seed -5", "--seed"},
      {"sweep_seed_minus_5", sweep.substr(0, sweep.find(" --seeds")), "--seeds -5", "--seeds"},
      {"run_end_minus_5", "run", "highway --end -5", "--end"},
      {"run_end_0", "run", "highway --end 0", "--end"},
      {"sumocfg_end_0", "run", "--sumocfg " + cfg + " --from hw0 --to hw1 --end 0", "--end"},
      {"sumocfg_depart_minus_10", "run", "--sumocfg " + cfg + " --from hw0 --to hw1 --depart -10", "--depart"},
      {"sumocfg_depart_after_end", "run", "--sumocfg " + cfg + " --from hw0 --to hw1 --depart 500 --end 100",
       "--end"},
      {"sumocfg_from_is_to", "run", "--sumocfg " + cfg + " --from hw0 --to hw0", "--to"},
      {"scenario_with_from", "run", "highway --from hw0 --to hw1", "--from"},
      {"scenario_with_to", "run", "highway --to hw1", "--to"},
      {"scenario_with_depart", "run", "highway --depart 5", "--depart"},
      {"sumocfg_internal_from", "run", "--sumocfg " + cfg + " --from :J0_0 --to hw1", "--from"},
      {"sumocfg_internal_to", "run", "--sumocfg " + cfg + " --from hw0 --to :J0_0", "--to"},
      {"run_control_substeps_0", "run", "highway --control-substeps 0", "--control-substeps"},
      {"run_candidates_0", "run", "highway --candidates 0", "--candidates"},
      {"run_step_profile_no_dir", "run", "highway --step-profile /nonexistent-dir/p.json", "--step-profile"},
      {"run_seed_not_a_number", "run", "highway --seed abc", "--seed"},
      {"run_end_not_a_number", "run", "highway --end soon", "--end"},
      {"run_unknown_vehicle", "run", "highway --vehicle tank", "--vehicle"},
      {"run_unknown_driver", "run", "highway --driver human", "--driver"},
      {"suite_drivers_human", "suite", "--only highway --drivers human", "--drivers"},
      {"replay_speed_minus_1", "replay", (Scratch() / "no_run").string() + " --speed -1", "--speed", false},
      {"replay_every_0", "replay", (Scratch() / "no_run").string() + " --every 0", "--every", false},
      {"corpus_jobs_0", "corpus run", (Scratch() / "no_corpus").string() + " --jobs 0", "--jobs"},
      {"unknown_command", "", "frobnicate", "", false},
  };
}

INSTANTIATE_TEST_SUITE_P(Cli, BadArgument, ::testing::ValuesIn(Cases()),
                         [](const ::testing::TestParamInfo<Case>& i) { return i.param.name; });

// A directory holding an earlier result and a marker file of the user's.
fs::path EarlierOutput(const std::string& name) {
  const fs::path d = Scratch() / name;
  fs::remove_all(d);
  fs::create_directories(d);
  std::ofstream(d / "mine.txt") << "keep me\n";
  return d;
}

std::string Autonovi(const std::string& args, const fs::path& err, int* exit_code) {
  const std::string cmd = std::string(AUTONOVI_BIN) + " " + args + " > /dev/null 2> " + err.string();
  const int st = std::system(cmd.c_str());
  *exit_code = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return Slurp(err);
}

TEST(ExistingOutput, RunAndDemoRefuseANonEmptyDirectoryWithoutForce) {
  for (const std::string cmd : {"run highway --end 1", "demo --steps 2"}) {
    const fs::path d = EarlierOutput("existing_" + cmd.substr(0, cmd.find(' ')));
    int rc = 0;
    const std::string err = Autonovi(cmd + " --out " + d.string(), Scratch() / "existing.err", &rc);
    EXPECT_EQ(rc, 2) << err;
    EXPECT_EQ(err.rfind("autonovi " + cmd.substr(0, cmd.find(' ')) + ": error: --out " + d.string() + ": ", 0), 0u)
        << err;
    EXPECT_NE(err.find("--force"), std::string::npos) << err;
    EXPECT_EQ(Slurp(d / "mine.txt"), "keep me\n");
    EXPECT_EQ(std::distance(fs::directory_iterator(d), fs::directory_iterator()), 1) << "nothing written into it";
  }
}

TEST(ExistingOutput, SuiteSweepAndCorpusRefuseADirectoryThatIsNotTheirs) {
  for (const std::string cmd : {"suite --only highway --jobs 1", "sweep --scenario highway --densities 2 --jobs 1",
                                "corpus generate --count 1"}) {
    const std::string word = cmd.substr(0, cmd.find(' '));
    const fs::path d = EarlierOutput("foreign_" + word);
    int rc = 0;
    const std::string err = Autonovi(cmd + " --out " + d.string(), Scratch() / "foreign.err", &rc);
    EXPECT_EQ(rc, 2) << err;
    EXPECT_EQ(err.rfind("autonovi " + word + ": error: --out " + d.string() + ": ", 0), 0u) << err;
    EXPECT_EQ(std::distance(fs::directory_iterator(d), fs::directory_iterator()), 1) << "nothing written into it";
  }
}

// `profile` without --out writes into the current directory; the checked-in
// profiles change only with --update-checked-in.
TEST(Profile, WritesIntoTheCurrentDirectoryByDefault) {
  const fs::path d = EarlierOutput("profile_cwd");
  const fs::path checked_in = kData / "dynamics/profiles/hatchback_mu1.0.txt";
  const auto before = fs::last_write_time(checked_in);
  const std::string cmd = "cd " + d.string() + " && " + AUTONOVI_BIN + " profile --vehicle hatchback > out.log 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << Slurp(d / "out.log");
  EXPECT_TRUE(fs::exists(d / "hatchback_mu1.0.txt"));
  EXPECT_EQ(fs::last_write_time(checked_in), before) << "the checked-in profile was rewritten";
  int rc = 0;
  const std::string err =
      Autonovi("profile --vehicle hatchback --update-checked-in --out x.txt", Scratch() / "profile.err", &rc);
  EXPECT_EQ(rc, 2) << err;
  EXPECT_EQ(fs::last_write_time(checked_in), before);
}

// A relative --out is the working directory's, for every output file: SUMO
// resolves some output options (device.ssm.file) against the configuration's
// folder, so the bridge hands it absolute paths.
TEST(RelativeOut, EveryOutputLandsInTheRunDirectoryNotBesideTheConfiguration) {
  const std::string cfg = HighwayConfig();
  const fs::path cwd = EarlierOutput("relative_out_cwd");
  fs::remove(cwd / "mine.txt");
  const std::string cmd = "cd " + cwd.string() + " && " + AUTONOVI_BIN + " run --sumocfg " + cfg +
                          " --from hw0 --to hw1 --end 5 --out rel > out.log 2>&1";
  const int st = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 0) << Slurp(cwd / "out.log");
  for (const char* f : {"ssm.xml", "fcd.xml", "collisions.xml", "sumo.log", "metrics.json"}) {
    EXPECT_TRUE(fs::exists(cwd / "rel" / f)) << f;
  }
  EXPECT_FALSE(fs::exists(fs::path(cfg).parent_path() / "rel")) << "outputs beside the configuration";
}

TEST(Cli, AnUnknownCommandIsNamed) {
  const Result r = RunCli({"unknown_named", "", "frobnicate", "", false});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("'frobnicate'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("run"), std::string::npos) << "lists the valid commands: " << r.err;
}

TEST(Cli, ParserErrorsHaveThePrefix) {
  const Result r = RunCli({"unknown_option", "run", "highway --no-such-option", "", true});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err.rfind("autonovi run: error: ", 0), 0u) << r.err;
}

TEST(Cli, HelpExitsZero) {
  const Result r = RunCli({"help", "run", "--help", "", false});
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

}  // namespace
