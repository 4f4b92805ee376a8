#include "dynamics/pid.h"

#include <algorithm>
#include <cmath>

#include "dynamics/physics_model.h"

namespace autonovi::dynamics {
namespace {
double Clamp(double x, double lo, double hi) { return x < lo ? lo : (x > hi ? hi : x); }
}  // namespace

double Pid::Update(double target, double measured, double dt_s, double feedforward,
                   PidState& s) const {
  const double e = target - measured;
  double deriv = 0.0;
  if (s.has_prev && dt_s > 0.0) deriv = -(measured - s.prev_measurement) / dt_s;
  s.prev_measurement = measured;
  s.has_prev = true;
  const bool in_band = g_.integral_band <= 0.0 || std::fabs(e) <= g_.integral_band;
  const double u_unsat = feedforward + g_.kp * e + g_.ki * s.integral + g_.kd * deriv;
  const double u = Clamp(u_unsat, g_.out_min, g_.out_max);
  const bool pushing_sat = (u_unsat > g_.out_max && e > 0.0) || (u_unsat < g_.out_min && e < 0.0);
  if (dt_s > 0.0 && in_band && !pushing_sat)
    s.integral = Clamp(s.integral + e * dt_s, -g_.integral_limit, g_.integral_limit);
  return u;
}

// Speed: a closed-loop time constant near 1/kp (s) with the force-model
// inversion; ki removes the residual of the feed-forward. Steering: the
// actuator already tracks its position command, kp only speeds the last part
// up and ki (inside a 0.05 rad band) removes offsets.
ControlGains GainsFor(const std::string& vehicle) {
  const std::string name = VehicleByName(vehicle).name;
  ControlGains g;
  g.speed.out_min = -12.0;
  g.speed.out_max = 12.0;
  g.speed.integral_limit = 2.0;
  g.speed.integral_band = 0.5;
  g.steer.out_min = -1.2;
  g.steer.out_max = 1.2;
  g.steer.integral_limit = 0.05;
  g.steer.integral_band = 0.05;
  if (name == "hatchback") {
    g.speed.kp = 1.8; g.speed.ki = 0.6;
    g.steer.kp = 0.5; g.steer.ki = 1.0;
  } else if (name == "sports") {
    g.speed.kp = 2.0; g.speed.ki = 0.7;
    g.steer.kp = 0.6; g.steer.ki = 1.2;
  } else {
    g.speed.kp = 1.5; g.speed.ki = 0.5;
    g.steer.kp = 0.4; g.steer.ki = 0.8;
  }
  return g;
}

namespace {
// The speed loop's acceleration demand stays within the closed loop's ride
// envelope (DynamicsProfile::drive_accel_max_mps2), which q models.
PidGains RideGains(PidGains g, const DynamicsProfile& profile) {
  g.out_max = std::min(g.out_max, std::max(0.0, profile.drive_accel_max_mps2));
  return g;
}
}  // namespace

SpeedController::SpeedController(const VehicleParams& params, const DynamicsProfile& profile)
    : SpeedController(params, profile, GainsFor(params.name).speed) {}

SpeedController::SpeedController(const VehicleParams& params, const DynamicsProfile& profile,
                                 const PidGains& gains)
    : p_(params),
      throttle_max_(Clamp(profile.throttle_pedal_max, 0.0, 1.0)),
      brake_max_(Clamp(profile.brake_pedal_max, 0.0, 1.0)),
      pid_(RideGains(gains, profile)) {}

// a_des = a' + PID(v', v); F = m a_des + drag(v) + roll(v);
// u_t = F / min(F_drive, P / v) when F >= 0, F / F_brake otherwise.
double SpeedController::Update(double target, double speed, double dt_s, PidState& st,
                               double accel_mps2, double max_decel_mps2) const {
  const double v = std::max(0.0, speed);
  if (target <= pid_.gains().integral_band && st.integral > 0.0) st.integral = 0.0;
  double a_des = pid_.Update(target, v, dt_s, std::isfinite(accel_mps2) ? accel_mps2 : 0.0, st);
  if (max_decel_mps2 >= 0.0) a_des = std::max(a_des, -max_decel_mps2);
  const double resist = 0.5 * PhysicsConfig{}.air_density_kgpm3 * p_.drag_area_m2 * v * v +
                        p_.rolling_resistance * p_.mass_kg * kGravityMps2 * std::min(1.0, v / 0.1);
  // Holding still: brake rather than fight rolling resistance.
  if (target <= 0.0 && v < 0.3) return -brake_max_;
  const double f = p_.mass_kg * a_des + resist;
  const double drive = std::min(p_.max_drive_force_n, p_.engine_power_w / std::max(v, 1.0));
  double u = f >= 0.0 ? f / drive : f / p_.max_brake_force_n;
  // A stop is commanded: never drive (an integral wound up while accelerating
  // would otherwise hold a creep against the rolling-resistance feed-forward).
  if (target <= 0.0) u = std::min(u, 0.0);
  return Clamp(u, -brake_max_, throttle_max_);
}

SteeringController::SteeringController(const VehicleParams& params)
    : SteeringController(params, GainsFor(params.name).steer) {}

SteeringController::SteeringController(const VehicleParams& params, const PidGains& gains)
    : max_steer_rad_(params.max_steer_rad), pid_(gains) {}

double SteeringController::Update(double target, double steer, double dt_s, PidState& st) const {
  const double t = Clamp(target, -max_steer_rad_, max_steer_rad_);
  const double cmd = t + pid_.Update(t, steer, dt_s, 0.0, st);
  return Clamp(cmd / max_steer_rad_, -1.0, 1.0);
}

}  // namespace autonovi::dynamics
