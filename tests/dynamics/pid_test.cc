// PID controllers (paper, "Control Input"): closed-form checks of the control
// law and anti-windup, then step responses of the physics ego for all three
// vehicles.
//
// Stated bounds (mu = 1.0, checked-in profiles):
//  * speed step 0 -> 15 m/s: overshoot <= 0.15 m/s (1 %), settles within
//    +-0.3 m/s in <= 8 s; step 15 -> 5 m/s: undershoot <= 0.15 m/s, settles in <= 4 s;
//  * steering step 0 -> 0.15 rad at 8 m/s: overshoot <= 5 %, settles within
//    +-2 % in <= 0.15 / steer_rate_max + 0.5 s.
#include "dynamics/pid.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "dynamics/physics_model.h"

namespace autonovi::dynamics {
namespace {

const std::string kProfileDir = std::string(AUTONOVI_DATA_DIR) + "/dynamics/profiles";

TEST(Pid, ProportionalIntegralDerivativeClosedForm) {
  PidGains g;
  g.kp = 2.0;
  g.ki = 0.5;
  g.kd = 0.1;
  g.out_min = -100;
  g.out_max = 100;
  const Pid pid(g);
  PidState s;
  // First call: no derivative yet, integral updated after the output.
  EXPECT_DOUBLE_EQ(pid.Update(1.0, 0.0, 0.1, 0.0, s), 2.0);
  EXPECT_DOUBLE_EQ(s.integral, 0.1);
  // Second: e = 0.5, I = 0.1, d(-y)/dt = -0.5 / 0.1 = -5.
  EXPECT_DOUBLE_EQ(pid.Update(1.0, 0.5, 0.1, 0.25, s), 0.25 + 1.0 + 0.05 - 0.5);
  EXPECT_DOUBLE_EQ(s.integral, 0.15);
}

TEST(Pid, ClampsAndDoesNotWindUpWhileSaturated) {
  PidGains g;
  g.kp = 1.0;
  g.ki = 1.0;
  g.out_min = -1.0;
  g.out_max = 1.0;
  const Pid pid(g);
  PidState s;
  for (int i = 0; i < 100; ++i) EXPECT_DOUBLE_EQ(pid.Update(10.0, 0.0, 0.1, 0.0, s), 1.0);
  EXPECT_DOUBLE_EQ(s.integral, 0.0);  // frozen: the output was saturated upwards
  // Error reverses: the output leaves saturation at once (no stored windup).
  EXPECT_DOUBLE_EQ(pid.Update(0.0, 0.5, 0.1, 0.0, s), -0.5);
  g.integral_band = 0.2;
  g.integral_limit = 0.05;
  const Pid banded(g);
  PidState b;
  banded.Update(1.0, 0.0, 0.1, 0.0, b);
  EXPECT_DOUBLE_EQ(b.integral, 0.0);  // outside the band
  for (int i = 0; i < 50; ++i) banded.Update(1.0, 0.9, 0.1, 0.0, b);
  EXPECT_DOUBLE_EQ(b.integral, 0.05);  // clamped
}

// A target within the integral band of 0 is a stop: the drive-side integral
// learnt cruising is dropped (it would hold the car against the brake); a
// cruising target keeps it.
TEST(SpeedControllerTest, ANearStopTargetDropsTheDriveSideIntegral) {
  const VehicleParams& vp = VehicleByName("hatchback");
  const DynamicsProfile prof = ProfileFor("hatchback", 1.0, kProfileDir);
  PhysicsModel m(vp, 1.0);
  m.Reset(KinematicState{0, 0, 0, 15.0, 0});
  const SpeedController speed(vp, prof);
  PidState st;
  for (int i = 0; i < 600; ++i) m.Step(speed.Update(15.0, m.speed_mps(), 0.05, st), 0.0, 0.05);
  ASSERT_GT(st.integral, 0.0);  // learnt against drag and rolling resistance
  PidState cruise = st;
  speed.Update(15.0, 14.9, 0.05, cruise);
  EXPECT_GT(cruise.integral, st.integral);
  PidState fresh = st;
  fresh.integral = 0.0;
  const double u_fresh = speed.Update(0.01, 1.0, 0.05, fresh);
  const double u = speed.Update(0.01, 1.0, 0.05, st);
  EXPECT_DOUBLE_EQ(u, u_fresh);
  EXPECT_LT(u, 0.0);  // brakes
}

struct StepMetrics {
  double overshoot = 0.0;      // beyond the target, in the direction of the step
  double settling_s = 0.0;     // last time outside the band
};

StepMetrics SpeedStep(const std::string& vehicle, double v0, double v1, double band, double T) {
  const VehicleParams& vp = VehicleByName(vehicle);
  const DynamicsProfile prof = ProfileFor(vehicle, 1.0, kProfileDir);
  PhysicsModel m(vp, 1.0);
  m.Reset(KinematicState{0, 0, 0, v0, 0});
  const SpeedController speed(vp, prof);
  PidState st;
  const double dt = 0.05;
  StepMetrics r;
  const double dir = v1 > v0 ? 1.0 : -1.0;
  for (int i = 0; i * dt < T; ++i) {
    const double u = speed.Update(v1, m.speed_mps(), dt, st);
    m.Step(u, 0.0, dt);
    const double e = m.speed_mps() - v1;
    r.overshoot = std::max(r.overshoot, dir * e);
    if (std::fabs(e) > band) r.settling_s = (i + 1) * dt;
    EXPECT_FALSE(std::isnan(m.speed_mps()));
  }
  return r;
}

class StepResponse : public ::testing::TestWithParam<std::string> {};

TEST_P(StepResponse, SpeedReachesTargetWithBoundedOvershootAndSettling) {
  const auto up = SpeedStep(GetParam(), 0.0, 15.0, 0.3, 20.0);
  std::printf("%s speed 0->15: overshoot %.3f m/s, settling %.2f s\n", GetParam().c_str(),
              up.overshoot, up.settling_s);
  EXPECT_LE(up.overshoot, 0.15);
  EXPECT_LE(up.settling_s, 8.0);
  const auto down = SpeedStep(GetParam(), 15.0, 5.0, 0.3, 12.0);
  std::printf("%s speed 15->5: undershoot %.3f m/s, settling %.2f s\n", GetParam().c_str(),
              down.overshoot, down.settling_s);
  EXPECT_LE(down.overshoot, 0.15);
  EXPECT_LE(down.settling_s, 4.0);
}

// The ride envelope (kRideAccelMps2): speeding up from rest or from a cruise,
// the physics ego's acceleration under the speed loop never exceeds nuPlan's
// comfort bound of 2.40 m/s^2 (raw, before any smoothing), and it does use
// the envelope (mean acceleration over the ramp at least 85 % of it).
// Without it the same step goes beyond the bound.
TEST_P(StepResponse, SpeedingUpStaysWithinTheComfortBound) {
  const VehicleParams& vp = VehicleByName(GetParam());
  DynamicsProfile prof = ProfileFor(GetParam(), 1.0, kProfileDir);
  {
    const SpeedController full(vp, prof);
    PhysicsModel m(vp, 1.0);
    PidState st;
    double a_max = 0.0;
    for (int i = 0; i < 40; ++i) {
      m.Step(full.Update(20.0, m.speed_mps(), 0.05, st), 0.0, 0.05);
      a_max = std::max(a_max, m.state().ax_mps2);
    }
    EXPECT_GT(a_max, 2.40) << "the whole throttle envelope";
  }
  prof.drive_accel_max_mps2 = kRideAccelMps2;
  const SpeedController speed(vp, prof);
  for (const double v0 : {0.0, 10.0}) {
    PhysicsModel m(vp, 1.0);
    m.Reset(KinematicState{0, 0, 0, v0, 0});
    PidState st;
    const double dt = 0.05, v1 = 20.0;
    double a_max = 0.0, t_ramp = -1.0;
    for (int i = 0; i * dt < 15.0; ++i) {
      m.Step(speed.Update(v1, m.speed_mps(), dt, st), 0.0, dt);
      a_max = std::max(a_max, m.state().ax_mps2);
      if (t_ramp < 0.0 && m.speed_mps() >= v1 - 0.5) t_ramp = (i + 1) * dt;
    }
    std::printf("%s speed %.0f->%.0f: max accel %.3f m/s^2, %.2f s to within 0.5 m/s\n",
                GetParam().c_str(), v0, v1, a_max, t_ramp);
    EXPECT_LE(a_max, 2.40);
    ASSERT_GT(t_ramp, 0.0);
    EXPECT_GE((v1 - 0.5 - v0) / t_ramp, 0.85 * kRideAccelMps2);
  }
}

// The ride envelope's braking (kRideDecelMps2): with the plan's bound passed
// to the speed loop, slowing from 20 to 0 m/s stays within nuPlan's -4.05
// m/s^2 (raw) except in the last 0.5 m/s, where the hold-still brake takes
// over, and uses the envelope (mean deceleration down to 1 m/s at least
// 85 % of it); without the bound the same step brakes harder than the
// comfort bound.
TEST_P(StepResponse, RideBrakingStaysWithinTheComfortBound) {
  const VehicleParams& vp = VehicleByName(GetParam());
  const DynamicsProfile prof = ProfileFor(GetParam(), 1.0, kProfileDir);
  const SpeedController speed(vp, prof);
  for (const bool ride : {true, false}) {
    PhysicsModel m(vp, 1.0);
    m.Reset(KinematicState{0, 0, 0, 20.0, 0});
    PidState st;
    const double dt = 0.05, bound = ride ? kRideDecelMps2 : std::numeric_limits<double>::infinity();
    double a_min = 0.0, t_slow = -1.0;
    for (int i = 0; i * dt < 10.0; ++i) {
      m.Step(speed.Update(0.0, m.speed_mps(), dt, st, 0.0, bound), 0.0, dt);
      if (m.speed_mps() > 0.5) a_min = std::min(a_min, m.state().ax_mps2);
      if (t_slow < 0.0 && m.speed_mps() <= 1.0) t_slow = (i + 1) * dt;
    }
    std::printf("%s brake 20->0 (%s): min accel %.3f m/s^2, %.2f s to 1 m/s\n", GetParam().c_str(),
                ride ? "ride" : "full", a_min, t_slow);
    ASSERT_GT(t_slow, 0.0);
    if (ride) {
      EXPECT_GE(a_min, -4.05);
      EXPECT_GE(19.0 / t_slow, 0.85 * kRideDecelMps2);
    } else {
      EXPECT_LT(a_min, -4.05);
    }
  }
}

TEST_P(StepResponse, SteeringReachesTargetWithBoundedOvershootAndSettling) {
  const VehicleParams& vp = VehicleByName(GetParam());
  PhysicsModel m(vp, 1.0);
  m.Reset(KinematicState{0, 0, 0, 8.0, 0});
  const DynamicsProfile prof = ProfileFor(GetParam(), 1.0, kProfileDir);
  const SpeedController speed(vp, prof);
  const SteeringController steer(vp);
  PidState ss, sp;
  const double target = 0.15, dt = 0.02;
  double overshoot = 0.0, settling = 0.0;
  for (int i = 0; i * dt < 4.0; ++i) {
    const double ut = speed.Update(8.0, m.speed_mps(), dt, sp);
    const double up = steer.Update(target, m.state().steer_rad, dt, ss);
    m.Step(ut, up, dt);
    const double e = m.state().steer_rad - target;
    overshoot = std::max(overshoot, e);
    if (std::fabs(e) > 0.02 * target) settling = (i + 1) * dt;
  }
  const double bound = target / vp.steer_rate_max_radps + 0.5;
  std::printf("%s steer 0->0.15: overshoot %.4f rad, settling %.2f s (bound %.2f)\n",
              GetParam().c_str(), overshoot, settling, bound);
  EXPECT_LE(overshoot, 0.05 * target);
  EXPECT_LE(settling, bound);
}

INSTANTIATE_TEST_SUITE_P(AllVehicles, StepResponse,
                         ::testing::Values("hatchback", "sports", "suv"));

}  // namespace
}  // namespace autonovi::dynamics
