// Scenario loader: every shipped scenario loads, its variants expand and refer
// to things that exist (edges, lanes, actors); broken files give errors that
// name the file and the JSON path.
#include "experiments/scenario.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <tinyxml2.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include <unistd.h>

namespace autonovi::experiments {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const std::string kData = AUTONOVI_DATA_DIR;

// Edge id -> number of lanes of the non-internal edges of a .net.xml.
std::map<std::string, int> NetEdges(const std::string& net) {
  tinyxml2::XMLDocument doc;
  EXPECT_EQ(doc.LoadFile(net.c_str()), tinyxml2::XML_SUCCESS) << net;
  std::map<std::string, int> edges;
  const auto* root = doc.FirstChildElement("net");
  if (root == nullptr) return edges;
  for (auto* e = root->FirstChildElement("edge"); e; e = e->NextSiblingElement("edge")) {
    if (e->Attribute("function")) continue;
    int lanes = 0;
    for (auto* l = e->FirstChildElement("lane"); l; l = l->NextSiblingElement("lane")) ++lanes;
    edges[e->Attribute("id")] = lanes;
  }
  return edges;
}

// Ids of vehicles, persons and flows defined in route files.
std::set<std::string> RouteActors(const std::vector<std::string>& files) {
  std::set<std::string> ids;
  for (const auto& f : files) {
    tinyxml2::XMLDocument doc;
    EXPECT_EQ(doc.LoadFile(f.c_str()), tinyxml2::XML_SUCCESS) << f;
    const auto* root = doc.FirstChildElement("routes");
    if (root == nullptr) continue;
    for (auto* e = root->FirstChildElement(); e; e = e->NextSiblingElement()) {
      const std::string tag = e->Name();
      if ((tag == "vehicle" || tag == "person" || tag == "flow") && e->Attribute("id")) {
        ids.insert(e->Attribute("id"));
      }
    }
  }
  return ids;
}

TEST(ScenarioTest, EveryShippedScenarioLoadsWithItsVariants) {
  const std::vector<Scenario> all = LoadAllScenarios(kData);
  std::set<std::string> bases;
  for (const auto& s : all) bases.insert(s.name);
  EXPECT_EQ(bases, (std::set<std::string>{"bicycle", "car_entering", "city", "dense_turn",
                                          "highway", "jaywalk", "s_turns"}));
  const std::vector<std::string> names = ScenarioNames(kData);
  EXPECT_EQ(names.size(), all.size());
  EXPECT_THAT(names, ::testing::IsSupersetOf({"bicycle:free", "bicycle:adjacent", "highway:empty",
                                               "highway:traffic", "car_entering:10mph_right",
                                               "car_entering:50mph_both", "jaywalk:near", "jaywalk:far",
                                               "city", "s_turns", "dense_turn"}));
  EXPECT_EQ(all.size(), 15u);
}

// Property over every variant: the network and every file exist, the ego's
// edge and lane exist, goal edges exist, event actors are in the demand.
TEST(ScenarioTest, EveryVariantRefersToExistingEdgesLanesAndActors) {
  for (const Scenario& s : LoadAllScenarios(kData)) {
    SCOPED_TRACE(s.FullName());
    EXPECT_TRUE(fs::exists(s.network));
    const auto edges = NetEdges(s.network);
    ASSERT_TRUE(edges.count(s.ego.edge)) << s.ego.edge;
    EXPECT_LT(s.ego.lane, edges.at(s.ego.edge));
    for (const Goal& g : s.goals) {
      if (!g.edge.empty()) {
        EXPECT_TRUE(edges.count(g.edge)) << g.edge;
      }
    }
    const std::set<std::string> actors = RouteActors(s.route_files);
    for (const EventSpec& e : s.events) {
      if (e.type != EventType::kInsertVehicle) {
        EXPECT_TRUE(actors.count(e.actor)) << e.actor;
      }
      if (!e.trigger.to_actor.empty()) {
        EXPECT_TRUE(actors.count(e.trigger.to_actor));
      }
    }
    EXPECT_GT(s.step_length_s, 0.0);
    // Keeps the suite inside its time budget (a run ends as soon as its goals
    // are reached; simulated time costs ~1 s of wall time per 40 s). 270 s:
    // the city's 180 s plus one 90 s signal cycle, so a permissive left turn
    // that just misses a green does not fail "all goals reached".
    EXPECT_LE(s.end_time_s, 270.0);
  }
}

TEST(ScenarioTest, VariantsOverrideFieldsAndMergeEventsById) {
  const Scenario slow = LoadScenario("car_entering:10mph_right", kData);
  const Scenario both = LoadScenario("car_entering:50mph_both", kData);
  EXPECT_DOUBLE_EQ(slow.ego.speed_mps, 4.47);
  ASSERT_TRUE(slow.ego.desired_speed_mps);
  EXPECT_DOUBLE_EQ(*slow.ego.desired_speed_mps, 4.47);
  EXPECT_EQ(slow.ego.edge, "m0");  // not overridden: kept from the base
  ASSERT_EQ(both.events.size(), 2u);  // the variant appends "blocker_leaves"
  EXPECT_EQ(both.events[1].trigger.after_event, "blocker_enters");
  const EventSpec& e = both.events[0];
  EXPECT_EQ(e.type, EventType::kMoveVehicle);  // base fields kept
  EXPECT_DOUBLE_EQ(*e.trigger.ego_distance_m, 64.0);
  ASSERT_TRUE(e.trigger.to_point);
  EXPECT_DOUBLE_EQ(e.move.to.y(), 0.0);
  EXPECT_NEAR(*e.move.heading_rad, 80.0 * kPi / 180.0, 1e-12);
  ASSERT_EQ(both.route_files.size(), 1u);
  EXPECT_THAT(both.route_files[0], HasSubstr("car_entering_both.rou.xml"));
  EXPECT_THAT(slow.route_files[0], HasSubstr("car_entering_right.rou.xml"));
  EXPECT_EQ(both.RunId(), "car_entering-50mph_both");
}

TEST(ScenarioTest, BareNameMeansFirstVariantAndPlainFilesHaveNone) {
  EXPECT_EQ(LoadScenario("bicycle", kData).variant, "free");
  const Scenario near = LoadScenario("jaywalk", kData);
  EXPECT_EQ(near.variant, "near");
  ASSERT_EQ(near.events.size(), 1u);
  EXPECT_EQ(near.events[0].type, EventType::kJaywalk);
  EXPECT_EQ(near.events[0].trigger.to_actor, "jay");
  const Scenario far = LoadScenario("jaywalk:far", kData);
  ASSERT_EQ(far.events.size(), 1u);
  EXPECT_EQ(far.events[0].actor, "jay_far");
  EXPECT_EQ(far.events[0].trigger.to_actor, "jay_far");
  EXPECT_DOUBLE_EQ(*far.events[0].trigger.ego_distance_m, 50.0);
  EXPECT_DOUBLE_EQ(far.events[0].move.to.y(), -7.4);
  EXPECT_DOUBLE_EQ(far.events[0].move.speed_mps, 1.4);  // kept from the base
  const Scenario plain = LoadScenario("s_turns", kData);
  EXPECT_EQ(plain.variant, "");
  EXPECT_EQ(plain.FullName(), "s_turns");
  EXPECT_TRUE(plain.route_files.empty());
}

TEST(ScenarioTest, UnknownNamesListTheValidOnes) {
  try {
    LoadScenario("bicycel", kData);
    FAIL() << "no error";
  } catch (const ScenarioError& e) {
    EXPECT_THAT(e.what(), HasSubstr("unknown scenario 'bicycel'"));
    EXPECT_THAT(e.what(), HasSubstr("bicycle:adjacent"));
    EXPECT_THAT(e.what(), HasSubstr("s_turns"));
  }
  try {
    LoadScenario("highway:busy", kData);
    FAIL() << "no error";
  } catch (const ScenarioError& e) {
    EXPECT_THAT(e.what(), HasSubstr("highway.json: unknown variant 'busy'"));
    EXPECT_THAT(e.what(), HasSubstr("highway:traffic"));
  }
}

// A scenario file written next to the test binary's temp dir.
class BrokenFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("autonovi_scn_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string Write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / (name + ".json");
    std::ofstream(p) << text;
    return p.string();
  }
  // Loads and returns the error message ("" when it loaded).
  std::string ErrorOf(const std::string& name, const std::string& text) {
    const std::string path = Write(name, text);
    try {
      LoadScenarioVariants(path, kData);
    } catch (const ScenarioError& e) {
      return e.what();
    }
    return "";
  }
  // A valid document with `extra` spliced into the top level.
  static std::string Doc(const std::string& name, const std::string& extra,
                         const std::string& events = "[]") {
    return "{\"name\": \"" + name +
           "\", \"network\": \"networks/highway/highway.net.xml\","
           " \"ego\": {\"edge\": \"hw0\", \"lane\": 1}, \"goals\": [{\"edge\": \"hw1\"}],"
           " \"events\": " + events + extra + "}";
  }
  fs::path dir_;
};

