// Physical parameters of the three ego vehicles of the paper (section
// "Ego-Vehicles": hatchback, sports car, SUV). Mass, length and maximum
// steering angle are the paper's; every other value is chosen and documented
// in vehicle_params.cc.
#pragma once

#include <string>
#include <vector>

namespace autonovi::dynamics {

struct VehicleParams {
  std::string name;             // "hatchback", "sports", "suv"
  double mass_kg = 1400.0;
  double length_m = 4.0;
  double width_m = 1.75;
  double wheelbase_m = 2.5;     // L_f + L_r
  double lf_m = 1.1;            // centre of mass to front axle
  double lr_m = 1.4;            // centre of mass to rear axle
  double cog_height_m = 0.55;
  double yaw_inertia_kgm2 = 2000.0;
  double max_steer_rad = 1.0;          // road-wheel angle limit phi_max
  double steer_rate_max_radps = 0.8;   // actuator slew limit
  double cornering_stiffness_front_n_per_rad = 80000.0;
  double cornering_stiffness_rear_n_per_rad = 90000.0;
  double tire_peak_mu = 1.0;     // peak tire-road friction on a dry road (scaled by road mu)
  double engine_power_w = 80000.0;
  double max_drive_force_n = 5000.0;  // traction-independent drivetrain limit
  double max_brake_force_n = 12000.0;
  double drag_area_m2 = 0.7;     // C_d * A
  double rolling_resistance = 0.012;
  double max_speed_mps = 50.0;   // top speed used by the profiling trials
  double front_drive_share = 1.0;  // fraction of drive force on the front axle
  double brake_front_share = 0.65;
  // Distance from the centre of mass to the centre of the footprint box,
  // positive when the box centre is ahead of the centre of mass.
  double box_center_ahead_of_com_m = 0.0;

  // --- Added by the dynamics work (fields appended; see vehicle_params.cc) ---
  double track_m = 1.5;                 // lateral distance between the wheels of an axle
  double wheel_radius_m = 0.31;
  double wheel_inertia_kgm2 = 2.4;      // per axle (two wheels plus drivetrain share)
  // Longitudinal slip stiffness per axle, as a multiple of the axle's static load
  // (N per unit slip ratio per N of load).
  double longitudinal_stiffness_per_load = 25.0;
  double tire_shape_c = 1.3;            // Pacejka shape factor C of the combined-slip curve
  // Load sensitivity k: a tire's friction is mu (1 - k (Fz / Fz0 - 1)), so lateral
  // load transfer (CoG height / track) lowers an axle's total grip.
  double tire_load_sensitivity = 0.25;
  double steer_servo_time_s = 0.02;     // position servo time constant of the actuator
  // Outward steering rate falls to (1 - k) of steer_rate_max_radps at the lock.
  double steer_rate_lock_reduction = 0.5;
};

// The three paper vehicles.
const VehicleParams& Hatchback();
const VehicleParams& SportsCar();
const VehicleParams& Suv();
// By name: "hatchback", "sports" (alias "sportscar", "sports_car"), "suv".
// Throws std::invalid_argument naming the unknown vehicle and the valid names.
const VehicleParams& VehicleByName(const std::string& name);
std::vector<std::string> VehicleNames();

}  // namespace autonovi::dynamics
