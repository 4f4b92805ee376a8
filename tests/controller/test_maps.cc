#include "tests/controller/test_maps.h"

#include "controller/right_of_way.h"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace autonovi::testing {

namespace {
Vec2 LeftNormal(const Vec2& d) { return Vec2(-d.y(), d.x()); }
}  // namespace

std::vector<Vec2> OffsetPolyline(const std::vector<Vec2>& pts, double left_m) {
  std::vector<Vec2> out;
  const size_t n = pts.size();
  for (size_t i = 0; i < n; ++i) {
    Vec2 d = Vec2::Zero();
    if (i + 1 < n) d += (pts[i + 1] - pts[i]).normalized();
    if (i > 0) d += (pts[i] - pts[i - 1]).normalized();
    out.push_back(pts[i] + LeftNormal(d.normalized()) * left_m);
  }
  return out;
}

JunctionId MapBuilder::AddJunction(const std::string& id, const Vec2& position, JunctionType type) {
  Junction j;
  j.id = id;
  j.type = type;
  j.position = position;
  return map_.AddJunction(std::move(j));
}

EdgeId MapBuilder::AddRoad(const std::string& id, JunctionId from, JunctionId to,
                           const std::vector<Vec2>& curb, int num_lanes, double speed_limit_mps,
                           double lane_width_m) {
  Edge e;
  e.id = id;
  e.from = from;
  e.to = to;
  const EdgeId eid = map_.AddEdge(std::move(e));
  for (int i = 0; i < num_lanes; ++i) {
    autonovi::Lane l;
    l.id = fmt::format("{}_{}", id, i);
    l.edge = eid;
    l.index = i;
    l.center = Polyline(OffsetPolyline(curb, lane_width_m * (i + 0.5)));
    l.length_m = l.center.length();
    l.width_m = lane_width_m;
    l.speed_limit_mps = speed_limit_mps;
    map_.AddLane(std::move(l));  // junction lane lists are filled in Build()
  }
  return eid;
}

ConnectionId MapBuilder::Connect(LaneId from, LaneId to, TurnDirection dir, const std::string& state,
                                 const std::string& tl_id, int link_index) {
  const autonovi::Lane& fl = map_.lane(from);
  const autonovi::Lane& tlane = map_.lane(to);
  const JunctionId j = map_.edge(fl.edge).to;
  const Vec2 a = fl.center.PointAt(fl.center.length());
  const Vec2 b = tlane.center.PointAt(0.0);
  const Vec2 da = HeadingVector(fl.center.HeadingAt(fl.center.length()));
  const Vec2 db = HeadingVector(tlane.center.HeadingAt(0.0));
  std::vector<Vec2> pts;
  const double cross = Cross(da, db);
  if (dir == TurnDirection::kStraight || std::abs(cross) < 1e-6) {
    pts = {a, b};
  } else {
    // Control point: intersection of a + t da and b - u db.
    const Vec2 ab = b - a;
    const double t = Cross(ab, db) / cross;
    const Vec2 c = a + t * da;
    for (int k = 0; k <= 10; ++k) {
      const double u = k / 10.0;
      pts.push_back((1 - u) * (1 - u) * a + 2 * (1 - u) * u * c + u * u * b);
    }
  }
  Edge ie;
  ie.id = fmt::format(":{}_{}", map_.junction(j).id, internal_count_++);
  ie.function = EdgeFunction::kInternal;
  ie.from = j;
  ie.to = j;
  const EdgeId ieid = map_.AddEdge(std::move(ie));
  autonovi::Lane il;
  il.id = map_.edge(ieid).id + "_0";
  il.edge = ieid;
  il.index = 0;
  il.center = Polyline(pts);
  il.length_m = il.center.length();
  il.width_m = fl.width_m;
  il.speed_limit_mps = dir == TurnDirection::kStraight ? fl.speed_limit_mps : 6.0;
  il.internal = true;
  const LaneId via = map_.AddLane(std::move(il));
  Connection c;
  c.from_lane = from;
  c.to_lane = to;
  c.via_lane = via;
  c.dir = dir;
  c.state = state;
  c.tl_id = tl_id;
  c.link_index = link_index;
  const ConnectionId cid = map_.AddConnection(c);
  Connection c2;
  c2.from_lane = via;
  c2.to_lane = to;
  c2.dir = dir;
  c2.state = state;
  map_.AddConnection(c2);
  return cid;
}

