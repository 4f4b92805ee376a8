// Trajectory sampling (paper, section "Trajectory Sampling").
//
// Candidate controls u_c = (target speed v_c, target steering phi_c), held over
// the horizon and tracked by the closed-loop rollout q (EvolveToward):
//   1. the guide candidate: the largest collision-free speed at phi' found by
//      forward projection, searching down from v' in even steps to 0 (always a
//      candidate, collision-free or not);
//   2. an even grid around (v', phi'): speeds over
//      [v' - speed_span_below, v' + speed_span_above] and steering offsets over
//      curvature kappa' +- kappa_span, kappa_span = lateral_accel_span / v^2
//      (clamped), phi = atan(L kappa); the behaviour state scales and biases it;
//   3. a small grid around the previous step's solution (v_{t-1}, phi_{t-1});
//   4. a few wide-steer candidates (swerves, braking and steering combined) out
//      to the profile's lateral limit a_lat,max / v^2 when that exceeds the grid;
//   5. with a stop point binding (SamplingInput::stop_distance_m), the stopping
//      control: target v' at phi', capped at every step by the braking curve
//      to rest d ahead (BrakingCurve::NextSpeed of the distance left), so the
//      ego drives on at v', brakes at b and comes to rest d ahead. Every
//      other candidate holds a constant target over the horizon, and one that
//      stays clear of a stop d ahead has v_c <= d / tau: alone they re-impose
//      the creep the paper's d / tau cap gives (d decays as exp(-t / tau),
//      about 10 s for the last metres). S judges it as the constant v'
//      candidate: its target is never above v', so its speeds never exceed
//      that candidate's, nor its lateral accelerations.
// Each candidate is discarded when S (profile.Feasible) rejects it; otherwise it
// is forward-integrated with q at the sample times t_i = i dt, i = 0..K.
//
// Braking envelopes (issue "Comfortable driving", with the ride envelope on:
// `--ride`; otherwise ride_decel_mps2 is +inf and both are the vehicle's).
// q speeds up within DynamicsProfile::RideAccel. It brakes within one of
// two envelopes, a candidate's `brake`:
//   * kRide, at most ride_decel_mps2 (3.85 m/s^2, inside nuPlan's comfort
//     bound): the grid (2.) and the previous-solution grid (3.), and the guide
//     candidate (1.) searched within it;
//   * kFull, the vehicle's A(v, -1): the swerves (4.), the stopping control
//     (5., whose braking curve already bounds it once on the curve), and a
//     second guide candidate searched within it when no speed brakes clear
//     of every control obstacle within the ride envelope.
// The full-envelope candidates are always there, so an obstacle that only
// hard braking avoids is avoided over the whole horizon, not once the horizon
// has shrunk to it. S and the rollouts use the candidate's envelope, and the
// speed loop is held to the chosen one's (PlanResult::max_decel_mps2). Which
// to take is the cost's: slowing at the ride bound keeps the speeds nearer
// the reference (c_vel) and covers more road (c_prog) than slowing harder to
// the same target, while c_accel (|vdot| summed) is the same for both.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "controller/control_obstacle.h"
#include "controller/stop_point.h"
#include "dynamics/profile.h"

