// A SUMO simulation session coupled to an ego vehicle whose motion the
// project computes. No SUMO type appears here (pimpl); the backend, libsumo
// in-process (default) or libtraci over a socket (needed for sumo-gui), is
// chosen at run time by SessionConfig::backend.
//
// Closed loop, one iteration per SUMO step (step_s, default 0.05 s):
//
//   Session s(config);                       // starts SUMO, opens the run dir
//   s.AddEgo(ego_spec);                      // inserts the ego, steps once
//   while (...) {
//     const WorldSnapshot& w = s.Sense();    // world at s.time_s()
//     ... plan, integrate own dynamics to the pose for time_s() + step_s ...
//     s.SetEgoPose({centre, heading, speed, accel});
//     s.Step();                              // SUMO advances; audit; snapshot
//     s.LogEgo({steering, behavior, planner_ms, extra});
//   }
//   s.Close();                               // SUMO flushes fcd.xml etc.
//
// Timing: Vehicle::moveToXY takes effect in the next simulation step, so the
// pose given to SetEgoPose() is where SUMO has the ego after Step(), at
// time_s() + step_s. Step() applies the pose (moveToXY with keepRoute=2, exact
// placement, and setPreviousSpeed with the speed at the start of the step, the
// one traffic plans with during it), advances SUMO,
// reads the subscriptions (a fixed number of API calls, independent of the
// number of vehicles), builds the next snapshot and runs the collision audit
// on it. Sense() only returns that snapshot (no SUMO call).
//
// The ego is a SUMO vehicle with its own vType (length/width from
// dynamics::VehicleParams), speed mode 0 and lane-change mode 0: SUMO never
// moves it on its own, but traffic, signals and detectors see it. Its SUMO
// route is kept equal to the project's route (SetRoute()).
//
// The snapshot's ego box is SUMO's read-back of the placed pose (equal to the
// commanded one within 1 cm); its speed and acceleration are the commanded
// ones. (SUMO's read-back speed of a moved vehicle, which FCD and SSM report,
// is its displacement over the step: the mean speed of the step, off for one
// step where the ego crosses into a junction. SUMO caps it at lane speed x the
// vehicle's speed factor, so a project-driven ego gets a fixed factor at which
// the cap never binds.)
//
// Run directory (SessionConfig::run_dir, created if missing):
//   config.json          exact configuration (session, SUMO command line, ego, run_info)
//   ego_log.csv          one row per LogEgo(): time_s,x_m,y_m,heading_rad,speed_mps,
//                        accel_mps2,steering_rad,behavior,planner_ms,lane,<extra columns>
//   collisions.csv       geometric audit: time_s,other_id,other_type,new_contact,
//                        ego_speed_mps,other_speed_mps,category (bridge/collision_audit.h)
//   sumo_collisions.csv  SUMO's own collision list (Simulation::getCollisions) per step,
//                        geometric_contact 1/0: whether the audit sees that contact
//   summary.json         steps, end time, API calls, contact counts (at Close)
//                        (these three: rows, writers and readers in bridge/session_files.h)
//   fcd.xml              SUMO's floating-car data, all actors incl. the ego
//   collisions.xml       SUMO's collision output
//   ssm.xml              SUMO's surrogate safety measures of the ego (if ssm_for_ego)
//   sumo.log             SUMO's messages; sumo_stdout.log (libtraci server output)
// CSV rows are flushed as written: a crash loses at most the current step.
//
// Errors: std::runtime_error with a clear message — SUMO failing to start
// (e.g. a bad input file: the message quotes SUMO's error), SUMO dying or the
// connection dropping mid-run ("SUMO connection lost at t=... s: ..."), the
// ego disappearing, unwritable outputs. std::invalid_argument for bad config
// values (non-positive step, unknown vehicle ...). After a fatal error the
// session is closed; outputs written so far stay readable.
//
// One Session at a time per process with the libsumo backend (libsumo is a
// process-wide singleton); libtraci sessions could coexist but are not needed.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bridge/collision_audit.h"
#include "bridge/session_files.h"  // SumoCollision
#include "bridge/step_profile.h"
#include "controller/road_map.h"
#include "controller/world_snapshot.h"
#include "dynamics/vehicle_params.h"

