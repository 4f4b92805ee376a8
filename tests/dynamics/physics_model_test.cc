// Property tests of the ground-truth physics (dynamics/physics_model.h) and its
// agreement with the planner's kinematic model q where the tires are linear.
//
// Stated tolerances: with |a_y| ~ 1 m/s^2 at 10 m/s for 3 s the kinematic
// rollout (Evolve) stays within 0.5 m and 0.03 rad of the physics; with the
// front tires saturated (0.35 rad of steering at 15 m/s) they differ by > 3 m.
#include "dynamics/physics_model.h"

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "dynamics/pid.h"

namespace autonovi::dynamics {
namespace {

const std::string kProfileDir = std::string(AUTONOVI_DATA_DIR) + "/dynamics/profiles";

bool Finite(const PhysicsState& s) {
  return std::isfinite(s.x_m) && std::isfinite(s.y_m) && std::isfinite(s.heading_rad) &&
         std::isfinite(s.vx_mps) && std::isfinite(s.vy_mps) && std::isfinite(s.yaw_rate_radps);
}

TEST(PhysicsModel, StandstillIsRobust) {
  for (const auto& name : VehicleNames()) {
    PhysicsModel m(VehicleByName(name), 0.3);
    m.Reset(KinematicState{});
    for (int i = 0; i < 100; ++i) m.Step(-1.0, (i % 2) ? 1.0 : -1.0, 0.05);
    EXPECT_TRUE(Finite(m.state()));
    EXPECT_NEAR(m.state().x_m, 0.0, 1e-9) << name << ": braked car must not creep";
    EXPECT_EQ(m.state().vx_mps, 0.0);
    for (int i = 0; i < 100; ++i) m.Step(1.0, 1.0, 0.05);  // full throttle, full lock, ice
    EXPECT_TRUE(Finite(m.state()));
    for (int i = 0; i < 200; ++i) m.Step(-1.0, 0.0, 0.05);
    EXPECT_TRUE(Finite(m.state()));
    EXPECT_GE(m.state().vx_mps, 0.0);
    EXPECT_LT(m.speed_mps(), 0.05) << name;
  }
}

TEST(PhysicsModel, FixedSubstepsIndependentOfCallerStep) {
  auto run = [](double dt) {
    PhysicsModel m(Suv(), 0.7);
    m.Reset(KinematicState{0, 0, 0, 10.0, 0});
    const int n = static_cast<int>(std::lround(2.0 / dt));
    for (int i = 0; i < n; ++i) m.Step(0.4, 0.1, dt);
    return m.state();
  };
  const PhysicsState a = run(0.1), b = run(0.01), c = run(0.02);
  EXPECT_NEAR(a.x_m, b.x_m, 1e-9);
  EXPECT_NEAR(a.y_m, c.y_m, 1e-9);
  EXPECT_NEAR(a.vx_mps, c.vx_mps, 1e-9);
  EXPECT_NEAR(a.time_s, 2.0, 1e-9);
  EXPECT_THROW(PhysicsModel(Suv(), 0.7).Step(std::nan(""), 0.0, 0.1), std::invalid_argument);
  EXPECT_THROW(PhysicsModel(Suv(), 0.0), std::invalid_argument);
}

TEST(PhysicsModel, SkidsBeyondGripAndNotBelow) {
  for (const auto& name : VehicleNames()) {
    PhysicsModel gentle(VehicleByName(name), 1.0), hard(VehicleByName(name), 1.0);
    gentle.Reset(KinematicState{0, 0, 0, 20.0, 0});
    hard.Reset(KinematicState{0, 0, 0, 20.0, 0});
    bool gentle_skid = false, hard_skid = false;
    for (int i = 0; i < 60; ++i) {
      gentle_skid |= gentle.Step(0.1, 0.03, 0.05).skidded;
      hard_skid |= hard.Step(0.1, 0.6, 0.05).skidded;
    }
    EXPECT_FALSE(gentle_skid) << name;
    EXPECT_TRUE(hard_skid) << name;
    // Past the peak the lateral acceleration is bounded by the road's grip.
    EXPECT_LT(std::fabs(hard.state().ay_mps2), 1.0 * 1.1 * kGravityMps2 + 0.5) << name;
  }
}

double TimeTo(const VehicleParams& vp, double v) {
  PhysicsModel m(vp, 1.0);
  m.Reset(KinematicState{});
  for (int i = 0; i < 4000; ++i) {
    m.Step(1.0, 0.0, 0.01);
    if (m.speed_mps() >= v) return m.state().time_s;
  }
  return 1e9;
}

double StoppingDistance(const std::string& name, double v0) {
  const DynamicsProfile prof = ProfileFor(name, 1.0, kProfileDir);
  PhysicsModel m(VehicleByName(name), 1.0);
  m.Reset(KinematicState{0, 0, 0, v0, 0});
  for (int i = 0; i < 2000 && m.speed_mps() > 0.01; ++i) m.Step(-prof.brake_pedal_max, 0.0, 0.01);
  return m.state().x_m;
}

TEST(PhysicsModel, SportsAcceleratesHardestSuvBrakesWorst) {
  const double hatch = TimeTo(Hatchback(), 27.0), sports = TimeTo(SportsCar(), 27.0),
               suv = TimeTo(Suv(), 27.0);
  EXPECT_LT(sports, hatch);
  EXPECT_LT(sports, suv);
  const double d_h = StoppingDistance("hatchback", 25.0), d_s = StoppingDistance("sports", 25.0),
               d_u = StoppingDistance("suv", 25.0);
  EXPECT_GT(d_u, d_h);
  EXPECT_GT(d_u, d_s);
  // Closed form bound: never shorter than v^2 / (2 mu_peak g).
  EXPECT_GT(d_s, 25.0 * 25.0 / (2.0 * 1.1 * kGravityMps2));
}

TEST(PhysicsModel, BoxCentreIsOffsetAlongHeading) {
  PhysicsModel m(Hatchback(), 1.0);
  m.Reset(KinematicState{10.0, 5.0, 0.5, 0.0, 0.0});
  const double d = Hatchback().box_center_ahead_of_com_m;
  EXPECT_NEAR(m.box_center_x_m(), 10.0 + d * std::cos(0.5), 1e-12);
  EXPECT_NEAR(m.box_center_y_m(), 5.0 + d * std::sin(0.5), 1e-12);
}

// Physics under the PIDs (speed held, constant steering target) against the
// kinematic q with the same speed and steering.
struct Divergence {
  double position_m, heading_rad;
};
Divergence Compare(const std::string& name, double v, double steer, double T) {
  const VehicleParams& vp = VehicleByName(name);
  const DynamicsProfile prof = ProfileFor(name, 1.0, kProfileDir);
  PhysicsModel m(vp, 1.0);
  m.Reset(KinematicState{0, 0, 0, v, steer});
  const SpeedController sc(vp, prof);
  const SteeringController st(vp);
  PidState s1, s2;
  KinematicState k{0, 0, 0, v, steer};
  const double dt = 0.02;
  for (int i = 0; i * dt < T; ++i) {
    m.Step(sc.Update(v, m.speed_mps(), dt, s1), st.Update(steer, m.state().steer_rad, dt, s2), dt);
    k = Evolve(k, 0.0, 0.0, dt, prof);
  }
  return {std::hypot(m.state().x_m - k.x_m, m.state().y_m - k.y_m),
          std::fabs(m.state().heading_rad - k.heading_rad)};
}

TEST(PhysicsModel, KinematicModelAgreesAtLowLateralAccelerationOnly) {
  for (const auto& name : VehicleNames()) {
    const double wb = VehicleByName(name).wheelbase_m;
    const double steer = std::atan(1.0 * wb / 100.0);  // a_y = 1 m/s^2 at 10 m/s
    const Divergence low = Compare(name, 10.0, steer, 3.0);
    EXPECT_LT(low.position_m, 0.5) << name;
    EXPECT_LT(low.heading_rad, 0.03) << name;
    const Divergence sat = Compare(name, 15.0, 0.35, 3.0);
    EXPECT_GT(sat.position_m, 3.0) << name;
  }
}

}  // namespace
}  // namespace autonovi::dynamics
