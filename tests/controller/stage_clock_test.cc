// The stage clock (controller/stage_clock.h) and the planner's stage times on it.
#include "controller/stage_clock.h"

#include <gtest/gtest.h>

#include <chrono>
#include <string>
#include <thread>

#include "controller/planner.h"
#include "tests/controller/planner_fixtures.h"

namespace autonovi {
namespace {

using testing::MakeEgo;
using testing::MakeNeighbor;
using testing::MakeStraightRoad;
using testing::TestProfile;

TEST(StageClock, ThreadCpuTimeDoesNotCountSleeping) {
  const std::int64_t c0 = StageClockNs(StageClock::kThreadCpu), w0 = StageClockNs(StageClock::kWall);
  std::this_thread::sleep_for(std::chrono::milliseconds(60));
  const double cpu = StageMs(c0, StageClockNs(StageClock::kThreadCpu));
  const double wall = StageMs(w0, StageClockNs(StageClock::kWall));
  EXPECT_GE(wall, 60.0);
  EXPECT_GE(cpu, 0.0);
  EXPECT_LT(cpu, 10.0);  // a sleeping thread burns no CPU (10 ms: the wake-up and the reads)
}

TEST(StageClock, ThreadCpuTimeCountsWork) {
  const std::int64_t c0 = StageClockNs(StageClock::kThreadCpu), w0 = StageClockNs(StageClock::kWall);
  volatile double x = 0.0;
  // Spin until 20 ms of CPU are used (at most 10 s of wall time on a busy machine).
  while (StageMs(c0, StageClockNs(StageClock::kThreadCpu)) < 20.0 &&
         StageMs(w0, StageClockNs(StageClock::kWall)) < 10000.0) {
    for (int i = 0; i < 10000; ++i) x = x + 1e-9 * i;
  }
  const double cpu = StageMs(c0, StageClockNs(StageClock::kThreadCpu));
  const double wall = StageMs(w0, StageClockNs(StageClock::kWall));
  EXPECT_GE(cpu, 20.0);
  EXPECT_GE(wall, cpu - 1.0);  // one thread cannot use more CPU than time passes
}

TEST(StageClock, Names) {
  EXPECT_STREQ(ToString(StageClock::kWall), "wall");
  EXPECT_STREQ(ToString(StageClock::kThreadCpu), "thread_cpu");
}

// A busy 3-lane scene: the stage times on either clock are consistent (none
// negative, their sum within the total), the collision stage is timed when
// trajectories are checked, and the clock does not change the choice.
TEST(StageClock, PlannerStageTimesAddUpOnEitherClock) {
  const RoadMap map = MakeStraightRoad(3, 400.0, 13.89);
  const auto profile = TestProfile();
  WorldSnapshot snap;
  const dynamics::KinematicState ego = MakeEgo(100.0, 4.8, 0.0, 12.0);
  snap.ego.box = OrientedBox{Vec2(ego.x_m, ego.y_m), ego.heading_rad, profile.length_m, profile.width_m};
  snap.ego.speed_mps = ego.speed_mps;
  snap.ego.lane = map.FindLane("in_1");
  for (int k = 0; k < 12; ++k) {
    const int l = k % 3;
    const double x = 100.0 + (k % 2 == 0 ? 1.0 : -1.0) * (12.0 + 7.0 * k);
    snap.neighbors.push_back(MakeNeighbor("n" + std::to_string(k), NeighborType::kVehicle, Vec2(x, 1.6 + 3.2 * l),
                                          0.0, 6.0 + k % 5, 4.5, 1.8, map.FindLane("in_" + std::to_string(l))));
  }
  for (const bool prune : {true, false}) {
    double speed[2] = {0, 0}, steer[2] = {0, 0};
    for (const StageClock clock : {StageClock::kWall, StageClock::kThreadCpu}) {
      SCOPED_TRACE(std::string(ToString(clock)) + (prune ? " pruned" : " full"));
      PlannerConfig cfg;
      cfg.prune_candidates = prune;
      cfg.stage_clock = clock;
      Planner planner(map, profile, cfg);
      PlannerState st;
      PlanResult r;
      for (int i = 0; i < 3; ++i) planner.Plan(snap, ego, st, false, &r);
      const PlanTiming& t = r.timing;
      ASSERT_GT(t.collision_checked, 0);
      for (double ms : {t.route_rules_fsm_ms, t.guide_ms, t.prediction_ms, t.sampling_ms, t.collision_ms, t.cost_ms}) {
        EXPECT_GE(ms, 0.0);
      }
      EXPECT_GT(t.collision_ms, 0.0);
      EXPECT_GT(t.total_ms, 0.0);
      const double stages =
          t.route_rules_fsm_ms + t.guide_ms + t.prediction_ms + t.sampling_ms + t.collision_ms + t.cost_ms;
      EXPECT_LE(stages, t.total_ms + 1e-9);
      speed[clock == StageClock::kThreadCpu] = r.target_speed_mps;
      steer[clock == StageClock::kThreadCpu] = r.target_steer_rad;
    }
    EXPECT_EQ(speed[0], speed[1]);
    EXPECT_EQ(steer[0], steer[1]);
  }
}

}  // namespace
}  // namespace autonovi