namespace autonovi::bridge {

enum class Backend { kLibsumo, kLibtraci };
// "libsumo" / "libtraci"; throws std::invalid_argument otherwise.
Backend ParseBackend(const std::string& name);
const char* ToString(Backend b);

struct SessionConfig {
  Backend backend = Backend::kLibsumo;
  bool gui = false;           // run sumo-gui (forces the libtraci backend); needs a display
  std::string sumo_binary;    // libtraci server binary; "" -> "sumo" or "sumo-gui"
  // Inputs: either a .sumocfg, or a net plus route/additional files (both may be
  // given; SUMO merges them, command-line files winning).
  std::string sumocfg;
  std::string net_file;
  std::vector<std::string> route_files;
  std::vector<std::string> additional_files;
  double step_s = 0.05;
  int seed = 42;
  double begin_s = 0.0;
  std::string run_dir = "out/run";
  double sensing_radius_m = 100.0;
  double road_mu = 1.0;       // reported in every WorldSnapshot
  bool ssm_for_ego = false;   // SUMO device.ssm on the ego -> run_dir/ssm.xml
  bool fcd_output = true;
  std::vector<std::string> extra_args;  // appended verbatim to SUMO's command line
  double connect_timeout_s = 30.0;      // libtraci: waiting for the server
  std::vector<std::string> ego_log_extra_columns;  // names of EgoLogRow::extra
  nlohmann::json run_info = nlohmann::json::object();  // copied to config.json "run_info"
};

struct EgoSpec {
  std::string id = "ego";
  dynamics::VehicleParams vehicle = dynamics::Hatchback();  // length_m / width_m used
  std::string vclass = "passenger";
  std::vector<std::string> route;  // edge ids, first edge holds the initial pose
  // Initial pose (box centre, heading rad CCW from +x) and speed.
  Vec2 center = Vec2::Zero();
  double heading_rad = 0.0;
  double speed_mps = 0.0;
  // Baseline mode: SUMO's own driver model drives the ego after it is placed at
  // the initial pose (no SetEgoPose needed; speed/lane-change modes left at
  // SUMO's defaults). The audit and log then use the SUMO-reported pose.
  bool sumo_driven = false;
  std::optional<double> max_speed_mps;  // vType maxSpeed; unset = vehicle.max_speed_mps
  // Insertion like any SUMO vehicle (set depart_pos_m): SUMO inserts the ego on
  // lane `depart_lane` of route[0], front bumper at depart_pos_m, at speed_mps,
  // at the first step at which its insertion rule holds (MSLane::isInsertionSuccess:
  // the footprint plus the secure gap at that speed, from the ego vType's
  // minGap 2.5 m, decel and tau, clear of leaders and followers on the lane).
  // AddEgo steps the simulation until then, at most max_depart_wait_s.
  // Unset: the ego is added at once and placed at `center` (tests, scripted starts).
  std::optional<double> depart_pos_m;
  int depart_lane = 0;
  double max_depart_wait_s = 3600.0;
};

// State of any actor, looked up on demand (ActorState).
struct ActorSnapshot {
  std::string id;
  bool is_person = false;
  Vec2 center = Vec2::Zero();  // footprint box centre
  double heading_rad = 0.0;
  double speed_mps = 0.0;
  double length_m = 0.0;
  double width_m = 0.0;
  std::string sumo_lane;
  double speed_factor = 1.0;       // vehicles: SUMO's speed factor of the vehicle
  double type_speed_factor = 1.0;  // vehicles: that of its vType
};

// The pose the project computed for the end of the next step.
struct EgoPose {
  Vec2 center = Vec2::Zero();  // footprint box centre, world frame (m)
  double heading_rad = 0.0;
  double speed_mps = 0.0;
  double accel_mps2 = 0.0;     // reported to SUMO with the speed
};

// A background vehicle added at run time (tests, scripted scenario events).
struct TrafficVehicleSpec {
  std::string id;
  std::vector<std::string> route;     // edge ids
  std::string type_id = "DEFAULT_VEHTYPE";  // existing vType, or created from the fields below
  bool create_type = false;           // create type_id with vclass/length/width
  std::string vclass = "passenger";
  double length_m = 4.5;
  double width_m = 1.8;
  int depart_lane = 0;                // lane index on route[0]
  double depart_pos_m = 0.0;          // front-bumper position along that lane
  double depart_speed_mps = 0.0;
  // Fixed speed (SUMO's own control off: speed mode 0), e.g. 0 for a stopped
  // obstacle; unset = normal SUMO driving.
  std::optional<double> hold_speed_mps;
};

// Extra per-step fields of ego_log.csv (pose, speed, accel, lane come from the
// last commanded pose and the current snapshot).
struct EgoLogRow {
  double steering_rad = 0.0;
  std::string behavior;
  double planner_ms = 0.0;
  std::vector<std::string> extra;  // one value per SessionConfig::ego_log_extra_columns
};

class Session {
 public:
  // Reads the network (config.net_file; or `map` when given, which must
  // outlive the session and match the network SUMO loads), creates the run
  // directory, writes config.json, starts SUMO and subscribes to the traffic
  // lights.
  explicit Session(SessionConfig config, const RoadMap* map = nullptr);
  ~Session();  // Close()
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  // Adds the ego (own vType, route, speed/lane-change mode 0), places it at the
  // initial pose, subscribes around it and advances one step so that Sense()
  // describes a world with the ego in it. Throws if an ego already exists or
  // the route is unknown to SUMO.
  // With spec.depart_pos_m set, waits for SUMO's insertion (see EgoSpec) and
  // returns false when the ego could not depart within max_depart_wait_s
  // (then no ego exists and the caller ends the run).
  bool AddEgo(const EgoSpec& spec);
  // Simulated seconds between the AddEgo call and the ego's insertion.
  double depart_delay_s() const;
  // What went wrong without ending the run (e.g. SUMO refusing a route), in order.
  const std::vector<std::string>& warnings() const;
  void AddVehicle(const TrafficVehicleSpec& spec);
  // A pedestrian walking along `edges` (sidewalks) from depart_pos_m to arrival_pos_m.
  void AddPedestrian(const std::string& id, const std::vector<std::string>& edges,
                     double depart_pos_m, double arrival_pos_m,
                     const std::string& type_id = "DEFAULT_PEDTYPE");

