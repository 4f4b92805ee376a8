// Tests of bridge/net_reader: the demo network (golden values read off
// networks/demo/demo.net.xml) and broken files with "FILE:LINE: problem" errors.
#include "bridge/net_reader.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace autonovi::bridge {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const std::string kDemoNet = std::string(AUTONOVI_DATA_DIR) + "/networks/demo/demo.net.xml";

class DemoNet : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { map_ = new RoadMap(ReadNet(kDemoNet)); }
  static void TearDownTestSuite() { delete map_; }
  static const RoadMap& map() { return *map_; }
  static LaneId L(const std::string& id) {
    const LaneId l = map_->FindLane(id);
    EXPECT_NE(l, kNone) << id;
    return l;
  }
  static RoadMap* map_;
};
RoadMap* DemoNet::map_ = nullptr;

TEST_F(DemoNet, ReadsEdgesLanesAndAttributes) {
  const EdgeId wc = map().FindEdge("W_C");
  ASSERT_NE(wc, kNone);
  const Edge& e = map().edge(wc);
  EXPECT_EQ(e.function, EdgeFunction::kNormal);
  EXPECT_EQ(map().junction(e.from).id, "W");
  EXPECT_EQ(map().junction(e.to).id, "C");
  EXPECT_EQ(e.priority, 3);
  ASSERT_EQ(e.lanes.size(), 3u);
  const Lane& side = map().lane(e.lanes[0]);
  EXPECT_EQ(side.id, "W_C_0");
  EXPECT_DOUBLE_EQ(side.width_m, 2.0);
  EXPECT_TRUE(side.Allows("pedestrian"));
  EXPECT_FALSE(side.Allows("passenger"));
  const Lane& l1 = map().lane(e.lanes[1]);
  EXPECT_EQ(l1.id, "W_C_1");
  EXPECT_EQ(l1.index, 1);
  EXPECT_DOUBLE_EQ(l1.width_m, 3.2);  // default
  EXPECT_DOUBLE_EQ(l1.speed_limit_mps, 13.89);
  EXPECT_DOUBLE_EQ(l1.length_m, 242.80);
  EXPECT_NEAR(l1.center.length(), 242.80, 1e-9);
  EXPECT_TRUE(l1.Allows("passenger"));
  EXPECT_FALSE(l1.internal);
  EXPECT_TRUE(map().lane(L(":C_11_0")).internal);
  EXPECT_EQ(map().edge(map().FindEdge(":C_11")).function, EdgeFunction::kInternal);
  EXPECT_EQ(map().junction(map().edge(map().FindEdge(":C_11")).from).id, "C");
  EXPECT_EQ(map().edge(map().FindEdge(":C_c0")).function, EdgeFunction::kCrossing);
  EXPECT_EQ(map().edge(map().FindEdge(":C_w0")).function, EdgeFunction::kWalkingArea);
}

TEST_F(DemoNet, ReadsJunctionsAndConnections) {
  const Junction& c = map().junction(map().FindJunction("C"));
  EXPECT_EQ(c.type, JunctionType::kTrafficLight);
  EXPECT_EQ(c.position, Vec2(0.0, 0.0));
  EXPECT_GE(c.shape.size(), 4u);
  EXPECT_EQ(map().junction(map().FindJunction("E")).type, JunctionType::kPriorityStop);
  EXPECT_EQ(map().junction(map().FindJunction("W")).type, JunctionType::kDeadEnd);
  EXPECT_NE(std::find(c.incoming_lanes.begin(), c.incoming_lanes.end(), L("W_C_1")),
            c.incoming_lanes.end());
  EXPECT_NE(std::find(c.internal_lanes.begin(), c.internal_lanes.end(), L(":C_11_0")),
            c.internal_lanes.end());
  // <connection from="W_C" to="C_E" fromLane="1" toLane="1" via=":C_11_0" tl="C" linkIndex="11" dir="s" state="o"/>
  const ConnectionId cid = map().FindConnection(L("W_C_1"), L("C_E_1"));
  ASSERT_NE(cid, kNone);
  const Connection& con = map().connection(cid);
  EXPECT_EQ(con.via_lane, L(":C_11_0"));
  EXPECT_EQ(con.dir, TurnDirection::kStraight);
  EXPECT_EQ(con.tl_id, "C");
  EXPECT_EQ(con.link_index, 11);
  EXPECT_EQ(con.state, "o");
  const Connection& left = map().connection(map().FindConnection(L("W_C_2"), L("C_N_1")));
  EXPECT_EQ(left.dir, TurnDirection::kLeft);
  EXPECT_EQ(left.link_index, 13);
  const Connection& minor = map().connection(map().FindConnection(L("C_E_1"), L("E_ES_0")));
  EXPECT_EQ(minor.dir, TurnDirection::kRight);
  EXPECT_TRUE(minor.tl_id.empty());
  EXPECT_EQ(map().ViaChain(cid), std::vector<LaneId>{L(":C_11_0")});
}

