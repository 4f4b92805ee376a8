// Closed-form tests of dynamics/profile.{h,cc}: piecewise evaluation, A, Phi,
// eq. latslip / latslip_steering, S, q (Evolve, EvolveToward), file round trip,
// mu interpolation.
#include "dynamics/profile.h"

#include <cmath>
#include <fstream>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace autonovi::dynamics {
namespace {

const std::string kProfileDir = std::string(AUTONOVI_DATA_DIR) + "/dynamics/profiles";

DynamicsProfile ConstantProfile() {
  DynamicsProfile p;
  p.vehicle = "test";
  p.mu = 0.8;
  p.wheelbase_m = 2.5;
  p.max_steer_rad = 0.6;
  p.max_speed_mps = 40.0;
  p.max_accel = {{0.0, 40.0}, {{{3.0, 0.0, 0.0}}}};
  p.max_brake = {{0.0, 40.0}, {{{8.0, 0.0, 0.0}}}};
  p.steer_rate = {{0.0, 0.6}, {{{0.5, 0.0, 0.0}}}};
  return p;
}

TEST(PiecewiseQuadratic, EvaluatesEachPieceAboutItsLeftBreak) {
  PiecewiseQuadratic f{{0.0, 1.0, 3.0}, {{{1.0, 2.0, 3.0}}, {{6.0, -1.0, 0.5}}}};
  EXPECT_DOUBLE_EQ(f.Eval(0.5), 1.0 + 2.0 * 0.5 + 3.0 * 0.25);
  EXPECT_DOUBLE_EQ(f.Eval(2.0), 6.0 - 1.0 + 0.5);
  EXPECT_DOUBLE_EQ(f.Eval(-1.0), 1.0 - 2.0 + 3.0);           // first piece extrapolated
  EXPECT_DOUBLE_EQ(f.Eval(5.0), 6.0 - 4.0 + 0.5 * 16.0);      // last piece extrapolated
}

TEST(Profile, AAndPhiScaleTheEnvelopes) {
  const auto p = ConstantProfile();
  EXPECT_DOUBLE_EQ(p.A(10.0, 0.5), 1.5);
  EXPECT_DOUBLE_EQ(p.A(10.0, -1.0), -8.0);
  EXPECT_DOUBLE_EQ(p.A(10.0, 7.0), 3.0);  // clamped to u_t = 1
  EXPECT_DOUBLE_EQ(p.A(10.0, std::nan("")), 0.0);
  EXPECT_DOUBLE_EQ(p.Phi(0.1, -0.5), -0.25);
}

TEST(Profile, LatslipEquations) {
  auto p = ConstantProfile();
  p.lateral_grip = 1.0;
  const double r = 50.0;
  EXPECT_NEAR(p.MaxSpeedForRadius(r), std::sqrt(0.8 * r * kGravityMps2), 1e-12);
  EXPECT_NEAR(p.MaxSteerForSpeed(20.0), std::atan(2.5 * 0.8 * kGravityMps2 / 400.0), 1e-12);
  EXPECT_DOUBLE_EQ(p.MaxSteerForSpeed(0.0), 0.6);
  p.lateral_grip = 0.5;
  EXPECT_NEAR(p.MaxSpeedForRadius(r), std::sqrt(0.4 * r * kGravityMps2), 1e-12);
  // Holding the max steer at that speed gives exactly the lateral limit.
  const double v = 15.0;
  EXPECT_NEAR(KinematicLateralAccel(v, p.MaxSteerForSpeed(v), p.wheelbase_m),
              p.LateralAccelLimit(), 1e-9);
}

TEST(Profile, FeasibleChecksLateralLimitAndEnvelope) {
  const auto p = ConstantProfile();
  KinematicState x;
  x.speed_mps = 15.0;
  const double phi_lim = p.MaxSteerForSpeed(15.0);
  EXPECT_TRUE(p.Feasible(x, 15.0, 0.95 * phi_lim, 2.0));
  EXPECT_FALSE(p.Feasible(x, 15.0, 1.05 * phi_lim, 2.0));
  EXPECT_TRUE(p.Feasible(x, 20.0, 0.0, 2.0));    // needs 2.5 m/s^2 <= 3
  EXPECT_FALSE(p.Feasible(x, 25.0, 0.0, 2.0));   // needs 5 m/s^2 > 3
  EXPECT_TRUE(p.Feasible(x, 0.0, 0.0, 2.0));     // needs 7.5 <= 8
  EXPECT_FALSE(p.Feasible(x, 0.0, 0.0, 1.5));    // needs 10 > 8
  EXPECT_FALSE(p.Feasible(x, 45.0, 0.0, 100.0)); // above v_max
  EXPECT_FALSE(p.Feasible(x, 10.0, 0.7, 10.0));  // beyond phi_max
  // Turning in before slowing down: target is fine at 5 m/s, the transition is not.
  const double phi_slow = 0.9 * p.MaxSteerForSpeed(5.0);
  EXPECT_TRUE(p.Feasible(KinematicState{0, 0, 0, 5.0, 0.0}, 5.0, phi_slow, 2.0));
  EXPECT_FALSE(p.Feasible(x, 5.0, phi_slow, 2.0));
}

// S as its definition reads: the 8 states EvolveToward reaches over the horizon
// must stay within the lateral limit (besides the envelope checks). Feasible
// evolves speed and steering alone; the verdicts must agree.
bool FeasibleByEvolveToward(const DynamicsProfile& p, const KinematicState& x, double v1,
                            double phi1, double horizon_s) {
  const double a_lat = p.LateralAccelLimit();
  if (v1 < 0.0 || v1 > p.max_speed_mps + 1e-9 || std::fabs(phi1) > p.max_steer_rad + 1e-9) return false;
  if (KinematicLateralAccel(v1, phi1, p.wheelbase_m) > a_lat + 1e-9) return false;
  const double a_need = (v1 - x.speed_mps) / horizon_s, v_mid = 0.5 * (v1 + x.speed_mps);
  if (a_need > p.A(v_mid, 1.0) + 1e-9 || a_need < p.A(v_mid, -1.0) - 1e-9) return false;
  const double dphi = phi1 - x.steer_rad;
  if (std::fabs(dphi) / horizon_s > std::fabs(p.Phi(x.steer_rad, dphi >= 0.0 ? 1.0 : -1.0)) + 1e-9)
    return false;
  KinematicState s = x;
  for (int i = 0; i < 8; ++i) {
    s = EvolveToward(s, v1, phi1, horizon_s / 8, p);
    if (KinematicLateralAccel(s.speed_mps, s.steer_rad, p.wheelbase_m) > a_lat + 1e-9) return false;
  }
  return true;
}

TEST(Profile, FeasibleAgreesWithEvolveTowardStates) {
  const DynamicsProfile p =
      ProfileFor("hatchback", 1.0, std::string(AUTONOVI_DATA_DIR) + "/dynamics/profiles");
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> v(0.0, 40.0), phi(-0.6, 0.6), u(0.0, 1.0);
  int yes = 0, no = 0;
  for (int k = 0; k < 20000; ++k) {
    const KinematicState x{u(rng), u(rng), u(rng), v(rng), phi(rng)};
    const double v1 = v(rng), p1 = phi(rng) * (u(rng) < 0.5 ? 0.1 : 1.0), h = 0.5 + 3.0 * u(rng);
    const bool f = p.Feasible(x, v1, p1, h);
    ASSERT_EQ(f, FeasibleByEvolveToward(p, x, v1, p1, h)) << "case " << k;
    (f ? yes : no) += 1;
  }
  EXPECT_GT(yes, 1000);  // both verdicts are exercised
  EXPECT_GT(no, 1000);
}

TEST(Profile, SeparableFeasibilityEqualsFeasible) {
  const DynamicsProfile p =
      ProfileFor("suv", 0.7, std::string(AUTONOVI_DATA_DIR) + "/dynamics/profiles");
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> v(0.0, 40.0), phi(-0.6, 0.6), u(0.0, 1.0);
  SeparableFeasibility sf;
  int yes = 0, no = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const KinematicState x{0.0, 0.0, 0.0, v(rng), phi(rng) * 0.3};
    const double h = trial % 50 == 0 ? 0.0 : 0.5 + 3.0 * u(rng);
    sf.Reset(&p, x, h);
    // A grid (shared speeds and steerings, as the sampler makes) plus strays.
    std::vector<double> vs, ps;
    for (int k = 0; k < 8; ++k) vs.push_back(v(rng));
    for (int k = 0; k < 10; ++k) ps.push_back(phi(rng) * (k % 2 ? 0.1 : 1.0));
    vs.push_back(-1.0);
    ps.push_back(1.5);
    for (double a : vs) {
      for (double b : ps) {
        const bool f = sf.Feasible(a, b);
        ASSERT_EQ(f, p.Feasible(x, a, b, h)) << "trial " << trial << " v " << a << " phi " << b;
        (f ? yes : no) += 1;
      }
    }
  }
  EXPECT_GT(yes, 1000);
  EXPECT_GT(no, 1000);
}

