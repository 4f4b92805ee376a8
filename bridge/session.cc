#include "bridge/session.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <unordered_map>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "bridge/net_reader.h"
#include "bridge/net_validate.h"
#include "bridge/perception.h"
#include "bridge/run_config.h"
#include "bridge/run_output.h"
#include "bridge/sumo_backend.h"

namespace autonovi::bridge {
namespace fs = std::filesystem;

Backend ParseBackend(const std::string& name) {
  if (name == "libsumo") return Backend::kLibsumo;
  if (name == "libtraci") return Backend::kLibtraci;
  throw std::invalid_argument(fmt::format("unknown SUMO backend '{}' (valid: libsumo, libtraci)", name));
}

const char* ToString(Backend b) { return b == Backend::kLibsumo ? "libsumo" : "libtraci"; }

namespace {

// SUMO finds actors whose shape lies within the radius of the ego's box; a
// neighbour box within sensing_radius_m can have its front bumper up to one
// vehicle length further away, so the subscription radius carries a margin.
constexpr double kContextMarginM = 25.0;

// SUMO derives the speed of a vehicle placed by moveToXY from its displacement
// and caps it at the lane's speed limit times the vehicle's speed factor
// (drawn per vehicle, about 1 +- 0.1). A project-driven ego at the limit was
// then reported slower than it drove: FCD and SSM got the capped speed, and
// SUMO logged the step-to-step drop from the commanded previous speed as
// emergency braking (17.7 m/s^2 at 16.7 m/s). The ego's own planner keeps the
// speed limit; SUMO only has to report the true speed, so its factor is fixed
// at the smallest one whose cap reaches the vehicle's top speed on every lane.
// It is set on the vehicle once SUMO has inserted it, and the ego departs with
// the factor 1: SUMO raises its network-wide maximum speed factor to that of
// each departing vehicle, and every lane's search for followers (lane changes,
// insertion) reaches the braking distance at the limit times that maximum
// (squared in it). A departure at this factor (60 for the sports car in the
// city, whose walking areas have a 1 m/s limit) made those searches reach far
// upstream, and SUMO's step cost twice that under its own driver. The
// planner keeps the speed limit, so traffic's own maximum still bounds the
// ego's speed in those searches.
double ProjectDrivenSpeedFactor(const RoadMap& map, double max_speed_mps) {
  double min_limit = std::numeric_limits<double>::infinity();
  for (const Lane& l : map.lanes()) {
    if (l.speed_limit_mps > 0.0) min_limit = std::min(min_limit, l.speed_limit_mps);
  }
  if (!std::isfinite(min_limit)) return 1.0;
  return std::max(1.0, max_speed_mps / min_limit);
}

std::string Join(const std::vector<std::string>& v, const char* sep) {
  std::string out;
  for (size_t i = 0; i < v.size(); ++i) out += (i ? sep : "") + v[i];
  return out;
}

std::string Absolute(const std::string& p) { return p.empty() ? p : fs::absolute(p).string(); }

void Validate(const SessionConfig& c, const RoadMap* map) {
  if (!(c.step_s > 0.0) || !std::isfinite(c.step_s)) {
    throw std::invalid_argument(fmt::format("step_s must be positive, got {}", c.step_s));
  }
  if (!(c.sensing_radius_m > 0.0)) {
    throw std::invalid_argument(fmt::format("sensing_radius_m must be positive, got {}", c.sensing_radius_m));
  }
  if (c.net_file.empty() && !map) {
    throw std::invalid_argument("SessionConfig: net_file is required (the road map is read from it)");
  }
  if (c.net_file.empty() && c.sumocfg.empty()) {
    throw std::invalid_argument("SessionConfig: give a sumocfg or a net_file");
  }
  if (c.run_dir.empty()) throw std::invalid_argument("SessionConfig: run_dir is empty");
}

std::vector<std::string> SumoArgs(const SessionConfig& c) {
  // Output paths are absolute: SUMO resolves some of them (device.ssm.file)
  // against the configuration file's folder, not the working directory.
  const fs::path run = fs::absolute(c.run_dir);
  std::vector<std::string> a;
  if (!c.sumocfg.empty()) a.insert(a.end(), {"-c", Absolute(c.sumocfg)});
  if (!c.net_file.empty()) a.insert(a.end(), {"-n", Absolute(c.net_file)});
  std::vector<std::string> routes, adds;
  for (const auto& r : c.route_files) routes.push_back(Absolute(r));
  for (const auto& r : c.additional_files) adds.push_back(Absolute(r));
  if (!routes.empty()) a.insert(a.end(), {"-r", Join(routes, ",")});
  if (!adds.empty()) a.insert(a.end(), {"-a", Join(adds, ",")});
  a.insert(a.end(), {"--step-length", fmt::format("{}", c.step_s), "--seed", std::to_string(c.seed),
                     "--begin", fmt::format("{}", c.begin_s)});
  a.insert(a.end(), {"--collision.mingap-factor", "0", "--collision.check-junctions", "true",
                     "--collision.action", "warn", "--collision-output", (run / "collisions.xml").string()});
  if (c.fcd_output) a.insert(a.end(), {"--fcd-output", (run / "fcd.xml").string()});
  if (c.ssm_for_ego) {
    a.insert(a.end(), {"--device.ssm.file", (run / "ssm.xml").string(), "--device.ssm.measures",
                       "TTC DRAC PET", "--device.ssm.range", "50",
                       // Log conflicts up to TTC 10 s (SUMO's default logs only
                       // TTC < 3 s), DRAC > 3 m/s^2, PET < 2 s.
                       "--device.ssm.thresholds", "10 3 2"});
  }
  a.insert(a.end(), {"--log", (run / "sumo.log").string(), "--no-step-log", "true",
                     "--duration-log.disable", "true"});
  if (c.gui) a.insert(a.end(), {"--start", "true", "--quit-on-end", "true"});
  a.insert(a.end(), c.extra_args.begin(), c.extra_args.end());
  return a;
}

}  // namespace

struct Session::Impl {
  SessionConfig cfg;
  std::unique_ptr<RoadMap> own_map;
  const RoadMap* map = nullptr;
  std::vector<std::string> args;
  std::unique_ptr<SumoBackend> sumo;
  std::unique_ptr<Perception> perception;
  CollisionAudit audit;
  FirstSeen first_seen;  // the at_insertion rule's appearance time
  CsvWriter ego_log, audit_log, sumo_log;
  RunConfig run_config;  // config.json

