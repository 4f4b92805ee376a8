// Template implementation of SumoBackend over one SUMO client namespace.
// Include ONLY from libsumo_backend.cc (after <libsumo/libsumo.h>) or
// libtraci_backend.cc (after <libsumo/libtraci.h>). `Api` is a traits struct
// naming the classes: Simulation, Vehicle, VehicleType, Route, Person,
// TrafficLight, Polygon, POI. Derived classes provide Start/Close/running and decide how a
// fatal error is reported (Fatal()).
#pragma once

#include <cmath>
#include <exception>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "bridge/sumo_backend.h"

namespace autonovi::bridge::detail {

// --- decoding of subscription results (libsumo:: value types, shared by both
// clients) -----------------------------------------------------------------

template <class T>
const T* ResultAs(const libsumo::TraCIResults& r, int var) {
  auto it = r.find(var);
  if (it == r.end() || !it->second) return nullptr;
  return dynamic_cast<const T*>(it->second.get());
}
inline double ResultDouble(const libsumo::TraCIResults& r, int var, double def = 0.0) {
  const auto* d = ResultAs<libsumo::TraCIDouble>(r, var);
  return d ? d->value : def;
}
inline int ResultInt(const libsumo::TraCIResults& r, int var, int def = -1) {
  const auto* d = ResultAs<libsumo::TraCIInt>(r, var);
  return d ? d->value : def;
}
inline std::string ResultString(const libsumo::TraCIResults& r, int var) {
  const auto* d = ResultAs<libsumo::TraCIString>(r, var);
  return d ? d->value : std::string();
}
inline std::vector<std::string> ResultStrings(const libsumo::TraCIResults& r, int var) {
  const auto* d = ResultAs<libsumo::TraCIStringList>(r, var);
  return d ? d->value : std::vector<std::string>();
}
inline bool ResultPosition(const libsumo::TraCIResults& r, int var, double* x, double* y) {
  const auto* p = ResultAs<libsumo::TraCIPosition>(r, var);
  if (!p) return false;
  *x = p->x;
  *y = p->y;
  return true;
}

// Variables subscribed per context object. Vehicles and persons of the two
// context subscriptions come back merged in one map keyed by object id; the
// vehicle set contains VAR_VEHICLECLASS, the person set VAR_VEHICLE. Person
// length/width are NOT subscribed: libsumo 1.15 files a person's type-level
// variables under the type id instead of the person id, so they are looked up
// once per type (VehicleType::getLength/getWidth) and cached.
inline const std::vector<int>& VehicleContextVars() {
  static const std::vector<int> v = {
      libsumo::VAR_POSITION, libsumo::VAR_ANGLE,  libsumo::VAR_SPEED,
      libsumo::VAR_ACCELERATION, libsumo::VAR_LENGTH, libsumo::VAR_WIDTH,
      libsumo::VAR_VEHICLECLASS, libsumo::VAR_TYPE, libsumo::VAR_LANE_ID};
  return v;
}
inline const std::vector<int>& PersonContextVars() {
  static const std::vector<int> v = {libsumo::VAR_POSITION, libsumo::VAR_ANGLE,
                                     libsumo::VAR_SPEED,    libsumo::VAR_TYPE,
                                     libsumo::VAR_LANE_ID,  libsumo::VAR_VEHICLE};
  return v;
}
inline const std::vector<int>& EgoVars() {
  static const std::vector<int> v = {
      libsumo::VAR_POSITION, libsumo::VAR_ANGLE,   libsumo::VAR_SPEED,
      libsumo::VAR_ACCELERATION, libsumo::VAR_ROAD_ID, libsumo::VAR_LANE_ID,
      libsumo::VAR_EDGES, libsumo::VAR_ROUTE_INDEX};
  return v;
}

template <class Api>
class SumoBackendBase : public SumoBackend {
 public:
  void Step() override {
    Call([] { Api::Simulation::step(); });
  }
  double Time() override {
    last_time_s_ = Call([] { return Api::Simulation::getTime(); });
    return last_time_s_;
  }