LaneId MapBuilder::FindLane(const std::string& edge_id, int index) const {
  for (size_t i = 0; i < map_.lanes().size(); ++i) {
    if (map_.lanes()[i].id == fmt::format("{}_{}", edge_id, index)) return static_cast<LaneId>(i);
  }
  throw std::invalid_argument(fmt::format("test_maps: no lane {}_{}", edge_id, index));
}

EdgeId MapBuilder::FindEdge(const std::string& edge_id) const {
  for (size_t i = 0; i < map_.edges().size(); ++i) {
    if (map_.edges()[i].id == edge_id) return static_cast<EdgeId>(i);
  }
  throw std::invalid_argument(fmt::format("test_maps: no edge {}", edge_id));
}

RoadMap MapBuilder::Build() {
  // Junction lane lists: incoming normal lanes and internal lanes, rebuilt from
  // the edges (RoadMap only exposes junctions read-only, so copy them).
  RoadMap out;
  std::vector<Junction> js = map_.junctions();
  for (size_t i = 0; i < map_.lanes().size(); ++i) {
    const autonovi::Lane& l = map_.lanes()[i];
    const autonovi::Edge& e = map_.edge(l.edge);
    if (l.internal && e.from != kNone) js[static_cast<size_t>(e.from)].internal_lanes.push_back(static_cast<LaneId>(i));
    if (!l.internal && e.to != kNone) js[static_cast<size_t>(e.to)].incoming_lanes.push_back(static_cast<LaneId>(i));
  }
  for (Junction& j : js) out.AddJunction(std::move(j));
  for (const autonovi::Edge& e : map_.edges()) {
    autonovi::Edge copy = e;
    copy.lanes.clear();
    out.AddEdge(std::move(copy));
  }
  for (const autonovi::Lane& l : map_.lanes()) {
    autonovi::Lane copy = l;
    copy.outgoing.clear();
    copy.incoming.clear();
    out.AddLane(std::move(copy));
  }
  for (const Connection& c : map_.connections()) out.AddConnection(c);
  out.Finalize();
  map_ = RoadMap{};
  internal_count_ = 0;
  return out;
}

RoadMap MakeStraightRoad(int lanes, double length_m, double speed_limit_mps, int out_lanes) {
  if (out_lanes < 0) out_lanes = lanes;
  MapBuilder b;
  const JunctionId start = b.AddJunction("start", Vec2(0, 0), JunctionType::kDeadEnd);
  const JunctionId j = b.AddJunction("J", Vec2(length_m + 5.0, 0), JunctionType::kPriority);
  const JunctionId end = b.AddJunction("end", Vec2(2 * length_m + 10.0, 0), JunctionType::kDeadEnd);
  b.AddRoad("in", start, j, {Vec2(0, 0), Vec2(length_m, 0)}, lanes, speed_limit_mps);
  b.AddRoad("out", j, end, {Vec2(length_m + 10.0, 0), Vec2(2 * length_m + 10.0, 0)}, out_lanes,
            speed_limit_mps);
  for (int i = 0; i < lanes; ++i) {
    b.Connect(b.FindLane("in", i), b.FindLane("out", std::min(i, out_lanes - 1)), TurnDirection::kStraight);
  }
  return b.Build();
}