TEST_F(DemoNet, ClosestPointAndArcLength) {
  // W_C_1 runs from (-250,-4.8) to (-7.2,-4.8) in +x.
  const LanePosition p = map().Project(L("W_C_1"), Vec2(-100.0, -4.0));
  EXPECT_NEAR(p.s_m, 150.0, 1e-9);
  EXPECT_NEAR(p.lateral_m, 0.8, 1e-9);  // left of travel (+y) is positive
  EXPECT_NEAR(p.distance_m, 0.8, 1e-9);
  EXPECT_NEAR(map().HeadingOnLane(L("C_W_1"), 10.0), kPi, 1e-9);
  EXPECT_NEAR(map().StopLineS(L("W_C_1")), 242.8, 1e-9);
  EXPECT_EQ(map().junction(map().JunctionAtEnd(L("W_C_1"))).id, "C");
}

TEST_F(DemoNet, PointAlongCrossesTheInternalLane) {
  const std::vector<LaneId> seq = {L("W_C_1"), L(":C_11_0"), L("C_E_1")};
  // 2.8 m to the end of W_C_1, 14.4 m across the junction, 3 m into C_E_1.
  const RoadMap::PathPoint pp = map().PointAlong(seq, 240.0, 20.2);
  EXPECT_EQ(pp.seq_index, 2u);
  EXPECT_NEAR(pp.s_m, 3.0, 1e-9);
  EXPECT_NEAR(pp.point.x(), 7.2 + 3.0, 1e-9);
  EXPECT_NEAR(pp.point.y(), -4.8, 1e-9);
  EXPECT_NEAR(pp.heading_rad, 0.0, 1e-9);
  const RoadMap::PathPoint mid = map().PointAlong(seq, 240.0, 10.0);
  EXPECT_EQ(mid.seq_index, 1u);
  EXPECT_NEAR(mid.point.x(), 7.2 - 14.4 + 7.2, 1e-9);
}

TEST_F(DemoNet, NeighbourAndSuccessorLanes) {
  EXPECT_EQ(map().LeftLane(L("W_C_1")), L("W_C_2"));
  EXPECT_EQ(map().LeftLane(L("W_C_2")), kNone);
  EXPECT_EQ(map().RightLane(L("W_C_1")), kNone);  // the sidewalk forbids passenger cars
  EXPECT_EQ(map().RightLane(L("W_C_1"), "pedestrian"), L("W_C_0"));
  const std::vector<LaneId> succ = map().Successors(L("W_C_2"));
  EXPECT_THAT(succ, ::testing::UnorderedElementsAre(L("C_E_2"), L("C_N_1")));
}

TEST_F(DemoNet, LaneAtAWorldPoint) {
  auto a = map().LaneAt(Vec2(-100.0, -1.8), 0.0);
  ASSERT_TRUE(a);
  EXPECT_EQ(a->lane, L("W_C_2"));
  EXPECT_NEAR(a->s_m, 150.0, 1e-9);
  // Same point driving west: the opposite lanes are 3.4 m away, the eastbound
  // ones are excluded by heading.
  auto b = map().LaneAt(Vec2(-100.0, 1.8), kPi);
  ASSERT_TRUE(b);
  EXPECT_EQ(b->lane, L("C_W_2"));
  EXPECT_NEAR(b->s_m, 242.8 - (250.0 - 100.0), 1e-9);
  // Inside junction C, on the straight W->E path.
  auto c = map().LaneAt(Vec2(0.0, -4.8), 0.0);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->lane, L(":C_11_0"));
  EXPECT_FALSE(map().LaneAt(Vec2(1000.0, 1000.0)));
}

// --- broken files ---------------------------------------------------------

class BrokenNet : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("autonovi_net_reader_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Write(const std::string& text) {
    const std::string p = (dir_ / "broken.net.xml").string();
    std::ofstream(p) << text;
    return p;
  }
  // Expects ReadNet to throw runtime_error with "PATH:LINE: ...problem...".
  void ExpectError(const std::string& text, int line, const std::string& problem) {
    const std::string p = Write(text);
    try {
      ReadNet(p);
      ADD_FAILURE() << "no error for " << problem;
    } catch (const std::runtime_error& e) {
      EXPECT_THAT(e.what(), HasSubstr(p + ":" + std::to_string(line) + ": "));
      EXPECT_THAT(e.what(), HasSubstr(problem));
    }
  }
  fs::path dir_;
};

// A valid two-junction, one-edge network, one element per line.
std::string MiniNet(const std::string& lane_attrs = R"(index="0" speed="13.89" length="100.00" shape="0,0 100,0")",
                    const std::string& extra = "") {
  return "<net version=\"1.9\">\n"                                         // 1
         "<edge id=\"A_B\" from=\"A\" to=\"B\" priority=\"1\">\n"           // 2
         "<lane id=\"A_B_0\" " + lane_attrs + "/>\n"                       // 3
         "</edge>\n"                                                       // 4
         "<junction id=\"A\" type=\"dead_end\" x=\"0\" y=\"0\" incLanes=\"\" intLanes=\"\"/>\n"  // 5
         "<junction id=\"B\" type=\"dead_end\" x=\"100\" y=\"0\" incLanes=\"A_B_0\" intLanes=\"\"/>\n"  // 6
         + extra +                                                         // 7...
         "</net>\n";
}

