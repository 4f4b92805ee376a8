#include "bridge/net_reader.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <unordered_map>
#include <vector>

#include <fmt/format.h>
#include <tinyxml2.h>

namespace autonovi::bridge {
namespace {

using tinyxml2::XMLElement;

// Error helper: "FILE:LINE: problem".
class NetParser {
 public:
  explicit NetParser(std::string path) : path_(std::move(path)) {}

  // Reads the file path_, or `xml` when given (path_ then only names it).
  RoadMap Parse(const std::string* xml = nullptr);

 private:
  [[noreturn]] void Fail(const XMLElement* el, const std::string& problem) const {
    throw std::runtime_error(fmt::format("{}:{}: {}", path_, el ? el->GetLineNum() : 0, problem));
  }
  std::string Required(const XMLElement* el, const char* name) const;
  std::string Optional(const XMLElement* el, const char* name, const std::string& def = "") const;
  double Number(const XMLElement* el, const char* name, const std::string& text) const;
  double RequiredNumber(const XMLElement* el, const char* name) const {
    return Number(el, name, Required(el, name));
  }
  double OptionalNumber(const XMLElement* el, const char* name, double def) const {
    const char* v = el->Attribute(name);
    return v ? Number(el, name, v) : def;
  }
  int OptionalInt(const XMLElement* el, const char* name, int def) const;
  std::vector<Vec2> Shape(const XMLElement* el, const char* name, bool required) const;
  std::vector<std::string> Words(const std::string& s) const;

  void CollectJunctionIds(const XMLElement* net);
  void ReadEdges(const XMLElement* net);
  void ReadLanes(const XMLElement* edge_el, EdgeId edge, EdgeFunction f);
  void ReadJunctions(const XMLElement* net);
  void ReadConnections(const XMLElement* net);
  JunctionId JunctionRef(const XMLElement* el, const std::string& id) const;
  LaneId LaneRef(const XMLElement* el, const std::string& id) const;
  LaneId LaneOfEdge(const XMLElement* el, const std::string& edge, int index) const;

