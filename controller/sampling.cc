#include "controller/sampling.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace autonovi {

const char* ToString(CandidateSource s) {
  switch (s) {
    case CandidateSource::kGuide: return "guide";
    case CandidateSource::kGrid: return "grid";
    case CandidateSource::kPrevious: return "previous";
    case CandidateSource::kEmergency: return "emergency";
    case CandidateSource::kStop: return "stop";
  }
  return "grid";
}

void CandidateSet::Reset(int num_samples, int capacity) {
  num_samples_ = num_samples;
  cands_.clear();
  cands_.reserve(static_cast<size_t>(capacity));
  const size_t need = static_cast<size_t>(capacity) * static_cast<size_t>(num_samples);
  if (states_.size() < need) states_.resize(need);
}

int CandidateSet::Add(const Candidate& c) {
  cands_.push_back(c);
  const size_t need = cands_.size() * static_cast<size_t>(num_samples_);
  if (states_.size() < need) states_.resize(std::max(need, 2 * states_.size()));
  return static_cast<int>(cands_.size()) - 1;
}

double StopTarget(double target_mps, double stop_distance_m, const BrakingCurve& curve,
                  double covered_m, double v_mps, double dt_s) {
  if (!std::isfinite(stop_distance_m)) return target_mps;
  return std::min(target_mps, curve.NextSpeed(stop_distance_m - covered_m, v_mps, dt_s));
}

void Rollout(const dynamics::KinematicState& x0, double speed_mps, double steer_rad, double dt_s,
             int num_intervals, const dynamics::DynamicsProfile& profile,
             dynamics::KinematicState* out, double stop_distance_m, const BrakingCurve& curve,
             dynamics::BrakeEnvelope brake) {
  out[0] = x0;
  double covered = 0.0;
  for (int i = 1; i <= num_intervals; ++i) {
    const double v = out[i - 1].speed_mps;
    const double v_t = StopTarget(speed_mps, stop_distance_m, curve, covered, v, dt_s);
    out[i] = dynamics::EvolveToward(out[i - 1], v_t, steer_rad, dt_s, profile, brake);
    covered += 0.5 * dt_s * (v + out[i].speed_mps);
  }
}

double CommandSpeed(const Candidate& c, const dynamics::KinematicState* traj) {
  return std::isfinite(c.stop_distance_m) && c.rolled_out ? traj[1].speed_mps : c.speed_mps;
}

double CommandAccel(const Candidate& c, const dynamics::KinematicState* traj, int num_intervals,
                    double dt_s) {
  if (!std::isfinite(c.stop_distance_m) || !c.rolled_out || num_intervals < 2 || !(dt_s > 0.0)) return 0.0;
  return (traj[2].speed_mps - traj[1].speed_mps) / dt_s;
}

void SeparableRollout::Reset(const dynamics::KinematicState& x0, double dt_s, int num_intervals,
                             const dynamics::DynamicsProfile* profile, int max_keys) {
  x0_ = x0;
  dt_ = dt_s;
  k_ = num_intervals;
  p_ = profile;
  speed_keys_.clear();
  stop_keys_.clear();
  brake_keys_.clear();
  speed_rows_.clear();
  steer_keys_.clear();
  steer_rows_.clear();
  tan_rows_.clear();
  const size_t keys = static_cast<size_t>(std::max(0, max_keys));
  const size_t row = static_cast<size_t>(std::max(0, num_intervals) + 1);
  speed_keys_.reserve(keys);
  stop_keys_.reserve(keys);
  brake_keys_.reserve(keys);
  steer_keys_.reserve(keys);
  speed_rows_.reserve(keys * row);
  steer_rows_.reserve(keys * row);
  tan_rows_.reserve(keys * row);
}

namespace {
double Clamp(double x, double lo, double hi) { return x < lo ? lo : (x > hi ? hi : x); }
using dynamics::BrakeEnvelope;
using dynamics::LastValue;
}  // namespace