TEST_F(BrokenFileTest, ValidMinimalFileLoads) {
  EXPECT_EQ(ErrorOf("ok", Doc("ok", "")), "");
}

TEST_F(BrokenFileTest, UnknownTriggerKeyNamesFileAndPath) {
  const std::string ev =
      "[{\"type\": \"stop_vehicle\", \"actor\": \"a\", \"trigger\": {\"time_s\": 1}},"
      " {\"type\": \"stop_vehicle\", \"actor\": \"b\", \"trigger\": {\"time_s\": 1}},"
      " {\"type\": \"stop_vehicle\", \"actor\": \"c\", \"trigger\": {\"tme_s\": 1}}]";
  const std::string msg = ErrorOf("x", Doc("x", "", ev));
  EXPECT_THAT(msg, HasSubstr("x.json: events[2].trigger: unknown key 'tme_s'"));
}

TEST_F(BrokenFileTest, TypeAndRangeErrorsNameThePath) {
  EXPECT_THAT(ErrorOf("a", Doc("a", ", \"end_time_s\": \"long\"")),
              HasSubstr("a.json: end_time_s: expected a number, got string"));
  EXPECT_THAT(ErrorOf("b", Doc("b", ", \"mu\": 7")), HasSubstr("b.json: mu: value 7 out of range"));
  EXPECT_THAT(ErrorOf("c", Doc("c", ", \"colour\": 1")), HasSubstr("c.json: (top level): unknown key 'colour'"));
  EXPECT_THAT(ErrorOf("d", Doc("d", "", "[{\"type\": \"explode\", \"actor\": \"a\", \"trigger\": {\"time_s\": 1}}]")),
              HasSubstr("d.json: events[0].type: unknown event type 'explode' (valid: stop_vehicle"));
  EXPECT_THAT(ErrorOf("e", Doc("e", "", "[{\"type\": \"jaywalk\", \"actor\": \"p\", \"trigger\": {\"time_s\": 1}}]")),
              HasSubstr("e.json: events[0]: missing required key 'to'"));
  EXPECT_THAT(ErrorOf("f", Doc("f", "", "[{\"type\": \"set_speed\", \"actor\": \"p\", \"speed_mps\": 3, \"trigger\": {\"time_s\": 1, \"ego_distance_m\": 4}}]")),
              HasSubstr("f.json: events[0].trigger: needs exactly one of 'time_s', 'ego_distance_m' or 'after'"));
  std::string frac = Doc("h", "");
  frac.replace(frac.find("\"lane\": 1"), 9, "\"lane\": 1.5");
  EXPECT_THAT(ErrorOf("h", frac), HasSubstr("h.json: ego.lane: expected a whole lane index"));
  EXPECT_THAT(ErrorOf("g", Doc("wrong", "")), HasSubstr("g.json: name: 'wrong' differs from the file name 'g'"));
}

