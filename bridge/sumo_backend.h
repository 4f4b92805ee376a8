// Internal seam between the Session and SUMO: a narrow, SUMO-type-free
// interface with two implementations, libsumo (in-process) and libtraci
// (socket to a `sumo` / `sumo-gui` server process the backend starts itself).
// Both are one template (bridge/sumo_backend_impl.h) instantiated over the
// libsumo or the libtraci client namespace; only libsumo_backend.cc and
// libtraci_backend.cc include SUMO headers.
//
// Every call into SUMO goes through one wrapper that counts it (api_calls()),
// so tests can check that the per-step cost does not grow with traffic.
//
// Units: metres, seconds, m/s; angles here are SUMO's (degrees clockwise from
// north), positions SUMO's (front-bumper centre). The Session converts.
//
// Errors: a SUMO-side error the simulation survives (unknown vehicle, bad
// route ...) throws SumoError; a lost connection / dead server (libtraci) or a
// fatal error (libsumo) throws std::runtime_error "SUMO connection lost at
// t=<last time> s: <reason>" (libtraci) or "SUMO failed at t=...: ..." and the
// backend is no longer running().
#pragma once

#include <array>
#include <optional>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace autonovi::bridge {

// SUMO died or the connection to it was lost mid-run (a fatal libsumo error,
// a dead or killed server): the simulation cannot go on. Distinct from bad
// input, which fails at start-up with std::runtime_error.
class SumoDied : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A recoverable error reported by SUMO (a TraCIException).
class SumoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct SumoVehicleType {
  std::string id;
  std::string vclass = "passenger";
  double length_m = 4.5;
  double width_m = 1.8;
  double min_gap_m = 2.5;
  double max_speed_mps = 50.0;
  // Fixed speed factor (speedFactor with deviation 0); unset: SUMO's default
  // distribution. SUMO caps the speed it derives for a moveToXY-placed vehicle
  // at lane speed x the vehicle's speed factor, so a project-driven vehicle
  // needs a factor at which that cap never binds.
  std::optional<double> speed_factor;
  std::array<int, 4> rgba = {255, 0, 0, 255};
};

// One vehicle or person from the context subscription around the ego.
struct RawActor {
  std::string id;
  bool is_person = false;
  double x = 0.0, y = 0.0;   // SUMO position: front-bumper centre (persons: same convention)
  double angle_deg = 0.0;    // SUMO angle: degrees clockwise from north
  double speed_mps = 0.0;
  double accel_mps2 = 0.0;   // vehicles: SUMO's; persons: not reported (has_accel false)
  bool has_accel = false;
  double length_m = 0.0;
  double width_m = 0.0;
  std::string vclass;        // SUMO vClass ("passenger", "bicycle", "pedestrian", ...)
  std::string type_id;
  std::string lane_id;       // "" when off-lane
  bool riding = false;       // person inside a vehicle
  // Vehicles, QueryActor only: the vehicle's speed factor and its vType's
  // (the factor a vehicle of that type departs with when its deviation is 0).
  double speed_factor = 1.0;
  double type_speed_factor = 1.0;
};

struct RawEgo {
  bool present = false;
  double x = 0.0, y = 0.0;  // front-bumper centre
  double angle_deg = 0.0;
  double speed_mps = 0.0;
  double accel_mps2 = 0.0;
  std::string road_id;
  std::string lane_id;
  std::vector<std::string> route;  // SUMO's current route (edge ids)
  int route_index = -1;
};

struct RawTrafficLight {
  std::string state;          // one character per link index
  double next_switch_s = 0.0; // absolute simulation time of the next phase switch
};

struct RawNextTls {
  std::string id;
  int link_index = -1;
  double dist_m = 0.0;  // from the ego's front to the stop line
  char state = 'O';
};

struct RawCollision {
  std::string collider, victim, collider_type, victim_type, type, lane;
  double pos_m = 0.0;
};

// Everything read after one simulation step, by a fixed number of API calls.
struct RawStep {
  double time_s = 0.0;
  RawEgo ego;
  std::vector<RawActor> actors;  // context subscription result, ego excluded
  std::map<std::string, RawTrafficLight> lights;
  std::vector<RawNextTls> next_tls;
  std::vector<RawCollision> collisions;
};

class SumoBackend {
 public:
  virtual ~SumoBackend() = default;

  // Starts SUMO with `args` (options only, no binary name). `log_path` is where
  // SUMO's messages go (the caller passes --log too); it is quoted in errors.
  virtual void Start(const std::vector<std::string>& args, const std::string& log_path) = 0;
  // Ends the simulation (SUMO flushes and closes its outputs). Idempotent,
  // never throws.
  virtual void Close() noexcept = 0;
  virtual bool running() const = 0;
  // Pid of the SUMO server process (libtraci), -1 in-process (libsumo).
  virtual int server_pid() const { return -1; }

  virtual void Step() = 0;
  virtual double Time() = 0;