namespace autonovi {

struct SamplingConfig {
  int candidate_count = 150;            // total C, guide and previous-solution samples included
  double previous_fraction = 0.15;      // share of C around the previous solution
  double speed_span_below_mps = 8.0;
  double speed_span_above_mps = 1.0;
  double lateral_accel_span_mps2 = 2.5;  // steering grid spans kappa' +- a / v^2
  double min_curvature_span_1pm = 0.004;
  double max_curvature_span_1pm = 0.25;
  double min_span_speed_mps = 3.0;      // v floor in a / v^2
  double previous_speed_step_mps = 0.5;
  double previous_curvature_fraction = 0.15;  // previous-grid steer spacing / kappa_span
  int guide_speed_steps = 12;           // forward-projection steps from v' down to 0
  // Wide-steer candidates beyond the grid (swerves): curvature offsets
  // +-f kappa_lim for f in wide_steer_fractions, kappa_lim = a_lat,max / v^2
  // (profile.LateralAccelLimit()), at speeds v' - j wide_speed_step_mps,
  // j = 0..wide_speed_count-1. Only added when kappa_lim exceeds the grid span;
  // S still rejects the ones the tyres cannot hold. Taken out of the grid's share.
  std::vector<double> wide_steer_fractions{0.4, 0.7, 1.0};
  int wide_speed_count = 3;
  double wide_speed_step_mps = 2.0;
};

// Behaviour-state adjustments (controller/behavior.h supplies them).
struct SamplingBias {
  double steer_span_scale = 1.0;     // < 1 keeps the ego tight on the centre line (turns)
  double steer_bias_1pm = 0.0;       // curvature offset of the steering grid centre
  double max_steer_offset_rad = 1e9;  // |phi_c - phi'| limit (BehaviorParams::steer_range_rad)
  double speed_span_scale = 1.0;
  double previous_fraction = -1.0;   // >= 0 overrides SamplingConfig::previous_fraction
  double max_speed_mps = std::numeric_limits<double>::infinity();  // hard cap (rules, waiting)
};

enum class CandidateSource : std::uint8_t { kGuide, kGrid, kPrevious, kEmergency, kStop };
const char* ToString(CandidateSource s);

struct Candidate {
  double speed_mps = 0.0;   // v_c
  // +inf: v_c is the target at every step; finite (the stopping control):
  // the target is capped by the braking curve to rest this far ahead (StopTarget).
  double stop_distance_m = std::numeric_limits<double>::infinity();
  double steer_rad = 0.0;   // phi_c
  // Its braking (header "Braking envelopes"): the ride envelope or the
  // vehicle's whole one; the speed loop is held to the same (PlanResult).
  dynamics::BrakeEnvelope brake = dynamics::BrakeEnvelope::kFull;
  CandidateSource source = CandidateSource::kGrid;
  bool feasible = false;    // S(u_c, X)
  bool rolled_out = false;  // its trajectory is stored (CandidateSet::traj)
  CollisionHit hit;         // first collision within the full horizon
};

// A candidate's speed target for the step after speed v, with `covered_m`
// driven since sample 0: v_c, capped for a stopping control by
// curve.NextSpeed(stop_distance_m - covered_m, v, dt).
double StopTarget(double target_mps, double stop_distance_m, const BrakingCurve& curve,
                  double covered_m, double v_mps, double dt_s);

// Forward-integrates q from x0: out[0] = x0, out[i] = q(out[i-1], u_i, dt)
// with u_i = (StopTarget(v_c, ...) from state i-1, phi_c); the distance
// covered is summed by trapezoids of the speeds.
void Rollout(const dynamics::KinematicState& x0, double speed_mps, double steer_rad, double dt_s,
             int num_intervals, const dynamics::DynamicsProfile& profile,
             dynamics::KinematicState* out,
             double stop_distance_m = std::numeric_limits<double>::infinity(),
             const BrakingCurve& curve = BrakingCurve{},
             dynamics::BrakeEnvelope brake = dynamics::BrakeEnvelope::kFull);

// The speed command the trackers follow for candidate c with trajectory
// `traj`: v_c, or for a stopping control the speed its profile reaches after
// one dt (the target of its first step).
double CommandSpeed(const Candidate& c, const dynamics::KinematicState* traj);
// The acceleration that command carries (the speed loop's feed-forward): for
// a stopping control the profile's acceleration over its second step, where
// the trackers are headed once at the command; 0 for a set-point v_c, which
// the rollout reaches and then holds.
double CommandAccel(const Candidate& c, const dynamics::KinematicState* traj, int num_intervals,
                    double dt_s);

// The same rollouts for many controls from one start state, separably.
// dynamics::EvolveToward steps the speed by the deadbeat acceleration
// a = clamp((v' - v) / dt, A(v, -1), RideAccel(v)) (RideAccel = A(v, +1) unless
// the ride envelope is on) and the steering by the rate
// r = clamp((phi' - phi) / dt, Phi(phi, -1), Phi(phi, +1)): v_i depends on v'
// alone and phi_i on phi' alone. So each distinct v' gets one speed profile
// v_0..v_K, each distinct phi' one steering profile phi_0..phi_K with
// tan(phi_mid,i), phi_mid,i = (phi_{i-1} + phi_i) / 2, and a rollout only
// integrates the pose (eq. motionequations, as dynamics::EvolveToward does):
//   v_mid = (v_{i-1} + v_i) / 2,  omega = v_mid tan(phi_mid) / L,
//   theta_mid = theta + omega dt / 2,  p += v_mid dt (cos, sin)(theta_mid),
//   theta += omega dt,
// with (cos, sin)(theta) carried by rotations through omega dt / 2 (a series,
// SmallAngleCosSin) instead of two trigonometric calls per step.
// Rollout() equals the Rollout above to ~1e-12 m / rad
// (tests/controller/rollout_equivalence_test.cc checks it against EvolveToward).
class SeparableRollout {
 public:
  // Forgets the profiles; keeps the storage, reserved for max_keys distinct
  // speeds and steerings (no allocation once that many have been seen).
  void Reset(const dynamics::KinematicState& x0, double dt_s, int num_intervals,
             const dynamics::DynamicsProfile* profile, int max_keys = 0);
  void Rollout(double speed_mps, double steer_rad, dynamics::KinematicState* out,
               double stop_distance_m = std::numeric_limits<double>::infinity(),
               dynamics::BrakeEnvelope brake = dynamics::BrakeEnvelope::kFull);
  void set_braking(const BrakingCurve& curve) { curve_ = curve; }
  int num_speed_profiles() const { return static_cast<int>(speed_keys_.size()); }
  int num_steer_profiles() const { return static_cast<int>(steer_keys_.size()); }
  // v_0..v_K: the speeds of every Rollout toward this target speed (and stop).
  const double* SpeedProfile(double speed_mps,
                             double stop_distance_m = std::numeric_limits<double>::infinity(),
                             dynamics::BrakeEnvelope brake = dynamics::BrakeEnvelope::kFull);

