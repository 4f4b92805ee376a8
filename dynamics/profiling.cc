#include "dynamics/profiling.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>

#include <Eigen/Dense>
#include <fmt/format.h>

#include "dynamics/physics_model.h"
#include "dynamics/pid.h"

namespace autonovi::dynamics {
namespace {

struct Run {
  std::vector<TrialSample> log;
  bool traction_lost = false;
};

TrialSample Sample(const PhysicsModel& m, double u_t, double u_phi, const StepReport& rep) {
  const PhysicsState& s = m.state();
  TrialSample o;
  o.t_s = s.time_s;
  o.speed_mps = m.speed_mps();
  o.accel_mps2 = s.ax_mps2;
  o.lat_accel_mps2 = s.ay_mps2;
  o.u_t = u_t;
  o.u_phi = u_phi;
  o.steer_rad = s.steer_rad;
  o.steer_rate_radps = s.steer_rate_radps;
  o.max_utilization = std::max(rep.max_front_utilization, rep.max_rear_utilization);
  return o;
}

int Ticks(double seconds, double hz) { return static_cast<int>(std::lround(seconds * hz)); }

// Constant throttle from rest until v_max, the drag limit (accel below the
// stall threshold for 1 s) or the timeout.
Run ThrottleRun(const VehicleParams& vp, double mu, double pedal, const ProfilingConfig& c,
                bool stop_on_loss) {
  PhysicsModel m(vp, mu);
  m.Reset(KinematicState{});
  Run out;
  const double dt = 1.0 / c.log_hz;
  int stall = 0;
  for (int i = 0; i < Ticks(c.trial_timeout_s, c.log_hz); ++i) {
    const StepReport rep = m.Step(pedal, 0.0, dt);
    out.log.push_back(Sample(m, pedal, 0.0, rep));
    if (rep.skidded) {
      out.traction_lost = true;
      if (stop_on_loss) break;
    }
    const TrialSample& s = out.log.back();
    if (s.speed_mps >= vp.max_speed_mps) break;
    stall = (s.t_s > 2.0 && s.accel_mps2 < c.throttle_stall_accel_mps2) ? stall + 1 : 0;
    if (stall > Ticks(1.0, c.log_hz)) break;
  }
  return out;
}

// Constant brake effort from v0 to (almost) rest.
Run BrakeRun(const VehicleParams& vp, double mu, double v0, double pedal,
             const ProfilingConfig& c, bool stop_on_loss) {
  PhysicsModel m(vp, mu);
  m.Reset(KinematicState{0.0, 0.0, 0.0, v0, 0.0});
  Run out;
  const double dt = 1.0 / c.log_hz;
  for (int i = 0; i < Ticks(c.trial_timeout_s, c.log_hz); ++i) {
    const StepReport rep = m.Step(-pedal, 0.0, dt);
    out.log.push_back(Sample(m, -pedal, 0.0, rep));
    if (rep.skidded) {
      out.traction_lost = true;
      if (stop_on_loss) break;
    }
    if (out.log.back().speed_mps < 0.3) break;
  }
  return out;
}

// Largest pedal in [0, 1] for which `ok` holds (bisection, ok assumed monotone).
double MaxPedal(const std::function<bool(double)>& ok, int iterations) {
  if (ok(1.0)) return 1.0;
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < iterations; ++i) {
    const double mid = 0.5 * (lo + hi);
    (ok(mid) ? lo : hi) = mid;
  }
  return lo;
}

// Cruise-controlled run at speed v: u_phi(t, state) chooses the steering
// command, `done` ends it. Appends to `log`; returns false if stopped by timeout.
void FixedSpeedRun(const VehicleParams& vp, double mu, double v, const ProfilingConfig& c,
                   const std::function<double(double, const PhysicsModel&)>& u_phi,
                   const std::function<bool(const PhysicsModel&, const StepReport&)>& done,
                   std::vector<TrialSample>& log) {
  PhysicsModel m(vp, mu);
  m.Reset(KinematicState{0.0, 0.0, 0.0, v, 0.0});
  const SpeedController cruise(vp, DynamicsProfile{});
  PidState st;
  const double dt = 1.0 / c.log_hz;
  for (int i = 0; i < Ticks(c.trial_timeout_s, c.log_hz); ++i) {
    const double t = i * dt;
    const double ut = cruise.Update(v, m.speed_mps(), dt, st);
    const double up = u_phi(t, m);
    const StepReport rep = m.Step(ut, up, dt);
    log.push_back(Sample(m, ut, up, rep));
    if (done(m, rep)) break;
  }
}

// Lock-to-lock at full effort: +1 to the left lock, -1 to the right lock, +1 to centre.
void SteerTrial(const VehicleParams& vp, double mu, double v, const ProfilingConfig& c,
                std::vector<TrialSample>& log) {
  int phase = 0;
  const double tol = 1e-3;
  auto u = [&](double, const PhysicsModel& m) {
    const double d = m.state().steer_rad, dmax = vp.max_steer_rad;
    if (phase == 0 && d >= dmax - tol) phase = 1;
    if (phase == 1 && d <= -dmax + tol) phase = 2;
    return phase == 1 ? -1.0 : 1.0;
  };
  auto done = [&](const PhysicsModel& m, const StepReport&) {
    return phase == 2 && m.state().steer_rad >= 0.0;
  };
  FixedSpeedRun(vp, mu, v, c, u, done, log);
}

// Slow steering ramp at speed v; returns the largest |a_y| before a tire passes its peak.
double LateralTrial(const VehicleParams& vp, double mu, double v, const ProfilingConfig& c,
                    std::vector<TrialSample>& log) {
  double peak = 0.0;
  const double ramp = c.lateral_ramp_radps / vp.max_steer_rad;  // u_phi per second
  auto u = [&](double t, const PhysicsModel&) { return std::min(1.0, ramp * t); };
  auto done = [&](const PhysicsModel& m, const StepReport& rep) {
    if (rep.skidded) return true;
    peak = std::max(peak, std::fabs(m.state().ay_mps2));
    return m.state().steer_rad >= vp.max_steer_rad - 1e-3;
  };
  FixedSpeedRun(vp, mu, v, c, u, done, log);
  return peak;
}

std::vector<double> AccelBreaks(const VehicleParams& vp, double v_end) {
  const double vk = vp.engine_power_w / vp.max_drive_force_n;  // P / F_max: power-limit kink
  if (vk > 0.1 * v_end && vk < 0.85 * v_end) {
    const double w = (v_end - vk) / 3.0;
    return {0.0, vk, vk + w, vk + 2.0 * w, v_end};
  }
  return {0.0, v_end / 3.0, 2.0 * v_end / 3.0, v_end};
}

}  // namespace

