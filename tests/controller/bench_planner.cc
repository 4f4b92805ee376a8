// Planning-update benchmark (issue 4, "Speed"): one Planner::Plan on a
// synthetic 4-lane road with N neighbours and C candidate controls, horizon
// 3 s sampled every 0.1 s, plus the two timing figures of the paper: the
// collision check of one trajectory versus N, and the cost evaluation versus C.
//
//   build/bin/bench_planner --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cstdio>

#include <algorithm>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "controller/cost.h"
#include "controller/planner.h"
#include "tests/controller/planner_fixtures.h"

namespace autonovi {
namespace {

struct Scene {
  RoadMap map = testing::MakeStraightRoad(4, 2000.0, 16.0);
  dynamics::DynamicsProfile profile = testing::TestProfile();
  WorldSnapshot snapshot;
  dynamics::KinematicState ego;
};

// Ego on lane in_1 at x = 800 m, 14 m/s. Neighbours: 80 % vehicles on random
// lanes, 10 % cyclists on the right lane, 10 % pedestrians walking on the
// curb side; longitudinal spacing grows with N so that they do not overlap,
// and none starts within 12 m of the ego's lane position.
Scene MakeScene(int n) {
  Scene s;
  std::mt19937 rng(4242 + n);
  const double x0 = 800.0;
  s.ego = testing::MakeEgo(x0, 4.8, 0.0, 14.0);
  s.snapshot.ego.box = OrientedBox{Vec2(x0, 4.8), 0.0, s.profile.length_m, s.profile.width_m};
  s.snapshot.ego.speed_mps = 14.0;
  s.snapshot.ego.lane = s.map.FindLane("in_1");
  s.snapshot.ego.lane_s_m = x0;
  const double span = std::max(60.0, 2.5 * n);
  std::uniform_real_distribution<double> xs(-span, span), speed(8.0, 16.0);
  std::uniform_int_distribution<int> lane(0, 3);
  std::vector<double> used[4];
  for (int k = 0; k < n; ++k) {
    const double u = (k % 10) / 10.0;
    for (int tries = 0; tries < 200; ++tries) {
      const double dx = xs(rng);
      const int l = u < 0.8 ? lane(rng) : 0;
      if (l == 1 && std::abs(dx) < 12.0) continue;
      bool clash = false;
      for (double o : used[l]) clash |= std::abs(o - dx) < 6.0;
      if (clash && tries < 199) continue;
      used[l].push_back(dx);
      NeighborType type = u < 0.8 ? NeighborType::kVehicle
                                  : (u < 0.9 ? NeighborType::kCyclist : NeighborType::kPedestrian);
      const double y = type == NeighborType::kPedestrian ? -1.0 : 1.6 + 3.2 * l;
      const LaneId lid = type == NeighborType::kPedestrian ? kNone : s.map.FindLane("in_" + std::to_string(l));
      const double v = type == NeighborType::kVehicle ? speed(rng) : (type == NeighborType::kCyclist ? 5.0 : 1.4);
      const double len = type == NeighborType::kVehicle ? 4.5 : (type == NeighborType::kCyclist ? 1.8 : 0.5);
      const double wid = type == NeighborType::kVehicle ? 1.8 : (type == NeighborType::kCyclist ? 0.7 : 0.5);
      s.snapshot.neighbors.push_back(testing::MakeNeighbor("n" + std::to_string(k), type,
                                                           Vec2(x0 + dx, y), 0.0, v, len, wid, lid));
      break;
    }
  }
  return s;
}

// The nested scene family: one pool of kPoolSize placements, drawn once at
// the density of MakeScene(kPoolSize) (one neighbour per 2.5 m of road within
// +-500 m, same type mix, same 12 m clear of the ego, 6 m apart in a lane),
// sorted by distance from the ego (ties by draw order); NestedScene(n) is the
// pool's n nearest. So every scene of the family contains the smaller ones and
// shares their near field: a larger N only adds neighbours farther out, each
// of which the planner must still predict, cull or check. BM_PlanningUpdate's
// scenes are independent draws per N at a density that changes up to N = 24,
// so their costs need not grow with N (a different near field each).
constexpr int kPoolSize = 200;

Scene NestedScene(int n) {
  static const Scene pool = [] {
    Scene s = MakeScene(kPoolSize);
    const Vec2 ego = s.snapshot.ego.box.center;
    std::stable_sort(s.snapshot.neighbors.begin(), s.snapshot.neighbors.end(),
                     [&](const Neighbor& a, const Neighbor& b) {
                       return (a.box.center - ego).squaredNorm() < (b.box.center - ego).squaredNorm();
                     });
    return s;
  }();
  Scene s = pool;
  s.snapshot.neighbors.resize(static_cast<size_t>(std::min(n, kPoolSize)));
  return s;
}

PlannerConfig BenchConfig(int c) {
  PlannerConfig cfg;
  cfg.sampling.candidate_count = c;
  return cfg;
}

// Plan() on scene s with st.range(1) candidates, timed per update.
void TimePlanningUpdate(benchmark::State& st, const Scene& s) {
  Planner planner(s.map, s.profile, BenchConfig(static_cast<int>(st.range(1))));
  PlannerState ps;
  PlanResult r;
  for (int w = 0; w < 5; ++w) planner.Plan(s.snapshot, s.ego, ps, false, &r);  // warm-up
  double coll = 0.0, cost = 0.0;
  for (auto _ : st) {
    planner.Plan(s.snapshot, s.ego, ps, false, &r);
    benchmark::DoNotOptimize(r.target_speed_mps);
    coll += r.timing.collision_ms;
    cost += r.timing.cost_ms;
  }
  st.counters["candidates"] = r.timing.candidates;
  st.counters["collision_free"] = r.timing.collision_free;
  st.counters["checked"] = r.timing.collision_checked;
  st.counters["costed"] = r.timing.costed;
  st.counters["collision_ms"] = benchmark::Counter(coll, benchmark::Counter::kAvgIterations);
  st.counters["cost_ms"] = benchmark::Counter(cost, benchmark::Counter::kAvgIterations);
}

void BM_PlanningUpdate(benchmark::State& st) {
  TimePlanningUpdate(st, MakeScene(static_cast<int>(st.range(0))));
}
BENCHMARK(BM_PlanningUpdate)
    ->ArgsProduct({{0, 5, 10, 20, 30, 50, 100, 200}, {25, 50, 100, 150, 200, 400, 800}})
    ->Unit(benchmark::kMicrosecond);

// BM_PlanningUpdate on the nested family (NestedScene): a scene with more
// neighbours contains every smaller one.
void BM_PlanningUpdateNested(benchmark::State& st) {
  TimePlanningUpdate(st, NestedScene(static_cast<int>(st.range(0))));
}
BENCHMARK(BM_PlanningUpdateNested)
    ->ArgsProduct({{0, 5, 10, 20, 30, 50, 100, 200}, {150}})
    ->Unit(benchmark::kMicrosecond);

// What the stage clock costs (controller/stage_clock.h): the update of
// BM_PlanningUpdate/30/150 with stage times on the wall clock (clock 0, the
// default) and on the thread's CPU clock (clock 1), pruned (full 0) and
// with every candidate checked and costed (full 1, what sweeps time).
void BM_PlanningUpdateStageClock(benchmark::State& st) {
  Scene s = MakeScene(static_cast<int>(st.range(0)));
  PlannerConfig cfg = BenchConfig(static_cast<int>(st.range(1)));
  cfg.stage_clock = st.range(2) != 0 ? StageClock::kThreadCpu : StageClock::kWall;
  cfg.prune_candidates = st.range(3) == 0;
  Planner planner(s.map, s.profile, cfg);
  PlannerState ps;
  PlanResult r;
  for (int w = 0; w < 5; ++w) planner.Plan(s.snapshot, s.ego, ps, false, &r);  // warm-up
  double total = 0.0;
  for (auto _ : st) {
    planner.Plan(s.snapshot, s.ego, ps, false, &r);
    benchmark::DoNotOptimize(r.target_speed_mps);
    total += r.timing.total_ms;
  }
  st.counters["checked"] = r.timing.collision_checked;
  st.counters["total_ms"] = benchmark::Counter(total, benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_PlanningUpdateStageClock)
    ->ArgNames({"n", "c", "clock", "full"})
    ->ArgsProduct({{30}, {150}, {0, 1}, {0, 1}})
    ->Unit(benchmark::kMicrosecond);

// Rollouts of a 150-candidate set for the scene (shared by the next two).
struct Rollouts {
  Scene scene;
  NeighborPrediction pred;
  CandidateSet cands;
  CollisionChecker checker;
  EgoShape shape;
};

void MakeRollouts(int n, int c, Rollouts* out) {
  out->scene = MakeScene(n);
  out->pred.Predict(out->scene.map, out->scene.snapshot.neighbors, 0.1, 30);
  out->shape = EgoShape{out->scene.profile.length_m, out->scene.profile.width_m, 0.0};
  out->checker.Prepare(&out->pred, out->shape, CollisionConfig{});
  SamplingConfig sc;
  sc.candidate_count = c;
  SamplingInput in;
  in.ego = out->scene.ego;
  in.guide_speed_mps = 16.0;
  SampleCandidates(in, SamplingBias{}, out->scene.profile, sc, out->checker, &out->cands);
}

// Collision check of one trajectory versus N (paper Fig. timing::CA).
void BM_CollisionCheckPerTrajectory(benchmark::State& st) {
  Rollouts ro;
  MakeRollouts(static_cast<int>(st.range(0)), 150, &ro);
  std::vector<int> feasible;
  for (int k = 0; k < ro.cands.size(); ++k)
    if (ro.cands[k].feasible) feasible.push_back(k);
  size_t k = 0;
  for (auto _ : st) {
    const CollisionHit h = ro.checker.Check(ro.cands.traj(feasible[k]), 31);
    benchmark::DoNotOptimize(h);
    k = (k + 1) % feasible.size();
  }
  st.SetItemsProcessed(st.iterations());
}
BENCHMARK(BM_CollisionCheckPerTrajectory)
    ->Arg(0)->Arg(5)->Arg(10)->Arg(20)->Arg(30)->Arg(50)->Arg(100)->Arg(200)
    ->Unit(benchmark::kNanosecond);

// Cost evaluation of all C candidates (N = 30) (paper Fig. timing::CostEval).
void BM_CostEvaluation(benchmark::State& st) {
  const int c = static_cast<int>(st.range(0));
  Rollouts ro;
  MakeRollouts(30, c, &ro);
  LaneReference lr;
  std::vector<LaneId> seq{ro.scene.map.FindLane("in_1")};
  BuildLaneReference(ro.scene.map, seq, 800.0, 5.0, 150.0, 1.0, "passenger", &lr);
  std::vector<CostWeights::Proximity> prox(ro.scene.snapshot.neighbors.size());
  CostWeights w;
  for (size_t n = 0; n < prox.size(); ++n)
    prox[n] = w.ProximityFor(w.TypeConstant(ro.scene.snapshot.neighbors[n].type));
  CostContext cx;
  cx.lanes = &lr;
  cx.prediction = &ro.pred;
  cx.proximity = &prox;
  cx.ego = ro.shape;
  cx.weights = w;
  cx.target_speed_mps = 16.0;
  cx.target_displacement = Vec2(48.0, 0.0);
  for (auto _ : st) {
    double sum = 0.0;
    for (int k = 0; k < ro.cands.size(); ++k) {
      if (!ro.cands[k].feasible) continue;
      sum += EvaluateCost(cx, ro.cands.traj(k), 31).total;
    }
    benchmark::DoNotOptimize(sum);
  }
  st.SetItemsProcessed(st.iterations() * ro.cands.size());
}
BENCHMARK(BM_CostEvaluation)
    ->Arg(25)->Arg(50)->Arg(100)->Arg(150)->Arg(200)->Arg(400)->Arg(800)
    ->Unit(benchmark::kMicrosecond);

// One step of the kinematic state evolution q toward a target control
// (dynamics/profile.h EvolveToward), the inner loop of every rollout; targets
// alternate so that both the saturated and the settling branch are timed.
void BM_EvolveToward(benchmark::State& st) {
  const auto p = dynamics::ProfileFor("suv", 0.7, std::string(AUTONOVI_DATA_DIR) + "/dynamics/profiles");
  dynamics::KinematicState x{0.0, 0.0, 0.0, 12.0, 0.0};
  std::int64_t i = 0;
  for (auto _ : st) {
    x = dynamics::EvolveToward(x, (i & 1024) ? 20.0 : 5.0, (i & 512) ? 0.05 : -0.05, 0.1, p);
    benchmark::DoNotOptimize(x);
    ++i;
  }
}
BENCHMARK(BM_EvolveToward)->Unit(benchmark::kNanosecond);

}  // namespace
}  // namespace autonovi

// "***WARNING*** Library was built as DEBUG" comes from Debian's
// libbenchmark, which is compiled without NDEBUG; it says nothing about this
// program. What matters for the figures is how the planner was compiled:
// that goes into the benchmark's context (and its JSON output), and an
// unoptimized build refuses to run unless --allow-unoptimized is given.
int main(int argc, char** argv) {
#ifdef __OPTIMIZE__
  const bool optimized = true;
#else
  const bool optimized = false;
#endif
  bool allow = false;
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i) {
    if (std::string(argv[i]) == "--allow-unoptimized") {
      allow = true;
    } else {
      args.push_back(argv[i]);
    }
  }
  if (!optimized && !allow) {
    std::fprintf(stderr,
                 "bench_planner: the planner was compiled without optimization (build type %s); its timings "
                 "mean nothing. Build with -DCMAKE_BUILD_TYPE=RelWithDebInfo or Release, or pass "
                 "--allow-unoptimized.\n",
                 AUTONOVI_BUILD_TYPE);
    return 2;
  }
  benchmark::AddCustomContext("autonovi_build_type", AUTONOVI_BUILD_TYPE);
  benchmark::AddCustomContext("autonovi_optimized", optimized ? "yes" : "no");
  benchmark::AddCustomContext("benchmark_library_note",
                              "a 'Library was built as DEBUG' warning is about Debian's libbenchmark, not this program");
  int n = static_cast<int>(args.size());
  benchmark::Initialize(&n, args.data());
  if (benchmark::ReportUnrecognizedArguments(n, args.data())) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