TEST_F(BrokenFileTest, MissingFilesAndBadJsonAreNamed) {
  std::string doc = Doc("m", "");
  doc.replace(doc.find("highway.net.xml"), 15, "nowhere.net.xml");
  EXPECT_THAT(ErrorOf("m", doc), HasSubstr("m.json: network: file not found: networks/highway/nowhere.net.xml"));
  EXPECT_THAT(ErrorOf("j", "{\"name\": "), HasSubstr("j.json: invalid JSON"));
  EXPECT_THAT(ErrorOf("r", Doc("r", ", \"route_files\": [\"routes/none.rou.xml\"]")),
              HasSubstr("r.json: route_files[0]: file not found"));
  try {
    LoadScenario((dir_ / "absent.json").string(), kData);
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_THAT(e.what(), HasSubstr("absent.json: scenario file not found"));
  }
}

TEST_F(BrokenFileTest, VariantErrorsNameTheVariant) {
  EXPECT_THAT(ErrorOf("v", Doc("v", ", \"variants\": [{\"name\": \"a\", \"mu\": -1}]")),
              HasSubstr("v.json: mu (variant 'a'): value -1 out of range"));
  EXPECT_THAT(ErrorOf("w", Doc("w", ", \"variants\": [{\"name\": \"a\"}, {\"name\": \"a\"}]")),
              HasSubstr("w.json: variants[1].name: duplicate variant 'a'"));
  EXPECT_THAT(ErrorOf("u", Doc("u", ", \"variants\": [{\"name\": \"a\", \"speed\": 3}]")),
              HasSubstr("u.json: variants[0]: unknown key 'speed'"));
}

