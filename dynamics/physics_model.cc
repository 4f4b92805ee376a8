#include "dynamics/physics_model.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace autonovi::dynamics {
namespace {

constexpr double kG = kGravityMps2;
constexpr double kPi = 3.14159265358979323846;

double Clamp(double x, double lo, double hi) { return x < lo ? lo : (x > hi ? hi : x); }

}  // namespace

PhysicsModel::PhysicsModel(const VehicleParams& params, double road_mu,
                           const PhysicsConfig& config)
    : p_(params), mu_(road_mu), cfg_(config) {
  set_road_mu(road_mu);
  if (!(cfg_.substep_hz >= 200.0) || !std::isfinite(cfg_.substep_hz))
    throw std::invalid_argument(
        fmt::format("PhysicsModel: substep_hz {} must be >= 200", cfg_.substep_hz));
  if (!(p_.mass_kg > 0.0 && p_.wheelbase_m > 0.0 && p_.lf_m > 0.0 && p_.lr_m > 0.0))
    throw std::invalid_argument(
        fmt::format("PhysicsModel: vehicle '{}' needs positive mass and axle distances", p_.name));
}

void PhysicsModel::set_road_mu(double mu) {
  if (!(mu > 0.0 && mu <= 2.0))
    throw std::invalid_argument(fmt::format("PhysicsModel: road mu {} outside (0, 2]", mu));
  mu_ = mu;
}

void PhysicsModel::Reset(const PhysicsState& s) {
  s_ = s;
  s_.wheel_speed_front_radps = std::max(0.0, s_.wheel_speed_front_radps);
  s_.wheel_speed_rear_radps = std::max(0.0, s_.wheel_speed_rear_radps);
  front_ = rear_ = AxleState{};
  time_debt_s_ = 0.0;
}

// Kinematic steady state: vy = v L_r tan(phi) / L, r = v tan(phi) / L, wheels rolling.
void PhysicsModel::Reset(const KinematicState& k) {
  PhysicsState s;
  s.x_m = k.x_m;
  s.y_m = k.y_m;
  s.heading_rad = k.heading_rad;
  s.steer_rad = Clamp(k.steer_rad, -p_.max_steer_rad, p_.max_steer_rad);
  s.vx_mps = std::max(0.0, k.speed_mps);
  const double tan_d = std::tan(s.steer_rad);
  s.vy_mps = s.vx_mps * p_.lr_m * tan_d / p_.wheelbase_m;
  s.yaw_rate_radps = s.vx_mps * tan_d / p_.wheelbase_m;
  s.wheel_speed_rear_radps = s.vx_mps / p_.wheel_radius_m;
  const double vyf = s.vy_mps + p_.lf_m * s.yaw_rate_radps;
  s.wheel_speed_front_radps =
      std::max(0.0, s.vx_mps * std::cos(s.steer_rad) + vyf * std::sin(s.steer_rad)) /
      p_.wheel_radius_m;
  Reset(s);
}

StepReport PhysicsModel::Step(double u_t, double u_phi, double dt_s) {
  if (!(std::isfinite(u_t) && std::isfinite(u_phi) && std::isfinite(dt_s)) || dt_s < 0.0)
    throw std::invalid_argument(fmt::format(
        "PhysicsModel::Step: inputs must be finite and dt >= 0 (u_t {}, u_phi {}, dt {})", u_t,
        u_phi, dt_s));
  const double ut = Clamp(u_t, -1.0, 1.0), up = Clamp(u_phi, -1.0, 1.0);
  const double h = 1.0 / cfg_.substep_hz;
  time_debt_s_ += dt_s;
  const long long n = static_cast<long long>(std::floor(time_debt_s_ * cfg_.substep_hz + 1e-6));
  StepReport rep;
  for (long long i = 0; i < n; ++i) {
    Substep(h, ut, up);
    rep.max_front_utilization = std::max(rep.max_front_utilization, front_.utilization);
    rep.max_rear_utilization = std::max(rep.max_rear_utilization, rear_.utilization);
  }
  time_debt_s_ = std::max(0.0, time_debt_s_ - static_cast<double>(n) * h);
  rep.skidded = rep.max_front_utilization > 1.0 || rep.max_rear_utilization > 1.0;
  return rep;
}

