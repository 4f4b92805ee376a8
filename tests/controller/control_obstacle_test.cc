#include "controller/control_obstacle.h"

#include <cmath>
#include <cstring>
#include <random>

#include <gtest/gtest.h>

#include "controller/prediction.h"
#include "controller/road_map.h"

namespace autonovi {
namespace {

TEST(MinkowskiSum, AlignedRectanglesAddTheirSides) {
  const ConvexPolygon o = ControlObstacleShape(0.0, 4.0, 2.0, 0.0, 5.0, 1.0);
  ASSERT_EQ(o.n, 4);  // parallel edges merged
  double min_x = 1e9, max_x = -1e9, min_y = 1e9, max_y = -1e9;
  for (int k = 0; k < o.n; ++k) {
    min_x = std::min(min_x, o.v[k].x());
    max_x = std::max(max_x, o.v[k].x());
    min_y = std::min(min_y, o.v[k].y());
    max_y = std::max(max_y, o.v[k].y());
  }
  EXPECT_NEAR(min_x, -4.5, 1e-12);
  EXPECT_NEAR(max_x, 4.5, 1e-12);
  EXPECT_NEAR(min_y, -1.5, 1e-12);
  EXPECT_NEAR(max_y, 1.5, 1e-12);
  EXPECT_TRUE(ContainsPoint(o, Vec2(4.49, 1.49)));
  EXPECT_FALSE(ContainsPoint(o, Vec2(4.51, 0.0)));
  EXPECT_NEAR(DistanceToPolygon(o, Vec2(6.5, 0.0)), 2.0, 1e-12);
}

TEST(MinkowskiSum, RotatedRectangleGivesOctagonWithSummedArea) {
  // Area of A (+) B for convex A, B: |A| + |B| + 2 * mixed area; for two
  // rectangles a x b and c x d at relative angle t the sum is an octagon of
  // area ab + cd + (a c + b d) |sin t| + (a d + b c) |cos t|.
  const double a = 4.0, b = 2.0, c = 3.0, d = 1.0, t = 0.5;
  const ConvexPolygon o = ControlObstacleShape(0.0, a, b, t, c, d);
  ASSERT_EQ(o.n, 8);
  double area = 0.0;
  for (int k = 0; k < o.n; ++k) area += Cross(o.v[k], o.v[(k + 1) % o.n]);
  area *= 0.5;
  EXPECT_GT(area, 0.0);  // counter-clockwise
  EXPECT_NEAR(area, a * b + c * d + (a * c + b * d) * std::sin(t) + (a * d + b * c) * std::cos(t),
              1e-9);
}

TEST(ControlObstacle, MatchesSeparatingAxisTestOverRandomPoses) {
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> pos(-7.0, 7.0), ang(-kPi, kPi), len(0.5, 6.0),
      wid(0.4, 2.5);
  int overlaps = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    OrientedBox e{Vec2(pos(rng), pos(rng)), ang(rng), len(rng), wid(rng)};
    OrientedBox n{Vec2(pos(rng), pos(rng)), ang(rng), len(rng), wid(rng)};
    const ConvexPolygon o =
        ControlObstacleShape(n.heading_rad, n.length_m, n.width_m, e.heading_rad, e.length_m, e.width_m);
    const Vec2 rel = e.center - n.center;
    const bool sat = BoxesOverlap(e, n);
    overlaps += sat;
    // Skip poses within 1e-9 of touching (either answer is right there).
    const double dist = DistanceToPolygon(o, rel);
    if (dist > 0.0 && dist < 1e-9) continue;
    ASSERT_EQ(ContainsPoint(o, rel), sat) << "trial " << trial;
    ASSERT_NEAR(dist, BoxDistance(e, n), 1e-9) << "trial " << trial;
  }
  EXPECT_GT(overlaps, 1000);  // both outcomes exercised
  EXPECT_LT(overlaps, 19000);
}

// Only the all-round safety margin (no front, vulnerable or speed margins).
CollisionConfig BareConfig(double margin_m) {
  CollisionConfig c;
  c.safety_margin_m = margin_m;
  c.front_margin_m = 0.0;
  c.vulnerable_margin_m = 0.0;
  c.max_lateral_extra_m = 0.0;
  return c;
}

TEST(CollisionChecker, ReportsFirstOverlapAndCullsFarNeighbours) {
  const RoadMap map;  // off-lane neighbours only
  std::vector<Neighbor> nbs(2);
  nbs[0].id = "ahead";
  nbs[0].box = OrientedBox{Vec2(30.0, 0.0), 0.0, 4.0, 2.0};  // static
  nbs[1].id = "far";
  nbs[1].box = OrientedBox{Vec2(30.0, 80.0), 0.0, 4.0, 2.0};
  NeighborPrediction pred;
  pred.Predict(map, nbs, 0.1, 30);
  CollisionChecker ck;
  ck.Prepare(&pred, EgoShape{4.0, 2.0, 0.0}, BareConfig(0.0));
  // Ego moving at 10 m/s along +x from x = 0: the boxes touch when x_e = 26.
  std::vector<dynamics::KinematicState> tr(31);
  for (int i = 0; i <= 30; ++i) tr[i].x_m = 10.0 * 0.1 * i;
  const CollisionHit hit = ck.Check(tr.data(), 31);
  ASSERT_TRUE(hit.collides());
  EXPECT_EQ(hit.neighbor, 0);
  EXPECT_EQ(hit.sample, 26);
  // Stopping short of it: no hit.
  for (int i = 0; i <= 30; ++i) tr[i].x_m = std::min(tr[i].x_m, 25.9);
  EXPECT_FALSE(ck.Check(tr.data(), 31).collides());
  // The safety margin inflates the ego box on every side.
  ck.Prepare(&pred, EgoShape{4.0, 2.0, 0.0}, BareConfig(0.5));
  EXPECT_TRUE(ck.Check(tr.data(), 31).collides());
}


// Whether the ego, driving straight along y = 0 at 5 m/s (box 4 x 1.8 m) for
// 3 s, collides with the one neighbour `nb` under the shipped margins.
bool CollidesPassingAt(const RoadMap& map, const Neighbor& nb, double speed_mps) {
  std::vector<dynamics::KinematicState> tr(31);
  for (int i = 0; i <= 30; ++i) {
    tr[i].x_m = 0.1 * speed_mps * i;
    tr[i].speed_mps = speed_mps;
  }
  NeighborPrediction pred;
  pred.Predict(map, {nb}, 0.1, 30);
  CollisionChecker ck;
  ck.Prepare(&pred, EgoShape{4.0, 1.8, 0.0}, CollisionConfig{});
  ck.StartFrom(tr[0]);
  return ck.Check(tr.data(), 31).collides();
}

bool CollidesPassingAtFiveMps(const RoadMap& map, const Neighbor& nb) {
  return CollidesPassingAt(map, nb, 5.0);
}

// A 100 m lane of `e` along +x at height y, 2 m wide; a footway (pedestrians
// only) or open to every class.
LaneId AddStraightLane(RoadMap& map, const std::string& id, EdgeId e, double y, bool footway) {
  Lane l;
  l.id = id;
  l.edge = e;
  l.center = Polyline({Vec2(0.0, y), Vec2(100.0, y)});
  l.length_m = 100.0;
  l.width_m = 2.0;
  if (footway) l.allow = {"pedestrian"};
  return map.AddLane(l);
}

// A pedestrian standing on a footway (a sidewalk: a lane only pedestrians
// may use) keeps standing_vulnerable_margin_m, not vulnerable_margin_m: the
// ego passes one waiting at the kerb 1.2 m from its box. Walking, on a lane
// vehicles use, or off every lane (a virtual copy), the full margin applies.
TEST(CollisionChecker, APedestrianStandingOnAFootwayKeepsTheMarginOfAStep) {
  RoadMap map;
  Edge walk;
  walk.id = "walk";
  const EdgeId we = map.AddEdge(walk);
  Edge road;
  road.id = "road";
  const EdgeId re = map.AddEdge(road);
  const LaneId sidewalk = AddStraightLane(map, "walk_0", we, -2.0, true);
  const LaneId carriageway = AddStraightLane(map, "road_0", re, 5.0, false);
  map.Finalize();
  ASSERT_TRUE(IsFootway(map, sidewalk));
  ASSERT_FALSE(IsFootway(map, carriageway));
  // The ego along y = 0 at 5 m/s; its box (1.8 m wide) ends at y = -0.9, the
  // pedestrian's (0.5 m) starts at y = -2.1: 1.2 m apart, less than the
  // margins around a walking pedestrian (0.25 + 0.3 + 1.6).
  auto collides = [&](LaneId lane, double speed_mps) {
    Neighbor nb;
    nb.id = "ped";
    nb.type = NeighborType::kPedestrian;
    nb.box = OrientedBox{Vec2(10.0, -2.35), 0.0, 0.5, 0.5};
    nb.lane = lane;
    nb.speed_mps = speed_mps;
    nb.velocity = Vec2(speed_mps, 0.0);
    return CollidesPassingAtFiveMps(map, nb);
  };
  EXPECT_FALSE(collides(sidewalk, 0.0));
  EXPECT_TRUE(collides(sidewalk, 1.2));   // walking along the kerb
  EXPECT_TRUE(collides(kNone, 0.0));      // a virtual copy / off every lane
  EXPECT_TRUE(collides(carriageway, 0.0));  // standing in a lane vehicles use
}

// A pedestrian standing on a crossing within a step (0.5 m) of its end
// waits at the kerb to cross: SUMO reports it on the crossing, at its start.
// It keeps standing_vulnerable_margin_m like one on the footway beside it;
// the ego passes it 1.2 m from its box. Standing farther in (on the
// carriageway), or walking off the kerb, the full margin applies.
TEST(CollisionChecker, APedestrianWaitingAtACrossingsEndKeepsTheMarginOfAStep) {
  RoadMap map;
  Edge crossing;
  crossing.id = ":C_c0";
  crossing.function = EdgeFunction::kCrossing;
  const EdgeId ce = map.AddEdge(crossing);
  // Across the ego's way at x = 10, from y = -2.4 (the kerb on the ego's
  // right) or from y = -6 (the kerb 3.6 m farther out).
  auto add_crossing = [&](const std::string& id, double y0) {
    Lane l;
    l.id = id;
    l.edge = ce;
    l.center = Polyline({Vec2(10.0, y0), Vec2(10.0, 8.0)});
    l.length_m = 8.0 - y0;
    l.width_m = 4.0;
    l.allow = {"pedestrian"};
    return map.AddLane(l);
  };
  const LaneId near_kerb = add_crossing(":C_c0_0", -2.4);
  const LaneId far_kerb = add_crossing(":C_c0_1", -6.0);
  map.Finalize();
  auto collides = [&](LaneId lane, double speed_mps) {
    Neighbor nb;
    nb.id = "ped";
    nb.type = NeighborType::kPedestrian;
    nb.box = OrientedBox{Vec2(10.0, -2.35), kPi / 2, 0.5, 0.5};
    nb.lane = lane;
    nb.lane_s_m = map.Project(lane, nb.box.center).s_m;
    nb.speed_mps = speed_mps;
    nb.velocity = speed_mps * HeadingVector(kPi / 2);
    return CollidesPassingAtFiveMps(map, nb);
  };
  EXPECT_FALSE(collides(near_kerb, 0.0));  // waiting at the crossing's end
  EXPECT_TRUE(collides(far_kerb, 0.0));    // standing 3.65 m out on the crossing
  EXPECT_TRUE(collides(near_kerb, 1.2));   // walking off the kerb
}

// The side-margin floor ramps in with the ego's speed towards a pedestrian
// waiting at the kerb, as towards a car met standing: the ego, driving at
// 2 m/s along y = 0, passes one standing on the footway 1.0 m from its box
// (margins 0.25 + 0.3 * 2 / 4.47 + 0.5 = 0.88 m), and not at 5 m/s, with the
// whole floor (1.05 m). Walking along the kerb it keeps the full margins.
TEST(CollisionChecker, AnEgoCreepsPastAPedestrianWaitingAtTheKerb) {
  RoadMap map;
  Edge walk;
  walk.id = "walk";
  const EdgeId we = map.AddEdge(walk);
  const LaneId sidewalk = AddStraightLane(map, "walk_0", we, -2.0, true);
  map.Finalize();
  auto collides = [&](double ego_speed_mps, double ped_speed_mps) {
    Neighbor nb;
    nb.id = "ped";
    nb.type = NeighborType::kPedestrian;
    nb.box = OrientedBox{Vec2(7.0, -0.9 - 1.0 - 0.25), 0.0, 0.5, 0.5};
    nb.lane = sidewalk;
    nb.speed_mps = ped_speed_mps;
    nb.velocity = Vec2(ped_speed_mps, 0.0);
    return CollidesPassingAt(map, nb, ego_speed_mps);
  };
  EXPECT_FALSE(collides(2.0, 0.0));  // a creep past one waiting
  EXPECT_TRUE(collides(5.0, 0.0));   // at town speed the whole floor
  EXPECT_TRUE(collides(2.0, 1.2));   // walking: the full margin
}

// A cyclist standing with its heading against the ego's (met: waiting in a
// junction to turn across the ego's way) keeps standing_vulnerable_margin_m:
// the ego passes it 1.2 m from its box. Riding towards the ego, or standing
// in the ego's direction (to be overtaken), the full margin applies.
TEST(CollisionChecker, ACyclistMetStandingKeepsTheMarginOfAStep) {
  const RoadMap map;
  auto collides = [&](double heading, double speed_mps) {
    Neighbor nb;
    nb.id = "bike";
    nb.type = NeighborType::kCyclist;
    nb.box = OrientedBox{Vec2(12.0, -0.9 - 1.2 - 0.325), heading, 1.6, 0.65};
    nb.speed_mps = speed_mps;
    nb.velocity = speed_mps * HeadingVector(heading);
    return CollidesPassingAtFiveMps(map, nb);
  };
  EXPECT_FALSE(collides(kPi, 0.0));  // met, standing
  EXPECT_TRUE(collides(kPi, 1.5));   // riding towards the ego
  EXPECT_TRUE(collides(0.0, 0.0));   // standing in the ego's direction
}

// The following gap (front_margin_m) is kept from what the ego follows, not
// from a vehicle it meets. The ego creeps at 0.5 m/s heading 0.5 rad left of
// +x, towards the front corner of a car standing diagonally ahead with its
// box 1.8 m wide along x: standing in the ego's direction (heading 0) the
// car is followed and the 1 m gap ahead reaches it within the 3 s; standing
// against it (heading pi, a car waiting in the opposite lane at a junction
// exit) it is met, and only the side margins apply, which it clears.
TEST(CollisionChecker, FollowingGapOnlyTowardsVehiclesTheEgoFollows) {
  const RoadMap map;
  CollisionConfig cfg;
  cfg.safety_margin_m = 0.25;
  cfg.front_margin_m = 1.0;
  cfg.min_lateral_extra_m = 0.3;
  cfg.max_lateral_extra_m = 0.75;
  std::vector<dynamics::KinematicState> tr(31);
  for (int i = 0; i <= 30; ++i) {
    tr[i].x_m = 0.05 * i * std::cos(0.5);
    tr[i].y_m = 0.05 * i * std::sin(0.5);
    tr[i].heading_rad = 0.5;
    tr[i].speed_mps = 0.5;
  }
  auto collides = [&](double car_heading, double front_margin_m) {
    const double car_speed_mps = 0.0;
    std::vector<Neighbor> nbs(1);
    nbs[0].id = "car";
    nbs[0].type = NeighborType::kVehicle;
    nbs[0].box = OrientedBox{Vec2(5.5, 3.5), car_heading, 5.0, 1.8};
    nbs[0].speed_mps = car_speed_mps;
    nbs[0].velocity = car_speed_mps * HeadingVector(car_heading);
    NeighborPrediction pred;
    pred.Predict(map, nbs, 0.1, 30);
    CollisionChecker ck;
    CollisionConfig c = cfg;
    c.front_margin_m = front_margin_m;
    ck.Prepare(&pred, EgoShape{4.0, 1.9, 0.0}, c);
    ck.StartFrom(tr[0]);
    EXPECT_DOUBLE_EQ(ck.margin_scale(0), 1.0);  // free at the start with full margins
    return ck.Check(tr.data(), 31).collides();
  };
  EXPECT_TRUE(collides(0.0, 1.0));     // followed: the gap ahead reaches it
  EXPECT_FALSE(collides(0.0, 0.0));    // ...and it is the gap that does
  EXPECT_FALSE(collides(kPi, 1.0));    // met: side margins only
  EXPECT_TRUE(collides(kPi, 3.0) == collides(kPi, 0.0));  // the gap plays no part
}

// Towards a vehicle met standing the side-margin floor ramps in with the
// start speed (lateral_floor_speed_mps). A car stands facing the ego 0.4 m
// beside the ego's straight path, ahead of it: standing, the ego may creep
// past it at 1 m/s (side margin 0.25 m + 0); from a creep at 1 m/s the margin
// is 0.25 + 0.3 / 4.47 = 0.32 m and it still may; from 10 mph the full 0.55 m
// rejects the pass. A car standing in the ego's own direction keeps the floor.
TEST(CollisionChecker, AStandingEgoMayCreepPastAStandingCarItMeets) {
  const RoadMap map;
  const CollisionConfig cfg;  // the shipped margins
  ASSERT_DOUBLE_EQ(cfg.safety_margin_m + cfg.min_lateral_extra_m, 0.55);
  const double ego_w = 1.9, car_w = 1.8, gap = 0.4;
  auto collides = [&](double v0, double car_heading, double front_margin_m = 1.0) {
    std::vector<Neighbor> nbs(1);
    nbs[0].id = "car";
    nbs[0].type = NeighborType::kVehicle;
    nbs[0].box = OrientedBox{Vec2(6.0, 0.5 * ego_w + gap + 0.5 * car_w), car_heading, 5.0, car_w};
    NeighborPrediction pred;
    pred.Predict(map, nbs, 0.1, 30);
    std::vector<dynamics::KinematicState> tr(31);
    for (int i = 0; i <= 30; ++i) {
      tr[i].x_m = 0.1 * i;  // 3 m at 1 m/s: the ego's box (4 m) comes alongside
      tr[i].speed_mps = i == 0 ? v0 : 1.0;
    }
    CollisionChecker ck;
    CollisionConfig c = cfg;
    c.front_margin_m = front_margin_m;
    ck.Prepare(&pred, EgoShape{4.0, ego_w, 0.0}, c);
    ck.StartFrom(tr[0]);
    EXPECT_DOUBLE_EQ(ck.margin_scale(0), 1.0);  // free at the start
    return ck.Check(tr.data(), 31).collides();
  };
  EXPECT_FALSE(collides(0.0, kPi));
  EXPECT_FALSE(collides(1.0, kPi));
  EXPECT_TRUE(collides(cfg.lateral_floor_speed_mps, kPi));
  EXPECT_TRUE(collides(10.0, kPi));
  EXPECT_TRUE(collides(0.0, 0.0, 0.0));  // not met: the floor applies standing too
}

// A bicycle already touching the ego (its box overlaps the ego's bare box at
// the start) cannot be avoided by any candidate: holding still or driving
// away from it is admissible, driving on into it is not.
TEST(CollisionChecker, AContactAtTheStartMayBeHeldOrLeftButNotPressed) {
  const RoadMap map;
  const CollisionConfig cfg;
  std::vector<dynamics::KinematicState> hold(31), forward(31);
  for (int i = 0; i <= 30; ++i) {
    forward[i].x_m = 2.0 * 0.1 * i;
    forward[i].speed_mps = 2.0;
  }
  auto hits = [&](const Vec2& bike_centre, const std::vector<dynamics::KinematicState>& tr) {
    std::vector<Neighbor> nbs(1);
    nbs[0].id = "bike";
    nbs[0].type = NeighborType::kCyclist;
    nbs[0].box = OrientedBox{bike_centre, 0.0, 1.6, 0.65};
    NeighborPrediction pred;
    pred.Predict(map, nbs, 0.1, 30);
    CollisionChecker ck;
    ck.Prepare(&pred, EgoShape{4.6, 1.9, 0.0}, cfg);
    ck.StartFrom(tr[0]);
    EXPECT_DOUBLE_EQ(ck.margin_scale(0), 0.0);  // touching even without margins
    return ck.Check(tr.data(), 31).collides();
  };
  const Vec2 rear_right(-2.6, -1.0), front_right(2.6, -1.0);  // ego box [-2.3, 2.3] x [-0.95, 0.95]
  EXPECT_FALSE(hits(rear_right, hold));
  EXPECT_FALSE(hits(rear_right, forward));  // drives away from it
  EXPECT_FALSE(hits(front_right, hold));
  EXPECT_TRUE(hits(front_right, forward));  // drives on into it
}

}  // namespace
}  // namespace autonovi