TEST(Profile, EvolveMatchesClosedFormCircle) {
  auto p = ConstantProfile();
  KinematicState x{0.0, 0.0, 0.0, 10.0, 0.2};
  const double w = 10.0 * std::tan(0.2) / 2.5, R = 10.0 / w;
  const double T = 3.0;
  for (int i = 0; i < 300; ++i) x = Evolve(x, 0.0, 0.0, T / 300, p);
  EXPECT_NEAR(x.heading_rad, w * T, 1e-12);
  EXPECT_NEAR(x.x_m, R * std::sin(w * T), 1e-3);
  EXPECT_NEAR(x.y_m, R * (1.0 - std::cos(w * T)), 1e-3);
  EXPECT_DOUBLE_EQ(x.speed_mps, 10.0);
}

TEST(Profile, EvolveTowardSaturatesThenSettles) {
  const auto p = ConstantProfile();
  KinematicState x{0.0, 0.0, 0.0, 10.0, 0.0};
  x = EvolveToward(x, 20.0, 0.3, 1.0, p);
  EXPECT_NEAR(x.speed_mps, 13.0, 1e-12);  // 3 m/s^2 for 1 s
  EXPECT_NEAR(x.steer_rad, 0.3, 1e-12);   // 0.5 rad/s is enough
  DynamicsProfile ride = p;  // the ride envelope: min(A = 3, kRideAccelMps2)
  ride.drive_accel_max_mps2 = kRideAccelMps2;
  EXPECT_NEAR(EvolveToward(KinematicState{0.0, 0.0, 0.0, 10.0, 0.0}, 20.0, 0.0, 1.0, ride).speed_mps,
              10.0 + kRideAccelMps2, 1e-12);
  for (int i = 0; i < 10; ++i) x = EvolveToward(x, 20.0, 0.3, 1.0, p);
  EXPECT_NEAR(x.speed_mps, 20.0, 1e-12);
  x = EvolveToward(x, 0.0, 0.0, 0.1, p);
  EXPECT_NEAR(x.speed_mps, 19.2, 1e-12);
  for (int i = 0; i < 100; ++i) x = EvolveToward(x, 0.0, 0.0, 0.1, p);
  EXPECT_EQ(x.speed_mps, 0.0);  // never backwards
}

