// Planner::Plan without a trace allocates nothing once warm (issue 4: "allocate
// nothing per update after warm-up"). Global operator new is replaced by a
// counting one; the count is taken over updates of a moving scene (ego and
// traffic advance, neighbours appear and leave the tracks, a pedestrian
// crosses) after a warm-up on the same scene.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <random>
#include <string>
#include <vector>

#include "controller/planner.h"
#include "tests/controller/planner_fixtures.h"

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
}  // namespace

// The replacements pair malloc with free; GCC's -Wmismatched-new-delete does
// not see that they replace each other.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t n) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop

namespace autonovi {
namespace {

// Ego on in_1 at 14 m/s; 30 neighbours on the four lanes and a pedestrian
// walking across, all moved on by their velocity every step.
struct MovingScene {
  RoadMap map = testing::MakeStraightRoad(4, 2000.0, 16.0);
  dynamics::DynamicsProfile profile = testing::TestProfile();
  WorldSnapshot snapshot;
  dynamics::KinematicState ego = testing::MakeEgo(400.0, 4.8, 0.0, 14.0);

  MovingScene() {
    std::mt19937 rng(77);
    std::uniform_real_distribution<double> xs(-70.0, 70.0), speed(8.0, 16.0);
    for (int k = 0; k < 30; ++k) {
      const int l = k % 4;
      double dx = xs(rng);
      if (l == 1 && std::abs(dx) < 12.0) dx += dx < 0.0 ? -12.0 : 12.0;
      snapshot.neighbors.push_back(testing::MakeNeighbor(
          "v" + std::to_string(k), k % 10 == 9 ? NeighborType::kCyclist : NeighborType::kVehicle,
          Vec2(ego.x_m + dx, 1.6 + 3.2 * l), 0.0, speed(rng), 4.5, 1.8,
          map.FindLane("in_" + std::to_string(l))));
    }
    snapshot.neighbors.push_back(testing::MakeNeighbor("ped", NeighborType::kPedestrian,
                                                       Vec2(ego.x_m + 60.0, -1.0), kPi / 2, 1.3,
                                                       0.5, 0.5));
    Sync();
  }
  void Sync() {
    snapshot.ego.box = OrientedBox{Vec2(ego.x_m, ego.y_m), ego.heading_rad, profile.length_m,
                                   profile.width_m};
    snapshot.ego.speed_mps = ego.speed_mps;
    snapshot.ego.lane = map.FindLane("in_1");
    snapshot.ego.lane_s_m = ego.x_m;
  }
  // Moves everything on by dt: the ego along its planned trajectory.
  void Advance(const PlanResult& r, double dt) {
    snapshot.time_s += dt;
    if (r.trajectory.size() > 1) ego = r.trajectory[1];
    for (Neighbor& n : snapshot.neighbors) n.box.center += dt * n.velocity;
    Sync();
  }
};

TEST(PlannerAllocation, NoAllocationPerUpdateAfterWarmUp) {
  MovingScene s;
  const PlannerConfig config;
  Planner planner(s.map, s.profile, config);
  PlannerState state;
  PlanResult r;
  for (int k = 0; k < 10; ++k) {  // warm-up
    planner.Plan(s.snapshot, s.ego, state, false, &r);
    s.Advance(r, 0.1);
  }
  long total = 0;
  for (int k = 0; k < 20; ++k) {
    g_allocations = 0;
    g_counting = true;
    planner.Plan(s.snapshot, s.ego, state, false, &r);
    g_counting = false;
    total += g_allocations;
    EXPECT_EQ(g_allocations.load(), 0) << "update " << k;
    s.Advance(r, 0.1);
  }
  EXPECT_EQ(total, 0);
  EXPECT_GT(r.timing.neighbors, 20);  // the scene really is busy
}

// The counter itself works (the test above can fail).
TEST(PlannerAllocation, CounterSeesAnAllocation) {
  g_allocations = 0;
  g_counting = true;
  auto* v = new std::vector<int>(100);
  g_counting = false;
  delete v;
  EXPECT_GE(g_allocations.load(), 2);
}

}  // namespace
}  // namespace autonovi