// Position servo to u_phi phi_max with time constant T, rate limited to
// r_max (1 - k (phi / phi_max)^2) moving outwards and r_max moving inwards.
void PhysicsModel::StepSteering(double h, double u_phi) {
  const double dmax = p_.max_steer_rad, d = s_.steer_rad;
  double rate = (u_phi * dmax - d) / std::max(p_.steer_servo_time_s, h);
  const bool outward = rate * d > 0.0;
  const double q = d / dmax;
  const double lim =
      p_.steer_rate_max_radps * (outward ? 1.0 - p_.steer_rate_lock_reduction * q * q : 1.0);
  rate = Clamp(rate, -lim, lim);
  s_.steer_rad = Clamp(d + rate * h, -dmax, dmax);
  s_.steer_rate_radps = (s_.steer_rad - d) / h;
}

// Slips, grip and combined-slip forces of one axle (see the header).
void PhysicsModel::UpdateAxle(AxleState& a, double fz_axle, double fz_static, double vxw,
                              double vyw, double wheel_speed, double cx, double ca) const {
  const double vref = std::max(std::fabs(vxw), cfg_.slip_ref_speed_mps);
  a.load_n = fz_axle;
  a.slip_ratio = (p_.wheel_radius_m * wheel_speed - vxw) / vref;
  const double tan_a = vyw / vref;
  a.slip_angle_rad = std::atan(tan_a);
  // Lateral load transfer between the two tires, and load sensitivity
  // mu_i = mu (1 - k (Fz_i / Fz0 - 1)) summed over both: sum Fz_i^2 = Fz^2/2 + 2 dFz^2.
  const double dlat = std::min(0.5 * fz_axle, fz_axle * std::fabs(s_.ay_mps2) * p_.cog_height_m /
                                                  (kG * std::max(p_.track_m, 0.1)));
  const double fz0 = 0.5 * fz_static, k = p_.tire_load_sensitivity;
  const double sum_sq = 0.5 * fz_axle * fz_axle + 2.0 * dlat * dlat;
  const double grip = std::max(0.0, mu_ * p_.tire_peak_mu * ((1.0 + k) * fz_axle - k * sum_sq / fz0));
  a.grip_n = grip;
  const double ux = cx * a.slip_ratio, uy = ca * tan_a;
  const double u = std::hypot(ux, uy);
  const double c = p_.tire_shape_c;
  if (grip < 1e-9) {
    a.force_x_n = a.force_y_n = 0.0;
    a.utilization = u > 1e-12 ? 1e9 : 0.0;
    return;
  }
  const double f = grip * std::sin(c * std::atan(u / (c * grip)));
  a.utilization = u / (c * grip * std::tan(kPi / (2.0 * c)));
  const double gain = u > 1e-12 ? f / u : 1.0;  // dF/du -> 1 at zero slip
  a.force_x_n = gain * ux;
  a.force_y_n = -gain * uy;
}