const double* SeparableRollout::SpeedProfile(double speed_mps, double stop_distance_m,
                                             dynamics::BrakeEnvelope brake) {
  const size_t row = static_cast<size_t>(k_ + 1);
  const bool stop = std::isfinite(stop_distance_m);
  for (size_t j = 0; j < speed_keys_.size(); ++j) {
    if (speed_keys_[j] == speed_mps && brake_keys_[j] == brake &&
        (stop ? stop_keys_[j] == stop_distance_m : !std::isfinite(stop_keys_[j])))
      return speed_rows_.data() + j * row;
  }
  speed_keys_.push_back(speed_mps);
  stop_keys_.push_back(stop_distance_m);
  brake_keys_.push_back(brake);
  speed_rows_.resize(speed_keys_.size() * row);
  double* v = speed_rows_.data() + (speed_keys_.size() - 1) * row;
  // Speed half of dynamics::EvolveToward (deadbeat within A's envelope)
  // toward StopTarget, as the plain Rollout steps it.
  const double vmax = p_->max_speed_mps;
  double v_t = Clamp(speed_mps, 0.0, vmax);
  v[0] = x0_.speed_mps;
  double covered = 0.0;
  LastValue up, down;  // once the target is reached v repeats: A is not re-evaluated
  for (int i = 1; i <= k_; ++i) {
    const double vi = v[i - 1];
    if (stop) {
      if (i > 1) covered += 0.5 * dt_ * (v[i - 2] + vi);
      v_t = Clamp(StopTarget(speed_mps, stop_distance_m, curve_, covered, vi, dt_), 0.0, vmax);
    } else if (vi == v_t) {  // reached: a = +0 from here on, so v stays what vi + 0 gives
      std::fill(v + i, v + k_ + 1, Clamp(vi + 0.0, 0.0, vmax));
      break;
    }
    const double a_need = (v_t - vi) / dt_;
    double a = a_need >= 0.0 ? std::min(a_need, up.Get(vi, [&] { return p_->RideAccel(vi); }))
                             : std::max(a_need, down.Get(vi, [&] { return p_->BrakeAccel(vi, brake); }));
    if (!std::isfinite(a)) a = 0.0;
    v[i] = Clamp(vi + a * dt_, 0.0, vmax);
  }
  return v;
}

const double* SeparableRollout::SteerProfile(double steer_rad, const double** tan_mid) {
  const size_t row = static_cast<size_t>(k_ + 1);
  for (size_t j = 0; j < steer_keys_.size(); ++j) {
    if (steer_keys_[j] == steer_rad) {
      *tan_mid = tan_rows_.data() + j * row;
      return steer_rows_.data() + j * row;
    }
  }
  steer_keys_.push_back(steer_rad);
  steer_rows_.resize(steer_keys_.size() * row);
  tan_rows_.resize(steer_keys_.size() * row);
  double* phi = steer_rows_.data() + (steer_keys_.size() - 1) * row;
  double* tn = tan_rows_.data() + (steer_keys_.size() - 1) * row;
  // Steering half of dynamics::EvolveToward (deadbeat within Phi's envelope).
  const double pmax = p_->max_steer_rad;
  const double phi_t = Clamp(steer_rad, -pmax, pmax);
  phi[0] = x0_.steer_rad;
  tn[0] = 0.0;  // unused
  LastValue up, down, tangent;  // once the target is reached phi repeats
  for (int i = 1; i <= k_; ++i) {
    const double pi = phi[i - 1];
    if (pi == phi_t) {  // reached: r = +0, so phi stays what pi + 0 gives, phi_mid with it
      const double same = Clamp(pi + 0.0, -pmax, pmax);
      const double t = tangent.Get(same, [&] { return std::tan(same); });
      std::fill(phi + i, phi + k_ + 1, same);
      std::fill(tn + i, tn + k_ + 1, t);
      break;
    }
    const double r_need = (phi_t - pi) / dt_;
    double r = r_need >= 0.0 ? std::min(r_need, up.Get(pi, [&] { return p_->Phi(pi, 1.0); }))
                             : std::max(r_need, down.Get(pi, [&] { return p_->Phi(pi, -1.0); }));
    if (!std::isfinite(r)) r = 0.0;
    phi[i] = Clamp(pi + r * dt_, -pmax, pmax);
    const double mid = 0.5 * (pi + phi[i]);
    tn[i] = tangent.Get(mid, [&] { return std::tan(mid); });
  }
  *tan_mid = tn;
  return phi;
}

