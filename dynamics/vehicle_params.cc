#include "dynamics/vehicle_params.h"

#include <stdexcept>

#include <fmt/format.h>

namespace autonovi::dynamics {
namespace {
constexpr double kDeg = 3.14159265358979323846 / 180.0;
}  // namespace

// Mass, length and max steering are the paper's (section "Ego-Vehicles"); the
// rest is chosen to be typical of each class and so that the SUV corners and
// brakes worst (lowest tire peak mu, highest CoG over its track, weakest brakes
// per kg) and the sports car accelerates hardest (300 kW, 9 kN drive limit).
//
// Cornering stiffnesses are per axle, about 15-22 x the static axle load per
// rad, rear/front chosen for a mild understeer gradient
// K = m/L (L_r/C_f - L_f/C_r): hatchback 0.0013, sports 0.0008, SUV 0.0014
// rad per m/s^2. Brake force and its front share decide where the trials find
// lock-up (brake_pedal_max); drive force and mu decide wheel spin
// (throttle_pedal_max). max_speed_mps is the end of the throttle trial, below
// each car's drag-limited top speed. box_center_ahead_of_com_m = L_f + front
// overhang - length / 2 (overhangs: 0.80, 1.00, 0.95 m).

const VehicleParams& Hatchback() {
  static const VehicleParams p = [] {
    VehicleParams v;
    v.name = "hatchback";  // front-wheel drive city car
    v.mass_kg = 1365.0;
    v.length_m = 3.8;
    v.width_m = 1.70;
    v.track_m = 1.47;
    v.wheelbase_m = 2.45;
    v.lf_m = 0.98;  // 60 % of the weight on the front axle
    v.lr_m = 1.47;
    v.cog_height_m = 0.55;
    v.yaw_inertia_kgm2 = 2050.0;
    v.max_steer_rad = 60.0 * kDeg;
    v.steer_rate_max_radps = 0.8;
    v.cornering_stiffness_front_n_per_rad = 135000.0;
    v.cornering_stiffness_rear_n_per_rad = 115000.0;
    v.tire_peak_mu = 1.0;
    v.tire_load_sensitivity = 0.25;
    v.engine_power_w = 70000.0;
    v.max_drive_force_n = 4500.0;
    v.max_brake_force_n = 12500.0;
    v.brake_front_share = 0.72;
    v.front_drive_share = 1.0;
    v.drag_area_m2 = 0.66;
    v.rolling_resistance = 0.012;
    v.max_speed_mps = 45.0;
    v.wheel_radius_m = 0.30;
    v.wheel_inertia_kgm2 = 2.0;
    v.box_center_ahead_of_com_m = 0.98 + 0.80 - 3.8 / 2.0;
    return v;
  }();
  return p;
}

const VehicleParams& SportsCar() {
  static const VehicleParams p = [] {
    VehicleParams v;
    v.name = "sports";  // rear-wheel drive, low and stiff
    v.mass_kg = 1750.0;
    v.length_m = 4.6;
    v.width_m = 1.90;
    v.track_m = 1.60;
    v.wheelbase_m = 2.70;
    v.lf_m = 1.30;  // 52 % front
    v.lr_m = 1.40;
    v.cog_height_m = 0.48;
    v.yaw_inertia_kgm2 = 3100.0;
    v.max_steer_rad = 63.0 * kDeg;
    v.steer_rate_max_radps = 1.0;
    v.cornering_stiffness_front_n_per_rad = 170000.0;
    v.cornering_stiffness_rear_n_per_rad = 185000.0;
    v.tire_peak_mu = 1.1;
    v.tire_load_sensitivity = 0.2;
    v.engine_power_w = 300000.0;
    v.max_drive_force_n = 9000.0;
    v.max_brake_force_n = 18500.0;
    v.brake_front_share = 0.65;
    v.front_drive_share = 0.0;
    v.drag_area_m2 = 0.62;
    v.rolling_resistance = 0.011;
    v.max_speed_mps = 60.0;
    v.wheel_radius_m = 0.33;
    v.wheel_inertia_kgm2 = 2.6;
    v.box_center_ahead_of_com_m = 1.30 + 1.00 - 4.6 / 2.0;
    return v;
  }();
  return p;
}

const VehicleParams& Suv() {
  static const VehicleParams p = [] {
    VehicleParams v;
    v.name = "suv";  // all-wheel drive (40 % front), tall, all-season tires
    v.mass_kg = 1866.0;
    v.length_m = 4.8;
    v.width_m = 1.95;
    v.track_m = 1.65;
    v.wheelbase_m = 2.85;
    v.lf_m = 1.28;  // 55 % front
    v.lr_m = 1.57;
    v.cog_height_m = 0.72;
    v.yaw_inertia_kgm2 = 3800.0;
    v.max_steer_rad = 55.0 * kDeg;
    v.steer_rate_max_radps = 0.6;
    v.cornering_stiffness_front_n_per_rad = 140000.0;
    v.cornering_stiffness_rear_n_per_rad = 140000.0;
    v.tire_peak_mu = 0.9;
    v.tire_load_sensitivity = 0.3;
    v.engine_power_w = 150000.0;
    v.max_drive_force_n = 6500.0;
    v.max_brake_force_n = 13500.0;
    v.brake_front_share = 0.70;
    v.front_drive_share = 0.4;
    v.drag_area_m2 = 0.95;
    v.rolling_resistance = 0.015;
    v.max_speed_mps = 45.0;
    v.wheel_radius_m = 0.36;
    v.wheel_inertia_kgm2 = 3.2;
    v.box_center_ahead_of_com_m = 1.28 + 0.95 - 4.8 / 2.0;
    return v;
  }();
  return p;
}

const VehicleParams& VehicleByName(const std::string& name) {
  if (name == "hatchback") return Hatchback();
  if (name == "sports" || name == "sportscar" || name == "sports_car") return SportsCar();
  if (name == "suv") return Suv();
  throw std::invalid_argument(
      fmt::format("unknown vehicle '{}' (valid: hatchback, sports, suv)", name));
}

std::vector<std::string> VehicleNames() { return {"hatchback", "sports", "suv"}; }

}  // namespace autonovi::dynamics
