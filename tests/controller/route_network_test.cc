// Property tests of the route and traffic-rule stages over every scenario
// network in networks/ (read with bridge/net_reader, no simulation):
//   * A* returns the same (turnarounds, travel time) as an independent
//     Dijkstra over the same lexicographic cost model, for seeded random
//     start/goal edge pairs;
//   * every plan is connected, its maneuvers have source and destination
//     lanes, and the lane sequence ahead follows real connections;
//   * foe paths of every vehicle connection are computable and never include
//     the ego's own approach.
#include <gtest/gtest.h>

#include <filesystem>
#include <queue>
#include <random>

#include "bridge/net_reader.h"
#include "controller/route.h"
#include "controller/traffic_rules.h"

namespace autonovi {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> Networks() {
  std::vector<std::string> out;
  for (const auto& dir : fs::directory_iterator(fs::path(AUTONOVI_DATA_DIR) / "networks")) {
    if (!dir.is_directory()) continue;
    for (const auto& f : fs::directory_iterator(dir.path())) {
      const std::string name = f.path().filename().string();
      if (name.size() > 8 && name.substr(name.size() - 8) == ".net.xml") out.push_back(f.path().string());
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

bool Usable(const RoadMap& map, EdgeId e) {
  if (map.edge(e).function != EdgeFunction::kNormal) return false;
  for (LaneId l : map.edge(e).lanes) {
    if (map.lane(l).Allows("passenger")) return true;
  }
  return false;
}

double EdgeTime(const Router& r, EdgeId e) {
  double t = 1e18;
  for (LaneId l : r.map().edge(e).lanes) {
    if (r.map().lane(l).Allows("passenger")) t = std::min(t, r.LaneTime(l));
  }
  return t;
}

// Plain Dijkstra over edges with the documented cost: start from the start
// edge's end, arc = (1 for a dir t connection, internal lanes (or the straight
// gap) + whole destination edge), compared lexicographically (turnarounds
// first); the result is (turnarounds, time to the END of the goal edge),
// time -1 when unreachable.
using Key = std::pair<int, double>;
Key Dijkstra(const Router& r, EdgeId start, EdgeId goal) {
  const RoadMap& map = r.map();
  std::vector<Key> g(map.edges().size(), Key{1 << 30, 1e18});
  using Item = std::pair<Key, EdgeId>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  auto relax = [&](EdgeId from, Key base) {
    for (LaneId l : map.edge(from).lanes) {
      if (!map.lane(l).Allows("passenger")) continue;
      for (ConnectionId c : map.lane(l).outgoing) {
        const LaneId to = map.connection(c).to_lane;
        const EdgeId te = map.lane(to).edge;
        if (!map.lane(to).Allows("passenger") || !Usable(map, te)) continue;
        double via = 0.0;
        const auto chain = map.ViaChain(c);
        for (LaneId v : chain) via += r.LaneTime(v);
        if (chain.empty()) {
          via += (map.PointOnLane(to, 0.0) - map.PointOnLane(l, map.lane_length(l))).norm() /
                 std::max(map.lane(to).speed_limit_mps, 1.0);
        }
        const Key cand{base.first + (map.connection(c).dir == TurnDirection::kTurnaround ? 1 : 0),
                       base.second + via + EdgeTime(r, te)};
        if (cand < g[static_cast<size_t>(te)]) {
          g[static_cast<size_t>(te)] = cand;
          open.push({cand, te});
        }
      }
    }
  };
  relax(start, Key{0, 0.0});
  while (!open.empty()) {
    auto [d, e] = open.top();
    open.pop();
    if (d > g[static_cast<size_t>(e)]) continue;
    if (e == goal) return d;
    relax(e, d);
  }
  return Key{0, -1.0};
}

TEST(RouteNetworks, AStarMatchesDijkstraAndPlansAreConsistent) {
  const auto nets = Networks();
  ASSERT_FALSE(nets.empty());
  std::mt19937 rng(20170924);
  int planned = 0;
  for (const std::string& path : nets) {
    SCOPED_TRACE(path);
    const RoadMap map = bridge::ReadNet(path);
    const Router router(map);
    std::vector<EdgeId> edges;
    for (size_t e = 0; e < map.edges().size(); ++e) {
      if (Usable(map, static_cast<EdgeId>(e))) edges.push_back(static_cast<EdgeId>(e));
    }
    ASSERT_FALSE(edges.empty());
    std::uniform_int_distribution<size_t> pick(0, edges.size() - 1);
    for (int k = 0; k < 60; ++k) {
      const EdgeId s = edges[pick(rng)], g = edges[pick(rng)];
      if (s == g) continue;
      LaneId sl = kNone;
      for (LaneId l : map.edge(s).lanes) {
        if (map.lane(l).Allows("passenger")) sl = l;
      }
      const auto plan = router.Plan(LanePosition{sl, map.lane_length(sl)}, RouteGoal::AtEdge(g));
      const auto [ref_turnarounds, ref] = Dijkstra(router, s, g);
      if (ref < 0.0) {
        EXPECT_FALSE(plan) << map.edge(s).id << " -> " << map.edge(g).id;
        continue;
      }
      ASSERT_TRUE(plan) << map.edge(s).id << " -> " << map.edge(g).id;
      ++planned;
      EXPECT_EQ(plan->turnarounds, ref_turnarounds);
      EXPECT_NEAR(plan->travel_time_s, ref, 1e-6 * std::max(1.0, ref));
      int turnaround_maneuvers = 0;
      for (const RoadTransition& m : plan->maneuvers) turnaround_maneuvers += m.kind == ManeuverKind::kTurnaround ? 1 : 0;
      EXPECT_EQ(turnaround_maneuvers, plan->turnarounds);
      ASSERT_EQ(plan->maneuvers.size() + 1, plan->edges.size());
      for (const RoadTransition& m : plan->maneuvers) {
        EXPECT_FALSE(m.source_lanes.empty());
        EXPECT_FALSE(m.dest_lanes.empty());
        EXPECT_TRUE(m.IsSourceLane(m.start_lane));
      }
      // The lane sequence from a valid source lane walks real connections.
      const LaneId first = plan->maneuvers.empty() ? sl : plan->maneuvers[0].source_lanes[0];
      const auto seq = router.LaneSequenceAhead(*plan, first, 0.0, 1e9);
      ASSERT_FALSE(seq.empty());
      for (size_t i = 0; i + 1 < seq.size(); ++i) {
        const Lane& a = map.lane(seq[i]);
        bool linked = false;
        for (ConnectionId c : a.outgoing) {
          const Connection& con = map.connection(c);
          linked |= con.via_lane == seq[i + 1] || (con.via_lane == kNone && con.to_lane == seq[i + 1]) ||
                    (a.internal && con.to_lane == seq[i + 1]);
        }
        EXPECT_TRUE(linked) << a.id << " -> " << map.lane(seq[i + 1]).id;
      }
    }
  }
  EXPECT_GT(planned, 20);
}

TEST(RouteNetworks, FoePathsOnEveryVehicleConnection) {
  for (const std::string& path : Networks()) {
    SCOPED_TRACE(path);
    const RoadMap map = bridge::ReadNet(path);
    for (size_t c = 0; c < map.connections().size(); ++c) {
      const Connection& con = map.connection(static_cast<ConnectionId>(c));
      const Lane& from = map.lane(con.from_lane);
      if (from.internal || !from.Allows("passenger") || map.edge(from.edge).to == kNone) continue;
      for (const FoePath& f : FindFoePaths(map, static_cast<ConnectionId>(c))) {
        EXPECT_NE(map.lane(f.approach_lane).edge, from.edge);
        EXPECT_TRUE(std::isfinite(f.conflict_s_m));
        EXPECT_GE(f.conflict_s_m, 0.0);
      }
    }
  }
}

}  // namespace
}  // namespace autonovi