void SeparableRollout::Rollout(double speed_mps, double steer_rad, dynamics::KinematicState* out,
                               double stop_distance_m, dynamics::BrakeEnvelope brake) {
  const double* v = SpeedProfile(speed_mps, stop_distance_m, brake);
  const double* tn = nullptr;
  const double* phi = SteerProfile(steer_rad, &tn);
  const double inv_l = 1.0 / std::max(p_->wheelbase_m, 1e-9);
  out[0] = x0_;
  if (!(dt_ > 0.0)) {  // EvolveToward holds the state for dt <= 0
    std::fill(out + 1, out + k_ + 1, x0_);
    return;
  }
  double x = x0_.x_m, y = x0_.y_m, h = x0_.heading_rad;
  double ch = std::cos(h), sh = std::sin(h);  // (cos, sin)(theta_{i-1})
  double last_half = std::numeric_limits<double>::quiet_NaN(), cd = 1.0, sd = 0.0;
  for (int i = 1; i <= k_; ++i) {
    const double vm = 0.5 * (v[i - 1] + v[i]);
    const double omega = vm * tn[i] * inv_l;
    const double half = 0.5 * omega * dt_;
    double cm, sm;  // (cos, sin)(theta_mid)
    if (std::fabs(half) <= kMaxSeriesStepRad) {
      if (!(half == last_half)) {  // a constant yaw rate repeats the rotation
        last_half = half;
        SmallAngleCosSin(half, &cd, &sd);
      }
      cm = cd * ch - sd * sh;
      sm = sd * ch + cd * sh;
      ch = cd * cm - sd * sm;
      sh = sd * cm + cd * sm;
    } else {
      cm = std::cos(h + half);
      sm = std::sin(h + half);
      ch = std::cos(h + omega * dt_);
      sh = std::sin(h + omega * dt_);
    }
    x += vm * cm * dt_;
    y += vm * sm * dt_;
    h += omega * dt_;
    dynamics::KinematicState& o = out[i];
    o.x_m = x;
    o.y_m = y;
    o.heading_rad = h;
    o.speed_mps = v[i];
    o.steer_rad = phi[i];
  }
}

double CurvatureSpan(double speed_mps, const SamplingConfig& config) {
  const double v = std::max(speed_mps, config.min_span_speed_mps);
  return std::clamp(config.lateral_accel_span_mps2 / (v * v), config.min_curvature_span_1pm,
                    config.max_curvature_span_1pm);
}