  std::string path_;
  RoadMap map_;
  std::unordered_map<std::string, JunctionId> junction_index_;  // pre-assigned in file order
  std::unordered_map<std::string, LaneId> lane_index_;
  std::unordered_map<std::string, EdgeId> edge_index_;
};

std::string NetParser::Required(const XMLElement* el, const char* name) const {
  const char* v = el->Attribute(name);
  if (!v) Fail(el, fmt::format("<{}> lacks required attribute '{}'", el->Name(), name));
  return v;
}

std::string NetParser::Optional(const XMLElement* el, const char* name,
                                const std::string& def) const {
  const char* v = el->Attribute(name);
  return v ? std::string(v) : def;
}

double NetParser::Number(const XMLElement* el, const char* name, const std::string& text) const {
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end == text.c_str() || *end != '\0' || errno == ERANGE || !std::isfinite(v)) {
    Fail(el, fmt::format("<{}> attribute '{}' is not a number: '{}'", el->Name(), name, text));
  }
  return v;
}

int NetParser::OptionalInt(const XMLElement* el, const char* name, int def) const {
  const char* v = el->Attribute(name);
  if (!v) return def;
  const double d = Number(el, name, v);
  // Range first: converting a double outside int's range is undefined.
  if (!(d >= -2147483648.0 && d <= 2147483647.0) || d != std::floor(d)) {
    Fail(el, fmt::format("<{}> attribute '{}' is not an integer: '{}'", el->Name(), name, v));
  }
  return static_cast<int>(d);
}

std::vector<std::string> NetParser::Words(const std::string& s) const {
  std::vector<std::string> out;
  std::istringstream in(s);
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

// SUMO shapes: "x,y x,y ..." (a third ",z" component is ignored).
std::vector<Vec2> NetParser::Shape(const XMLElement* el, const char* name, bool required) const {
  const std::string text = required ? Required(el, name) : Optional(el, name);
  std::vector<Vec2> pts;
  for (const std::string& w : Words(text)) {
    const size_t c1 = w.find(',');
    if (c1 == std::string::npos) Fail(el, fmt::format("malformed {} point '{}'", name, w));
    const size_t c2 = w.find(',', c1 + 1);
    const std::string xs = w.substr(0, c1);
    const std::string ys = w.substr(c1 + 1, c2 == std::string::npos ? std::string::npos : c2 - c1 - 1);
    pts.emplace_back(Number(el, name, xs), Number(el, name, ys));
  }
  return pts;
}

JunctionId NetParser::JunctionRef(const XMLElement* el, const std::string& id) const {
  auto it = junction_index_.find(id);
  if (it == junction_index_.end()) Fail(el, fmt::format("reference to unknown junction '{}'", id));
  return it->second;
}

LaneId NetParser::LaneRef(const XMLElement* el, const std::string& id) const {
  auto it = lane_index_.find(id);
  if (it == lane_index_.end()) Fail(el, fmt::format("reference to unknown lane '{}'", id));
  return it->second;
}

LaneId NetParser::LaneOfEdge(const XMLElement* el, const std::string& edge, int index) const {
  auto it = edge_index_.find(edge);
  if (it == edge_index_.end()) Fail(el, fmt::format("reference to unknown edge '{}'", edge));
  for (LaneId l : map_.edge(it->second).lanes) {
    if (map_.lane(l).index == index) return l;
  }
  Fail(el, fmt::format("edge '{}' has no lane with index {}", edge, index));
}

// Junction ids get their RoadMap index in file order, so edges (which come
// first in a .net.xml) can refer to them before they are added.
void NetParser::CollectJunctionIds(const XMLElement* net) {
  JunctionId next = 0;
  for (const XMLElement* j = net->FirstChildElement("junction"); j;
       j = j->NextSiblingElement("junction")) {
    const std::string id = Required(j, "id");
    if (!junction_index_.emplace(id, next).second) Fail(j, fmt::format("duplicate junction '{}'", id));
    ++next;
  }
}

EdgeFunction ParseFunction(const std::string& f, bool* ok) {
  *ok = true;
  if (f.empty() || f == "normal") return EdgeFunction::kNormal;
  if (f == "internal") return EdgeFunction::kInternal;
  if (f == "crossing") return EdgeFunction::kCrossing;
  if (f == "walkingarea") return EdgeFunction::kWalkingArea;
  if (f == "connector") return EdgeFunction::kConnector;
  *ok = false;
  return EdgeFunction::kNormal;
}

// Internal, crossing and walking-area edges carry no from/to: their junction is
// the id between the leading ':' and the last '_' (":C_4" -> "C").
std::string JunctionOfInternalId(const std::string& edge_id) {
  const size_t us = edge_id.rfind('_');
  if (edge_id.size() < 2 || edge_id[0] != ':' || us == std::string::npos || us < 2) return "";
  return edge_id.substr(1, us - 1);
}

void NetParser::ReadEdges(const XMLElement* net) {
  for (const XMLElement* e = net->FirstChildElement("edge"); e; e = e->NextSiblingElement("edge")) {
    Edge edge;
    edge.id = Required(e, "id");
    bool ok = false;
    const std::string fn = Optional(e, "function");
    edge.function = ParseFunction(fn, &ok);
    if (!ok) Fail(e, fmt::format("edge '{}' has unknown function '{}'", edge.id, fn));
    if (edge.function == EdgeFunction::kNormal || edge.function == EdgeFunction::kConnector) {
      edge.from = JunctionRef(e, Required(e, "from"));
      edge.to = JunctionRef(e, Required(e, "to"));
    } else {
      const std::string j = JunctionOfInternalId(edge.id);
      edge.from = edge.to = JunctionRef(e, j.empty() ? edge.id : j);
    }
    edge.priority = OptionalInt(e, "priority", 0);
    if (edge_index_.count(edge.id)) Fail(e, fmt::format("duplicate edge '{}'", edge.id));
    const EdgeId id = map_.AddEdge(edge);
    edge_index_[edge.id] = id;
    ReadLanes(e, id, edge.function);
  }
}

void NetParser::ReadLanes(const XMLElement* edge_el, EdgeId edge, EdgeFunction f) {
  const XMLElement* first = edge_el->FirstChildElement("lane");
  if (!first) Fail(edge_el, fmt::format("edge '{}' has no <lane>", edge_el->Attribute("id")));
  for (const XMLElement* l = first; l; l = l->NextSiblingElement("lane")) {
    Lane lane;
    lane.id = Required(l, "id");
    lane.edge = edge;
    lane.index = OptionalInt(l, "index", -1);
    if (lane.index < 0) Fail(l, fmt::format("lane '{}' lacks a valid 'index'", lane.id));
    std::vector<Vec2> pts = Shape(l, "shape", /*required=*/true);
    if (pts.size() < 2) Fail(l, fmt::format("lane '{}' shape has fewer than two points", lane.id));
    lane.center = Polyline(std::move(pts));
    lane.length_m = RequiredNumber(l, "length");
    lane.speed_limit_mps = RequiredNumber(l, "speed");
    lane.width_m = OptionalNumber(l, "width", 3.2);
    lane.allow = Words(Optional(l, "allow"));
    lane.disallow = Words(Optional(l, "disallow"));
    lane.internal = f == EdgeFunction::kInternal || f == EdgeFunction::kCrossing ||
                    f == EdgeFunction::kWalkingArea;
    if (lane_index_.count(lane.id)) Fail(l, fmt::format("duplicate lane '{}'", lane.id));
    const std::string lid = lane.id;
    lane_index_[lid] = map_.AddLane(std::move(lane));
  }
}

void NetParser::ReadJunctions(const XMLElement* net) {
  for (const XMLElement* j = net->FirstChildElement("junction"); j;
       j = j->NextSiblingElement("junction")) {
    Junction jn;
    jn.id = Required(j, "id");
    jn.type = ParseJunctionType(Required(j, "type"));
    jn.position = Vec2(RequiredNumber(j, "x"), RequiredNumber(j, "y"));
    jn.shape = Shape(j, "shape", /*required=*/false);
    for (const std::string& l : Words(Optional(j, "incLanes"))) jn.incoming_lanes.push_back(LaneRef(j, l));
    for (const std::string& l : Words(Optional(j, "intLanes"))) jn.internal_lanes.push_back(LaneRef(j, l));
    map_.AddJunction(std::move(jn));
  }
}

void NetParser::ReadConnections(const XMLElement* net) {
  for (const XMLElement* c = net->FirstChildElement("connection"); c;
       c = c->NextSiblingElement("connection")) {
    Connection con;
    const int from_index = OptionalInt(c, "fromLane", -1);
    const int to_index = OptionalInt(c, "toLane", -1);
    if (from_index < 0) Fail(c, "<connection> lacks a valid 'fromLane'");
    if (to_index < 0) Fail(c, "<connection> lacks a valid 'toLane'");
    con.from_lane = LaneOfEdge(c, Required(c, "from"), from_index);
    con.to_lane = LaneOfEdge(c, Required(c, "to"), to_index);
    const std::string via = Optional(c, "via");
    con.via_lane = via.empty() ? kNone : LaneRef(c, via);
    con.dir = ParseTurnDirection(Optional(c, "dir"));
    con.state = Optional(c, "state");
    con.tl_id = Optional(c, "tl");
    con.link_index = OptionalInt(c, "linkIndex", -1);
    if (!con.tl_id.empty() && con.link_index < 0) {
      Fail(c, fmt::format("connection controlled by '{}' lacks 'linkIndex'", con.tl_id));
    }
    map_.AddConnection(con);
  }
}

RoadMap NetParser::Parse(const std::string* xml) {
  tinyxml2::XMLDocument doc;
  const tinyxml2::XMLError err =
      xml ? doc.Parse(xml->data(), xml->size()) : doc.LoadFile(path_.c_str());
  if (err == tinyxml2::XML_ERROR_FILE_NOT_FOUND || err == tinyxml2::XML_ERROR_FILE_COULD_NOT_BE_OPENED) {
    throw std::runtime_error(fmt::format("{}:0: cannot open network file", path_));
  }
  if (err != tinyxml2::XML_SUCCESS) {
    throw std::runtime_error(fmt::format("{}:{}: malformed XML: {}", path_, doc.ErrorLineNum(),
                                         doc.ErrorStr() ? doc.ErrorStr() : "parse error"));
  }
  const XMLElement* net = doc.RootElement();
  if (!net || std::string(net->Name()) != "net") {
    Fail(net, fmt::format("root element is <{}>, expected <net>", net ? net->Name() : ""));
  }
  CollectJunctionIds(net);
  ReadEdges(net);
  ReadJunctions(net);
  ReadConnections(net);
  map_.Finalize();
  return std::move(map_);
}

}  // namespace

RoadMap ReadNet(const std::string& path) { return NetParser(path).Parse(); }

RoadMap ReadNetXml(const std::string& xml, const std::string& name) {
  return NetParser(name).Parse(&xml);
}

}  // namespace autonovi::bridge