  // Scripted events (experiments/events): a vehicle's speed, reached at
  // rate_mps2 (> 0: the vehicle's decel (or accel) is set to it; <= 0: its
  // own limits) and then held (SUMO's setSpeed; a negative speed hands control
  // back to SUMO).
  void SetVehicleSpeed(const std::string& id, double speed_mps, double rate_mps2 = 0.0);
  // Places a vehicle or person at an exact pose (box centre; moveToXY with
  // keepRoute=2, takes effect in the next Step()); is_person selects the domain.
  void MoveActor(const std::string& id, const Vec2& center, double heading_rad, double speed_mps,
                 bool is_person);
  // Any actor by id, whether or not it is within the sensing radius (a few API
  // calls per lookup); nullopt when SUMO knows no such vehicle or person.
  std::optional<ActorSnapshot> ActorState(const std::string& id);

  // Latest snapshot (after the last Step(); empty before AddEgo()).
  const WorldSnapshot& Sense() const;
  // Pose for the end of the next Step(); required before each Step() once the ego exists.
  void SetEgoPose(const EgoPose& pose);
  // Replaces the ego's route (edge ids); SUMO's route follows from the edge
  // the ego is on. The route is re-asserted whenever SUMO's differs.
  void SetRoute(const std::vector<std::string>& edges);
  // One SUMO step (see the header comment). Throws std::runtime_error when
  // SUMO dies or the connection is lost; the session is closed afterwards.
  void Step();
  // Appends a row to ego_log.csv for the current time.
  void LogEgo(const EgoLogRow& row);
  // Ends the simulation, flushing SUMO's outputs and the CSV files. Idempotent.
  void Close();

  double time_s() const;
  long steps() const;        // Step() calls so far (AddEgo's step included)
  long api_calls() const;    // SUMO API calls so far (all kinds)
  bool has_ego() const;
  const std::vector<AuditHit>& audit_hits() const;        // this step
  // Actors SUMO inserted this step (its departed vehicles and persons), and
  // the neighbours first seen less than kAppearanceReactionS ago, read on the
  // steps where an actor touches the ego (empty on the others): every actor in
  // contact with the ego that entered the simulation this step, or appeared
  // next to it within a reaction time, is in it. The collision categories'
  // at_insertion rule (ContactAtInsertion, collision_audit.h).
  const std::vector<std::string>& entered_ids() const;
  const std::vector<SumoCollision>& sumo_collisions() const;  // this step
  long audit_contacts() const;  // distinct ego contacts so far
  const RoadMap& road_map() const;
  const SessionConfig& config() const;
  const std::vector<std::string>& route() const;
  // SUMO's current route of the ego, as read by the last Step() (subscription).
  const std::vector<std::string>& sumo_route() const;
  // The exact SUMO command line (options, without the binary).
  const std::vector<std::string>& sumo_args() const;
  // libtraci: pid of the SUMO server process; -1 otherwise or after Close().
  int server_pid() const;
  // Times Step() and LogEgo() into `profile` (the step-loop timing experiment;
  // bridge/step_profile.h); nullptr (the default) stops timing. Not owned.
  void set_step_profile(StepProfile* profile);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace autonovi::bridge