namespace {

struct Context {
  const SamplingInput& in;
  const SamplingBias& bias;
  const dynamics::DynamicsProfile& profile;
  const SamplingConfig& config;
  CandidateSet* out;
};

double Horizon(const SamplingInput& in) { return in.dt_s * in.num_intervals; }

// Adds a candidate, decides S and rolls it out when feasible.
int AddCandidate(const Context& cx, double v, double phi, CandidateSource src, BrakeEnvelope brake) {
  Candidate c;
  c.speed_mps = std::clamp(v, 0.0, std::min(cx.bias.max_speed_mps, cx.profile.max_speed_mps));
  c.steer_rad = std::clamp(phi, -cx.profile.max_steer_rad, cx.profile.max_steer_rad);
  c.source = src;
  c.brake = brake;
  c.feasible = cx.out->feasibility().Feasible(c.speed_mps, c.steer_rad, brake);
  const int idx = cx.out->Add(c);
  if (!cx.in.defer_rollouts) cx.out->EnsureRollout(idx);
  return idx;
}

// Steering for a curvature offset from phi', limited by the behaviour state.
double SteerAt(const Context& cx, double dkappa) {
  const double L = cx.profile.wheelbase_m;
  const double kappa0 = std::tan(cx.in.guide_steer_rad) / L;
  const double phi = std::atan(L * (kappa0 + cx.bias.steer_bias_1pm + dkappa));
  const double lim = cx.bias.max_steer_offset_rad;
  return std::clamp(phi, cx.in.guide_steer_rad - lim, cx.in.guide_steer_rad + lim);
}

// 1. Largest collision-free speed at phi' by forward projection, v' down to 0,
// braking within `brake`. Returns whether it is collision-free.
bool AddGuideCandidate(const Context& cx, const CollisionChecker& checker, BrakeEnvelope brake) {
  const int steps = std::max(1, cx.config.guide_speed_steps);
  const double v0 = std::min(cx.in.guide_speed_mps, cx.bias.max_speed_mps);
  const double phi = cx.in.guide_steer_rad;
  const int idx = cx.out->Add(Candidate{});
  Candidate best;
  best.source = CandidateSource::kGuide;
  best.brake = brake;
  best.speed_mps = std::max(0.0, v0);
  best.steer_rad = phi;
  int best_sample = -1;  // latest first collision among feasible trials (if none is free)
  const int n = cx.in.num_intervals + 1;
  // Trial rollouts go to the slot after idx, the winner is copied into idx.
  const int scratch = cx.out->Add(Candidate{});
  for (int j = 0; j <= steps; ++j) {
    const double v = std::max(0.0, v0 * (1.0 - static_cast<double>(j) / steps));
    if (!cx.out->feasibility().Feasible(v, phi, brake)) continue;
    dynamics::KinematicState* tr = cx.out->traj(scratch);
    cx.out->rollouts().Rollout(v, phi, tr, std::numeric_limits<double>::infinity(), brake);
    const CollisionHit hit = checker.Check(tr, n);
    const int first = hit.collides() ? hit.sample : n;
    if (first > best_sample) {
      best_sample = first;
      best.speed_mps = v;
      best.feasible = true;
      best.rolled_out = true;
      best.hit = hit;
      std::copy(tr, tr + n, cx.out->traj(idx));
    }
    if (!hit.collides()) break;
  }
  (*cx.out)[idx] = best;
  // Drop the scratch slot (it is the last one).
  cx.out->PopBack();
  return best.feasible && !best.hit.collides();
}

// 2. Even grid around (v', phi').
void AddGrid(const Context& cx, int count) {
  if (count <= 0) return;
  const int n_s = std::clamp(static_cast<int>(std::lround(std::sqrt(2.0 * count))), 1, count);
  const int n_v = (count + n_s - 1) / n_s;
  const double scale = cx.bias.speed_span_scale;
  const double v_lo = std::max(0.0, cx.in.guide_speed_mps - cx.config.speed_span_below_mps * scale);
  const double v_hi = cx.in.guide_speed_mps + cx.config.speed_span_above_mps * scale;
  const double span =
      CurvatureSpan(std::max(cx.in.ego.speed_mps, cx.in.guide_speed_mps), cx.config) *
      cx.bias.steer_span_scale;
  for (int k = 0; k < count; ++k) {
    const int iv = k % n_v, is = k / n_v;
    const double v = n_v > 1 ? v_lo + (v_hi - v_lo) * iv / (n_v - 1) : cx.in.guide_speed_mps;
    const double dk = n_s > 1 ? -span + 2.0 * span * is / (n_s - 1) : 0.0;
    AddCandidate(cx, v, SteerAt(cx, dk), CandidateSource::kGrid, BrakeEnvelope::kRide);
  }
}

// 3. Small grid around the previous solution (v_{t-1}, phi_{t-1}).
void AddPrevious(const Context& cx, int count) {
  if (count <= 0) return;
  const double L = cx.profile.wheelbase_m;
  const int n_ps = (count + 2) / 3;
  const double span =
      CurvatureSpan(std::max(cx.in.ego.speed_mps, cx.in.guide_speed_mps), cx.config) *
      cx.bias.steer_span_scale;
  const double dk = cx.config.previous_curvature_fraction * span;
  const double kappa_prev = std::tan(cx.in.previous_steer_rad) / L;
  for (int k = 0; k < count; ++k) {
    const int iv = k % 3, is = k / 3;
    const double v = cx.in.previous_speed_mps + (iv - 1) * cx.config.previous_speed_step_mps;
    const double off = (is - 0.5 * (n_ps - 1)) * dk;
    double phi = std::atan(L * (kappa_prev + off));
    const double lim = cx.bias.max_steer_offset_rad;
    phi = std::clamp(phi, cx.in.guide_steer_rad - lim, cx.in.guide_steer_rad + lim);
    AddCandidate(cx, v, phi, CandidateSource::kPrevious, BrakeEnvelope::kRide);
  }
}

// Wide-steer curvature half-range at speed v: a_lat,max / v^2 (1/m), 0 when the
// grid already covers it.
double WideSpan(const Context& cx) {
  const double v = std::max({cx.in.ego.speed_mps, cx.in.guide_speed_mps, cx.config.min_span_speed_mps});
  const double grid = CurvatureSpan(v, cx.config) * cx.bias.steer_span_scale;
  const double lim = cx.profile.LateralAccelLimit() / (v * v);
  return lim > grid * 1.05 ? lim : 0.0;
}

int WideCount(const Context& cx) {
  if (WideSpan(cx) <= 0.0) return 0;
  return 2 * static_cast<int>(cx.config.wide_steer_fractions.size()) *
         std::max(0, cx.config.wide_speed_count);
}

// 4. Swerves: +-f kappa_lim at v' and a few lower speeds, at most `count` of
// them (a small candidate count has no room for all).
void AddWide(const Context& cx, int count) {
  const double span = WideSpan(cx);
  if (span <= 0.0) return;
  for (int j = 0; j < cx.config.wide_speed_count; ++j) {
    const double v = std::max(0.0, cx.in.guide_speed_mps - j * cx.config.wide_speed_step_mps);
    for (double f : cx.config.wide_steer_fractions) {
      for (double side : {-1.0, 1.0}) {
        if (count-- <= 0) return;
        AddCandidate(cx, v, SteerAt(cx, side * f * span), CandidateSource::kGrid, BrakeEnvelope::kFull);
      }
    }
  }
}

// 5. The stopping control (header): at rest stop_distance_m ahead.
bool WantsStopCandidate(const SamplingInput& in) {
  return in.stop_distance_m > 0.0 && std::isfinite(in.stop_distance_m) && in.guide_speed_mps > 0.0;
}

void AddStopCandidate(const Context& cx) {
  Candidate c;
  c.speed_mps = std::clamp(cx.in.guide_speed_mps, 0.0, std::min(cx.bias.max_speed_mps, cx.profile.max_speed_mps));
  c.stop_distance_m = cx.in.stop_distance_m;
  c.steer_rad = std::clamp(cx.in.guide_steer_rad, -cx.profile.max_steer_rad, cx.profile.max_steer_rad);
  c.source = CandidateSource::kStop;
  c.brake = BrakeEnvelope::kFull;
  c.feasible = cx.out->feasibility().Feasible(c.speed_mps, c.steer_rad, c.brake);
  const int idx = cx.out->Add(c);
  if (!cx.in.defer_rollouts) cx.out->EnsureRollout(idx);
}

}  // namespace

