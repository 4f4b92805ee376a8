// Ride comfort of a run against nuPlan's comfort bounds (issue 12), computed
// the same way for every driver from the ego's sampled pose and speed.
// SUMO-free.
//
// Bounds (nuPlan's ego comfort metrics):
//   longitudinal acceleration   -4.05 .. 2.40 m/s^2
//   lateral acceleration        |a_lat|  <= 4.89 m/s^2
//   yaw rate                    |omega|  <= 0.95 rad/s
//   yaw acceleration            |alpha|  <= 1.93 rad/s^2
//   longitudinal jerk           |j_lon|  <= 4.13 m/s^3
//   jerk magnitude              |j_mag|  <= 8.37 m/s^3
//
// Signals, all Savitzky-Golay estimates of polynomial order 2 (the local
// least-squares quadratic fitted to the samples of a window; at the ends the
// first or last full window is used and its polynomial is evaluated at the
// sample, as scipy's mode="interp" does; the fit uses the samples' own
// times, so an irregular step is handled exactly):
//   a_lon  = d/dt of the speed,               window accel_window_s (0.8 s)
//   omega  = d/dt of the unwrapped heading,   window accel_window_s
//   a_lat  = v * omega
//   j_lon  = d/dt of a_lon,                   window jerk_window_s (1.5 s)
//   alpha  = d/dt of omega,                   window jerk_window_s
//   j_mag  = d/dt of hypot(a_lon, a_lat),     window jerk_window_s
// The windows are nuPlan's: 8 samples for accelerations and 15 for jerks at
// its 10 Hz; a window holds the odd number of samples nearest to its length
// over the median step (at 0.05 s: 17 and 31 samples).
//
// Emergencies. A sample is an emergency when
//   * the planner flagged it (AutonoVi's emergency flag), or
//   * avoiding the actor in the ego's path needs braking beyond the comfort
//     bound: its deceleration rate to avoid a crash, DRAC = closing speed^2 /
//     (2 gap), exceeds 4.05 m/s^2 (RequiredDeceleration).
// A smoothed value mixes the samples of its window, so a sample counts as in
// an emergency when any sample within half a jerk window of it is one.
//
// Time outside a bound: the sum of the sample intervals (t_k - t_{k-1}) of
// samples whose value is outside it, split into normal driving and
// emergencies. time_outside_*_s counts a sample once when any quantity is
// outside its bound.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "controller/geometry.h"

namespace autonovi::experiments {

struct ComfortBounds {
  double lon_accel_min_mps2 = -4.05;
  double lon_accel_max_mps2 = 2.40;
  double lat_accel_mps2 = 4.89;
  double yaw_rate_radps = 0.95;
  double yaw_accel_radps2 = 1.93;
  double lon_jerk_mps3 = 4.13;
  double jerk_mag_mps3 = 8.37;
};

struct ComfortConfig {
  ComfortBounds bounds;
  double accel_window_s = 0.8;
  double jerk_window_s = 1.5;
  int poly_order = 2;
};

struct ComfortSample {
  double time_s = 0.0;
  double speed_mps = 0.0;
  double heading_rad = 0.0;
  bool emergency = false;  // planner flag or a braking demand beyond the bound
};

// One quantity: its extreme values and the time spent outside its bound.
struct ComfortQuantity {
  double min = 0.0, max = 0.0;  // over the run (0 when there are no samples)
  double outside_normal_s = 0.0;
  double outside_emergency_s = 0.0;
};

struct ComfortReport {
  int accel_window_samples = 0, jerk_window_samples = 0;
  ComfortQuantity lon_accel, lat_accel, yaw_rate, yaw_accel, lon_jerk, jerk_mag;
  double time_outside_normal_s = 0.0;
  double time_outside_emergency_s = 0.0;
  double emergency_s = 0.0;  // time counted as emergency
};

// Savitzky-Golay estimate of the `deriv`-th derivative (0..order) of y at
// every sample, window of `window` samples (odd, >= order + 1; clamped to the
// number of samples), local polynomial of `order` in the samples' times t.
std::vector<double> SavitzkyGolay(const std::vector<double>& t, const std::vector<double>& y, int window,
                                  int order, int deriv);

// Deceleration needed to stop short of `other` (box, world velocity) when the
// ego (box, speed along its heading) brakes at constant deceleration: DRAC =
// closing^2 / (2 gap) for an actor whose box overlaps the ego's lateral
// extent ahead of it and that it is closing on; nullopt otherwise.
std::optional<double> RequiredDeceleration(const OrientedBox& ego, double ego_speed_mps, const OrientedBox& other,
                                           const Vec2& other_velocity);

// Samples in increasing time order (at least one); throws std::invalid_argument otherwise.
ComfortReport EvaluateComfort(const std::vector<ComfortSample>& samples, const ComfortConfig& config = {});

// metrics.json's "comfort" object: "filter" (method, order, windows), one
// object per quantity ("lon_accel_mps2": {"min", "max", "bound": [lo, hi],
// "outside_normal_s", "outside_emergency_s"}; a symmetric one has "max_abs"
// and "bound": its limit), then time_outside_normal_s,
// time_outside_emergency_s and emergency_s. Units are in the quantities'
// names.
nlohmann::json ComfortToJson(const ComfortReport& r, const ComfortConfig& config = {});

}  // namespace autonovi::experiments