PiecewiseQuadratic FitPiecewiseQuadratic(const std::vector<double>& xs,
                                         const std::vector<double>& ys,
                                         const std::vector<double>& breaks) {
  if (xs.size() != ys.size())
    throw std::invalid_argument("FitPiecewiseQuadratic: xs and ys differ in size");
  if (breaks.size() < 2 || !std::is_sorted(breaks.begin(), breaks.end()))
    throw std::invalid_argument("FitPiecewiseQuadratic: need >= 2 increasing breaks");
  const int interior = static_cast<int>(breaks.size()) - 2;
  const int cols = 3 + 2 * interior;
  if (static_cast<int>(xs.size()) < cols)
    throw std::invalid_argument(
        fmt::format("FitPiecewiseQuadratic: {} samples for {} unknowns", xs.size(), cols));
  Eigen::MatrixXd M(xs.size(), cols);
  Eigen::VectorXd y(xs.size());
  for (std::size_t i = 0; i < xs.size(); ++i) {
    const double d = xs[i] - breaks[0];
    M(i, 0) = 1.0;
    M(i, 1) = d;
    M(i, 2) = d * d;
    for (int k = 0; k < interior; ++k) {
      const double dk = std::max(0.0, xs[i] - breaks[k + 1]);
      M(i, 3 + 2 * k) = dk;
      M(i, 4 + 2 * k) = dk * dk;
    }
    y(i) = ys[i];
  }
  const Eigen::VectorXd a = M.colPivHouseholderQr().solve(y);
  // Re-expand on each piece j about b_j: value, slope and curvature there.
  PiecewiseQuadratic f;
  f.breaks = breaks;
  for (std::size_t j = 0; j + 1 < breaks.size(); ++j) {
    const double b = breaks[j], d0 = b - breaks[0];
    double c0 = a(0) + a(1) * d0 + a(2) * d0 * d0;
    double c1 = a(1) + 2.0 * a(2) * d0;
    double c2 = a(2);
    for (int k = 0; k < static_cast<int>(j) && k < interior; ++k) {
      const double dk = b - breaks[k + 1];
      c0 += a(3 + 2 * k) * dk + a(4 + 2 * k) * dk * dk;
      c1 += a(3 + 2 * k) + 2.0 * a(4 + 2 * k) * dk;
      c2 += a(4 + 2 * k);
    }
    f.coeffs.push_back({c0, c1, c2});
  }
  return f;
}

FitReport EvaluateFit(const std::string& name, const PiecewiseQuadratic& f,
                      const std::vector<double>& xs, const std::vector<double>& ys) {
  FitReport r;
  r.name = name;
  r.samples = static_cast<int>(xs.size());
  if (xs.empty()) return r;
  double mean = 0.0;
  for (double y : ys) mean += y;
  mean /= static_cast<double>(ys.size());
  double ss_res = 0.0, ss_tot = 0.0;
  for (std::size_t i = 0; i < xs.size(); ++i) {
    const double e = f.Eval(xs[i]) - ys[i];
    ss_res += e * e;
    ss_tot += (ys[i] - mean) * (ys[i] - mean);
    r.max_abs_error = std::max(r.max_abs_error, std::fabs(e));
  }
  r.rms_error = std::sqrt(ss_res / static_cast<double>(xs.size()));
  r.r2 = ss_tot > 0.0 ? 1.0 - ss_res / ss_tot : (ss_res == 0.0 ? 1.0 : 0.0);
  return r;
}

