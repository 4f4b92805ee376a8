// The data-driven vehicle dynamics profile as the planner sees it (paper,
// section "Data-driven Vehicle Dynamics Model"): A(v, u_t), Phi(phi, u_s) and
// the feasibility function S(u, X), fitted from profiling trials on the
// physics model (dynamics/profiling.h) and stored one file per vehicle and
// friction under dynamics/profiles/.
//
// This header is the contract between dynamics/ and controller/.
#pragma once

#include <array>
#include <limits>
#include <string>
#include <vector>

namespace autonovi::dynamics {

// Piecewise quadratic y(x) = c0 + c1 (x - x_k) + c2 (x - x_k)^2 on [x_k, x_{k+1}).
// Outside [breaks.front(), breaks.back()] the end pieces are evaluated (extrapolated).
struct PiecewiseQuadratic {
  std::vector<double> breaks;                 // size = pieces + 1, increasing
  std::vector<std::array<double, 3>> coeffs;  // size = pieces
  double Eval(double x) const;
};

// Planner-side state X_e (the parts q and S use). Position is the centre of mass.
struct KinematicState {
  double x_m = 0.0;
  double y_m = 0.0;
  double heading_rad = 0.0;
  double speed_mps = 0.0;
  double steer_rad = 0.0;  // road-wheel angle phi
};

// The speed loop's acceleration bound when speeding up: nuPlan's comfort bound
// for longitudinal acceleration, 2.40 m/s^2, less 0.2 m/s^2 for the tracker's
// error (the physics ego reaches the demand within 0.06 m/s^2 from below; the
// integral and the force model's mismatch could push it the other way).
// Pinned by pid_test SpeedingUpStaysWithinTheComfortBound.
inline constexpr double kRideAccelMps2 = 2.2;
// Braking in normal driving: nuPlan's comfort bound of -4.05 m/s^2 less the
// same 0.2 m/s^2 for the tracker. Pinned by pid_test
// RideBrakingStaysWithinTheComfortBound.
inline constexpr double kRideDecelMps2 = 3.85;

// Which braking a closed-loop transition may use: the ride envelope (normal
// driving, at most ride_decel_mps2) or the vehicle's whole envelope A(v, -1)
// (an emergency stop: as hard as the tyres allow).
enum class BrakeEnvelope : unsigned char { kRide, kFull };

struct DynamicsProfile {
  std::string vehicle;          // "hatchback" | "sports" | "suv"
  double mu = 1.0;              // road friction the profile was fitted for
  double wheelbase_m = 2.5;     // L_f + L_r
  double lf_m = 1.1;
  double lr_m = 1.4;
  double length_m = 4.0;
  double width_m = 1.8;
  double max_steer_rad = 1.0;   // phi_max
  double max_speed_mps = 50.0;  // v_max reached in the throttle trial
  PiecewiseQuadratic max_accel;  // m/s^2 at u_t = +1 as a function of speed (>= 0)
  PiecewiseQuadratic max_brake;  // m/s^2 deceleration magnitude at u_t = -1 vs speed (>= 0)
  PiecewiseQuadratic steer_rate; // rad/s at |u_s| = 1 as a function of |phi| (>= 0)

  // --- Added by the dynamics work (fields appended, existing ones unchanged) ---
  // Vehicle-specific lateral grip: the lateral limit of eq. latslip uses the
  // effective friction mu_lat = mu * lateral_grip, where lateral_grip is the
  // steady lateral acceleration the cornering trials reached on this road
  // divided by mu g (tire peak, load sensitivity from lateral load transfer and
  // the SUV's rollover threshold all lower it; see dynamics/profiling.h).
  // 1.0 reproduces the paper's v = sqrt(mu r g) exactly.
  double lateral_grip = 1.0;
  // Physical pedal fraction that u_t = +1 / -1 stands for: the highest constant
  // throttle / brake effort with which the profiling trials lost no traction
  // (no wheel spin / no lock-up). The PID clamps its output to these.
  double throttle_pedal_max = 1.0;
  double brake_pedal_max = 1.0;
  // The ride envelope of the closed loop (issue "Comfortable driving"): the
  // speed loop demands at most this acceleration when speeding up, so q
  // (EvolveToward, the rollouts, S's closed-loop states) speeds up at
  // RideAccel(v) = min(A(v, +1), drive_accel_max_mps2). Braking keeps the full
  // envelope A(v, -1): an emergency stop stays as hard as the tyres allow.
  // +inf (the default, the paper's closed loop): the whole throttle envelope;
  // `autonovi run --ride` sets kRideAccelMps2. Not a fitted quantity: not
  // stored in profile files.
  double drive_accel_max_mps2 = std::numeric_limits<double>::infinity();
  // The ride envelope's braking bound (BrakeEnvelope::kRide); +inf by default
  // (kRide brakes as kFull), `--ride` sets kRideDecelMps2. Not stored either.
  double ride_decel_mps2 = std::numeric_limits<double>::infinity();

  // mu * lateral_grip * g (m/s^2): the lateral acceleration limit used by
  // MaxSpeedForRadius, MaxSteerForSpeed and Feasible.
  double LateralAccelLimit() const;

