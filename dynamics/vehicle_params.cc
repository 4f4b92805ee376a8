#include "dynamics/vehicle_params.h"

#include <stdexcept>

#include <fmt/format.h>

namespace autonovi::dynamics {

// Values beyond the paper's mass, length and steering limit are typical of
// production cars of each class (placeholders to be refined by the dynamics work).
const VehicleParams& Hatchback() {
  static const VehicleParams p = [] {
    VehicleParams v;
    v.name = "hatchback";
    v.mass_kg = 1365.0;
    v.length_m = 3.8;
    v.width_m = 1.7;
    v.wheelbase_m = 2.45;
    v.lf_m = 1.0;
    v.lr_m = 1.45;
    v.max_steer_rad = 60.0 * 3.14159265358979323846 / 180.0;
    return v;
  }();
  return p;
}

const VehicleParams& SportsCar() {
  static const VehicleParams p = [] {
    VehicleParams v;
    v.name = "sports";
    v.mass_kg = 1750.0;
    v.length_m = 4.6;
    v.width_m = 1.9;
    v.wheelbase_m = 2.7;
    v.lf_m = 1.3;
    v.lr_m = 1.4;
    v.max_steer_rad = 63.0 * 3.14159265358979323846 / 180.0;
    v.engine_power_w = 300000.0;
    return v;
  }();
  return p;
}

const VehicleParams& Suv() {
  static const VehicleParams p = [] {
    VehicleParams v;
    v.name = "suv";
    v.mass_kg = 1866.0;
    v.length_m = 4.8;
    v.width_m = 1.95;
    v.wheelbase_m = 2.85;
    v.lf_m = 1.35;
    v.lr_m = 1.5;
    v.cog_height_m = 0.75;
    v.max_steer_rad = 55.0 * 3.14159265358979323846 / 180.0;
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