namespace {

struct Arm {
  const char* name;
  Vec2 u;  // unit vector from the centre outwards
};

std::string LinkState(JunctionType type, bool major_road, TurnDirection dir) {
  switch (type) {
    case JunctionType::kTrafficLight: return "O";
    case JunctionType::kAllwayStop: return "w";
    case JunctionType::kPriorityStop:
      return major_road ? (dir == TurnDirection::kLeft ? "m" : "M") : "s";
    case JunctionType::kPriority:
      return major_road ? (dir == TurnDirection::kLeft ? "m" : "M") : "m";
    case JunctionType::kUnregulated: return "M";
    default: return "=";
  }
}

}  // namespace

RoadMap MakeFourWay(JunctionType type, int lanes, double arm_length_m, double speed_limit_mps,
                    bool turnarounds) {
  const double half = 10.0;
  const double w = 3.2;
  const std::vector<Arm> arms = {{"W", Vec2(-1, 0)}, {"E", Vec2(1, 0)}, {"S", Vec2(0, -1)}, {"N", Vec2(0, 1)}};
  MapBuilder b;
  const JunctionId c = b.AddJunction("C", Vec2::Zero(), type);
  for (const Arm& a : arms) {
    const JunctionId end = b.AddJunction(fmt::format("{}_end", a.name), a.u * (half + arm_length_m),
                                         JunctionType::kDeadEnd);
    // Incoming: travel -u; its curb is on the right of travel, i.e. at
    // -LeftNormal(-u) * lanes * w from the arm axis.
    const Vec2 tin = -a.u;
    const Vec2 off_in = -LeftNormal(tin) * (lanes * w);
    b.AddRoad(fmt::format("{}_in", a.name), end, c,
              {a.u * (half + arm_length_m) + off_in, a.u * half + off_in}, lanes, speed_limit_mps);
    const Vec2 off_out = -LeftNormal(a.u) * (lanes * w);
    b.AddRoad(fmt::format("{}_out", a.name), c, end,
              {a.u * half + off_out, a.u * (half + arm_length_m) + off_out}, lanes, speed_limit_mps);
  }
  auto arm_with = [&](const Vec2& u) -> const Arm& {
    for (const Arm& a : arms) {
      if ((a.u - u).norm() < 1e-9) return a;
    }
    throw std::logic_error("test_maps: no arm");
  };
  int link = 0;
  for (const Arm& a : arms) {
    const bool major = a.u.y() == 0.0;  // W/E road is the major road
    const Vec2 t = -a.u;
    const std::string in = fmt::format("{}_in", a.name);
    const std::string tl = type == JunctionType::kTrafficLight ? "C" : "";
    auto idx = [&]() { return type == JunctionType::kTrafficLight ? link++ : -1; };
    const Arm& straight = arm_with(t);
    for (int i = 0; i < lanes; ++i) {
      b.Connect(b.FindLane(in, i), b.FindLane(fmt::format("{}_out", straight.name), i), TurnDirection::kStraight,
                LinkState(type, major, TurnDirection::kStraight), tl, idx());
    }
    const Arm& right = arm_with(Vec2(t.y(), -t.x()));
    b.Connect(b.FindLane(in, 0), b.FindLane(fmt::format("{}_out", right.name), 0), TurnDirection::kRight,
              LinkState(type, major, TurnDirection::kRight), tl, idx());
    const Arm& left = arm_with(Vec2(-t.y(), t.x()));
    b.Connect(b.FindLane(in, lanes - 1), b.FindLane(fmt::format("{}_out", left.name), lanes - 1),
              TurnDirection::kLeft, LinkState(type, major, TurnDirection::kLeft), tl, idx());
  }
  if (turnarounds) {
    for (const Arm& a : arms) {
      b.Connect(b.FindLane(fmt::format("{}_out", a.name), lanes - 1),
                b.FindLane(fmt::format("{}_in", a.name), lanes - 1), TurnDirection::kTurnaround);
    }
  }
  return b.Build();
}

