// The two PID controllers of the paper's section "Control Input": one drives
// the speed to the target v', the other the steering angle to phi'. The
// controllers are const; their integral and derivative memory lives in an
// explicit PidState passed in and out (as Drake keeps it in a Context).
#pragma once

#include <limits>
#include <string>

#include "dynamics/profile.h"
#include "dynamics/vehicle_params.h"

namespace autonovi::dynamics {

struct PidGains {
  double kp = 1.0;
  double ki = 0.0;
  double kd = 0.0;
  double out_min = -1.0;
  double out_max = 1.0;
  double integral_limit = 1e9;  // |integral of error| clamp (anti-windup)
  double integral_band = 0.0;   // integrate only while |error| <= band (0 = always)
};

struct PidState {
  double integral = 0.0;        // integral of the error (error units x s)
  double prev_measurement = 0.0;
  bool has_prev = false;
};

// u = kp e + ki I + kd d(-y)/dt + feedforward, clamped to [out_min, out_max].
// Derivative on the measurement (no kick on target steps). Anti-windup: the
// integral is clamped, only accumulates inside the band, and is frozen while
// the output is saturated in the direction the error would push it.
class Pid {
 public:
  explicit Pid(const PidGains& gains) : g_(gains) {}
  double Update(double target, double measured, double dt_s, double feedforward,
                PidState& state) const;
  const PidGains& gains() const { return g_; }

 private:
  PidGains g_;
};

// Per-vehicle gains.
struct ControlGains {
  PidGains speed;  // error m/s -> commanded acceleration m/s^2
  PidGains steer;  // error rad -> steering command offset rad
};
ControlGains GainsFor(const std::string& vehicle);

// Speed loop: the PID outputs a desired acceleration, which is turned into the
// pedal u_t through the vehicle's force model (drive force min(F, P/v) or brake
// force, plus drag and rolling-resistance feed-forward), then clamped to the
// profile's traction-safe pedal range [-brake_pedal_max, throttle_pedal_max].
class SpeedController {
 public:
  SpeedController(const VehicleParams& params, const DynamicsProfile& profile);
  SpeedController(const VehicleParams& params, const DynamicsProfile& profile,
                  const PidGains& gains);
  // Throttle/brake u_t for the physics model. A target within the integral
  // band of 0 is a stop: a positive integral (the drive-side residual learnt
  // cruising against drag) is dropped, as it only holds the car against the
  // brake (it held +1.1 m/s^2 and let a car coast into a standing one at
  // 0.4 m/s; pid_test ANearStopTargetDropsTheDriveSideIntegral).
  // accel_mps2 is the planned
  // acceleration at the target (feed-forward into a_des): a P loop alone
  // tracks a speed ramp of slope a with a lag of a / kp (1.25 m/s for a
  // 2.5 m/s^2 stop at kp = 2), which a planned stop cannot afford.
  // max_decel_mps2 bounds the braking the loop demands (the plan's envelope:
  // DynamicsProfile::ride_decel_mps2 in normal driving, +inf for the vehicle's
  // whole envelope).
  double Update(double target_speed_mps, double speed_mps, double dt_s, PidState& state,
                double accel_mps2 = 0.0,
                double max_decel_mps2 = std::numeric_limits<double>::infinity()) const;

 private:
  VehicleParams p_;
  double throttle_max_, brake_max_;
  Pid pid_;
};

// Steering loop: u_phi = (phi' + PID(phi', phi)) / phi_max, clamped to [-1, 1]
// (u_phi is the position command of the steering actuator).
class SteeringController {
 public:
  SteeringController(const VehicleParams& params);
  SteeringController(const VehicleParams& params, const PidGains& gains);
  double Update(double target_steer_rad, double steer_rad, double dt_s, PidState& state) const;

 private:
  double max_steer_rad_;
  Pid pid_;
};

}  // namespace autonovi::dynamics
