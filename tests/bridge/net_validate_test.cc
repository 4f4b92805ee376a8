// Tests of bridge/net_validate against the real SUMO: every shipped network
// passes; broken copies of one (the kinds of damage that crashed SUMO inside
// `autonovi run`) are rejected with "FILE:LINE: problem" before SUMO runs.
#include "bridge/net_validate.h"

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace autonovi::bridge {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::StartsWith;

const fs::path kData = AUTONOVI_DATA_DIR;

std::string Slurp(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

class NetValidate : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(AUTONOVI_TEST_TMP_DIR) / ("net_validate_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    net_ = Slurp(kData / "networks/dense_turn/dense_turn.net.xml");
    ASSERT_FALSE(net_.empty());
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p) << text;
    return p.string();
  }
  std::string ErrorOf(const std::string& path) {
    try {
      ValidateNetForSumo(path);
    } catch (const NetValidationError& e) {
      return e.what();
    }
    return "";
  }
  fs::path dir_;
  std::string net_;
};

TEST_F(NetValidate, EveryShippedNetworkPasses) {
  int n = 0;
  for (const auto& d : fs::directory_iterator(kData / "networks")) {
    if (!d.is_directory()) continue;
    for (const auto& f : fs::directory_iterator(d.path())) {
      const std::string name = f.path().filename().string();
      if (name.size() < 8 || name.compare(name.size() - 8, 8, ".net.xml") != 0) continue;
      EXPECT_EQ(ErrorOf(f.path().string()), "") << f.path();
      ++n;
    }
  }
  EXPECT_GE(n, 8);
}

TEST_F(NetValidate, TruncatedNetworkIsRejectedWithItsLine) {
  const std::string p = Write("trunc.net.xml", net_.substr(0, net_.size() / 2));
  const std::string e = ErrorOf(p);
  EXPECT_THAT(e, StartsWith(p + ":"));
  EXPECT_THAT(e, HasSubstr("SUMO rejects the network"));
  EXPECT_THAT(e, ::testing::Not(HasSubstr(p + ":0:")));  // SUMO names the line
}

TEST_F(NetValidate, GarbageInAnAttributeIsRejected) {
  std::string text = net_;
  const size_t at = text.find("speed=\"");
  ASSERT_NE(at, std::string::npos);
  text.replace(at + 7, text.find('"', at + 7) - (at + 7), "fast");
  const std::string p = Write("garbage.net.xml", text);
  const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
  // Xerces reports the position where it noticed the problem: the element's
  // line or, after a self-closing element, the next one.
  const std::string e = ErrorOf(p);
  ASSERT_THAT(e, StartsWith(p + ":"));
  const int reported = std::atoi(e.c_str() + p.size() + 1);
  EXPECT_TRUE(reported == line || reported == line + 1) << e << " (attribute on line " << line << ")";
  EXPECT_THAT(e, HasSubstr(": SUMO rejects the network: "));
}

TEST_F(NetValidate, MissingFileAndMissingSumoAreClearErrors) {
  EXPECT_THAT(ErrorOf((dir_ / "none.net.xml").string()), HasSubstr("none.net.xml:0: cannot open network file"));
  const std::string p = Write("ok.net.xml", net_);
  NetValidationOptions o;
  o.sumo_binary = "/nonexistent/sumo";
  try {
    ValidateNetForSumo(p, o);
    ADD_FAILURE() << "no error without a sumo binary";
  } catch (const NetValidationError& e) {
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/sumo"));
  }
}

}  // namespace
}  // namespace autonovi::bridge