RoadMap MakeBlock(bool loop) {
  const double half = 5.0;  // junction box half size
  MapBuilder b;
  const JunctionId w = b.AddJunction("W", Vec2(-100, 0), JunctionType::kDeadEnd);
  const JunctionId p = b.AddJunction("P", Vec2(0, 0), JunctionType::kPriority);
  const JunctionId q = b.AddJunction("Q", Vec2(200, 0), loop ? JunctionType::kPriority : JunctionType::kDeadEnd);
  const JunctionId r = b.AddJunction("R", Vec2(200, 100), JunctionType::kPriority);
  const JunctionId t = b.AddJunction("T", Vec2(0, 100), JunctionType::kPriority);
  const JunctionId x = b.AddJunction("X", Vec2(300, 0), JunctionType::kDeadEnd);
  const RoadMap& m = b.map();
  // Along the axis from junction a to junction b, lane centre 1.6 m right of
  // it (curb 3.2 m right); shortened by the box half size at inner junctions.
  auto road = [&](const std::string& id, JunctionId a, JunctionId bj) {
    const Vec2 pa = m.junction(a).position, pb = m.junction(bj).position;
    const Vec2 d = (pb - pa).normalized();
    const Vec2 right(d.y(), -d.x());
    const double ta = m.junction(a).type == JunctionType::kDeadEnd ? 0.0 : half;
    const double tb = m.junction(bj).type == JunctionType::kDeadEnd ? 0.0 : half;
    b.AddRoad(id, a, bj, {pa + d * ta + right * 3.2, pb - d * tb + right * 3.2}, 1, 13.89);
  };
  road("in", w, p);
  road("back", p, w);
  road("east", p, q);
  road("west", q, p);
  if (loop) {
    road("far", q, x);
    road("QR", q, r);
    road("RQ", r, q);
    road("RT", r, t);
    road("TP", t, p);
  }
  auto link = [&](const char* from, const char* to, TurnDirection dir) {
    b.Connect(b.FindLane(from, 0), b.FindLane(to, 0), dir);
  };
  link("in", "east", TurnDirection::kStraight);
  link("in", "back", TurnDirection::kTurnaround);
  link("east", "west", TurnDirection::kTurnaround);
  link("west", "back", TurnDirection::kStraight);
  if (loop) {
    link("east", "far", TurnDirection::kStraight);
    link("east", "QR", TurnDirection::kLeft);
    link("QR", "RQ", TurnDirection::kTurnaround);
    link("QR", "RT", TurnDirection::kLeft);
    link("RQ", "far", TurnDirection::kLeft);
    link("RQ", "west", TurnDirection::kRight);
    link("RT", "TP", TurnDirection::kLeft);
    link("TP", "back", TurnDirection::kRight);
    link("TP", "east", TurnDirection::kLeft);
  }
  return b.Build();
}

void AddJunctionLogic(RoadMap* map, const std::string& junction_id,
                      const std::function<bool(ConnectionId, ConnectionId)>& yields) {
  const JunctionId j = map->FindJunction(junction_id);
  if (j == kNone) throw std::invalid_argument("test_maps: no junction " + junction_id);
  const std::vector<LaneId>& lanes = map->junction(j).internal_lanes;
  const size_t n = lanes.size();
  std::vector<ConnectionId> link(n, kNone);
  for (size_t i = 0; i < n; ++i) {
    for (size_t c = 0; c < map->connections().size(); ++c) {
      if (map->connections()[c].via_lane == lanes[i]) link[i] = static_cast<ConnectionId>(c);
    }
  }
  std::vector<LinkRequest> req(n);
  for (size_t i = 0; i < n; ++i) {
    req[i].response.assign(n, 0);
    req[i].foes.assign(n, 0);
    if (link[i] == kNone) continue;
    for (const FoePath& f : FindFoePaths(*map, link[i])) {
      for (size_t k = 0; k < n; ++k) {
        if (link[k] != f.connection) continue;
        req[i].foes[k] = 1;
        req[i].response[k] = yields(link[i], link[k]) ? 1 : 0;
      }
    }
  }
  map->SetJunctionLogic(j, std::move(req));
}

}  // namespace autonovi::testing
