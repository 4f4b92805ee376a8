// A user's .sumocfg read the way SUMO reads it (experiments/sumocfg.h), with
// the real `sumo` binary normalizing it: flat and sectioned styles, file
// lists, relative paths, begin/end/step-length; broken files rejected with
// file:line.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "experiments/cli_registry.h"
#include "experiments/sumocfg.h"

namespace autonovi::experiments {
namespace {

namespace fs = std::filesystem;

// A directory with a copy of a shipped network and two route files.
fs::path CaseDir(const std::string& name) {
  const fs::path d = fs::path(AUTONOVI_TEST_TMP_DIR) / "sumocfg" / name;
  fs::remove_all(d);
  fs::create_directories(d / "sub");
  fs::copy_file(fs::path(DataDir()) / "networks/bicycle/bicycle.net.xml", d / "net.net.xml");
  for (const char* r : {"a.rou.xml", "b.rou.xml"}) {
    std::ofstream(d / "sub" / r) << "<routes>\n</routes>\n";
  }
  return d;
}

void Write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

TEST(SumoConfig, FlatStyleWithFileListsAndTimes) {
  const fs::path d = CaseDir("flat");
  Write(d / "c.sumocfg", R"(<configuration>
  <net-file value="net.net.xml"/>
  <route-files value="sub/a.rou.xml,sub/b.rou.xml"/>
  <begin value="5"/>
  <end value="100"/>
  <step-length value="0.1"/>
</configuration>
)");
  const SumoConfig c = ReadSumoConfig((d / "c.sumocfg").string(), (d / "scratch").string());
  EXPECT_EQ(fs::path(c.net_file), fs::canonical(d / "net.net.xml"));
  ASSERT_EQ(c.route_files.size(), 2u);
  EXPECT_EQ(fs::path(c.route_files[1]), fs::canonical(d / "sub" / "b.rou.xml"));
  EXPECT_EQ(c.begin_s, 5.0);
  EXPECT_EQ(c.end_s, 100.0);
  EXPECT_EQ(c.step_length_s, 0.1);
}

TEST(SumoConfig, SectionedStyleRelativeToTheConfiguration) {
  const fs::path d = CaseDir("sectioned");
  Write(d / "sub" / "c.sumocfg", R"(<configuration>
  <input>
    <net-file value="../net.net.xml"/>
    <route-files value="a.rou.xml"/>
    <additional-files value="b.rou.xml"/>
  </input>
  <time><begin value="0:01:00"/></time>
</configuration>
)");
  const SumoConfig c = ReadSumoConfig((d / "sub" / "c.sumocfg").string(), (d / "scratch").string());
  EXPECT_EQ(fs::path(c.net_file), fs::canonical(d / "net.net.xml"));
  ASSERT_EQ(c.additional_files.size(), 1u);
  EXPECT_EQ(fs::path(c.additional_files[0]), fs::canonical(d / "sub" / "b.rou.xml"));
  EXPECT_EQ(c.begin_s, 60.0);
  EXPECT_FALSE(c.end_s.has_value());
}

std::string Rejection(const fs::path& cfg, const fs::path& scratch) {
  try {
    ReadSumoConfig(cfg.string(), scratch.string());
  } catch (const UserError& e) {
    return e.what();
  }
  return "";
}

TEST(SumoConfig, BrokenXmlIsRejectedWithFileAndLine) {
  const fs::path d = CaseDir("broken_xml");
  Write(d / "c.sumocfg", "<configuration>\n  <net-file value=\"net.net.xml\"\n</configuration>\n");
  const std::string e = Rejection(d / "c.sumocfg", d / "scratch");
  EXPECT_NE(e.find((d / "c.sumocfg").string() + ":4:"), std::string::npos) << e;
}

TEST(SumoConfig, AnUnknownOptionIsRejectedWithItsLine) {
  const fs::path d = CaseDir("unknown_option");
  Write(d / "c.sumocfg", "<configuration>\n  <net-file value=\"net.net.xml\"/>\n  <no-such-option value=\"1\"/>\n"
                         "</configuration>\n");
  const std::string e = Rejection(d / "c.sumocfg", d / "scratch");
  EXPECT_NE(e.find((d / "c.sumocfg").string() + ":3:"), std::string::npos) << e;
  EXPECT_NE(e.find("no-such-option"), std::string::npos) << e;
}

TEST(SumoConfig, AMissingNetworkIsNamed) {
  const fs::path d = CaseDir("missing_net");
  Write(d / "c.sumocfg", "<configuration>\n  <net-file value=\"nowhere.net.xml\"/>\n</configuration>\n");
  const std::string e = Rejection(d / "c.sumocfg", d / "scratch");
  EXPECT_NE(e.find("nowhere.net.xml"), std::string::npos) << e;
  EXPECT_NE(e.find(":2:"), std::string::npos) << e;
}

TEST(SumoConfig, ADirectoryGivenAsTheConfigurationIsNamed) {
  const fs::path d = CaseDir("a_directory");
  try {
    (void)ReadSumoConfig(d.string(), (d / "scratch").string());
    ADD_FAILURE() << "a directory was read as a configuration";
  } catch (const UserError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(d.string() + ": not a readable file", 0), 0u) << e.what();
  }
}

TEST(SumoConfig, NoNetworkAtAllIsAnError) {
  EXPECT_THROW(ParseSumoConfigXml("<configuration><input/></configuration>", "x.sumocfg", "/tmp"), UserError);
  EXPECT_THROW(ParseSumoConfigXml("<notaconfig/>", "x.sumocfg", "/tmp"), UserError);
  EXPECT_THROW(ParseSumoConfigXml(std::string(2 << 20, ' '), "x.sumocfg", "/tmp"), UserError);
}

// A file name the system cannot look up (longer than NAME_MAX) names no
// file: the error is the reader's own, naming the configuration, its line and
// the option, not std::filesystem's "status: File name too long".
TEST(SumoConfig, ANetworkNameTooLongToLookUpIsNamedAsMissing) {
  for (const std::string option : {"net-file", "route-files", "additional-files"}) {
    const std::string name(300, 'n');
    const std::string net = option == "net-file" ? name : std::string(AUTONOVI_DATA_DIR) + "/networks/city/city.net.xml";
    std::string xml = "<configuration><input>\n<net-file value=\"" + net + "\"/>\n";
    if (option != "net-file") xml += "<" + option + " value=\"" + name + "\"/>\n";
    xml += "</input></configuration>\n";
    try {
      (void)ParseSumoConfigXml(xml, "long.sumocfg", "/tmp");
      ADD_FAILURE() << option << ": accepted";
    } catch (const UserError& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.rfind("long.sumocfg:", 0), 0u) << what;
      EXPECT_NE(what.find(option), std::string::npos) << what;
      EXPECT_NE(what.find("does not exist"), std::string::npos) << what;
    }
  }
}

}  // namespace
}  // namespace autonovi::experiments
