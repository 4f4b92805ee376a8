// Data-driven profile A, Phi, S and the kinematic state evolution q (paper,
// sections "Vehicle State Space" and "Data-driven Vehicle Dynamics Model").
//
// Profile file format (plain text, one "key value..." per line, '#' starts a
// comment line, blank lines ignored):
//
//   format autonovi-profile 1        (first non-comment line, required)
//   vehicle suv
//   mu 0.7
//   wheelbase_m 2.85   lf_m ..  lr_m ..  length_m ..  width_m ..
//   max_steer_rad ..   max_speed_mps ..
//   lateral_grip ..    throttle_pedal_max ..  brake_pedal_max ..
//   max_accel.breaks x0 x1 ... xn     (n + 1 increasing numbers)
//   max_accel.piece c0 c1 c2          (n lines, in order; y = c0 + c1 d + c2 d^2, d = x - x_k)
//   max_brake.breaks ... / max_brake.piece ...
//   steer_rate.breaks ... / steer_rate.piece ...
//
// Every key is required exactly once (pieces: exactly n). Numbers are written
// with 12 significant digits.
#include "dynamics/profile.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

#include "dynamics/vehicle_params.h"

namespace autonovi::dynamics {
namespace {

constexpr double kEps = 1e-9;

double Clamp(double x, double lo, double hi) { return x < lo ? lo : (x > hi ? hi : x); }


// Index of the piece holding x (end pieces extrapolate). Linear scan: the
// profiles have a handful of pieces, so this beats a binary search.
std::size_t PieceIndex(const PiecewiseQuadratic& f, double x) {
  const std::size_t n = f.coeffs.size();
  std::size_t k = 0;
  while (k + 1 < n && k + 1 < f.breaks.size() && x >= f.breaks[k + 1]) ++k;
  return k;
}

// Coefficients of f's quadratic on the piece containing x_mid, re-expanded
// about the new origin x0: y = c0 + c1 (x - x0) + c2 (x - x0)^2.
std::array<double, 3> ReExpand(const PiecewiseQuadratic& f, double x_mid, double x0) {
  if (f.coeffs.empty()) return {0.0, 0.0, 0.0};
  const std::size_t k = PieceIndex(f, x_mid);
  const auto& c = f.coeffs[k];
  const double xk = f.breaks.empty() ? 0.0 : f.breaks[std::min(k, f.breaks.size() - 1)];
  const double s = x0 - xk;
  return {c[0] + c[1] * s + c[2] * s * s, c[1] + 2.0 * c[2] * s, c[2]};
}

}  // namespace

double PiecewiseQuadratic::Eval(double x) const {
  if (coeffs.empty()) return 0.0;
  const std::size_t k = PieceIndex(*this, x);
  const auto& c = coeffs[k];
  const double xk = breaks.empty() ? 0.0 : breaks[std::min(k, breaks.size() - 1)];
  const double d = x - xk;
  return c[0] + d * (c[1] + d * c[2]);
}

double DynamicsProfile::LateralAccelLimit() const {
  return std::max(0.0, mu * lateral_grip * kGravityMps2);
}

// A(v, u_t) = u_t * a_max(v) for u_t >= 0, u_t * b_max(v) for u_t < 0, where
// a_max, b_max >= 0 are the fitted envelopes (m/s^2). Non-finite u gives 0.
double DynamicsProfile::A(double v_mps, double u_t) const {
  if (!(std::isfinite(u_t) && std::isfinite(v_mps))) return 0.0;
  const double u = Clamp(u_t, -1.0, 1.0);
  if (u >= 0.0) return u * std::max(0.0, max_accel.Eval(v_mps));
  return u * std::max(0.0, max_brake.Eval(v_mps));
}

double DynamicsProfile::RideAccel(double v_mps) const {
  return std::min(A(v_mps, 1.0), std::max(0.0, drive_accel_max_mps2));
}

double DynamicsProfile::BrakeAccel(double v_mps, BrakeEnvelope e) const {
  const double full = A(v_mps, -1.0);
  return e == BrakeEnvelope::kRide ? std::max(full, -std::max(0.0, ride_decel_mps2)) : full;
}

// Phi(phi, u_s): steering rate (rad/s). The fitted steer_rate(|phi|) is the
// rate available moving away from the centre (it falls towards the lock);
// moving back towards the centre the actuator has its full rate steer_rate(0).
double DynamicsProfile::Phi(double phi_rad, double u_s) const {
  if (!(std::isfinite(u_s) && std::isfinite(phi_rad))) return 0.0;
  const double u = Clamp(u_s, -1.0, 1.0);
  const bool outward = (u > 0.0 && phi_rad >= 0.0) || (u < 0.0 && phi_rad <= 0.0);
  const double rate = steer_rate.Eval(outward ? std::fabs(phi_rad) : 0.0);
  return u * std::max(0.0, rate);
}

// Eq. latslip with the vehicle's effective friction: v = sqrt(mu_lat r g),
// capped at the vehicle's top speed. r <= 0 gives 0.
double DynamicsProfile::MaxSpeedForRadius(double radius_m) const {
  if (!(radius_m > 0.0)) return 0.0;
  if (std::isinf(radius_m)) return max_speed_mps;
  return std::min(max_speed_mps, std::sqrt(LateralAccelLimit() * radius_m));
}

// Eq. latslip_steering: phi = atan(L mu_lat g / v^2), clamped to phi_max.
double DynamicsProfile::MaxSteerForSpeed(double v_mps) const {
  const double v2 = v_mps * v_mps;
  if (!(v2 > kEps)) return max_steer_rad;
  return std::min(max_steer_rad, std::atan(wheelbase_m * LateralAccelLimit() / v2));
}

double KinematicLateralAccel(double v_mps, double steer_rad, double wheelbase_m) {
  return v_mps * v_mps * std::fabs(std::tan(steer_rad)) / std::max(wheelbase_m, kEps);
}

// S(u, X). Rejects (returns false) when
//  1. an input is not finite, v' < 0, v' > v_max or |phi'| > phi_max;
//  2. the target itself breaks eq. latslip: v'^2 tan|phi'| / L > mu_lat g;
//  3. with horizon_s > 0: the mean acceleration (v' - v) / horizon exceeds the
//     envelope A(v_mid, +-1) at the mid speed, or the steering change needs a
//     rate above Phi's envelope;
//  4. with horizon_s > 0: the closed-loop transition (EvolveToward, 8 steps over
//     the horizon) passes through a state whose lateral acceleration exceeds
//     mu_lat g (e.g. steering in before the speed has come down).
bool DynamicsProfile::Feasible(const KinematicState& x, double target_speed_mps,
                               double target_steer_rad, double horizon_s, BrakeEnvelope e) const {
  const double v1 = target_speed_mps, p1 = target_steer_rad;
  if (!(std::isfinite(v1) && std::isfinite(p1) && std::isfinite(x.speed_mps) &&
        std::isfinite(x.steer_rad) && std::isfinite(horizon_s)))
    return false;
  if (v1 < 0.0 || v1 > max_speed_mps + kEps || std::fabs(p1) > max_steer_rad + kEps) return false;
  const double a_lat = LateralAccelLimit();
  if (KinematicLateralAccel(v1, p1, wheelbase_m) > a_lat + kEps) return false;
  if (!(horizon_s > 0.0)) return true;
  const double dv = v1 - x.speed_mps;
  const double v_mid = 0.5 * (v1 + x.speed_mps);
  const double a_need = dv / horizon_s;
  if (a_need > A(v_mid, 1.0) + kEps || a_need < A(v_mid, -1.0) - kEps) return false;
  const double dphi = p1 - x.steer_rad;
  if (std::fabs(dphi) / horizon_s > std::fabs(Phi(x.steer_rad, dphi >= 0.0 ? 1.0 : -1.0)) + kEps)
    return false;
  // The speed and steering of EvolveToward over kSteps steps (the pose does
  // not enter the lateral check, so it is not integrated).
  constexpr int kSteps = 8;
  const double dt = horizon_s / kSteps;
  const double v_t = Clamp(v1, 0.0, max_speed_mps);
  const double phi_t = Clamp(p1, -max_steer_rad, max_steer_rad);
  double v = x.speed_mps, phi = x.steer_rad;
  for (int i = 0; i < kSteps; ++i) {
    const double a_step = (v_t - v) / dt;
    double a = a_step >= 0.0 ? std::min(a_step, RideAccel(v)) : std::max(a_step, BrakeAccel(v, e));
    const double r_need = (phi_t - phi) / dt;
    double r = r_need >= 0.0 ? std::min(r_need, Phi(phi, 1.0)) : std::max(r_need, Phi(phi, -1.0));
    if (!std::isfinite(a)) a = 0.0;
    if (!std::isfinite(r)) r = 0.0;
    v = Clamp(v + a * dt, 0.0, max_speed_mps);
    phi = Clamp(phi + r * dt, -max_steer_rad, max_steer_rad);
    if (KinematicLateralAccel(v, phi, wheelbase_m) > a_lat + kEps) return false;
  }
  return true;
}

void SeparableFeasibility::Reset(const DynamicsProfile* profile, const KinematicState& x,
                                 double horizon_s, int max_keys) {
  if (max_keys > 0) {
    speeds_.reserve(static_cast<size_t>(max_keys));
    steers_.reserve(static_cast<size_t>(max_keys));
  }
  p_ = profile;
  x_ = x;
  horizon_s_ = horizon_s;
  state_ok_ = std::isfinite(x.speed_mps) && std::isfinite(x.steer_rad) && std::isfinite(horizon_s);
  n_speeds_ = n_steers_ = 0;
}

const SeparableFeasibility::Half& SeparableFeasibility::SpeedHalf(double v1, BrakeEnvelope e) {
  for (size_t k = 0; k < n_speeds_; ++k) {
    if (speeds_[k].key == v1 && speeds_[k].envelope == e) return speeds_[k];
  }
  if (n_speeds_ == speeds_.size()) speeds_.emplace_back();
  Half& h = speeds_[n_speeds_++];
  const DynamicsProfile& p = *p_;
  h.key = v1;
  h.envelope = e;
  h.ok = std::isfinite(v1) && v1 >= 0.0 && v1 <= p.max_speed_mps + kEps;
  h.target = v1 * v1;
  if (!h.ok || !(horizon_s_ > 0.0)) return h;
  const double a_need = (v1 - x_.speed_mps) / horizon_s_;
  const double v_mid = 0.5 * (v1 + x_.speed_mps);
  h.ok = !(a_need > p.A(v_mid, 1.0) + kEps || a_need < p.A(v_mid, -1.0) - kEps);
  // The speed of EvolveToward's states (Feasible's loop).
  const double dt = horizon_s_ / kSteps;
  const double v_t = Clamp(v1, 0.0, p.max_speed_mps);
  double v = x_.speed_mps;
  LastValue up, down;  // v repeats once the target is reached
  for (int i = 0; i < kSteps; ++i) {
    const double a_step = (v_t - v) / dt;
    double a = a_step >= 0.0 ? std::min(a_step, up.Get(v, [&] { return p.RideAccel(v); }))
                             : std::max(a_step, down.Get(v, [&] { return p.BrakeAccel(v, e); }));
    if (!std::isfinite(a)) a = 0.0;
    v = Clamp(v + a * dt, 0.0, p.max_speed_mps);
    h.steps[static_cast<size_t>(i)] = v * v;
  }
  return h;
}

const SeparableFeasibility::Half& SeparableFeasibility::SteerHalf(double p1) {
  for (size_t k = 0; k < n_steers_; ++k) {
    if (steers_[k].key == p1) return steers_[k];
  }
  if (n_steers_ == steers_.size()) steers_.emplace_back();
  Half& h = steers_[n_steers_++];
  const DynamicsProfile& p = *p_;
  h.key = p1;
  h.ok = std::isfinite(p1) && std::fabs(p1) <= p.max_steer_rad + kEps;
  h.target = std::fabs(std::tan(p1));
  if (!h.ok || !(horizon_s_ > 0.0)) return h;
  const double dphi = p1 - x_.steer_rad;
  h.ok = !(std::fabs(dphi) / horizon_s_ >
           std::fabs(p.Phi(x_.steer_rad, dphi >= 0.0 ? 1.0 : -1.0)) + kEps);
  const double dt = horizon_s_ / kSteps;
  const double phi_t = Clamp(p1, -p.max_steer_rad, p.max_steer_rad);
  double phi = x_.steer_rad;
  LastValue up, down, tangent;  // phi repeats once the target is reached
  for (int i = 0; i < kSteps; ++i) {
    const double r_need = (phi_t - phi) / dt;
    double r = r_need >= 0.0 ? std::min(r_need, up.Get(phi, [&] { return p.Phi(phi, 1.0); }))
                             : std::max(r_need, down.Get(phi, [&] { return p.Phi(phi, -1.0); }));
    if (!std::isfinite(r)) r = 0.0;
    phi = Clamp(phi + r * dt, -p.max_steer_rad, p.max_steer_rad);
    h.steps[static_cast<size_t>(i)] = tangent.Get(phi, [&] { return std::fabs(std::tan(phi)); });
  }
  return h;
}

bool SeparableFeasibility::Feasible(double target_speed_mps, double target_steer_rad,
                                    BrakeEnvelope e) {
  if (!state_ok_) return false;
  const Half& v = SpeedHalf(target_speed_mps, e);
  if (!v.ok) return false;
  const Half& s = SteerHalf(target_steer_rad);
  if (!s.ok) return false;
  // KinematicLateralAccel's expression, v^2 |tan phi| / L, from the halves.
  const double lim = p_->LateralAccelLimit() + kEps, L = std::max(p_->wheelbase_m, kEps);
  if (v.target * s.target / L > lim) return false;
  if (!(horizon_s_ > 0.0)) return true;
  for (size_t i = 0; i < static_cast<size_t>(kSteps); ++i) {
    if (v.steps[i] * s.steps[i] / L > lim) return false;
  }
  return true;
}

namespace {

// One step of eq. motionequations with v' = a and phi' = rate held over dt:
// v and phi are stepped first (v clamped to [0, v_max], phi to +-phi_max); the
// pose uses their step averages and the mid-step heading (second order in dt).
KinematicState Integrate(const KinematicState& x, double a, double rate, double dt_s,
                         const DynamicsProfile& p) {
  KinematicState n = x;
  n.speed_mps = Clamp(x.speed_mps + a * dt_s, 0.0, p.max_speed_mps);
  n.steer_rad = Clamp(x.steer_rad + rate * dt_s, -p.max_steer_rad, p.max_steer_rad);
  const double v = 0.5 * (x.speed_mps + n.speed_mps);
  const double phi = 0.5 * (x.steer_rad + n.steer_rad);
  const double yaw_rate = v * std::tan(phi) / std::max(p.wheelbase_m, kEps);
  const double th_mid = x.heading_rad + 0.5 * yaw_rate * dt_s;
  n.x_m = x.x_m + v * std::cos(th_mid) * dt_s;
  n.y_m = x.y_m + v * std::sin(th_mid) * dt_s;
  n.heading_rad = x.heading_rad + yaw_rate * dt_s;
  return n;
}

}  // namespace

// q(X, u, dt), eq. motionequations: v' = A(v, u_t), phi' = Phi(phi, u_s),
// theta' = v tan(phi) / (L_f + L_r), p' = v (cos theta, sin theta), A and Phi
// evaluated at the start of the step. No allocation, no exceptions.
KinematicState Evolve(const KinematicState& x, double u_t, double u_s, double dt_s,
                      const DynamicsProfile& p) {
  if (!(dt_s > 0.0)) return x;
  return Integrate(x, p.A(x.speed_mps, u_t), p.Phi(x.steer_rad, u_s), dt_s, p);
}

// Closed-loop q: the controls that reach (v', phi') within this step if A and
// Phi allow it (deadbeat), saturated at |u| = 1 otherwise; identical to Evolve
// with those controls. This is the limit of the speed and steering PIDs at high
// gain with the profile's output clamps.
KinematicState EvolveToward(const KinematicState& x, double target_speed_mps,
                            double target_steer_rad, double dt_s, const DynamicsProfile& p,
                            BrakeEnvelope e) {
  if (!(dt_s > 0.0)) return x;
  const double v_t = Clamp(target_speed_mps, 0.0, p.max_speed_mps);
  const double phi_t = Clamp(target_steer_rad, -p.max_steer_rad, p.max_steer_rad);
  const double a_need = (v_t - x.speed_mps) / dt_s;
  const double a = a_need >= 0.0 ? std::min(a_need, p.RideAccel(x.speed_mps))
                                 : std::max(a_need, p.BrakeAccel(x.speed_mps, e));
  const double r_need = (phi_t - x.steer_rad) / dt_s;
  const double r = r_need >= 0.0 ? std::min(r_need, p.Phi(x.steer_rad, 1.0))
                                 : std::max(r_need, p.Phi(x.steer_rad, -1.0));
  return Integrate(x, std::isfinite(a) ? a : 0.0, std::isfinite(r) ? r : 0.0, dt_s, p);
}

PiecewiseQuadratic BlendPiecewise(const PiecewiseQuadratic& a, const PiecewiseQuadratic& b,
                                  double w) {
  std::set<double> xs(a.breaks.begin(), a.breaks.end());
  xs.insert(b.breaks.begin(), b.breaks.end());
  PiecewiseQuadratic out;
  out.breaks.assign(xs.begin(), xs.end());
  if (out.breaks.size() < 2) return w < 0.5 ? a : b;
  for (std::size_t k = 0; k + 1 < out.breaks.size(); ++k) {
    const double x0 = out.breaks[k], mid = 0.5 * (x0 + out.breaks[k + 1]);
    const auto ca = ReExpand(a, mid, x0), cb = ReExpand(b, mid, x0);
    out.coeffs.push_back({(1 - w) * ca[0] + w * cb[0], (1 - w) * ca[1] + w * cb[1],
                          (1 - w) * ca[2] + w * cb[2]});
  }
  return out;
}

DynamicsProfile BlendProfiles(const DynamicsProfile& a, const DynamicsProfile& b, double w) {
  auto mix = [w](double x, double y) { return (1.0 - w) * x + w * y; };
  DynamicsProfile p = a;
  p.mu = mix(a.mu, b.mu);
  p.max_speed_mps = mix(a.max_speed_mps, b.max_speed_mps);
  // Blend the lateral limit itself (mu * grip), not the two factors.
  p.lateral_grip = p.mu > kEps ? mix(a.mu * a.lateral_grip, b.mu * b.lateral_grip) / p.mu : 0.0;
  p.throttle_pedal_max = mix(a.throttle_pedal_max, b.throttle_pedal_max);
  p.brake_pedal_max = mix(a.brake_pedal_max, b.brake_pedal_max);
  p.max_accel = BlendPiecewise(a.max_accel, b.max_accel, w);
  p.max_brake = BlendPiecewise(a.max_brake, b.max_brake, w);
  p.steer_rate = BlendPiecewise(a.steer_rate, b.steer_rate, w);
  return p;
}

std::vector<double> ProfileMus() { return {0.3, 0.7, 1.0}; }

std::string ProfileFileName(const std::string& vehicle, double mu) {
  const bool one_decimal = std::fabs(mu * 10.0 - std::round(mu * 10.0)) < 1e-9;
  return one_decimal ? fmt::format("{}_mu{:.1f}.txt", vehicle, mu)
                     : fmt::format("{}_mu{:.2f}.txt", vehicle, mu);
}

DynamicsProfile ProfileFor(const std::string& vehicle, double mu, const std::string& profile_dir) {
  const std::string name = VehicleByName(vehicle).name;
  const auto mus = ProfileMus();
  if (!std::isfinite(mu) || mu < mus.front() - kEps || mu > mus.back() + kEps)
    throw std::invalid_argument(fmt::format(
        "ProfileFor: mu {} outside the profiled range [{}, {}]", mu, mus.front(), mus.back()));
  for (double m : mus)
    if (std::fabs(mu - m) < 1e-6) return LoadProfile(profile_dir + "/" + ProfileFileName(name, m));
  std::size_t hi = 1;
  while (mus[hi] < mu) ++hi;
  const double lo_mu = mus[hi - 1], hi_mu = mus[hi];
  const DynamicsProfile a = LoadProfile(profile_dir + "/" + ProfileFileName(name, lo_mu));
  const DynamicsProfile b = LoadProfile(profile_dir + "/" + ProfileFileName(name, hi_mu));
  DynamicsProfile p = BlendProfiles(a, b, (mu - lo_mu) / (hi_mu - lo_mu));
  p.mu = mu;
  return p;
}

// ---------------------------------------------------------------- file I/O

namespace {

void WritePiecewise(std::ostream& os, const std::string& key, const PiecewiseQuadratic& f) {
  os << key << ".breaks";
  for (double b : f.breaks) os << fmt::format(" {:.12g}", b);
  os << "\n";
  for (const auto& c : f.coeffs)
    os << fmt::format("{}.piece {:.12g} {:.12g} {:.12g}\n", key, c[0], c[1], c[2]);
}

struct Parser {
  std::string path;
  int line_no = 0;
  [[noreturn]] void Fail(const std::string& what) const {
    throw std::runtime_error(fmt::format("{}:{}: {}", path, line_no, what));
  }
  std::vector<double> Numbers(std::istringstream& in, const std::string& key) const {
    std::vector<double> v;
    std::string tok;
    while (in >> tok) {
      std::size_t used = 0;
      double d = 0.0;
      try {
        d = std::stod(tok, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != tok.size() || !std::isfinite(d)) Fail("bad number '" + tok + "' for " + key);
      v.push_back(d);
    }
    return v;
  }
};

void CheckPiecewise(const Parser& ps, const std::string& key, const PiecewiseQuadratic& f) {
  if (f.breaks.size() < 2) ps.Fail(key + ": needs at least 2 breaks");
  if (f.coeffs.size() + 1 != f.breaks.size())
    ps.Fail(fmt::format("{}: {} breaks need {} pieces, found {}", key, f.breaks.size(),
                        f.breaks.size() - 1, f.coeffs.size()));
  for (std::size_t i = 1; i < f.breaks.size(); ++i)
    if (!(f.breaks[i] > f.breaks[i - 1])) ps.Fail(key + ": breaks not increasing");
}

}  // namespace

void SaveProfile(const DynamicsProfile& p, const std::string& path) {
  std::ostringstream os;
  os << "# AutonoVi-SUMO data-driven dynamics profile (format: dynamics/profile.cc)\n"
     << "# A(v,u_t) envelopes in m/s^2 vs speed m/s; steer_rate rad/s vs |phi| rad\n"
     << "format autonovi-profile 1\n"
     << "vehicle " << p.vehicle << "\n";
  const std::vector<std::pair<const char*, double>> scalars = {
      {"mu", p.mu},
      {"wheelbase_m", p.wheelbase_m},
      {"lf_m", p.lf_m},
      {"lr_m", p.lr_m},
      {"length_m", p.length_m},
      {"width_m", p.width_m},
      {"max_steer_rad", p.max_steer_rad},
      {"max_speed_mps", p.max_speed_mps},
      {"lateral_grip", p.lateral_grip},
      {"throttle_pedal_max", p.throttle_pedal_max},
      {"brake_pedal_max", p.brake_pedal_max}};
  for (const auto& [k, v] : scalars) os << fmt::format("{} {:.12g}\n", k, v);
  WritePiecewise(os, "max_accel", p.max_accel);
  WritePiecewise(os, "max_brake", p.max_brake);
  WritePiecewise(os, "steer_rate", p.steer_rate);
  std::ofstream f(path);
  if (!f) throw std::runtime_error(fmt::format("{}: cannot open for writing", path));
  f << os.str();
  if (!f) throw std::runtime_error(fmt::format("{}: write failed", path));
}

DynamicsProfile LoadProfile(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw std::runtime_error(fmt::format("{}: cannot open profile", path));
  DynamicsProfile p;
  std::map<std::string, double*> scalars = {
      {"mu", &p.mu},
      {"wheelbase_m", &p.wheelbase_m},
      {"lf_m", &p.lf_m},
      {"lr_m", &p.lr_m},
      {"length_m", &p.length_m},
      {"width_m", &p.width_m},
      {"max_steer_rad", &p.max_steer_rad},
      {"max_speed_mps", &p.max_speed_mps},
      {"lateral_grip", &p.lateral_grip},
      {"throttle_pedal_max", &p.throttle_pedal_max},
      {"brake_pedal_max", &p.brake_pedal_max}};
  std::map<std::string, PiecewiseQuadratic*> funcs = {
      {"max_accel", &p.max_accel}, {"max_brake", &p.max_brake}, {"steer_rate", &p.steer_rate}};
  Parser ps{path};
  std::set<std::string> seen;
  bool format_ok = false;
  std::string line;
  while (std::getline(f, line)) {
    ++ps.line_no;
    std::istringstream in(line);
    std::string key;
    if (!(in >> key) || key[0] == '#') continue;
    if (!format_ok) {
      std::string name, version;
      in >> name >> version;
      if (key != "format" || name != "autonovi-profile" || version != "1")
        ps.Fail("expected 'format autonovi-profile 1' as first line");
      format_ok = true;
      continue;
    }
    const bool is_piece = key.size() > 6 && key.compare(key.size() - 6, 6, ".piece") == 0;
    if (!is_piece && !seen.insert(key).second) ps.Fail("duplicate key " + key);
    if (key == "vehicle") {
      if (!(in >> p.vehicle)) ps.Fail("vehicle: missing name");
      continue;
    }
    if (auto it = scalars.find(key); it != scalars.end()) {
      const auto v = ps.Numbers(in, key);
      if (v.size() != 1) ps.Fail(key + ": expected one number");
      *it->second = v[0];
      continue;
    }
    const auto dot = key.find('.');
    const auto fit = funcs.find(key.substr(0, dot));
    if (dot == std::string::npos || fit == funcs.end()) ps.Fail("unknown key " + key);
    const std::string part = key.substr(dot + 1);
    const auto v = ps.Numbers(in, key);
    if (part == "breaks") {
      fit->second->breaks = v;
    } else if (part == "piece") {
      if (v.size() != 3) ps.Fail(key + ": expected 3 coefficients");
      fit->second->coeffs.push_back({v[0], v[1], v[2]});
    } else {
      ps.Fail("unknown key " + key);
    }
  }
  ps.line_no = 0;
  if (!format_ok) ps.Fail("empty profile (no 'format' line)");
  for (const char* k : {"vehicle"}) if (!seen.count(k)) ps.Fail(std::string("missing key ") + k);
  for (const auto& [k, v] : scalars) {
    if (!seen.count(k)) ps.Fail("missing key " + k);
    (void)v;
  }
  for (const auto& [k, fn] : funcs) {
    if (!seen.count(k + ".breaks")) ps.Fail("missing key " + k + ".breaks");
    CheckPiecewise(ps, k, *fn);
  }
  if (!(p.mu > 0.0) || !(p.wheelbase_m > 0.0) || !(p.max_steer_rad > 0.0) ||
      !(p.max_speed_mps > 0.0) || p.lateral_grip < 0.0)
    ps.Fail("mu, wheelbase_m, max_steer_rad, max_speed_mps must be > 0, lateral_grip >= 0");
  return p;
}

}  // namespace autonovi::dynamics