// EvolveToward's cost per call is measured by bench_planner
// (BM_EvolveToward), not by a timed unit test.

TEST(Profile, FileRoundTripAndErrors) {
  auto p = ConstantProfile();
  p.lateral_grip = 0.77;
  const std::string path = ::testing::TempDir() + "/profile_rt.txt";
  SaveProfile(p, path);
  const auto q = LoadProfile(path);
  EXPECT_EQ(q.vehicle, "test");
  EXPECT_DOUBLE_EQ(q.lateral_grip, 0.77);
  EXPECT_EQ(q.max_brake.coeffs.size(), 1u);
  EXPECT_DOUBLE_EQ(q.max_brake.Eval(3.0), 8.0);
  {
    std::ofstream f(path);
    f << "format autonovi-profile 1\nvehicle x\nmu abc\n";
  }
  try {
    LoadProfile(path);
    FAIL() << "expected a parse error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path + ":3"), std::string::npos) << e.what();
  }
  EXPECT_THROW(LoadProfile(path + ".missing"), std::runtime_error);
}

TEST(Profile, CheckedInProfilesLoadAndInterpolateAcrossMu) {
  for (const char* v : {"hatchback", "sports", "suv"}) {
    const auto lo = ProfileFor(v, 0.3, kProfileDir);
    const auto mid = ProfileFor(v, 0.7, kProfileDir);
    const auto hi = ProfileFor(v, 1.0, kProfileDir);
    EXPECT_EQ(lo.vehicle, v);
    EXPECT_LT(lo.MaxSpeedForRadius(40.0), hi.MaxSpeedForRadius(40.0));
    const auto m = ProfileFor(v, 0.85, kProfileDir);
    EXPECT_DOUBLE_EQ(m.mu, 0.85);
    const double w = 0.5;
    for (double s : {0.0, 7.0, 19.0, 33.0}) {
      EXPECT_NEAR(m.max_brake.Eval(s), (1 - w) * mid.max_brake.Eval(s) + w * hi.max_brake.Eval(s),
                  1e-9);
      EXPECT_NEAR(m.max_accel.Eval(s), (1 - w) * mid.max_accel.Eval(s) + w * hi.max_accel.Eval(s),
                  1e-9);
    }
    EXPECT_NEAR(m.LateralAccelLimit(), 0.5 * (mid.LateralAccelLimit() + hi.LateralAccelLimit()),
                1e-9);
  }
  EXPECT_THROW(ProfileFor("truck", 0.7, kProfileDir), std::invalid_argument);
  EXPECT_THROW(ProfileFor("suv", 0.1, kProfileDir), std::invalid_argument);
}

}  // namespace
}  // namespace autonovi::dynamics
