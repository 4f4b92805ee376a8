// Profiling trials and fits (dynamics/profiling.h) and the feasibility
// function S against the physics it summarises.
//
// Stated bounds: every fit has R^2 >= 0.98; max |error| <= 0.1 m/s^2 for the
// acceleration and braking envelopes and <= 0.01 rad/s for the steering rate.
// Regenerated profiles equal the checked-in files to 1e-6 (functions sampled
// on 50 points, scalars relative).
#include "dynamics/profiling.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "dynamics/physics_model.h"
#include "dynamics/pid.h"

namespace autonovi::dynamics {
namespace {

const std::string kProfileDir = std::string(AUTONOVI_DATA_DIR) + "/dynamics/profiles";

TEST(FitPiecewiseQuadratic, RecoversAContinuousPiecewiseQuadratic) {
  // y = 1 + 2x - x^2 on [0, 2), continuous with y = 1 + 0 (x-2) + 0.5 (x-2)^2 after.
  auto truth = [](double x) { return x < 2.0 ? 1.0 + 2.0 * x - x * x : 1.0 + 0.5 * (x - 2) * (x - 2); };
  std::vector<double> xs, ys;
  for (int i = 0; i <= 200; ++i) {
    xs.push_back(i * 0.025);
    ys.push_back(truth(xs.back()));
  }
  const auto f = FitPiecewiseQuadratic(xs, ys, {0.0, 2.0, 5.0});
  for (double x : {0.0, 0.7, 1.99, 2.0, 3.3, 5.0}) EXPECT_NEAR(f.Eval(x), truth(x), 1e-9);
  const auto r = EvaluateFit("t", f, xs, ys);
  EXPECT_NEAR(r.r2, 1.0, 1e-12);
  EXPECT_THROW(FitPiecewiseQuadratic({0.0}, {1.0}, {0.0, 1.0}), std::invalid_argument);
}

void ExpectSameFunction(const PiecewiseQuadratic& a, const PiecewiseQuadratic& b, double lo,
                        double hi, const std::string& what) {
  for (int i = 0; i <= 50; ++i) {
    const double x = lo + (hi - lo) * i / 50.0;
    EXPECT_NEAR(a.Eval(x), b.Eval(x), 1e-6) << what << " at " << x;
  }
}

// Fits reproduce the trial data, and regenerating gives the checked-in file.
class Regenerate : public ::testing::TestWithParam<std::string> {};

TEST_P(Regenerate, FitsReproduceTrialsAndMatchCheckedInProfiles) {
  for (double mu : ProfileMus()) {
    const ProfilingResult r = RunProfiling(VehicleByName(GetParam()), mu);
    const std::string tag = GetParam() + " mu " + std::to_string(mu);
    for (const FitReport* f : {&r.accel_fit, &r.brake_fit, &r.steer_fit}) {
      EXPECT_GE(f->r2, 0.98) << tag << " " << f->name;
      EXPECT_GT(f->samples, 100) << tag << " " << f->name;
    }
    EXPECT_LE(r.accel_fit.max_abs_error, 0.1) << tag;
    EXPECT_LE(r.brake_fit.max_abs_error, 0.1) << tag;
    EXPECT_LE(r.steer_fit.max_abs_error, 0.01) << tag;
    const DynamicsProfile& p = r.profile;
    const DynamicsProfile q = LoadProfile(kProfileDir + "/" + ProfileFileName(GetParam(), mu));
    for (auto [a, b] : {std::pair{p.mu, q.mu}, {p.max_speed_mps, q.max_speed_mps},
                        {p.lateral_grip, q.lateral_grip},
                        {p.throttle_pedal_max, q.throttle_pedal_max},
                        {p.brake_pedal_max, q.brake_pedal_max}, {p.wheelbase_m, q.wheelbase_m}})
      EXPECT_NEAR(a, b, 1e-6 * std::max(1.0, std::fabs(b))) << tag;
    ExpectSameFunction(p.max_accel, q.max_accel, 0.0, p.max_speed_mps, tag + " accel");
    ExpectSameFunction(p.max_brake, q.max_brake, 0.0, p.max_speed_mps, tag + " brake");
    ExpectSameFunction(p.steer_rate, q.steer_rate, 0.0, p.max_steer_rad, tag + " steer");
  }
}

// S rejects a steering target that makes the physics skid and accepts one that
// does not (speed held by the speed PID, steering by the steering PID, 4 s).
bool SkidsHolding(const std::string& name, double mu, double v, double steer) {
  const VehicleParams& vp = VehicleByName(name);
  const DynamicsProfile prof = ProfileFor(name, mu, kProfileDir);
  PhysicsModel m(vp, mu);
  m.Reset(KinematicState{0, 0, 0, v, 0});
  const SpeedController sc(vp, prof);
  const SteeringController st(vp);
  PidState s1, s2;
  bool skid = false;
  for (int i = 0; i < 200; ++i)
    skid |= m.Step(sc.Update(v, m.speed_mps(), 0.02, s1),
                   st.Update(steer, m.state().steer_rad, 0.02, s2), 0.02)
                .skidded;
  return skid;
}

TEST_P(Regenerate, FeasibilityRejectsSkidAndAcceptsGrip) {
  for (double mu : ProfileMus()) {
    const DynamicsProfile p = ProfileFor(GetParam(), mu, kProfileDir);
    const double v = mu > 0.5 ? 15.0 : 10.0;
    const KinematicState x{0, 0, 0, v, 0};
    const double ok = 0.9 * p.MaxSteerForSpeed(v), bad = p.MaxSteerForSpeed(v) + 0.3;
    EXPECT_TRUE(p.Feasible(x, v, ok, 2.0)) << GetParam() << " mu " << mu;
    EXPECT_FALSE(SkidsHolding(GetParam(), mu, v, ok)) << GetParam() << " mu " << mu;
    EXPECT_FALSE(p.Feasible(x, v, bad, 2.0)) << GetParam() << " mu " << mu;
    EXPECT_TRUE(SkidsHolding(GetParam(), mu, v, bad)) << GetParam() << " mu " << mu;
  }
}

// Braking from 20 m/s to rest over a horizon: S accepts 0.9 of the fitted
// envelope (the speed PID following that ramp never locks a wheel) and rejects
// 1.5 of it (the brake effort that would deliver it locks the wheels).
TEST_P(Regenerate, FeasibilityRejectsLockUpAndAcceptsEnvelopeBraking) {
  for (double mu : {0.3, 0.7}) {
    const std::string& name = GetParam();
    const DynamicsProfile p = ProfileFor(name, mu, kProfileDir);
    const VehicleParams& vp = VehicleByName(name);
    const double v0 = 20.0, b = p.max_brake.Eval(10.0);
    const KinematicState x{0, 0, 0, v0, 0};
    EXPECT_TRUE(p.Feasible(x, 0.0, 0.0, v0 / (0.9 * b))) << name << " mu " << mu;
    EXPECT_FALSE(p.Feasible(x, 0.0, 0.0, v0 / (1.5 * b))) << name << " mu " << mu;
    // Accepted: follow the 0.9 b ramp with the speed PID.
    PhysicsModel m(vp, mu);
    m.Reset(x);
    const SpeedController sc(vp, p);
    PidState s;
    bool skid = false;
    for (int i = 0; i * 0.02 < v0 / (0.9 * b) + 1.0; ++i) {
      const double target = std::max(0.0, v0 - 0.9 * b * i * 0.02);
      skid |= m.Step(sc.Update(target, m.speed_mps(), 0.02, s), 0.0, 0.02).skidded;
    }
    EXPECT_FALSE(skid) << name << " mu " << mu;
    EXPECT_LT(m.speed_mps(), 1.0) << name << " mu " << mu;
    // Rejected: 1.5 x the lock-up-free brake effort.
    PhysicsModel h(vp, mu);
    h.Reset(x);
    bool locked = false;
    for (int i = 0; i < 100; ++i)
      locked |= h.Step(-std::min(1.0, 1.5 * p.brake_pedal_max), 0.0, 0.02).skidded;
    EXPECT_TRUE(locked) << name << " mu " << mu;
  }
}

INSTANTIATE_TEST_SUITE_P(AllVehicles, Regenerate, ::testing::Values("hatchback", "sports", "suv"));

TEST(SafeSpeed, SuvSlowestAndLowFrictionSlower) {
  for (double radius : {20.0, 60.0, 150.0}) {
    for (double mu : ProfileMus()) {
      const double suv = ProfileFor("suv", mu, kProfileDir).MaxSpeedForRadius(radius);
      EXPECT_LT(suv, ProfileFor("hatchback", mu, kProfileDir).MaxSpeedForRadius(radius));
      EXPECT_LT(suv, ProfileFor("sports", mu, kProfileDir).MaxSpeedForRadius(radius));
    }
    for (const auto& v : VehicleNames())
      EXPECT_LT(ProfileFor(v, 0.3, kProfileDir).MaxSpeedForRadius(radius),
                ProfileFor(v, 1.0, kProfileDir).MaxSpeedForRadius(radius))
          << v;
  }
}

}  // namespace
}  // namespace autonovi::dynamics