  void AddVehicleType(const SumoVehicleType& t) override {
    Call([&] { Api::VehicleType::copy("DEFAULT_VEHTYPE", t.id); });
    Call([&] { Api::VehicleType::setVehicleClass(t.id, t.vclass); });
    Call([&] { Api::VehicleType::setLength(t.id, t.length_m); });
    Call([&] { Api::VehicleType::setWidth(t.id, t.width_m); });
    Call([&] { Api::VehicleType::setMinGap(t.id, t.min_gap_m); });
    Call([&] { Api::VehicleType::setMaxSpeed(t.id, t.max_speed_mps); });
    if (t.speed_factor) {
      Call([&] { Api::VehicleType::setSpeedFactor(t.id, *t.speed_factor); });
      Call([&] { Api::VehicleType::setSpeedDeviation(t.id, 0.0); });
    }
    const libsumo::TraCIColor color(t.rgba[0], t.rgba[1], t.rgba[2], t.rgba[3]);
    Call([&] { Api::VehicleType::setColor(t.id, color); });
  }
  void SetVehicleTypeParameter(const std::string& type_id, const std::string& key,
                               const std::string& value) override {
    Call([&] { Api::VehicleType::setParameter(type_id, key, value); });
  }
  void AddRoute(const std::string& id, const std::vector<std::string>& edges) override {
    Call([&] { Api::Route::add(id, edges); });
  }
  void AddVehicle(const std::string& id, const std::string& route_id, const std::string& type_id,
                  const std::string& depart_lane, const std::string& depart_pos,
                  const std::string& depart_speed) override {
    Call([&] { Api::Vehicle::add(id, route_id, type_id, "now", depart_lane, depart_pos, depart_speed); });
  }
  std::vector<std::string> DepartedIds() override {
    return Call([] { return Api::Simulation::getDepartedIDList(); });
  }
  std::vector<std::string> DepartedPersonIds() override {
    return Call([] { return Api::Simulation::getDepartedPersonIDList(); });
  }
  void AddPerson(const std::string& id, const std::vector<std::string>& edges, double depart_pos_m,
                 double arrival_pos_m, const std::string& type_id) override {
    if (edges.empty()) throw SumoError(fmt::format("person '{}' has no edges", id));
    Call([&] { Api::Person::add(id, edges.front(), depart_pos_m, libsumo::DEPARTFLAG_NOW, type_id); });
    Call([&] { Api::Person::appendWalkingStage(id, edges, arrival_pos_m); });
  }
  void SetSpeedMode(const std::string& id, int mode) override {
    Call([&] { Api::Vehicle::setSpeedMode(id, mode); });
  }
  void SetLaneChangeMode(const std::string& id, int mode) override {
    Call([&] { Api::Vehicle::setLaneChangeMode(id, mode); });
  }
  void SetSpeed(const std::string& id, double v) override {
    Call([&] { Api::Vehicle::setSpeed(id, v); });
  }
  void MoveToXY(const std::string& id, const std::string& edge, int lane, double x, double y,
                double angle_deg, int keep_route) override {
    Call([&] { Api::Vehicle::moveToXY(id, edge, lane, x, y, angle_deg, keep_route); });
  }
  void SetPreviousSpeed(const std::string& id, double v, double a) override {
    Call([&] { Api::Vehicle::setPreviousSpeed(id, v, a); });
  }
  void SetRoute(const std::string& id, const std::vector<std::string>& edges) override {
    Call([&] { Api::Vehicle::setRoute(id, edges); });
  }

