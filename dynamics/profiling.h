// Profiling trials on the physics model and least-squares fits of the
// data-driven profile (paper, section "Data-driven Vehicle Dynamics Model"):
//
//  * throttle trial: from rest, the highest constant throttle with which the
//    run to v_max loses no traction (bisection on the pedal; "loss of
//    traction" = a tire past the peak of its force curve, utilization > 1);
//  * brake trial: from v_max to rest, the highest constant brake effort
//    without lock-up (same criterion);
//  * steering trials at fixed speeds (cruise-controlled): full-effort steering
//    changes lock to lock for Phi, and slow steering ramps that find the
//    largest lateral acceleration held before a tire passes its peak.
// All trials are logged at 60 Hz. A(v, +1), A(v, -1) and Phi(|phi|, 1) are
// C0-continuous piecewise quadratics fitted by linear least squares (Eigen QR).
//
// Lateral limit of S (the SUV note): eq. latslip v = sqrt(mu r g) assumes the
// car can use the whole road mu sideways. The profile instead carries
// mu_lat = mu * lateral_grip with
//   lateral_grip = margin * min(a_y,max, rollover_fraction * g * track / (2 h)) / (mu g),
// a_y,max the smallest peak over the ramp speeds. Tire peak mu and the loss of
// grip from lateral load transfer (tire load sensitivity, larger for a high CoG)
// enter through a_y,max; the static-stability rollover threshold caps it for
// tall vehicles. Deterministic: no randomness, fixed step sizes.
#pragma once

#include <string>
#include <vector>

#include "dynamics/profile.h"
#include "dynamics/vehicle_params.h"

namespace autonovi::dynamics {

struct ProfilingConfig {
  double log_hz = 60.0;
  double trial_timeout_s = 120.0;
  int bisection_iterations = 10;
  double accel_fit_min_speed_mps = 0.5;   // skip the wheel spin-up transient
  double brake_fit_min_speed_mps = 1.0;   // skip the last metre per second (stop)
  double brake_fit_skip_s = 0.3;          // skip the brake/slip build-up at the start
  double throttle_stall_accel_mps2 = 0.05;  // throttle trial ends below this accel (drag limit)
  std::vector<double> steer_trial_speeds_mps = {5.0, 10.0};
  std::vector<double> lateral_trial_speeds_mps = {12.0, 20.0};
  double lateral_ramp_radps = 0.03;       // steering command ramp of the grip trials
  double lateral_margin = 0.95;           // safety factor on the measured lateral peak
  double rollover_fraction = 0.8;         // of the static stability factor g t / (2 h)
};

// One 60 Hz log line.
struct TrialSample {
  double t_s = 0.0;
  double speed_mps = 0.0;
  double accel_mps2 = 0.0;      // body longitudinal acceleration
  double lat_accel_mps2 = 0.0;  // body lateral acceleration
  double u_t = 0.0;             // physical pedal, -1 full brake .. 1 full throttle
  double u_phi = 0.0;
  double steer_rad = 0.0;
  double steer_rate_radps = 0.0;
  double max_utilization = 0.0; // worst tire since the previous sample
};

struct FitReport {
  std::string name;
  int samples = 0;
  double r2 = 0.0;
  double max_abs_error = 0.0;
  double rms_error = 0.0;
};

struct ProfilingResult {
  DynamicsProfile profile;
  std::vector<TrialSample> throttle_trial;
  std::vector<TrialSample> brake_trial;
  std::vector<TrialSample> steer_trial;    // samples of all fixed-speed steering runs
  std::vector<TrialSample> lateral_trial;  // samples of all grip ramps
  FitReport accel_fit, brake_fit, steer_fit;
  double lateral_accel_peak_mps2 = 0.0;     // smallest peak over the ramp speeds
  double rollover_limit_mps2 = 0.0;
};

// Runs every trial and fit for one vehicle and road friction. Throws
// std::invalid_argument for mu outside (0, 2].
ProfilingResult RunProfiling(const VehicleParams& vehicle, double mu,
                             const ProfilingConfig& config = {});

// C0-continuous least-squares piecewise quadratic on the given breaks (>= 2,
// increasing); basis 1, d, d^2, (x - b_k)_+, (x - b_k)_+^2. Throws
// std::invalid_argument on size mismatch or too few samples.
PiecewiseQuadratic FitPiecewiseQuadratic(const std::vector<double>& xs,
                                         const std::vector<double>& ys,
                                         const std::vector<double>& breaks);
FitReport EvaluateFit(const std::string& name, const PiecewiseQuadratic& f,
                      const std::vector<double>& xs, const std::vector<double>& ys);

// The samples each fit uses (x, y), as RunProfiling selects them.
void AccelFitData(const ProfilingResult& r, const ProfilingConfig& c, std::vector<double>& xs,
                  std::vector<double>& ys);
void BrakeFitData(const ProfilingResult& r, const ProfilingConfig& c, std::vector<double>& xs,
                  std::vector<double>& ys);
void SteerFitData(const ProfilingResult& r, std::vector<double>& xs, std::vector<double>& ys);

}  // namespace autonovi::dynamics