void PhysicsModel::Substep(double h, double u_t, double u_phi) {
  StepSteering(h, u_phi);
  const double m = p_.mass_kg, L = p_.wheelbase_m, lf = p_.lf_m, lr = p_.lr_m;
  const double R = p_.wheel_radius_m;
  // Static and transferred axle loads (longitudinal transfer m a_x h / L).
  const double fzf_s = m * kG * lr / L, fzr_s = m * kG * lf / L;
  const double fzf = Clamp(fzf_s - m * s_.ax_mps2 * p_.cog_height_m / L, 0.05 * m * kG, 0.95 * m * kG);
  const double fzr = m * kG - fzf;
  // Hub velocities in the wheel frames.
  const double vx = s_.vx_mps, vy = s_.vy_mps, r = s_.yaw_rate_radps;
  const double cd = std::cos(s_.steer_rad), sd = std::sin(s_.steer_rad);
  const double vyf = vy + lf * r;
  const double vxw_f = vx * cd + vyf * sd, vyw_f = -vx * sd + vyf * cd;
  const double vxw_r = vx, vyw_r = vy - lr * r;
  // Wheel torques: power-limited drive, brakes opposing rotation.
  const double v = std::hypot(vx, vy);
  const double f_drive = std::max(0.0, u_t) * std::min(p_.max_drive_force_n, p_.engine_power_w / std::max(v, 1.0));
  const double f_brake = std::max(0.0, -u_t) * p_.max_brake_force_n;
  const double cxf = p_.longitudinal_stiffness_per_load * fzf_s;
  const double cxr = p_.longitudinal_stiffness_per_load * fzr_s;
  struct Wheel {
    AxleState* axle;
    double fz, fz_s, vxw, vyw, cx, ca, t_drive, t_brake, dvxw;
    double* omega;
  };
  Wheel wheels[2] = {
      {&front_, fzf, fzf_s, vxw_f, vyw_f, cxf, p_.cornering_stiffness_front_n_per_rad,
       f_drive * p_.front_drive_share * R, f_brake * p_.brake_front_share * R,
       h * s_.ax_mps2 * cd, &s_.wheel_speed_front_radps},
      {&rear_, fzr, fzr_s, vxw_r, vyw_r, cxr, p_.cornering_stiffness_rear_n_per_rad,
       f_drive * (1.0 - p_.front_drive_share) * R, f_brake * (1.0 - p_.brake_front_share) * R,
       h * s_.ax_mps2, &s_.wheel_speed_rear_radps}};
  for (Wheel& w : wheels) {
    UpdateAxle(*w.axle, w.fz, w.fz_s, w.vxw, w.vyw, *w.omega, w.cx, w.ca);
    // Linearly implicit wheel spin: J dw/dt = T_d - T_b - R F_x(kappa(w1, v1)) at
    // the end of the substep, F_x(w1, v1) ~ F_x0 + k (R dw - dv_xw) / v_ref with the
    // secant gain k = (F/u) C_x and dv_xw predicted from the last acceleration;
    // the brake cannot reverse the wheel.
    const double vref = std::max(std::fabs(w.vxw), cfg_.slip_ref_speed_mps);
    const double ux = w.cx * w.axle->slip_ratio;
    const double k = (std::fabs(ux) > 1e-9 ? std::fabs(w.axle->force_x_n / ux) : 1.0) * w.cx;
    const double j_eff = p_.wheel_inertia_kgm2 + h * R * R * k / vref;
    const double torque = w.t_drive - R * w.axle->force_x_n + R * k * w.dvxw / vref;
    const double w_free = *w.omega + h * torque / j_eff;
    *w.omega = std::max(0.0, w_free - h * w.t_brake / j_eff);
    UpdateAxle(*w.axle, w.fz, w.fz_s, w.vxw + w.dvxw, w.vyw, *w.omega, w.cx, w.ca);
  }
  // Body forces and the planar rigid-body equations (semi-implicit Euler).
  const double fxb_f = front_.force_x_n * cd - front_.force_y_n * sd;
  const double fyb_f = front_.force_x_n * sd + front_.force_y_n * cd;
  const double drag = 0.5 * cfg_.air_density_kgpm3 * p_.drag_area_m2 * vx * std::fabs(vx);
  const double roll = p_.rolling_resistance * m * kG * Clamp(vx / 0.1, -1.0, 1.0);
  s_.ax_mps2 = (fxb_f + rear_.force_x_n - drag - roll) / m;
  s_.ay_mps2 = (fyb_f + rear_.force_y_n) / m;
  const double yaw_acc = (lf * fyb_f - lr * rear_.force_y_n) / p_.yaw_inertia_kgm2;
  double nvx = vx + h * (s_.ax_mps2 + vy * r);
  double nvy = vy + h * (s_.ay_mps2 - vx * r);
  double nr = r + h * yaw_acc;
  // Low-speed blend to the kinematic model (no backwards creep, no singular slips).
  const double spd = std::hypot(nvx, nvy);
  const double w = Clamp((spd - cfg_.kinematic_below_mps) /
                             (cfg_.dynamic_above_mps - cfg_.kinematic_below_mps), 0.0, 1.0);
  if (w < 1.0) {
    nvx = std::max(0.0, nvx);
    const double tan_d = std::tan(s_.steer_rad);
    nvy = w * nvy + (1.0 - w) * nvx * lr * tan_d / L;
    nr = w * nr + (1.0 - w) * nvx * tan_d / L;
  }
  s_.vx_mps = nvx;
  s_.vy_mps = nvy;
  s_.yaw_rate_radps = nr;
  const double ch = std::cos(s_.heading_rad), sh = std::sin(s_.heading_rad);
  s_.x_m += h * (nvx * ch - nvy * sh);
  s_.y_m += h * (nvx * sh + nvy * ch);
  s_.heading_rad += h * nr;
  s_.time_s += h;
}

double PhysicsModel::speed_mps() const { return std::hypot(s_.vx_mps, s_.vy_mps); }

KinematicState PhysicsModel::Kinematic() const {
  return KinematicState{s_.x_m, s_.y_m, s_.heading_rad, speed_mps(), s_.steer_rad};
}

double PhysicsModel::box_center_x_m() const {
  return s_.x_m + p_.box_center_ahead_of_com_m * std::cos(s_.heading_rad);
}
double PhysicsModel::box_center_y_m() const {
  return s_.y_m + p_.box_center_ahead_of_com_m * std::sin(s_.heading_rad);
}

}  // namespace autonovi::dynamics