// Fuzz finding: values nested 200000 deep overflowed the stack when the
// variant merge copied them; nesting is limited (a scenario is 7 levels deep).
TEST_F(BrokenFileTest, DeepNestingIsAnErrorNotAStackOverflow) {
  const int depth = 200000;
  const std::string deep = std::string(depth, '[') + std::string(depth, ']');
  EXPECT_THAT(ErrorOf("deep", Doc("deep", ", \"variants\": [{\"name\": \"a\", \"mu\": " + deep + "}]")),
              HasSubstr("deep.json: values nested deeper than 32 levels"));
  // The deepest field of the schema still loads.
  const std::string ev =
      "[{\"type\": \"jaywalk\", \"actor\": \"p\", \"to\": [1, 2],"
      " \"trigger\": {\"ego_distance_m\": 5, \"to\": [3, 4]}}]";
  EXPECT_EQ(ErrorOf("okdeep", Doc("okdeep", ", \"variants\": [{\"name\": \"a\", \"events\": " + ev + "}]")), "");
}

// Fuzz finding (tests/fuzz/regressions/scenario_fuzz/number_overflow.json):
// a number beyond double's range escaped as a JSON library exception without
// the file's name.
TEST_F(BrokenFileTest, NumberBeyondDoubleNamesTheFile) {
  EXPECT_THAT(ErrorOf("big", Doc("big", ", \"mu\": 301e308")), HasSubstr("big.json: invalid JSON"));
}

TEST_F(BrokenFileTest, FileWithVariantSuffixSelectsIt) {
  const std::string path =
      Write("sel", Doc("sel", ", \"variants\": [{\"name\": \"a\"}, {\"name\": \"b\", \"mu\": 0.5}]"));
  const Scenario b = LoadScenario(path + ":b", kData);
  EXPECT_EQ(b.variant, "b");
  EXPECT_DOUBLE_EQ(b.mu, 0.5);
  EXPECT_DOUBLE_EQ(LoadScenario(path, kData).mu, 1.0);
}

}  // namespace
}  // namespace autonovi::experiments