  virtual void AddVehicleType(const SumoVehicleType& t) = 0;
  virtual void SetVehicleTypeParameter(const std::string& type_id, const std::string& key,
                                       const std::string& value) = 0;
  virtual void AddRoute(const std::string& id, const std::vector<std::string>& edges) = 0;
  // depart_lane / depart_pos / depart_speed use SUMO's syntax ("now", "1", "best", "max" ...).
  virtual void AddVehicle(const std::string& id, const std::string& route_id,
                          const std::string& type_id, const std::string& depart_lane,
                          const std::string& depart_pos, const std::string& depart_speed) = 0;
  // Ids of the vehicles SUMO inserted in the last step.
  virtual std::vector<std::string> DepartedIds() = 0;
  // Ids of the persons SUMO inserted in the last step.
  virtual std::vector<std::string> DepartedPersonIds() = 0;
  virtual void AddPerson(const std::string& id, const std::vector<std::string>& edges,
                         double depart_pos_m, double arrival_pos_m, const std::string& type_id) = 0;
  virtual void SetSpeedMode(const std::string& id, int mode) = 0;
  virtual void SetLaneChangeMode(const std::string& id, int mode) = 0;
  virtual void SetSpeed(const std::string& id, double speed_mps) = 0;
  virtual void MoveToXY(const std::string& id, const std::string& edge, int lane_index, double x,
                        double y, double angle_deg, int keep_route) = 0;
  virtual void SetPreviousSpeed(const std::string& id, double speed_mps, double accel_mps2) = 0;
  virtual void SetRoute(const std::string& id, const std::vector<std::string>& edges) = 0;
  virtual void SetAccel(const std::string& id, double accel_mps2) = 0;  // the vehicle's max accel
  virtual void SetDecel(const std::string& id, double decel_mps2) = 0;  // the vehicle's comfortable decel
  // The vehicle's own speed factor (its cap is the lane limit times it). Set
  // after departure it leaves SUMO's network-wide maximum factor, which SUMO
  // fixes at each departure, unchanged.
  virtual void SetSpeedFactor(const std::string& id, double factor) = 0;
  virtual void MovePersonToXY(const std::string& id, double x, double y, double angle_deg,
                              int keep_route) = 0;
  // On-demand state of one vehicle or person (not for per-step perception);
  // false when no actor has that id.
  virtual bool QueryActor(const std::string& id, RawActor* out) = 0;

  // ---- what replay needs: recorded actors, drawings, the GUI view ----
  // A copy of vehicle type `base` named `id` with the given size (<= 0: the
  // base's) and vClass ("": the base's).
  virtual void CopyVehicleType(const std::string& base, const std::string& id, double length_m, double width_m,
                               const std::string& vclass) = 0;
  virtual void RemoveVehicle(const std::string& id) = 0;
  virtual void RemovePerson(const std::string& id) = 0;
  virtual void SetVehicleColor(const std::string& id, const std::array<int, 4>& rgba) = 0;
  // A polyline (not filled) of `line_width_m` on `layer`; `type` is shown by the GUI.
  virtual void AddPolygon(const std::string& id, const std::vector<std::array<double, 2>>& shape,
                          const std::array<int, 4>& rgba, const std::string& type, int layer,
                          double line_width_m) = 0;
  virtual void SetPolygonShape(const std::string& id, const std::vector<std::array<double, 2>>& shape) = 0;
  virtual void SetPolygonType(const std::string& id, const std::string& type) = 0;
  virtual void RemovePolygon(const std::string& id) = 0;
  virtual void AddPoi(const std::string& id, double x, double y, const std::array<int, 4>& rgba,
                      const std::string& type, int layer, double width_m, double height_m) = 0;
  virtual void SetPoiPosition(const std::string& id, double x, double y) = 0;
  virtual void SetPoiType(const std::string& id, const std::string& type) = 0;
  // sumo-gui's view `view` ("View #0"): only the libtraci backend driving
  // sumo-gui has one; elsewhere these throw SumoError.
  virtual void GuiSetZoom(const std::string& /*view*/, double /*zoom*/) { NoGui(); }
  virtual void GuiTrackVehicle(const std::string& /*view*/, const std::string& /*vehicle_id*/) { NoGui(); }
  // The picture is written while the next step is drawn.
  virtual void GuiScreenshot(const std::string& /*view*/, const std::string& /*png_path*/, int /*width_px*/,
                             int /*height_px*/) {
    NoGui();
  }

  // Variable subscription on the ego and context subscriptions (vehicles and
  // persons) within radius_m of it.
  virtual void SubscribeEgo(const std::string& ego_id, double radius_m) = 0;
  // Variable subscription on every traffic light of the network.
  virtual void SubscribeTrafficLights() = 0;
  // Reads the subscription results and the per-step lists into *out.
  // ego_id may be empty (no ego yet): then only time, lights and collisions.
  virtual void ReadStep(const std::string& ego_id, RawStep* out) = 0;

  // Number of SUMO API calls made so far.
  long api_calls() const { return calls_; }

 protected:
  [[noreturn]] static void NoGui() { throw SumoError("this SUMO backend has no GUI view"); }
  long calls_ = 0;
};

std::unique_ptr<SumoBackend> MakeLibsumoBackend();

struct LibtraciOptions {
  std::string binary = "sumo";      // or "sumo-gui" (needs a display)
  double connect_timeout_s = 30.0;  // waiting for the server to accept
  std::string stdout_path;          // server's stdout/stderr; "" -> /dev/null
  std::vector<std::pair<std::string, std::string>> env;  // set for the server (e.g. DISPLAY)
};
// Ignores SIGPIPE process-wide (a write to a dead server must raise an error,
// not kill the process).
std::unique_ptr<SumoBackend> MakeLibtraciBackend(const LibtraciOptions& opts);

}  // namespace autonovi::bridge