  // ego
  bool has_ego = false;
  EgoSpec ego;
  std::vector<std::string> route;
  EgoPose pose;
  EgoPose placed;  // the pose SUMO holds now: the one applied for the current time
  // step state
  RawStep raw;
  WorldSnapshot snapshot;
  std::vector<AuditHit> hits;
  std::vector<std::string> entered;  // entered_ids()
  std::vector<SumoCollision> collisions;
  long steps = 0;
  long sumo_collision_count = 0;
  bool closed = false;
  StepProfile* profile = nullptr;  // set_step_profile (not owned)
  bool place_ego = false;
  bool first_ego_step = false;  // the next audit is the ego's first step in SUMO
  std::vector<std::string> rejected_route;  // the last route SUMO refused (not retried)
  std::vector<std::string> warnings;
  double depart_delay_s = 0.0;
  std::unordered_map<std::string, double> actor_length;  // MoveActor: vehicle lengths by id

  void Open();
  void ApplyEgoPose();
  void ReadAndAudit();
  void ReadEntered(const OrientedBox& ego_box);
  void SyncRoute();
  void WriteStepRows();
  void Fail();  // after a fatal error: close everything, keep outputs
  void CloseOutputs();
  fs::path Run(const char* name) const { return fs::path(cfg.run_dir) / name; }
};

void Session::Impl::Open() {
  fs::create_directories(cfg.run_dir);
  args = SumoArgs(cfg);
  run_config.session = cfg;
  run_config.sumo_args = args;
  WriteJsonFile(Run("config.json").string(), RunConfigToJson(run_config));
  std::vector<std::string> ego_cols = EgoLogBaseColumns();
  ego_cols.insert(ego_cols.end(), cfg.ego_log_extra_columns.begin(), cfg.ego_log_extra_columns.end());
  ego_log.Open(Run("ego_log.csv").string(), ego_cols);
  audit_log.Open(Run("collisions.csv").string(), CollisionsCsvColumns());
  sumo_log.Open(Run("sumo_collisions.csv").string(), SumoCollisionsCsvColumns());
  if (cfg.backend == Backend::kLibsumo) {
    sumo = MakeLibsumoBackend();
  } else {
    LibtraciOptions o;
    o.binary = !cfg.sumo_binary.empty() ? cfg.sumo_binary : (cfg.gui ? "sumo-gui" : "sumo");
    o.connect_timeout_s = cfg.connect_timeout_s;
    o.stdout_path = Run("sumo_stdout.log").string();
    sumo = MakeLibtraciBackend(o);
  }
  perception = std::make_unique<Perception>(*map, PerceptionConfig{cfg.sensing_radius_m, cfg.road_mu});
  try {
    sumo->Start(args, Run("sumo.log").string());
    sumo->SubscribeTrafficLights();
    sumo->ReadStep("", &raw);
  } catch (...) {
    Fail();
    throw;
  }
}

void Session::Impl::ApplyEgoPose() {
  const double len = ego.vehicle.length_m;
  const Vec2 front = CenterToFront(pose.center, pose.heading_rad, len);
  // Lane hint for SUMO's mapping: a normal lane of the route containing the pose.
  std::string edge;
  int lane_index = -1;
  if (auto lp = map->LaneAt(pose.center, pose.heading_rad, ego.vclass, /*include_internal=*/false, 2.0)) {
    const Lane& l = map->lane(lp->lane);
    const std::string& e = map->edge(l.edge).id;
    if (std::find(route.begin(), route.end(), e) != route.end()) {
      edge = e;
      lane_index = l.index;
    }
  }
  sumo->MoveToXY(ego.id, edge, lane_index, front.x(), front.y(), SumoAngleFromHeading(pose.heading_rad),
                 /*keep_route=*/2);
  // SUMO's speed of a moved vehicle over the coming step is its displacement
  // over that step (the mean speed, see ProjectDrivenSpeedFactor); the
  // "previous" speed is the one at the start of the step, which traffic plans
  // with during the step. Giving the end-of-step speed instead made SUMO's
  // acceleration (mean minus end speed) the opposite sign of the ego's.
  sumo->SetPreviousSpeed(ego.id, placed.speed_mps, placed.accel_mps2);
  placed = pose;
}

// SUMO's remaining route must equal the project's remaining route from the
// edge the ego is on; re-assert it (setRoute from the current edge) otherwise.
// Only on normal edges of the project's route (setRoute needs the current
// edge first; inside a junction the next normal edge will do).
void Session::Impl::SyncRoute() {
  const RawEgo& e = raw.ego;
  if (e.road_id.empty() || e.road_id[0] == ':') return;
  auto it = std::find(route.begin(), route.end(), e.road_id);
  if (it == route.end()) return;
  const std::vector<std::string> want(it, route.end());
  std::vector<std::string> have;
  if (e.route_index >= 0 && static_cast<size_t>(e.route_index) < e.route.size()) {
    have.assign(e.route.begin() + e.route_index, e.route.end());
  }
  if (have == want || want == rejected_route) return;
  try {
    sumo->SetRoute(ego.id, want);
  } catch (const SumoError& err) {
    // SUMO's route only keeps its bookkeeping (signals ahead, FCD) in step
    // with the project's route, which moves the ego; a route SUMO refuses
    // (its own connectivity view differs) is recorded, not fatal.
    rejected_route = want;
    warnings.push_back(fmt::format("t={:.2f} s: SUMO refused the ego's route from '{}': {}", raw.time_s,
                                   want.front(), err.what()));
  }
}

// SUMO's departed lists cost two calls; they only matter to a contact, so
// they are read on the steps where some actor touches the ego, as the audit
// places it (`ego_box`) or as SUMO reports it (the snapshot, which the
// metrics test), and then hold every actor in contact that entered this step.
void Session::Impl::ReadEntered(const OrientedBox& ego_box) {
  entered.clear();
  bool touching = false;
  for (const Neighbor& n : snapshot.neighbors) {
    touching = touching || BoxesOverlap(ego_box, n.box) || BoxesOverlap(snapshot.ego.box, n.box);
  }
  if (!touching) return;
  entered = sumo->DepartedIds();
  const std::vector<std::string> persons = sumo->DepartedPersonIds();
  entered.insert(entered.end(), persons.begin(), persons.end());
  for (const Neighbor& n : snapshot.neighbors) {
    if (first_seen.AppearedWithin(n.id, raw.time_s, kAppearanceReactionS) &&
        std::find(entered.begin(), entered.end(), n.id) == entered.end()) {
      entered.push_back(n.id);
    }
  }
}

void Session::Impl::ReadAndAudit() {
  sumo->ReadStep(has_ego ? ego.id : std::string(), &raw);
  if (has_ego && !raw.ego.present) {
    throw std::runtime_error(fmt::format("ego vehicle '{}' is no longer in the simulation at t={:.2f} s",
                                         ego.id, raw.time_s));
  }
  snapshot = perception->Build(raw, cfg.step_s, ego.vehicle.length_m, ego.vehicle.width_m, route);
  hits.clear();
  entered.clear();
  if (has_ego && !ego.sumo_driven) {
    // SUMO derives the remote-controlled ego's speed from the placement
    // displacement; the project's dynamics own the true speed and accel.
    snapshot.ego.speed_mps = pose.speed_mps;
    snapshot.ego.accel_mps2 = pose.accel_mps2;
  }
  if (has_ego && ego.sumo_driven) {
    // SUMO drove the ego: its reported pose is the truth for audit and log.
    pose = EgoPose{snapshot.ego.box.center, snapshot.ego.box.heading_rad, snapshot.ego.speed_mps,
                   snapshot.ego.accel_mps2};
  }
  if (has_ego) {
    OrientedBox box{pose.center, pose.heading_rad, ego.vehicle.length_m, ego.vehicle.width_m};
    std::optional<double> road;
    if (snapshot.ego.lane != kNone) {
      road = map->HeadingOnLane(snapshot.ego.lane, map->Project(snapshot.ego.lane, pose.center).s_m);
    }
    first_seen.Observe(raw.time_s, snapshot.neighbors);
    ReadEntered(box);
    hits = audit.Check(raw.time_s, box, pose.speed_mps, snapshot.neighbors, EnteredThisStep{first_ego_step, entered},
                       road);
    first_ego_step = false;
    SyncRoute();
  }
  collisions.clear();
  for (const RawCollision& c : raw.collisions) {
    SumoCollision sc{raw.time_s, c.collider, c.victim, c.collider_type, c.victim_type, c.type, c.lane, c.pos_m};
    // SUMO's along-lane check also reports actors that stand off their lane
    // without touching: label whether the geometric audit sees the contact.
    const std::string& other = c.collider == ego.id ? c.victim : c.collider;
    for (const AuditHit& h : hits) sc.geometric_contact = sc.geometric_contact || h.other_id == other;
    collisions.push_back(sc);
  }
  sumo_collision_count += static_cast<long>(collisions.size());
}

void Session::Impl::WriteStepRows() {
  for (const AuditHit& h : hits) audit_log.Row(CollisionsCsvCells(h));
  for (const SumoCollision& c : collisions) sumo_log.Row(SumoCollisionsCsvCells(c));
}

void Session::Impl::CloseOutputs() {
  ego_log.Close();
  audit_log.Close();
  sumo_log.Close();
}

void Session::Impl::Fail() {
  closed = true;
  if (sumo) sumo->Close();
  CloseOutputs();
}

Session::Session(SessionConfig config, const RoadMap* map) : impl_(std::make_unique<Impl>()) {
  if (config.gui) config.backend = Backend::kLibtraci;
  Validate(config, map);
  impl_->cfg = std::move(config);
  // Reject a network SUMO would choke on before SUMO loads it (a child sumo
  // process loads it with schema validation).
  if (!impl_->cfg.net_file.empty()) ValidateNetForSumo(impl_->cfg.net_file);
  if (map) {
    impl_->map = map;
  } else {
    impl_->own_map = std::make_unique<RoadMap>(ReadNet(impl_->cfg.net_file));
    impl_->map = impl_->own_map.get();
  }
  impl_->Open();
}

Session::~Session() {
  try {
    Close();
  } catch (...) {
  }
}

bool Session::AddEgo(const EgoSpec& spec) {
  Impl& m = *impl_;
  if (m.closed) throw std::logic_error("Session::AddEgo after Close()");
  if (m.has_ego) throw std::logic_error(fmt::format("Session already has an ego ('{}')", m.ego.id));
  if (spec.route.empty()) throw std::invalid_argument(fmt::format("ego '{}' has an empty route", spec.id));
  for (const std::string& e : spec.route) {
    if (m.map->FindEdge(e) == kNone) {
      throw std::invalid_argument(fmt::format("ego route edge '{}' is not in {}", e, m.cfg.net_file));
    }
  }
  if (!(spec.vehicle.length_m > 0.0) || !(spec.vehicle.width_m > 0.0)) {
    throw std::invalid_argument(fmt::format("ego vehicle '{}' needs a positive length and width", spec.vehicle.name));
  }
  m.ego = spec;
  m.route = spec.route;
  SumoVehicleType t;
  t.id = "autonovi_ego_" + spec.vehicle.name;
  t.vclass = spec.vclass;
  t.length_m = spec.vehicle.length_m;
  t.width_m = spec.vehicle.width_m;
  // SUMO's passenger-car standstill gap: it sets the insertion rule's clear
  // distance and the SUMO driver's queueing gap (collisions are checked with
  // --collision.mingap-factor 0, so it does not widen the ego's footprint).
  t.min_gap_m = 2.5;
  t.max_speed_mps = spec.max_speed_mps.value_or(spec.vehicle.max_speed_mps);
  if (!spec.sumo_driven) t.speed_factor = 1.0;  // raised after departure (ProjectDrivenSpeedFactor)
  const double speed_factor = ProjectDrivenSpeedFactor(*m.map, t.max_speed_mps);
  t.rgba = {220, 30, 30, 255};
  try {
    m.sumo->AddVehicleType(t);
    if (m.cfg.ssm_for_ego) m.sumo->SetVehicleTypeParameter(t.id, "has.ssm.device", "true");
    const std::string route_id = "autonovi_route_" + spec.id;
    m.sumo->AddRoute(route_id, spec.route);
    const double t_request = m.raw.time_s;
    if (spec.depart_pos_m) {
      // Like any SUMO vehicle: SUMO inserts it at its departure pose once its
      // insertion rule holds, retrying every step; the subscriptions made
      // while it waits deliver the first snapshot of the step that inserts it.
      m.sumo->AddVehicle(spec.id, route_id, t.id, std::to_string(spec.depart_lane),
                         fmt::format("{:.3f}", *spec.depart_pos_m), fmt::format("{:.3f}", spec.speed_mps));
      if (!spec.sumo_driven) {
        m.sumo->SetSpeedMode(spec.id, 0);
        m.sumo->SetLaneChangeMode(spec.id, 0);
      }
      m.sumo->SubscribeEgo(spec.id, m.cfg.sensing_radius_m + kContextMarginM);
      bool departed = false;
      while (!departed) {
        if (m.raw.time_s - t_request > spec.max_depart_wait_s + 1e-9) {
          m.depart_delay_s = m.raw.time_s - t_request;
          return false;
        }
        m.sumo->Step();
        ++m.steps;
        for (const std::string& id : m.sumo->DepartedIds()) departed = departed || id == spec.id;
        if (!departed) m.sumo->ReadStep("", &m.raw);
      }
      if (!spec.sumo_driven) m.sumo->SetSpeedFactor(spec.id, speed_factor);
      // SUMO's departure time is the start of the step that inserted the ego.
      m.depart_delay_s = std::max(0.0, m.raw.time_s - t_request);
      m.has_ego = true;
      m.run_config.ego = spec;
      WriteJsonFile(m.Run("config.json").string(), RunConfigToJson(m.run_config));
      m.pose = EgoPose{spec.center, spec.heading_rad, spec.speed_mps, 0.0};
      m.placed = m.pose;
      m.first_ego_step = true;
      m.ReadAndAudit();
      m.WriteStepRows();
      return true;
    }
    m.sumo->AddVehicle(spec.id, route_id, t.id, "best", "0", "0");
    if (!spec.sumo_driven) {
      m.sumo->SetSpeedMode(spec.id, 0);
      m.sumo->SetLaneChangeMode(spec.id, 0);
    }
    m.sumo->SubscribeEgo(spec.id, m.cfg.sensing_radius_m + kContextMarginM);
  } catch (const SumoError&) {
    throw;
  } catch (...) {
    m.Fail();
    throw;
  }
  m.has_ego = true;
  m.run_config.ego = spec;
  WriteJsonFile(m.Run("config.json").string(), RunConfigToJson(m.run_config));
  SetEgoPose(EgoPose{spec.center, spec.heading_rad, spec.speed_mps, 0.0});
  m.placed = m.pose;
  m.place_ego = true;  // the first step places even a SUMO-driven ego
  m.first_ego_step = true;
  Step();
  // A placed vehicle's speed is SUMO's displacement estimate (0 right after
  // insertion); hand the initial speed to SUMO's driver in baseline mode.
  if (spec.sumo_driven) m.sumo->SetPreviousSpeed(spec.id, spec.speed_mps, 0.0);
  else m.sumo->SetSpeedFactor(spec.id, speed_factor);
  return true;
}

double Session::depart_delay_s() const { return impl_->depart_delay_s; }
const std::vector<std::string>& Session::warnings() const { return impl_->warnings; }

void Session::AddVehicle(const TrafficVehicleSpec& s) {
  Impl& m = *impl_;
  if (s.id.empty() || s.route.empty()) throw std::invalid_argument("AddVehicle: id and route are required");
  if (s.create_type) {
    SumoVehicleType t;
    t.id = s.type_id;
    t.vclass = s.vclass;
    t.length_m = s.length_m;
    t.width_m = s.width_m;
    t.rgba = {200, 200, 200, 255};
    m.sumo->AddVehicleType(t);
  }
  const std::string route_id = "autonovi_route_" + s.id;
  m.sumo->AddRoute(route_id, s.route);
  m.sumo->AddVehicle(s.id, route_id, s.type_id, std::to_string(s.depart_lane),
                     fmt::format("{}", s.depart_pos_m), fmt::format("{}", s.depart_speed_mps));
  if (s.hold_speed_mps) {
    m.sumo->SetSpeedMode(s.id, 0);
    m.sumo->SetLaneChangeMode(s.id, 0);
    m.sumo->SetSpeed(s.id, *s.hold_speed_mps);
  }
}

void Session::AddPedestrian(const std::string& id, const std::vector<std::string>& edges,
                            double depart_pos_m, double arrival_pos_m, const std::string& type_id) {
  impl_->sumo->AddPerson(id, edges, depart_pos_m, arrival_pos_m, type_id);
}

void Session::SetVehicleSpeed(const std::string& id, double speed_mps, double rate_mps2) {
  Impl& m = *impl_;
  if (rate_mps2 > 0.0) {
    RawActor a;
    const bool known = m.sumo->QueryActor(id, &a);
    if (known && speed_mps >= 0.0 && speed_mps < a.speed_mps) m.sumo->SetDecel(id, rate_mps2);
    if (known && speed_mps > a.speed_mps) m.sumo->SetAccel(id, rate_mps2);
  }
  m.sumo->SetSpeed(id, speed_mps);
}

void Session::MoveActor(const std::string& id, const Vec2& center, double heading_rad, double speed_mps,
                        bool is_person) {
  Impl& m = *impl_;
  const double angle = SumoAngleFromHeading(heading_rad);
  if (is_person) {
    m.sumo->MovePersonToXY(id, center.x(), center.y(), angle, /*keep_route=*/2);
    return;
  }
  auto it = m.actor_length.find(id);
  if (it == m.actor_length.end()) {
    RawActor a;
    if (!m.sumo->QueryActor(id, &a)) throw SumoError(fmt::format("MoveActor: no vehicle '{}'", id));
    it = m.actor_length.emplace(id, a.length_m).first;
  }
  const Vec2 front = CenterToFront(center, heading_rad, it->second);
  m.sumo->MoveToXY(id, "", -1, front.x(), front.y(), angle, /*keep_route=*/2);
  m.sumo->SetPreviousSpeed(id, speed_mps, 0.0);
}

std::optional<ActorSnapshot> Session::ActorState(const std::string& id) {
  RawActor a;
  if (!impl_->sumo->QueryActor(id, &a)) return std::nullopt;
  ActorSnapshot s;
  s.id = id;
  s.is_person = a.is_person;
  s.heading_rad = HeadingFromSumoAngle(a.angle_deg);
  s.center = FrontToCenter(Vec2(a.x, a.y), s.heading_rad, a.length_m);
  s.speed_mps = a.speed_mps;
  s.length_m = a.length_m;
  s.width_m = a.width_m;
  s.sumo_lane = a.lane_id;
  s.speed_factor = a.speed_factor;
  s.type_speed_factor = a.type_speed_factor;
  return s;
}

const WorldSnapshot& Session::Sense() const { return impl_->snapshot; }

void Session::SetEgoPose(const EgoPose& p) {
  if (!std::isfinite(p.center.x()) || !std::isfinite(p.center.y()) || !std::isfinite(p.heading_rad) ||
      !std::isfinite(p.speed_mps) || !std::isfinite(p.accel_mps2)) {
    throw std::invalid_argument(fmt::format("SetEgoPose: non-finite pose ({}, {}, {}, {}, {})", p.center.x(),
                                            p.center.y(), p.heading_rad, p.speed_mps, p.accel_mps2));
  }
  impl_->pose = p;
}

void Session::SetRoute(const std::vector<std::string>& edges) {
  Impl& m = *impl_;
  for (const std::string& e : edges) {
    if (m.map->FindEdge(e) == kNone) throw std::invalid_argument(fmt::format("route edge '{}' is unknown", e));
  }
  m.route = edges;
  if (m.has_ego) m.SyncRoute();
}

void Session::Step() {
  Impl& m = *impl_;
  if (m.closed) throw std::logic_error("Session::Step after Close()");
  try {
    if (m.has_ego && (m.place_ego || !m.ego.sumo_driven)) {
      ScopedStepPart timed(m.profile, StepPart::kEgoPlacement);
      m.ApplyEgoPose();
    }
    m.place_ego = false;
    {
      ScopedStepPart timed(m.profile, StepPart::kSumoStep);
      m.sumo->Step();
    }
    {
      ScopedStepPart timed(m.profile, StepPart::kPerception);
      m.ReadAndAudit();
    }
    ++m.steps;
    ScopedStepPart timed(m.profile, StepPart::kOutputs);
    m.WriteStepRows();
  } catch (const SumoError&) {
    throw;  // SUMO survived (e.g. an unknown edge); the caller may go on
  } catch (...) {
    m.Fail();
    throw;
  }
}

void Session::LogEgo(const EgoLogRow& row) {
  Impl& m = *impl_;
  ScopedStepPart timed(m.profile, StepPart::kOutputs);
  if (row.extra.size() != m.cfg.ego_log_extra_columns.size()) {
    throw std::invalid_argument(fmt::format("LogEgo: {} extra values for {} extra columns", row.extra.size(),
                                            m.cfg.ego_log_extra_columns.size()));
  }
  const LaneId lane = m.snapshot.ego.lane;
  std::vector<std::string> f = {CsvNumber(m.raw.time_s, 3), CsvNumber(m.pose.center.x()),
                                CsvNumber(m.pose.center.y()), CsvNumber(m.pose.heading_rad, 5),
                                CsvNumber(m.pose.speed_mps), CsvNumber(m.pose.accel_mps2),
                                CsvNumber(row.steering_rad, 5), row.behavior, CsvNumber(row.planner_ms, 3),
                                lane == kNone ? std::string() : m.map->lane(lane).id};
  f.insert(f.end(), row.extra.begin(), row.extra.end());
  m.ego_log.Row(f);
}

void Session::Close() {
  Impl& m = *impl_;
  if (m.closed) return;
  m.closed = true;
  if (m.sumo) m.sumo->Close();
  m.CloseOutputs();
  WriteSessionSummary(m.Run("summary.json").string(),
                      SessionSummary{m.steps, m.raw.time_s, m.sumo ? m.sumo->api_calls() : 0, m.audit.contacts(),
                                     m.sumo_collision_count});
}

double Session::time_s() const { return impl_->raw.time_s; }
long Session::steps() const { return impl_->steps; }
long Session::api_calls() const { return impl_->sumo ? impl_->sumo->api_calls() : 0; }
bool Session::has_ego() const { return impl_->has_ego; }
const std::vector<AuditHit>& Session::audit_hits() const { return impl_->hits; }
const std::vector<std::string>& Session::entered_ids() const { return impl_->entered; }
const std::vector<SumoCollision>& Session::sumo_collisions() const { return impl_->collisions; }
long Session::audit_contacts() const { return impl_->audit.contacts(); }
const RoadMap& Session::road_map() const { return *impl_->map; }
const SessionConfig& Session::config() const { return impl_->cfg; }
const std::vector<std::string>& Session::route() const { return impl_->route; }
const std::vector<std::string>& Session::sumo_route() const { return impl_->raw.ego.route; }
const std::vector<std::string>& Session::sumo_args() const { return impl_->args; }
int Session::server_pid() const { return impl_->sumo ? impl_->sumo->server_pid() : -1; }
void Session::set_step_profile(StepProfile* profile) { impl_->profile = profile; }

}  // namespace autonovi::bridge