  // A(v, u_t): longitudinal acceleration, u_t in [-1, 1].
  double A(double v_mps, double u_t) const;
  // The closed loop's speeding-up acceleration, min(A(v, +1), drive_accel_max_mps2).
  double RideAccel(double v_mps) const;
  // The closed loop's braking (<= 0): A(v, -1), or for kRide no harder than
  // -ride_decel_mps2.
  double BrakeAccel(double v_mps, BrakeEnvelope e) const;
  // Phi(phi, u_s): steering rate, u_s in [-1, 1] (sign gives direction).
  double Phi(double phi_rad, double u_s) const;
  // Lateral limit v = sqrt(mu r g) (paper eq. latslip).
  double MaxSpeedForRadius(double radius_m) const;
  // Feasible steering for a speed, phi = atan((L_f + L_r) mu g / v^2)
  // (paper eq. latslip_steering), clamped to phi_max.
  double MaxSteerForSpeed(double v_mps) const;
  // S(u, X): false when holding target speed v' and steering phi' from state x
  // would exceed the lateral limit, or the acceleration needed over `horizon_s`
  // exceeds A's envelope.
  // The closed-loop states brake within envelope e.
  bool Feasible(const KinematicState& x, double target_speed_mps, double target_steer_rad,
                double horizon_s, BrakeEnvelope e = BrakeEnvelope::kFull) const;
};

// The last argument and value of a pure function of one double: the speed
// and steering of a transition (S, rollouts) repeat their argument once they
// reach their target, so A, Phi and tan are evaluated once per repeat.
struct LastValue {
  double arg = std::numeric_limits<double>::quiet_NaN(), value = 0.0;
  template <typename F>
  double Get(double x, F f) {
    if (!(x == arg)) {
      arg = x;
      value = f();
    }
    return value;
  }
};

// S for many targets from one state and horizon: the speed half and the
// steering half of DynamicsProfile::Feasible depend on the target speed alone
// and on the target steering alone, so they are computed once per distinct
// value (a candidate grid shares few of each) and combined per target by the
// lateral checks. Verdicts equal Feasible's bit for bit. The caches grow to the
// number of distinct values and are reused after Reset (no allocation once
// warm).
class SeparableFeasibility {
 public:
  static constexpr int kSteps = 8;  // as in Feasible
  // max_keys: storage reserved for that many distinct speeds and steerings.
  void Reset(const DynamicsProfile* profile, const KinematicState& x, double horizon_s,
             int max_keys = 0);
  bool Feasible(double target_speed_mps, double target_steer_rad,
                BrakeEnvelope e = BrakeEnvelope::kFull);

 private:
  struct Half {
    double key = 0.0;
    BrakeEnvelope envelope = BrakeEnvelope::kFull;  // speed halves only
    bool ok = false;                      // its own checks pass
    double target = 0.0;                  // v'^2, or |tan phi'|
    std::array<double, kSteps> steps{};   // the same along the 8 states
  };
  const Half& SpeedHalf(double v1, BrakeEnvelope e);
  const Half& SteerHalf(double p1);
  const DynamicsProfile* p_ = nullptr;
  KinematicState x_;
  double horizon_s_ = 0.0;
  bool state_ok_ = false;
  std::vector<Half> speeds_, steers_;
  size_t n_speeds_ = 0, n_steers_ = 0;
};

// Standard gravity used by the lateral limit (m/s^2).
inline constexpr double kGravityMps2 = 9.81;

// Steady-state lateral acceleration of the kinematic model, v^2 |tan(phi)| / L (m/s^2).
double KinematicLateralAccel(double v_mps, double steer_rad, double wheelbase_m);

// Linear blend (1 - w) a + w b of two piecewise quadratics, exact on the union of
// their breakpoints (both are re-expanded on each refined piece).
PiecewiseQuadratic BlendPiecewise(const PiecewiseQuadratic& a, const PiecewiseQuadratic& b,
                                  double w);
// Blend of two profiles of the same vehicle (scalars and functions), w in [0, 1].
DynamicsProfile BlendProfiles(const DynamicsProfile& a, const DynamicsProfile& b, double w);
// "suv_mu0.7.txt": file name of a checked-in profile (mu printed with one
// decimal when it has one, else two).
std::string ProfileFileName(const std::string& vehicle, double mu);
// The friction values shipped under dynamics/profiles/.
std::vector<double> ProfileMus();

// Loads a profile file; throws std::runtime_error naming the file and problem.
DynamicsProfile LoadProfile(const std::string& path);
void SaveProfile(const DynamicsProfile& p, const std::string& path);
// Checked-in profile for a vehicle and friction: exact file for mu in
// {0.3, 0.7, 1.0}, linear interpolation of the neighbouring profiles between.
DynamicsProfile ProfileFor(const std::string& vehicle, double mu, const std::string& profile_dir);

// q(X, u, t): the paper's kinematic bicycle model (eq. motionequations) driven
// by A and Phi, integrated over dt with the control held constant.
KinematicState Evolve(const KinematicState& x, double u_t, double u_s, double dt_s,
                      const DynamicsProfile& p);
// The closed-loop version used for candidate rollouts: the speed and steering
// PIDs track (target_speed, target_steer) as fast as A and Phi allow,
// speeding up within RideAccel and braking within envelope e.
KinematicState EvolveToward(const KinematicState& x, double target_speed_mps,
                            double target_steer_rad, double dt_s, const DynamicsProfile& p,
                            BrakeEnvelope e = BrakeEnvelope::kFull);

}  // namespace autonovi::dynamics