void AccelFitData(const ProfilingResult& r, const ProfilingConfig& c, std::vector<double>& xs,
                  std::vector<double>& ys) {
  xs.clear();
  ys.clear();
  for (const auto& s : r.throttle_trial) {
    if (s.speed_mps < c.accel_fit_min_speed_mps) continue;
    xs.push_back(s.speed_mps);
    ys.push_back(s.accel_mps2);
  }
}

void BrakeFitData(const ProfilingResult& r, const ProfilingConfig& c, std::vector<double>& xs,
                  std::vector<double>& ys) {
  xs.clear();
  ys.clear();
  for (const auto& s : r.brake_trial) {
    if (s.speed_mps < c.brake_fit_min_speed_mps || s.t_s < c.brake_fit_skip_s) continue;
    xs.push_back(s.speed_mps);
    ys.push_back(-s.accel_mps2);
  }
}

// Outward full-effort samples: the rate available moving away from the centre.
void SteerFitData(const ProfilingResult& r, std::vector<double>& xs, std::vector<double>& ys) {
  // The last 2 % before the lock is the servo's exponential approach, not the rate limit.
  constexpr double servo_zone = 0.98;
  xs.clear();
  ys.clear();
  for (const auto& s : r.steer_trial) {
    const bool outward = s.steer_rate_radps * s.steer_rad > 0.0 && s.u_phi * s.steer_rad > 0.0;
    if (!outward || std::fabs(s.steer_rad) > servo_zone * r.profile.max_steer_rad) continue;
    xs.push_back(std::fabs(s.steer_rad));
    ys.push_back(std::fabs(s.steer_rate_radps));
  }
}

ProfilingResult RunProfiling(const VehicleParams& vp, double mu, const ProfilingConfig& c) {
  if (!(mu > 0.0 && mu <= 2.0))
    throw std::invalid_argument(fmt::format("RunProfiling: mu {} outside (0, 2]", mu));
  ProfilingResult r;
  DynamicsProfile& p = r.profile;
  p.vehicle = vp.name;
  p.mu = mu;
  p.wheelbase_m = vp.wheelbase_m;
  p.lf_m = vp.lf_m;
  p.lr_m = vp.lr_m;
  p.length_m = vp.length_m;
  p.width_m = vp.width_m;
  p.max_steer_rad = vp.max_steer_rad;

  // Throttle: 0 -> v_max at the highest throttle without wheel spin.
  p.throttle_pedal_max = MaxPedal(
      [&](double u) { return !ThrottleRun(vp, mu, u, c, true).traction_lost; },
      c.bisection_iterations);
  r.throttle_trial = ThrottleRun(vp, mu, p.throttle_pedal_max, c, false).log;
  double v_end = 0.0;
  for (const auto& s : r.throttle_trial) v_end = std::max(v_end, s.speed_mps);
  p.max_speed_mps = v_end;

  // Brake: v_max -> 0 at the highest effort without lock-up.
  p.brake_pedal_max = MaxPedal(
      [&](double u) { return !BrakeRun(vp, mu, v_end, u, c, true).traction_lost; },
      c.bisection_iterations);
  r.brake_trial = BrakeRun(vp, mu, v_end, p.brake_pedal_max, c, false).log;

  // Steering at fixed speeds.
  for (double v : c.steer_trial_speeds_mps) SteerTrial(vp, mu, v, c, r.steer_trial);
  r.lateral_accel_peak_mps2 = 1e9;
  for (double v : c.lateral_trial_speeds_mps)
    r.lateral_accel_peak_mps2 =
        std::min(r.lateral_accel_peak_mps2, LateralTrial(vp, mu, v, c, r.lateral_trial));
  r.rollover_limit_mps2 =
      c.rollover_fraction * kGravityMps2 * vp.track_m / (2.0 * vp.cog_height_m);
  p.lateral_grip = c.lateral_margin * std::min(r.lateral_accel_peak_mps2, r.rollover_limit_mps2) /
                   (mu * kGravityMps2);

  std::vector<double> xs, ys;
  AccelFitData(r, c, xs, ys);
  p.max_accel = FitPiecewiseQuadratic(xs, ys, AccelBreaks(vp, v_end));
  r.accel_fit = EvaluateFit("max_accel", p.max_accel, xs, ys);
  BrakeFitData(r, c, xs, ys);
  p.max_brake = FitPiecewiseQuadratic(xs, ys, {0.0, v_end / 3.0, 2.0 * v_end / 3.0, v_end});
  r.brake_fit = EvaluateFit("max_brake", p.max_brake, xs, ys);
  SteerFitData(r, xs, ys);
  const double dm = vp.max_steer_rad;
  p.steer_rate = FitPiecewiseQuadratic(xs, ys, {0.0, 0.5 * dm, dm});
  r.steer_fit = EvaluateFit("steer_rate", p.steer_rate, xs, ys);
  return r;
}

}  // namespace autonovi::dynamics