 private:
  const double* SteerProfile(double steer_rad, const double** tan_mid);  // phi_0..phi_K
  dynamics::KinematicState x0_;
  double dt_ = 0.1;
  int k_ = 0;
  const dynamics::DynamicsProfile* p_ = nullptr;
  BrakingCurve curve_;
  std::vector<double> speed_keys_, stop_keys_, speed_rows_;   // rows of K + 1
  std::vector<dynamics::BrakeEnvelope> brake_keys_;
  std::vector<double> steer_keys_, steer_rows_, tan_rows_;  // rows of K + 1
};

// Candidates and their rollouts, stored contiguously (candidate-major).
class CandidateSet {
 public:
  void Reset(int num_samples, int capacity);
  int size() const { return static_cast<int>(cands_.size()); }
  int num_samples() const { return num_samples_; }
  Candidate& operator[](int c) { return cands_[static_cast<size_t>(c)]; }
  const Candidate& operator[](int c) const { return cands_[static_cast<size_t>(c)]; }
  dynamics::KinematicState* traj(int c) {
    return states_.data() + static_cast<size_t>(c) * static_cast<size_t>(num_samples_);
  }
  const dynamics::KinematicState* traj(int c) const {
    return states_.data() + static_cast<size_t>(c) * static_cast<size_t>(num_samples_);
  }
  int Add(const Candidate& c);  // returns the index; grows storage if needed
  void PopBack();               // removes the last candidate
  // Rolls a feasible candidate out if it is not yet (deferred rollouts).
  void EnsureRollout(int c);
  SeparableRollout& rollouts() { return rollouts_; }
  dynamics::SeparableFeasibility& feasibility() { return feasibility_; }

 private:
  SeparableRollout rollouts_;
  dynamics::SeparableFeasibility feasibility_;
  int num_samples_ = 0;
  std::vector<Candidate> cands_;
  std::vector<dynamics::KinematicState> states_;
};

struct SamplingInput {
  dynamics::KinematicState ego;
  double guide_speed_mps = 0.0;   // v'
  double guide_steer_rad = 0.0;   // phi'
  bool has_previous = false;
  double previous_speed_mps = 0.0;
  double previous_steer_rad = 0.0;
  double dt_s = 0.1;
  int num_intervals = 30;         // K
  // Leave the feasible grid and previous-solution candidates without their
  // rollout (rolled_out false) for CandidateSet::EnsureRollout on demand; the
  // guide candidate is always rolled out (its projection checks collisions).
  bool defer_rollouts = false;
  // Distance from the ego to where it must be at rest (the binding stop
  // point, less what the collision check keeps clear ahead): +inf without one.
  double stop_distance_m = std::numeric_limits<double>::infinity();
  BrakingCurve braking;           // of the stopping control (stop_point.h)
};

// Fills `out` with the candidates (feasibility decided, feasible ones rolled
// out; only the guide candidate is collision-checked here, with `checker`).
void SampleCandidates(const SamplingInput& in, const SamplingBias& bias,
                      const dynamics::DynamicsProfile& profile, const SamplingConfig& config,
                      const CollisionChecker& checker, CandidateSet* out);

// Half-width of the steering grid in curvature (1/m) at speed v.
double CurvatureSpan(double speed_mps, const SamplingConfig& config);

}  // namespace autonovi
