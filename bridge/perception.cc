#include "bridge/perception.h"

#include <algorithm>
#include <cmath>

namespace autonovi::bridge {
namespace {

constexpr double kDegToRad = kPi / 180.0;
const char* const kEgoTrack = "\x01ego";  // cannot clash with a SUMO id

bool StartsWith(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

// Arc length of `p` on `lane`, 0 for kNone.
double ArcLength(const RoadMap& map, LaneId lane, const Vec2& p) {
  return lane == kNone ? 0.0 : map.Project(lane, p).s_m;
}

}  // namespace

double HeadingFromSumoAngle(double angle_deg) { return WrapAngle(kPi / 2 - angle_deg * kDegToRad); }

double SumoAngleFromHeading(double heading_rad) {
  double a = 90.0 - heading_rad / kDegToRad;
  a = std::fmod(a, 360.0);
  return a < 0.0 ? a + 360.0 : a;
}

Vec2 FrontToCenter(const Vec2& front, double heading_rad, double length_m) {
  return front - 0.5 * length_m * HeadingVector(heading_rad);
}

Vec2 CenterToFront(const Vec2& center, double heading_rad, double length_m) {
  return center + 0.5 * length_m * HeadingVector(heading_rad);
}

NeighborType ClassifyActor(bool is_person, const std::string& vclass, const std::string& type_id) {
  if (is_person) return NeighborType::kPedestrian;
  if (vclass == "bicycle") return NeighborType::kCyclist;
  if (vclass == "ignoring" || StartsWith(type_id, "obstruction") || StartsWith(type_id, "obstacle") ||
      StartsWith(type_id, "parked")) {
    return NeighborType::kObstruction;
  }
  return NeighborType::kVehicle;
}

std::optional<SignalAhead> SignalFromRaw(const RoadMap& map, const RawStep& raw) {
  if (raw.next_tls.empty()) return std::nullopt;
  const RawNextTls& t = raw.next_tls.front();
  SignalAhead s;
  s.tls_id = t.id;
  s.link_index = t.link_index;
  s.state = ParseSignalState(t.state);
  s.distance_m = t.dist_m;
  auto it = raw.lights.find(t.id);
  if (it != raw.lights.end()) {
    s.time_to_switch_s = std::max(0.0, it->second.next_switch_s - raw.time_s);
    s.program_state = it->second.state;
  }
  for (const Connection& c : map.connections()) {
    if (c.tl_id == t.id && c.link_index == t.link_index) {
      s.lane = c.from_lane;
      break;
    }
  }
  return s;
}

namespace {

bool LinkHasPriority(const Connection& c, const RawStep& raw) {
  if (!c.tl_id.empty()) {
    auto it = raw.lights.find(c.tl_id);
    if (it == raw.lights.end() || c.link_index < 0 ||
        static_cast<size_t>(c.link_index) >= it->second.state.size()) {
      return false;
    }
    return it->second.state[static_cast<size_t>(c.link_index)] == 'G';
  }
  return c.state == "M" || c.state == "O";
}

// Connection from `lane` into a lane of edge `next` (kNone if none).
ConnectionId ConnectionInto(const RoadMap& map, LaneId lane, EdgeId next) {
  for (ConnectionId c : map.lane(lane).outgoing) {
    if (map.lane(map.connection(c).to_lane).edge == next) return c;
  }
  return kNone;
}

// Connection (from a normal lane) whose internal path holds `internal_lane`.
ConnectionId ConnectionThrough(const RoadMap& map, LaneId internal_lane) {
  for (size_t i = 0; i < map.connections().size(); ++i) {
    const Connection& c = map.connections()[i];
    if (c.via_lane == kNone || map.lane(c.from_lane).internal) continue;
    const std::vector<LaneId> chain = map.ViaChain(static_cast<ConnectionId>(i));
    if (std::find(chain.begin(), chain.end(), internal_lane) != chain.end()) {
      return static_cast<ConnectionId>(i);
    }
  }
  return kNone;
}

}  // namespace

std::optional<JunctionAhead> FindJunctionAhead(const RoadMap& map,
                                               const std::vector<std::string>& route,
                                               LaneId ego_lane, const Vec2& ego_front,
                                               const RawStep& raw) {
  if (ego_lane == kNone) return std::nullopt;
  const Lane& lane = map.lane(ego_lane);
  const Edge& edge = map.edge(lane.edge);
  JunctionAhead j;
  if (lane.internal) {
    j.junction = edge.from;
    j.distance_m = 0.0;
    j.connection = ConnectionThrough(map, ego_lane);
    if (j.connection != kNone) j.approach_lane = map.connection(j.connection).from_lane;
  } else {
    j.junction = edge.to;
    j.approach_lane = ego_lane;
    j.distance_m = std::max(0.0, map.lane_length(ego_lane) - map.Project(ego_lane, ego_front).s_m);
    auto it = std::find(route.begin(), route.end(), edge.id);
    if (it != route.end() && it + 1 != route.end()) {
      const EdgeId next = map.FindEdge(*(it + 1));
      if (next != kNone) j.connection = ConnectionInto(map, ego_lane, next);
    }
  }
  if (j.junction == kNone) return std::nullopt;
  const Junction& jn = map.junction(j.junction);
  j.sumo_id = jn.id;
  j.type = jn.type;
  j.ego_has_priority = j.connection != kNone && LinkHasPriority(map.connection(j.connection), raw);
  return j;
}

Perception::Perception(const RoadMap& map, PerceptionConfig cfg) : map_(map), cfg_(cfg) {}

void Perception::Differentiate(const std::string& id, double time_s, double heading, double speed,
                               double* yaw_rate, double* accel) {
  next_tracks_[id] = Track{time_s, heading, speed};
  auto it = tracks_.find(id);
  if (it == tracks_.end() || time_s <= it->second.time_s) {
    *yaw_rate = 0.0;
    if (accel) *accel = 0.0;
    return;
  }
  const double dt = time_s - it->second.time_s;
  *yaw_rate = WrapAngle(heading - it->second.heading_rad) / dt;
  if (accel) *accel = (speed - it->second.speed_mps) / dt;
}

EgoObservation Perception::MakeEgo(const RawStep& raw, double length_m, double width_m) {
  EgoObservation e;
  const double heading = HeadingFromSumoAngle(raw.ego.angle_deg);
  e.box.heading_rad = heading;
  e.box.length_m = length_m;
  e.box.width_m = width_m;
  e.box.center = FrontToCenter(Vec2(raw.ego.x, raw.ego.y), heading, length_m);
  e.speed_mps = raw.ego.speed_mps;
  e.accel_mps2 = raw.ego.accel_mps2;
  Differentiate(kEgoTrack, raw.time_s, heading, e.speed_mps, &e.yaw_rate_radps, nullptr);
  e.lane = map_.FindLane(raw.ego.lane_id);
  if (e.lane == kNone) {
    if (auto lp = map_.LaneAt(e.box.center, heading)) e.lane = lp->lane;
  }
  e.lane_s_m = ArcLength(map_, e.lane, e.box.center);
  return e;
}

Neighbor Perception::MakeNeighbor(const RawActor& a, double time_s) {
  Neighbor n;
  n.id = a.id;
  n.type = ClassifyActor(a.is_person, a.vclass, a.type_id);
  const double heading = HeadingFromSumoAngle(a.angle_deg);
  n.box.heading_rad = heading;
  n.box.length_m = a.length_m;
  n.box.width_m = a.width_m;
  n.box.center = FrontToCenter(Vec2(a.x, a.y), heading, a.length_m);
  n.speed_mps = a.speed_mps;
  n.velocity = a.speed_mps * HeadingVector(heading);
  double fd_accel = 0.0;
  Differentiate(a.id, time_s, heading, a.speed_mps, &n.yaw_rate_radps, &fd_accel);
  n.accel_mps2 = a.has_accel ? a.accel_mps2 : fd_accel;
  n.sumo_lane = a.lane_id;
  n.lane = map_.FindLane(a.lane_id);
  n.lane_s_m = ArcLength(map_, n.lane, n.box.center);
  return n;
}

WorldSnapshot Perception::Build(const RawStep& raw, double step_s, double ego_length_m,
                                double ego_width_m, const std::vector<std::string>& route) {
  next_tracks_.clear();
  WorldSnapshot w;
  w.time_s = raw.time_s;
  w.step_s = step_s;
  w.mu = cfg_.road_mu;
  if (raw.ego.present) {
    w.ego = MakeEgo(raw, ego_length_m, ego_width_m);
    for (const RawActor& a : raw.actors) {
      if (a.riding) continue;
      Neighbor n = MakeNeighbor(a, raw.time_s);
      if (BoxDistance(w.ego.box, n.box) <= cfg_.sensing_radius_m) w.neighbors.push_back(std::move(n));
    }
    w.signal = SignalFromRaw(map_, raw);
    w.junction = FindJunctionAhead(map_, route, w.ego.lane,
                                   CenterToFront(w.ego.box.center, w.ego.box.heading_rad, ego_length_m), raw);
  }
  tracks_.swap(next_tracks_);
  return w;
}

}  // namespace autonovi::bridge