namespace autonovi {
namespace {

TEST(ControlObstacle, RectangleFastPathEqualsGenericMerge) {
  std::mt19937 rng(777);
  std::uniform_real_distribution<double> ang(-kPi, kPi), len(0.3, 6.0), pt(-8.0, 8.0);
  for (int trial = 0; trial < 5000; ++trial) {
    const double hn = ang(rng), he = ang(rng), ln = len(rng), wn = len(rng), le = len(rng), we = len(rng);
    const ConvexPolygon fast = ControlObstacleShapeCS(std::cos(hn), std::sin(hn), ln, wn, std::cos(he),
                                                      std::sin(he), le, we);
    const ConvexPolygon ref = ControlObstacleShape(hn, ln, wn, he, le, we);
    for (int k = 0; k < 20; ++k) {
      const Vec2 p(pt(rng), pt(rng));
      ASSERT_NEAR(DistanceToPolygon(fast, p), DistanceToPolygon(ref, p), 1e-9);
    }
  }
}

}  // namespace
}  // namespace autonovi

namespace autonovi {
namespace {

// BoxDistance computes the two corner-set distances side by side (one SSE2
// lane each where the target has SSE2); it must equal the scalar composition
// of box_detail::CornerDist2 bit for bit, so that the proximity cost, and
// with it every choice, is the same on every build. Random poses, boxes
// aligned and perpendicular, and offsets of signed zero included.
TEST(BoxPairDistance, EqualsTheScalarCornerDistancesBitForBit) {
  std::mt19937 rng(4242);
  std::uniform_real_distribution<double> ang(-kPi, kPi), len(0.1, 4.0), off(-12.0, 12.0);
  std::uniform_int_distribution<int> kind(0, 5);
  for (int trial = 0; trial < 200000; ++trial) {
    double hn = ang(rng), he = ang(rng), dx = off(rng), dy = off(rng);
    switch (kind(rng)) {
      case 1: he = hn; break;                 // aligned
      case 2: he = hn + 0.5 * kPi; break;     // perpendicular
      case 3: dx = 0.0; break;
      case 4: dy = -0.0; break;
      default: break;
    }
    const BoxPair b{std::cos(hn), std::sin(hn), len(rng), len(rng),
                    std::cos(he), std::sin(he), len(rng), len(rng)};
    const box_detail::PairFrames f(b, dx, dy);
    double ref = 0.0;
    if (!f.Overlap(b)) {
      const double d_e = box_detail::CornerDist2(f.Dx, f.Dy, b.e_half_len * f.C, b.e_half_len * f.S,
                                                 -b.e_half_wid * f.S, b.e_half_wid * f.C,
                                                 b.n_half_len, b.n_half_wid);
      const double d_n = box_detail::CornerDist2(f.Ex, f.Ey, b.n_half_len * f.C, -b.n_half_len * f.S,
                                                 b.n_half_wid * f.S, b.n_half_wid * f.C,
                                                 b.e_half_len, b.e_half_wid);
      ref = std::sqrt(std::min(d_e, d_n));
    }
    const double got = BoxDistance(b, dx, dy);
    ASSERT_EQ(std::memcmp(&got, &ref, sizeof got), 0) << "trial " << trial << ": " << got << " vs " << ref;
  }
}

}  // namespace
}  // namespace autonovi