  void SetAccel(const std::string& id, double a) override {
    Call([&] { Api::Vehicle::setAccel(id, a); });
  }
  void SetDecel(const std::string& id, double d) override {
    Call([&] { Api::Vehicle::setDecel(id, d); });
  }
  void SetSpeedFactor(const std::string& id, double f) override {
    Call([&] { Api::Vehicle::setSpeedFactor(id, f); });
  }
  void MovePersonToXY(const std::string& id, double x, double y, double angle_deg, int keep_route) override {
    Call([&] { Api::Person::moveToXY(id, "", x, y, angle_deg, keep_route); });
  }
  void CopyVehicleType(const std::string& base, const std::string& id, double length_m, double width_m,
                       const std::string& vclass) override {
    Call([&] { Api::VehicleType::copy(base, id); });
    if (length_m > 0) Call([&] { Api::VehicleType::setLength(id, length_m); });
    if (width_m > 0) Call([&] { Api::VehicleType::setWidth(id, width_m); });
    if (!vclass.empty()) Call([&] { Api::VehicleType::setVehicleClass(id, vclass); });
  }
  void RemoveVehicle(const std::string& id) override {
    Call([&] { Api::Vehicle::remove(id); });
  }
  void RemovePerson(const std::string& id) override {
    Call([&] { Api::Person::remove(id); });
  }
  void SetVehicleColor(const std::string& id, const std::array<int, 4>& c) override {
    Call([&] { Api::Vehicle::setColor(id, libsumo::TraCIColor(c[0], c[1], c[2], c[3])); });
  }
  void AddPolygon(const std::string& id, const std::vector<std::array<double, 2>>& shape,
                  const std::array<int, 4>& c, const std::string& type, int layer, double line_width_m) override {
    Call([&] {
      Api::Polygon::add(id, Shape(shape), libsumo::TraCIColor(c[0], c[1], c[2], c[3]), false, type, layer,
                        line_width_m);
    });
  }
  void SetPolygonShape(const std::string& id, const std::vector<std::array<double, 2>>& shape) override {
    Call([&] { Api::Polygon::setShape(id, Shape(shape)); });
  }
  void SetPolygonType(const std::string& id, const std::string& type) override {
    Call([&] { Api::Polygon::setType(id, type); });
  }
  void RemovePolygon(const std::string& id) override {
    Call([&] { Api::Polygon::remove(id); });
  }
  void AddPoi(const std::string& id, double x, double y, const std::array<int, 4>& c, const std::string& type,
              int layer, double width_m, double height_m) override {
    Call([&] {
      Api::POI::add(id, x, y, libsumo::TraCIColor(c[0], c[1], c[2], c[3]), type, layer, "", width_m, height_m);
    });
  }
  void SetPoiPosition(const std::string& id, double x, double y) override {
    Call([&] { Api::POI::setPosition(id, x, y); });
  }
  void SetPoiType(const std::string& id, const std::string& type) override {
    Call([&] { Api::POI::setType(id, type); });
  }
  bool QueryActor(const std::string& id, RawActor* a) override {
    *a = RawActor{};
    a->id = id;
    try {
      const libsumo::TraCIPosition p = Call([&] { return Api::Vehicle::getPosition(id, false); });
      a->x = p.x;
      a->y = p.y;
      a->angle_deg = Call([&] { return Api::Vehicle::getAngle(id); });
      a->speed_mps = Call([&] { return Api::Vehicle::getSpeed(id); });
      a->length_m = Call([&] { return Api::Vehicle::getLength(id); });
      a->width_m = Call([&] { return Api::Vehicle::getWidth(id); });
      a->vclass = Call([&] { return Api::Vehicle::getVehicleClass(id); });
      a->lane_id = Call([&] { return Api::Vehicle::getLaneID(id); });
      a->type_id = Call([&] { return Api::Vehicle::getTypeID(id); });
      a->speed_factor = Call([&] { return Api::Vehicle::getSpeedFactor(id); });
      a->type_speed_factor = Call([&] { return Api::VehicleType::getSpeedFactor(a->type_id); });
      return true;
    } catch (const SumoError&) {
    }
    try {
      const libsumo::TraCIPosition p = Call([&] { return Api::Person::getPosition(id, false); });
      a->is_person = true;
      a->x = p.x;
      a->y = p.y;
      a->angle_deg = Call([&] { return Api::Person::getAngle(id); });
      a->speed_mps = Call([&] { return Api::Person::getSpeed(id); });
      a->type_id = Call([&] { return Api::Person::getTypeID(id); });
      a->vclass = "pedestrian";
      a->lane_id = Call([&] { return Api::Person::getLaneID(id); });
      const auto& dims = PersonTypeDims(a->type_id);
      a->length_m = dims.first;
      a->width_m = dims.second;
      return true;
    } catch (const SumoError&) {
    }
    return false;
  }

  void SubscribeEgo(const std::string& ego, double radius_m) override {
    Call([&] { Api::Vehicle::subscribe(ego, EgoVars()); });
    Call([&] {
      Api::Vehicle::subscribeContext(ego, libsumo::CMD_GET_VEHICLE_VARIABLE, radius_m,
                                     VehicleContextVars());
    });
    Call([&] {
      Api::Vehicle::subscribeContext(ego, libsumo::CMD_GET_PERSON_VARIABLE, radius_m,
                                     PersonContextVars());
    });
  }
  void SubscribeTrafficLights() override {
    const std::vector<std::string> ids = Call([] { return Api::TrafficLight::getIDList(); });
    for (const std::string& id : ids) {
      Call([&] {
        Api::TrafficLight::subscribe(
            id, {libsumo::TL_RED_YELLOW_GREEN_STATE, libsumo::TL_NEXT_SWITCH});
      });
    }
  }

  void ReadStep(const std::string& ego_id, RawStep* out) override {
    *out = RawStep{};
    out->time_s = Time();
    ReadLights(out);
    ReadCollisions(out);
    if (ego_id.empty()) return;
    const libsumo::TraCIResults ego =
        Call([&] { return Api::Vehicle::getSubscriptionResults(ego_id); });
    ReadEgo(ego, &out->ego);
    if (!out->ego.present) return;
    const libsumo::SubscriptionResults ctx =
        Call([&] { return Api::Vehicle::getContextSubscriptionResults(ego_id); });
    for (const auto& kv : ctx) {
      if (kv.first == ego_id) continue;
      RawActor a;
      if (ReadActor(kv.first, kv.second, &a)) out->actors.push_back(std::move(a));
    }
    for (const libsumo::TraCINextTLSData& t : Call([&] { return Api::Vehicle::getNextTLS(ego_id); })) {
      out->next_tls.push_back(RawNextTls{t.id, t.tlIndex, t.dist, t.state});
    }
  }