TEST_F(BrokenNet, ValidMiniNetReads) {
  const RoadMap m = ReadNet(Write(MiniNet()));
  EXPECT_EQ(m.lanes().size(), 1u);
  EXPECT_EQ(m.junction(m.FindJunction("B")).incoming_lanes, std::vector<LaneId>{0});
}

TEST_F(BrokenNet, MissingFile) {
  const std::string p = (dir_ / "does_not_exist.net.xml").string();
  try {
    ReadNet(p);
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr(p + ":0: cannot open"));
  }
}

TEST_F(BrokenNet, MalformedXml) {
  std::string text = MiniNet();
  text.replace(text.find("</edge>"), 7, "</edg>");
  // tinyxml2 reports the line of the element left unclosed (<edge>, line 2).
  ExpectError(text, 2, "malformed XML");
  // A truncated file.
  ExpectError(MiniNet().substr(0, MiniNet().find("<junction id=\"B\"")), 1, "malformed XML");
}

TEST_F(BrokenNet, WrongRoot) { ExpectError("<routes>\n</routes>\n", 1, "expected <net>"); }

TEST_F(BrokenNet, MissingRequiredAttribute) {
  ExpectError(MiniNet(R"(index="0" speed="13.89" length="100.00")"), 3,
              "<lane> lacks required attribute 'shape'");
  ExpectError(MiniNet(R"(index="0" length="100.00" shape="0,0 100,0")"), 3,
              "<lane> lacks required attribute 'speed'");
}

TEST_F(BrokenNet, MalformedNumberAndShape) {
  ExpectError(MiniNet(R"(index="0" speed="fast" length="100.00" shape="0,0 100,0")"), 3,
              "'speed' is not a number: 'fast'");
  ExpectError(MiniNet(R"(index="0" speed="13.89" length="100.00" shape="0,0 100")"), 3,
              "malformed shape point '100'");
  ExpectError(MiniNet(R"(index="0" speed="13.89" length="100.00" shape="0,0")"), 3,
              "fewer than two points");
}

TEST_F(BrokenNet, UnknownReferences) {
  ExpectError(MiniNet("", "").replace(MiniNet("").find("to=\"B\""), 6, "to=\"Q\""), 2,
              "unknown junction 'Q'");
  const std::string base = MiniNet(R"(index="0" speed="13.89" length="100.00" shape="0,0 100,0")",
                                   "<connection from=\"A_B\" to=\"Z_Y\" fromLane=\"0\" toLane=\"0\"/>\n");
  ExpectError(base, 7, "unknown edge 'Z_Y'");
  const std::string via = MiniNet(R"(index="0" speed="13.89" length="100.00" shape="0,0 100,0")",
                                  "<connection from=\"A_B\" to=\"A_B\" fromLane=\"0\" toLane=\"0\" via=\":B_0_0\"/>\n");
  ExpectError(via, 7, "unknown lane ':B_0_0'");
  const std::string idx = MiniNet(R"(index="0" speed="13.89" length="100.00" shape="0,0 100,0")",
                                  "<connection from=\"A_B\" to=\"A_B\" fromLane=\"3\" toLane=\"0\"/>\n");
  ExpectError(idx, 7, "edge 'A_B' has no lane with index 3");
  std::string inc = MiniNet();
  inc.replace(inc.find("incLanes=\"A_B_0\""), 16, "incLanes=\"A_B_7\"");
  ExpectError(inc, 6, "unknown lane 'A_B_7'");
}

// Fuzz finding (tests/fuzz/regressions/net_reader_fuzz/int_overflow.net.xml):
// an index beyond int's range was converted to int (undefined behaviour).
TEST_F(BrokenNet, IntegerOutOfRange) {
  ExpectError(MiniNet(R"(index="1e10" speed="13.89" length="100.00" shape="0,0 100,0")"), 3,
              "'index' is not an integer: '1e10'");
  ExpectError(MiniNet(R"(index="-3e9" speed="13.89" length="100.00" shape="0,0 100,0")"), 3,
              "'index' is not an integer: '-3e9'");
}

TEST(ReadNetXml, ReadsTextAndNamesItInErrors) {
  const std::string net = MiniNet();
  EXPECT_EQ(ReadNetXml(net, "mem.net.xml").lanes().size(), 1u);
  try {
    ReadNetXml(net.substr(0, net.size() / 2), "mem.net.xml");
    ADD_FAILURE() << "no error for a truncated text";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("mem.net.xml:"));
    EXPECT_THAT(e.what(), HasSubstr("malformed XML"));
  }
}

}  // namespace
}  // namespace autonovi::bridge
