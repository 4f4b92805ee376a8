// Ground-truth ego physics: a dynamic single-track (bicycle) model with
// nonlinear combined-slip tire forces limited by road friction. This is what
// SUMO displays; the planner only sees it through the fitted profiles
// (dynamics/profile.h), as the paper's ego only saw its physics engine through
// A, Phi and S (section "Data-driven Vehicle Dynamics Model").
//
// Frames and signs: world = SUMO network frame, heading CCW from +x. Body
// velocity (vx forward, vy left) of the centre of mass; yaw rate CCW positive;
// steer = road-wheel angle, positive to the left.
//
// Per axle (two wheels lumped): tire load Fz with longitudinal load transfer
// (m a_x h / L) and lateral load transfer (axle load a_y h / (g track)) acting
// through tire load sensitivity; longitudinal slip kappa = (R w - v_xw) / v_ref,
// slip angle tan(alpha) = v_yw / v_ref with v_ref = max(|v_xw|, 1 m/s).
// Combined slip (similarity method): u = |(C_x kappa, C_a tan alpha)| in N,
// total force F = D sin(C atan(u / (C D))), D = mu_road mu_tire(Fz) Fz, split
// along the slip vector. F never exceeds D (friction circle); past the peak
// (u > u_peak = C D tan(pi / 2C)) it falls towards D sin(C pi / 2): the tire
// skids. Wheel spin is integrated linearly implicitly (stiff at low speed).
// Drive force u_t min(F_max, P / v) split front/rear; brake torque opposes
// wheel rotation and can lock it; aero drag 0.5 rho CdA v^2 and rolling
// resistance. Steering: position servo to u_phi phi_max, rate limited.
// Below 1 m/s the lateral/yaw states are blended to the kinematic model (fully
// dynamic above 3 m/s), and vx is kept >= 0 there: no NaN, no backwards creep.
#pragma once

#include "dynamics/profile.h"
#include "dynamics/vehicle_params.h"

namespace autonovi::dynamics {

struct PhysicsConfig {
  double substep_hz = 500.0;           // fixed internal integration rate (>= 200)
  double kinematic_below_mps = 1.0;    // fully kinematic lateral/yaw below this speed
  double dynamic_above_mps = 3.0;      // fully dynamic above
  double air_density_kgpm3 = 1.2;
  double slip_ref_speed_mps = 1.0;     // v_ref floor of the slip definitions
};

struct PhysicsState {
  double x_m = 0.0;  // centre of mass, world frame
  double y_m = 0.0;
  double heading_rad = 0.0;
  double vx_mps = 0.0;  // body frame
  double vy_mps = 0.0;
  double yaw_rate_radps = 0.0;
  double steer_rad = 0.0;
  double steer_rate_radps = 0.0;  // actuator rate of the last substep
  double wheel_speed_front_radps = 0.0;
  double wheel_speed_rear_radps = 0.0;
  double ax_mps2 = 0.0;  // body-frame acceleration (sum of forces / m) of the last substep
  double ay_mps2 = 0.0;
  double time_s = 0.0;
};

// Tire state of one axle after the last substep.
struct AxleState {
  double load_n = 0.0;
  double slip_ratio = 0.0;      // kappa, > 0 driving (spin), -1 locked
  double slip_angle_rad = 0.0;
  double force_x_n = 0.0;       // tire frame, forward
  double force_y_n = 0.0;       // tire frame, left
  double grip_n = 0.0;          // D: the friction-circle radius
  double utilization = 0.0;     // combined slip / slip at peak force; > 1 means skidding
};

// Worst tire utilisation seen during one Step.
struct StepReport {
  double max_front_utilization = 0.0;
  double max_rear_utilization = 0.0;
  bool skidded = false;  // some axle went past the peak of its force curve
};

class PhysicsModel {
 public:
  // Throws std::invalid_argument for mu outside (0, 2] or substep_hz < 200.
  PhysicsModel(const VehicleParams& params, double road_mu, const PhysicsConfig& config = {});

  // Places the vehicle; wheel speeds are set to free rolling, slips to zero.
  void Reset(const KinematicState& s);
  void Reset(const PhysicsState& s);
  // Advances dt_s (>= 0) with u_t, u_phi in [-1, 1] held (clamped). Uses whole
  // substeps of 1 / substep_hz; a remainder is carried to the next call, so the
  // state is the one at the last whole substep. Throws on non-finite input.
  StepReport Step(double u_t, double u_phi, double dt_s);

  const PhysicsState& state() const { return s_; }
  const AxleState& front() const { return front_; }
  const AxleState& rear() const { return rear_; }
  const VehicleParams& params() const { return p_; }
  double road_mu() const { return mu_; }
  void set_road_mu(double mu);
  double speed_mps() const;  // |(vx, vy)|
  // Planner-side view: CoM pose, speed, steering.
  KinematicState Kinematic() const;
  // Centre of the footprint box (what SUMO positions), world frame.
  double box_center_x_m() const;
  double box_center_y_m() const;

 private:
  void Substep(double h, double u_t, double u_phi);
  void StepSteering(double h, double u_phi);
  void UpdateAxle(AxleState& a, double fz_axle, double fz_static, double vxw, double vyw,
                  double wheel_speed, double cx, double ca) const;

  VehicleParams p_;
  double mu_;
  PhysicsConfig cfg_;
  PhysicsState s_;
  AxleState front_, rear_;
  double time_debt_s_ = 0.0;
};

}  // namespace autonovi::dynamics