void CandidateSet::PopBack() { cands_.pop_back(); }

void CandidateSet::EnsureRollout(int c) {
  Candidate& cand = cands_[static_cast<size_t>(c)];
  if (!cand.feasible || cand.rolled_out) return;
  rollouts_.Rollout(cand.speed_mps, cand.steer_rad, traj(c), cand.stop_distance_m, cand.brake);
  cand.rolled_out = true;
}

void SampleCandidates(const SamplingInput& in, const SamplingBias& bias,
                      const dynamics::DynamicsProfile& profile, const SamplingConfig& config,
                      const CollisionChecker& checker, CandidateSet* out) {
  const int total = std::max(1, config.candidate_count);
  out->Reset(in.num_intervals + 1, total + 2);
  out->rollouts().Reset(in.ego, in.dt_s, in.num_intervals, &profile, total + 2);
  out->rollouts().set_braking(in.braking);
  out->feasibility().Reset(&profile, in.ego, Horizon(in), total + 2);
  const Context cx{in, bias, profile, config, out};
  // The guide in the ride envelope; when no speed brakes clear of every
  // obstacle within it, the same search with the vehicle's whole envelope.
  const bool ride_differs = std::isfinite(profile.ride_decel_mps2);
  if (!AddGuideCandidate(cx, checker, BrakeEnvelope::kRide) && ride_differs)
    AddGuideCandidate(cx, checker, BrakeEnvelope::kFull);
  const double frac = bias.previous_fraction >= 0.0 ? bias.previous_fraction
                                                    : config.previous_fraction;
  const int n_prev =
      in.has_previous ? std::clamp(static_cast<int>(std::lround(total * frac)), 0, total - 1) : 0;
  const int n_stop = WantsStopCandidate(in) && total - 1 - n_prev >= 2 ? 1 : 0;
  const int n_wide = std::clamp(WideCount(cx), 0, std::max(0, total - 1 - n_prev - n_stop - 1));
  AddGrid(cx, total - 1 - n_prev - n_stop - n_wide);
  AddPrevious(cx, n_prev);
  if (n_wide > 0) AddWide(cx, n_wide);
  if (n_stop > 0) AddStopCandidate(cx);
}

}  // namespace autonovi