 protected:
  // Reports a non-recoverable failure (connection lost, SUMO died); must throw.
  [[noreturn]] virtual void Fatal(const std::string& what) = 0;

  template <class F>
  auto Call(F&& f) -> decltype(f()) {
    ++calls_;
    if (!running()) throw std::runtime_error(fmt::format("SUMO is not running (t={:.2f} s)", last_time_s_));
    try {
      return f();
    } catch (const libsumo::TraCIException& e) {
      throw SumoError(std::string("SUMO: ") + e.what());
    } catch (const std::exception& e) {
      Fatal(e.what());
    }
  }

  double last_time_s_ = 0.0;

 private:
  static libsumo::TraCIPositionVector Shape(const std::vector<std::array<double, 2>>& pts) {
    libsumo::TraCIPositionVector v;
    for (const auto& p : pts) {
      libsumo::TraCIPosition q;
      q.x = p[0];
      q.y = p[1];
      v.value.push_back(q);
    }
    return v;
  }
  void ReadLights(RawStep* out) {
    const libsumo::SubscriptionResults tl =
        Call([] { return Api::TrafficLight::getAllSubscriptionResults(); });
    for (const auto& kv : tl) {
      RawTrafficLight l;
      l.state = ResultString(kv.second, libsumo::TL_RED_YELLOW_GREEN_STATE);
      l.next_switch_s = ResultDouble(kv.second, libsumo::TL_NEXT_SWITCH);
      out->lights.emplace(kv.first, std::move(l));
    }
  }
  void ReadCollisions(RawStep* out) {
    for (const libsumo::TraCICollision& c : Call([] { return Api::Simulation::getCollisions(); })) {
      out->collisions.push_back(RawCollision{c.collider, c.victim, c.colliderType, c.victimType,
                                             c.type, c.lane, c.pos});
    }
  }
  static void ReadEgo(const libsumo::TraCIResults& r, RawEgo* e) {
    e->present = ResultPosition(r, libsumo::VAR_POSITION, &e->x, &e->y);
    if (!e->present) return;
    e->angle_deg = ResultDouble(r, libsumo::VAR_ANGLE);
    e->speed_mps = ResultDouble(r, libsumo::VAR_SPEED);
    e->accel_mps2 = ResultDouble(r, libsumo::VAR_ACCELERATION);
    e->road_id = ResultString(r, libsumo::VAR_ROAD_ID);
    e->lane_id = ResultString(r, libsumo::VAR_LANE_ID);
    e->route = ResultStrings(r, libsumo::VAR_EDGES);
    e->route_index = ResultInt(r, libsumo::VAR_ROUTE_INDEX);
  }
  bool ReadActor(const std::string& id, const libsumo::TraCIResults& r, RawActor* a) {
    a->id = id;
    if (!ResultPosition(r, libsumo::VAR_POSITION, &a->x, &a->y)) return false;  // see PersonContextVars
    a->is_person = r.count(libsumo::VAR_VEHICLE) > 0 && r.count(libsumo::VAR_VEHICLECLASS) == 0;
    a->angle_deg = ResultDouble(r, libsumo::VAR_ANGLE);
    a->speed_mps = ResultDouble(r, libsumo::VAR_SPEED);
    a->type_id = ResultString(r, libsumo::VAR_TYPE);
    a->lane_id = ResultString(r, libsumo::VAR_LANE_ID);
    if (a->is_person) {
      a->vclass = "pedestrian";
      a->riding = !ResultString(r, libsumo::VAR_VEHICLE).empty();
      const auto& dims = PersonTypeDims(a->type_id);
      a->length_m = dims.first;
      a->width_m = dims.second;
    } else {
      a->vclass = ResultString(r, libsumo::VAR_VEHICLECLASS);
      a->accel_mps2 = ResultDouble(r, libsumo::VAR_ACCELERATION);
      a->has_accel = true;
      a->length_m = ResultDouble(r, libsumo::VAR_LENGTH);
      a->width_m = ResultDouble(r, libsumo::VAR_WIDTH);
    }
    return true;
  }
  // Two API calls the first time a person type is seen, none afterwards.
  const std::pair<double, double>& PersonTypeDims(const std::string& type) {
    auto it = person_dims_.find(type);
    if (it != person_dims_.end()) return it->second;
    const double len = Call([&] { return Api::VehicleType::getLength(type); });
    const double wid = Call([&] { return Api::VehicleType::getWidth(type); });
    return person_dims_.emplace(type, std::make_pair(len, wid)).first->second;
  }

  std::unordered_map<std::string, std::pair<double, double>> person_dims_;
};

}  // namespace autonovi::bridge::detail
