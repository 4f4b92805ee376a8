#include "experiments/runner.h"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>
#include <tinyxml2.h>

#include "bridge/net_reader.h"
#include "bridge/run_output.h"
#include "bridge/session.h"
#include "bridge/sumo_backend.h"  // bridge::SumoDied
#include "controller/planner.h"
#include "dynamics/physics_model.h"
#include "dynamics/pid.h"
#include "dynamics/profile.h"
#include "dynamics/vehicle_params.h"
#include "experiments/cli_registry.h"
#include "experiments/events.h"
#include "experiments/outcome.h"
#include "experiments/process_pool.h"
#include "experiments/run_dir.h"
#include "experiments/sumocfg.h"

namespace autonovi::experiments {

namespace fs = std::filesystem;

Driver ParseDriver(const std::string& s) {
  if (s == "autonovi") return Driver::kAutonovi;
  if (s == "sumo") return Driver::kSumo;
  throw std::invalid_argument(fmt::format("unknown driver '{}' (valid: autonovi, sumo)", s));
}

const char* ToString(Driver d) { return d == Driver::kAutonovi ? "autonovi" : "sumo"; }

namespace {

using Clock = std::chrono::steady_clock;

double MsSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// status.json; "running" also names this process (with libsumo: the one
// SUMO lives in).
void WriteStatus(const std::string& dir, const std::string& state, const std::string& error = "",
                 int sumo_pid = -1) {
  WriteRunStatus(dir, {state, error, state == "running" ? static_cast<long>(getpid()) : -1L, sumo_pid});
}

// Per-update planner counts and timings (planner.csv): the data of the
// paper's timing plots.
PlannerRow PlannerCsvRow(double t, const PlanResult& r) {
  return {t, r.timing, ToString(r.behavior), r.target_speed_mps, r.target_steer_rad, r.horizon_used_s, r.emergency};
}

// Per-update drawing data for the replay (plan_overlay.csv): the guiding
// arc at 13 points and the chosen trajectory.
OverlayFrame OverlayRow(double t, const PlanResult& r) {
  OverlayFrame row;
  row.time_s = t;
  row.behavior = ToString(r.behavior);
  const GuidingArc& arc = r.guide_arc;
  constexpr int kArcPoints = 12;
  for (int i = 0; i <= kArcPoints; ++i) row.guide.push_back(arc.PointAt(arc.length_m * i / kArcPoints));
  for (const auto& p : r.trajectory) row.trajectory.emplace_back(p.x_m, p.y_m);
  return row;
}

RouteGoal ToRouteGoal(const RoadMap& map, const Goal& g, const std::string& file) {
  if (g.point) return RouteGoal::AtPoint(*g.point);
  const EdgeId e = map.FindEdge(g.edge);
  if (e == kNone) throw UserError(fmt::format("{}: goal edge '{}' is not in the network", file, g.edge));
  return RouteGoal::AtEdge(e);
}

bool GoalReached(const RoadMap& map, const Goal& g, const WorldSnapshot& w) {
  if (g.point) return (w.ego.box.center - *g.point).norm() <= g.radius_m;
  if (w.ego.lane == kNone) return false;
  const Lane& lane = map.lane(w.ego.lane);
  return !lane.internal && map.edge(lane.edge).id == g.edge;
}

std::vector<std::string> EdgeIds(const RoadMap& map, const RoutePlan& plan) {
  std::vector<std::string> ids;
  ids.reserve(plan.edges.size());
  for (EdgeId e : plan.edges) ids.push_back(map.edge(e).id);
  return ids;
}

StepSample MakeSample(const bridge::Session& session, const RoadMap& map, const std::string& ego_id) {
  StepSample s = SampleFromSnapshot(session.Sense(), map);
  s.entered_ids = session.entered_ids();
  const std::vector<bridge::SumoCollision>& sumo_hits = session.sumo_collisions();
  for (const auto& c : sumo_hits) {
    if (c.collider == ego_id) s.sumo_collision_ids.push_back(c.victim);
    if (c.victim == ego_id) s.sumo_collision_ids.push_back(c.collider);
  }
  return s;
}

// Where the ego starts: box centre and heading on its departure lane.
struct StartPose {
  LaneId lane = kNone;
  Vec2 center = Vec2::Zero();
  double heading_rad = 0.0;
};

StartPose EgoStartPose(const RoadMap& map, const Scenario& sc, double length_m) {
  const std::string lane_id = fmt::format("{}_{}", sc.ego.edge, sc.ego.lane);
  StartPose p;
  p.lane = map.FindLane(lane_id);
  if (p.lane == kNone) {
    throw UserError(fmt::format("{}: ego start lane '{}' is not in the network {}", sc.source_file,
                                lane_id, sc.network));
  }
  const double len = map.lane_length(p.lane);
  const double s = std::clamp(sc.ego.pos_m - 0.5 * length_m, 0.0, len);
  p.center = map.PointOnLane(p.lane, s);
  p.heading_rad = map.HeadingOnLane(p.lane, s);
  return p;
}

// Everything of one run that the two drivers share.
struct RunContext {
  const Scenario& sc;
  const RunOptions& opt;
  const dynamics::VehicleParams& vehicle;
  RoadMap map;
  std::unique_ptr<bridge::Session> session;
  std::unique_ptr<EventScheduler> events;
  MetricsAccumulator metrics;
  size_t next_goal = 0;
  int replans = 0;
  double next_checkpoint_s = 0.0;
  // The step-loop timing experiment (RunOptions::step_profile_path).
  bridge::StepProfile step_profile;
  bridge::StepProfile* profile() { return opt.step_profile_path.empty() ? nullptr : &step_profile; }
  // Times the ego's step loop (called around it; a no-op without a profile).
  Clock::time_point loop_wall0;
  double loop_sim0 = 0.0;
  void StartLoop() {
    if (profile() == nullptr) return;
    session->set_step_profile(profile());
    loop_wall0 = Clock::now();
    loop_sim0 = session->time_s();
  }
  void EndLoop() {
    if (profile() == nullptr) return;
    step_profile.loop_wall_s = std::chrono::duration<double>(Clock::now() - loop_wall0).count();
    step_profile.sim_s = session->time_s() - loop_sim0;
    session->set_step_profile(nullptr);
  }

  // metrics.json as recorded so far, once per simulated second ("partial":
  // true), so that a process SUMO kills leaves its metrics behind.
  void Checkpoint(double t) {
    if (t < next_checkpoint_s) return;
    next_checkpoint_s = t + 1.0;
    RunMetrics m = metrics.CheckpointResult();
    m.partial = true;
    WriteMetricsJson((fs::path(opt.out_dir) / "metrics.json").string(), m);
  }

  // The progress line (RunOptions::progress), rewritten in place at most once
  // a wall-clock second: sim time, straight-line distance from the ego to its
  // current goal, and sim seconds per wall second since the ego departed.
  Clock::time_point progress_wall0 = Clock::now(), next_progress = Clock::now();
  double progress_sim0 = -1.0;
  bool progress_shown = false;
  void Progress(double t) {
    if (!opt.progress || opt.quiet) return;
    const Clock::time_point now = Clock::now();
    if (progress_sim0 < 0.0) {  // the first line after a second (a real-time factor to show)
      progress_sim0 = t;
      progress_wall0 = now;
      next_progress = now + std::chrono::seconds(1);
    }
    if (now < next_progress) return;
    next_progress = now + std::chrono::seconds(1);
    const double wall_s = std::chrono::duration<double>(now - progress_wall0).count();
    const Vec2 ego = session->Sense().ego.box.center;
    std::string to_goal = "-";
    if (next_goal < sc.goals.size()) {
      const Goal& g = sc.goals[next_goal];
      std::optional<Vec2> p = g.point;
      if (!p) {
        const EdgeId e = map.FindEdge(g.edge);
        if (e != kNone) {
          const LaneId l = map.edge(e).lanes.front();
          p = map.PointOnLane(l, map.lane_length(l));
        }
      }
      if (p) to_goal = fmt::format("{:.0f} m", (*p - ego).norm());
    }
    // Ends in '\r', not begins with it: the line after it (a SUMO warning the
    // supervisor drops, experiments/process_pool.h) starts a line of its own.
    fmt::print(stderr, "{}: t {:.1f} s, goal {}/{} {} away, {} x real time\033[K\r", sc.FullName(), t,
               std::min(next_goal + 1, sc.goals.size()), sc.goals.size(), to_goal,
               fmt::format("{:.1f}", (t - progress_sim0) / wall_s));
    std::fflush(stderr);
    progress_shown = true;
  }
  // Ends the progress line (the next output starts on a line of its own).
  void EndProgress() {
    if (!progress_shown) return;
    fmt::print(stderr, "\n");
    progress_shown = false;
  }

  RunContext(const Scenario& s, const RunOptions& o, const dynamics::VehicleParams& v)
      : sc(s), opt(o), vehicle(v), metrics(RunInfo{s.FullName(), v.name, ToString(o.driver),
                                                   static_cast<unsigned>(o.seed)}) {}
};

bridge::SessionConfig MakeSessionConfig(const RunContext& cx) {
  bridge::SessionConfig c;
  c.backend = bridge::ParseBackend(cx.opt.backend);
  c.gui = cx.opt.gui;
  c.sumocfg = cx.sc.sumocfg;
  c.net_file = cx.sc.network;
  c.route_files = cx.sc.route_files;
  c.additional_files = cx.sc.additional_files;
  c.step_s = cx.sc.step_length_s;
  c.begin_s = cx.sc.begin_s;
  c.seed = cx.opt.seed;
  c.run_dir = cx.opt.out_dir;
  c.road_mu = cx.sc.mu;
  c.ssm_for_ego = cx.opt.ssm;
  c.fcd_output = cx.opt.fcd;
  c.extra_args = cx.sc.sumo_options;
  c.ego_log_extra_columns = EgoLogExtraColumns();
  c.run_info = {{"scenario", cx.sc.FullName()},
                {"scenario_file", cx.sc.source_file},
                {"vehicle", cx.vehicle.name},
                {"driver", ToString(cx.opt.driver)},
                {"seed", cx.opt.seed},
                {"candidates", cx.opt.candidates},
                {"full_evaluation", cx.opt.full_evaluation},
                {"ride", cx.opt.ride},
                {"planner_clock", ToString(cx.opt.cpu_timing ? StageClock::kThreadCpu : StageClock::kWall)},
                {"mu", cx.sc.mu},
                {"end_time_s", cx.opt.end_time_s.value_or(cx.sc.end_time_s)},
                {"end_time_source", cx.opt.end_time_s ? "--end" : cx.sc.end_time_source},
                {"step_length_s", cx.sc.step_length_s}};
  if (!cx.sc.step_length_note.empty()) c.run_info["step_length_note"] = cx.sc.step_length_note;
  return c;
}

// The ego enters like any SUMO vehicle: on its start lane, front bumper at the
// start pose, under SUMO's insertion rule, waiting at most until the end.
void SetDeparture(const RunContext& cx, const StartPose& start, double end_time_s, bridge::EgoSpec* ego) {
  const LanePosition lp = cx.map.Project(start.lane, start.center);
  ego->depart_lane = cx.map.lane(start.lane).index;
  ego->depart_pos_m = std::min(lp.s_m + 0.5 * cx.vehicle.length_m, cx.map.lane_length(start.lane));
  ego->max_depart_wait_s = std::max(0.0, end_time_s - cx.session->time_s());
}

// Executes the actions of events that fired this step and applies scripted motions.
void RunEvents(RunContext& cx) {
  if (!cx.events) return;
  bridge::Session& s = *cx.session;
  const WorldSnapshot& w = s.Sense();
  auto lookup = [&](const std::string& id) -> std::optional<ActorPose> {
    for (const Neighbor& n : w.neighbors) {
      if (n.id == id) return ActorPose{n.box.center, n.box.heading_rad};
    }
    if (auto st = s.ActorState(id)) return ActorPose{st->center, st->heading_rad};
    return std::nullopt;
  };
  for (const FiredEvent& f : cx.events->Update(w.time_s, w.ego.box.center, lookup)) {
    const EventSpec& e = *f.spec;
    switch (e.type) {
      case EventType::kStopVehicle: s.SetVehicleSpeed(e.actor, 0.0, e.stop.decel_mps2); break;
      case EventType::kSetSpeed:
        s.SetVehicleSpeed(e.actor, e.set_speed.speed_mps, e.set_speed.accel_mps2);
        break;
      case EventType::kInsertVehicle: {
        bridge::TrafficVehicleSpec v;
        v.id = e.actor;
        v.route = e.insert.route;
        v.type_id = e.insert.vtype;
        v.depart_lane = e.insert.lane;
        v.depart_pos_m = e.insert.pos_m;
        v.depart_speed_mps = e.insert.speed_mps;
        if (e.insert.hold) v.hold_speed_mps = 0.0;
        s.AddVehicle(v);
        break;
      }
      case EventType::kMoveVehicle:
      case EventType::kJaywalk: break;  // applied through ScriptedPoses below
    }
  }
  for (const ScriptedPose& p : cx.events->ScriptedPoses(w.time_s + w.step_s)) {
    s.MoveActor(p.actor, p.position, p.heading_rad, p.speed_mps, p.type == EventType::kJaywalk);
  }
}

// Goal bookkeeping after a step; returns true when every goal is reached.
bool AdvanceGoals(RunContext& cx, Planner* planner, PlannerState* state) {
  const WorldSnapshot& w = cx.session->Sense();
  while (cx.next_goal < cx.sc.goals.size() && GoalReached(cx.map, cx.sc.goals[cx.next_goal], w)) {
    ++cx.next_goal;
    if (cx.next_goal == cx.sc.goals.size()) {
      cx.metrics.MarkCompleted(w.time_s);
      return true;
    }
    if (planner != nullptr) {
      const RouteGoal g = ToRouteGoal(cx.map, cx.sc.goals[cx.next_goal], cx.sc.source_file);
      if (!planner->SetGoal(w, g, *state)) {
        throw UserError(fmt::format("{}: goal {} is unreachable from the ego's position",
                                    cx.sc.source_file, cx.next_goal));
      }
      cx.session->SetRoute(EdgeIds(cx.map, *state->route.plan));
    }
  }
  return false;
}

void RunAutonovi(RunContext& cx, double end_time_s) {
  bridge::Session& s = *cx.session;
  dynamics::DynamicsProfile profile =
      dynamics::ProfileFor(cx.vehicle.name, cx.sc.mu, DataDir() + "/dynamics/profiles");
  if (cx.opt.ride) {
    profile.drive_accel_max_mps2 = dynamics::kRideAccelMps2;
    profile.ride_decel_mps2 = dynamics::kRideDecelMps2;
  }
  PlannerConfig pc;
  pc.box_ahead_of_com_m = cx.vehicle.box_center_ahead_of_com_m;
  if (cx.sc.ego.desired_speed_mps) pc.cruise_speed_mps = *cx.sc.ego.desired_speed_mps;
  if (cx.opt.candidates > 0) pc.sampling.candidate_count = cx.opt.candidates;
  pc.prune_candidates = !cx.opt.full_evaluation;
  pc.stage_clock = cx.opt.cpu_timing ? StageClock::kThreadCpu : StageClock::kWall;
  Planner planner(cx.map, profile, pc);
  PlannerState state;

  const StartPose start = EgoStartPose(cx.map, cx.sc, cx.vehicle.length_m);
  const RouteGoal first_goal = ToRouteGoal(cx.map, cx.sc.goals.front(), cx.sc.source_file);
  LanePosition start_pos = cx.map.Project(start.lane, start.center);
  const std::optional<RoutePlan> route = planner.router().Plan(start_pos, first_goal);
  if (!route) {
    throw UserError(fmt::format("{}: the first goal is unreachable from ego start edge '{}'",
                                cx.sc.source_file, cx.sc.ego.edge));
  }
  bridge::EgoSpec ego;
  ego.vehicle = cx.vehicle;
  ego.route = EdgeIds(cx.map, *route);
  ego.center = start.center;
  ego.heading_rad = start.heading_rad;
  ego.speed_mps = cx.sc.ego.speed_mps;
  SetDeparture(cx, start, end_time_s, &ego);
  const bool departed = s.AddEgo(ego);
  cx.metrics.SetDeparture(departed, s.depart_delay_s());
  if (!departed) return;
  if (!planner.SetGoal(s.Sense(), first_goal, state)) {
    throw UserError(fmt::format("{}: the first goal is unreachable", cx.sc.source_file));
  }

  dynamics::PhysicsModel physics(cx.vehicle, cx.sc.mu);
  dynamics::KinematicState k0;
  const Vec2 com = start.center - HeadingVector(start.heading_rad) * cx.vehicle.box_center_ahead_of_com_m;
  k0.x_m = com.x();
  k0.y_m = com.y();
  k0.heading_rad = start.heading_rad;
  k0.speed_mps = cx.sc.ego.speed_mps;
  physics.Reset(k0);
  const dynamics::SpeedController speed_ctl(cx.vehicle, profile);
  const dynamics::SteeringController steer_ctl(cx.vehicle);
  dynamics::PidState speed_pid, steer_pid;
  PlannerCsvWriter planner_csv((fs::path(cx.opt.out_dir) / "planner.csv").string());
  PlanOverlayWriter overlay_csv((fs::path(cx.opt.out_dir) / "plan_overlay.csv").string());

  PlanTraceWriter plan_trace;
  if (cx.opt.plan_trace.active()) plan_trace.Open((fs::path(cx.opt.out_dir) / "plan_trace.jsonl").string());
  PlanResult plan;
  std::vector<EdgeId> sumo_route = route->edges;
  const double dt = cx.sc.step_length_s;
  const int n_sub = std::max(1, cx.opt.control_substeps);
  bridge::StepProfile* const prof = cx.profile();
  cx.StartLoop();
  while (s.time_s() < end_time_s - 1e-9) {
    const WorldSnapshot& w = s.Sense();
    const auto t0 = Clock::now();
    const bool traced = cx.opt.plan_trace.contains(w.time_s);
    planner.Plan(w, physics.Kinematic(), state, cx.opt.trace_planner || traced, &plan);
    const double planner_ms = MsSince(t0);
    if (traced) plan_trace.Write(cx.map, w.time_s, physics.Kinematic(), plan);
    if (prof != nullptr) prof->Add(bridge::StepPart::kPlanner, planner_ms / 1000.0);
    {
      bridge::ScopedStepPart timed(prof, bridge::StepPart::kOutputs);
      planner_csv.Write(PlannerCsvRow(w.time_s, plan));
      overlay_csv.Write(OverlayRow(w.time_s, plan));
    }
    if (state.route.plan && state.route.plan->edges != sumo_route) {
      sumo_route = state.route.plan->edges;
      s.SetRoute(EdgeIds(cx.map, *state.route.plan));
    }
    double u_t = 0.0, u_phi = 0.0;
    {
      bridge::ScopedStepPart timed(prof, bridge::StepPart::kControl);
      for (int i = 0; i < n_sub; ++i) {
        const double h = dt / n_sub;
        u_t = speed_ctl.Update(plan.target_speed_mps, physics.speed_mps(), h, speed_pid, plan.target_accel_mps2,
                               plan.max_decel_mps2);
        u_phi = steer_ctl.Update(plan.target_steer_rad, physics.state().steer_rad, h, steer_pid);
        physics.Step(u_t, u_phi, h);
      }
    }
    bridge::EgoPose pose;
    pose.center = Vec2(physics.box_center_x_m(), physics.box_center_y_m());
    pose.heading_rad = physics.state().heading_rad;
    pose.speed_mps = physics.speed_mps();
    pose.accel_mps2 = physics.state().ax_mps2;
    s.SetEgoPose(pose);
    RunEvents(cx);
    s.Step();
    bridge::EgoLogRow row;
    row.steering_rad = physics.state().steer_rad;
    row.behavior = ToString(plan.behavior);
    row.planner_ms = planner_ms;
    row.extra = EgoLogExtraCells({true, plan.target_speed_mps, plan.target_steer_rad, u_t, u_phi,
                                  ToString(plan.rule), plan.emergency, static_cast<int>(cx.next_goal)});
    s.LogEgo(row);
    {
      bridge::ScopedStepPart timed(prof, bridge::StepPart::kMetrics);
      StepSample sample = MakeSample(s, cx.map, "ego");
      sample.planner_ms = planner_ms;
      sample.planner_emergency = plan.emergency;
      cx.metrics.Add(sample);
    }
    {
      bridge::ScopedStepPart timed(prof, bridge::StepPart::kCheckpoint);
      cx.Checkpoint(w.time_s);
    }
    {
      bridge::ScopedStepPart timed(prof, bridge::StepPart::kOutputs);
      cx.Progress(s.time_s());
    }
    if (AdvanceGoals(cx, &planner, &state) || InterruptSignal() != 0) break;
  }
  cx.EndLoop();
  cx.replans = state.route.replans;
}

void RunSumoDriver(RunContext& cx, double end_time_s) {
  bridge::Session& s = *cx.session;
  const StartPose start = EgoStartPose(cx.map, cx.sc, cx.vehicle.length_m);
  Router router(cx.map);
  // The baseline drives to every goal in turn along the same A* routes.
  std::vector<std::string> route;
  LanePosition from = cx.map.Project(start.lane, start.center);
  for (const Goal& g : cx.sc.goals) {
    const std::optional<RoutePlan> leg = router.Plan(from, ToRouteGoal(cx.map, g, cx.sc.source_file));
    if (!leg) throw UserError(fmt::format("{}: a goal is unreachable", cx.sc.source_file));
    std::vector<std::string> ids = EdgeIds(cx.map, *leg);
    if (!route.empty() && !ids.empty() && ids.front() == route.back()) ids.erase(ids.begin());
    route.insert(route.end(), ids.begin(), ids.end());
    const LaneId last = cx.map.edge(leg->edges.back()).lanes.front();
    from = LanePosition{last, leg->goal_s_m, 0.0, 0.0};
  }
  bridge::EgoSpec ego;
  ego.vehicle = cx.vehicle;
  ego.route = route;
  ego.center = start.center;
  ego.heading_rad = start.heading_rad;
  ego.speed_mps = cx.sc.ego.speed_mps;
  ego.sumo_driven = true;
  if (cx.sc.ego.desired_speed_mps) ego.max_speed_mps = *cx.sc.ego.desired_speed_mps;
  SetDeparture(cx, start, end_time_s, &ego);
  const bool departed = s.AddEgo(ego);
  cx.metrics.SetDeparture(departed, s.depart_delay_s());
  if (!departed) return;
  bridge::StepProfile* const prof = cx.profile();
  cx.StartLoop();
  while (s.time_s() < end_time_s - 1e-9) {
    RunEvents(cx);
    s.Step();
    bridge::EgoLogRow row;
    row.behavior = "sumo";
    row.extra = EgoLogExtraCells({false, 0, 0, 0, 0, "", false, static_cast<int>(cx.next_goal)});
    s.LogEgo(row);
    {
      bridge::ScopedStepPart timed(prof, bridge::StepPart::kMetrics);
      cx.metrics.Add(MakeSample(s, cx.map, "ego"));
    }
    {
      bridge::ScopedStepPart timed(prof, bridge::StepPart::kCheckpoint);
      cx.Checkpoint(s.time_s());
    }
    {
      bridge::ScopedStepPart timed(prof, bridge::StepPart::kOutputs);
      cx.Progress(s.time_s());
    }
    if (AdvanceGoals(cx, nullptr, nullptr) || InterruptSignal() != 0) break;
  }
  cx.EndLoop();
}

}  // namespace

// runner.h. The front bumper one vehicle length (plus 0.5 m) into the lane:
// the whole footprint is on it.
void ResolveAutoStart(const RoadMap& map, const dynamics::VehicleParams& v, Scenario* sc) {
  const EdgeId e = map.FindEdge(sc->ego.edge);
  if (e == kNone) {
    throw UserError(fmt::format("--from edge '{}' is not in the network {}", sc->ego.edge, sc->network));
  }
  if (map.edge(e).function == EdgeFunction::kInternal) {
    throw UserError(fmt::format("--from edge '{}' is an internal (junction) edge; give a normal edge", sc->ego.edge));
  }
  // As SUMO's departLane="best": the rightmost lane (that allows passenger
  // cars) from which the route goes on without a lane change, a source lane of
  // its first maneuver; the rightmost allowed lane when none is (the goal is
  // on this edge, or no route). A dead-end edge left by a turnaround from its
  // leftmost lane is thus left from that lane, not from a lane with no way on.
  LaneId rightmost = kNone;
  for (LaneId l : map.edge(e).lanes) {
    if (map.lane(l).Allows("passenger")) {
      rightmost = l;
      break;
    }
  }
  if (rightmost == kNone) {
    throw UserError(fmt::format("--from edge '{}' has no lane that allows passenger cars", sc->ego.edge));
  }
  const double pos_m = std::min(v.length_m + 0.5, map.lane_length(rightmost));
  LaneId depart = rightmost;
  if (!sc->goals.empty()) {
    const Vec2 rear = map.PointOnLane(rightmost, std::max(0.0, pos_m - 0.5 * v.length_m));
    const std::optional<RoutePlan> plan =
        Router(map).Plan(map.Project(rightmost, rear), ToRouteGoal(map, sc->goals.front(), sc->source_file));
    if (plan && !plan->maneuvers.empty()) {
      const std::vector<LaneId>& sources = plan->maneuvers.front().source_lanes;
      for (LaneId l : map.edge(e).lanes) {
        if (map.lane(l).Allows("passenger") && std::find(sources.begin(), sources.end(), l) != sources.end()) {
          depart = l;
          break;
        }
      }
    }
  }
  sc->ego.lane = map.lane(depart).index;
  sc->ego.pos_m = std::min(v.length_m + 0.5, map.lane_length(depart));
}

namespace {

// Free-flow time of a route: each edge's length at its first lane's speed limit.
double FreeFlowTime(const RoadMap& map, const RoutePlan& plan) {
  double t = 0.0;
  for (EdgeId e : plan.edges) {
    const LaneId l = map.edge(e).lanes.front();
    t += map.lane_length(l) / std::max(1.0, map.lane(l).speed_limit_mps);
  }
  return t;
}

// With no end time given anywhere, a run lasts until the ego arrives, at most
// 3 x the route's free-flow time (an average of a third of the speed limit,
// the level of service of congested urban streets) plus 120 s (two signal
// cycles of waiting).
double DefaultEndTime(const RoadMap& map, const Scenario& sc, const dynamics::VehicleParams& v,
                      double* free_flow_s) {
  const EdgeId e = map.FindEdge(sc.ego.edge);
  const LaneId l = map.edge(e).lanes.at(static_cast<size_t>(std::max(0, sc.ego.lane)));
  const Vec2 p = map.PointOnLane(l, std::max(0.0, sc.ego.pos_m - 0.5 * v.length_m));
  Router router(map);
  const std::optional<RoutePlan> plan =
      router.Plan(map.Project(l, p), ToRouteGoal(map, sc.goals.front(), sc.source_file));
  if (!plan) {
    throw UserError(fmt::format("{}: '{}' is unreachable from '{}' for a passenger car", sc.source_file,
                                sc.goals.front().edge, sc.ego.edge));
  }
  *free_flow_s = FreeFlowTime(map, *plan);
  return sc.ego.depart_s + 3.0 * *free_flow_s + 120.0;
}

}  // namespace

namespace {

// A SUMO XML output cut off by the death of its process: truncated after the
// last complete record and closed, so that readers (replay, plots) can use it.
void CloseCutOffXml(const fs::path& path, const std::string& root, const std::string& record_end) {
  if (!fs::exists(path)) return;
  std::string text;
  {
    std::ifstream f(path, std::ios::binary);
    text.assign(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
  }
  if (text.find("</" + root + ">") != std::string::npos) return;
  // SUMO writes a header comment first; the cut may fall inside it.
  const size_t comment = text.find("<!--");
  size_t body = 0;
  if (comment != std::string::npos) {
    const size_t comment_end = text.find("-->", comment);
    if (comment_end == std::string::npos) text += "\n-->\n";
    body = comment_end == std::string::npos ? text.size() : comment_end + 3;
  }
  size_t root_at = text.find("<" + root + ">", body);
  if (root_at == std::string::npos) root_at = text.find("<" + root + " ", body);
  if (root_at == std::string::npos) {
    text += "<" + root + ">\n</" + root + ">\n";
  } else {
    const size_t root_open_end = text.find('>', root_at);
    const size_t last = text.rfind(record_end);
    size_t cut = root_open_end == std::string::npos ? text.size() : root_open_end + 1;
    if (last != std::string::npos && root_open_end != std::string::npos && last > root_open_end) {
      cut = last + record_end.size();
    }
    text.resize(cut);
    text += "\n</" + root + ">\n";
  }
  bridge::WriteFileAtomically(path.string(), text);
}

// SUMO's XML outputs of a run whose SUMO died.
void CloseCutOffOutputs(const std::string& run_dir) {
  CloseCutOffXml(fs::path(run_dir) / "fcd.xml", "fcd-export", "</timestep>");
  CloseCutOffXml(fs::path(run_dir) / "collisions.xml", "collisions", "/>");
  CloseCutOffXml(fs::path(run_dir) / "ssm.xml", "SSMLog", "</conflict>");
}

}  // namespace

SumoWarnings CountSumoWarnings(const std::string& sumo_log) {
  SumoWarnings w;
  std::ifstream f(sumo_log);
  for (std::string line; std::getline(f, line);) {
    if (line.rfind(kSumoWarningPrefix, 0) != 0) continue;
    ++w.total;
    if (line.find("performs emergency braking") != std::string::npos) ++w.emergency_braking;
  }
  return w;
}

RunOutcome RunScenario(const Scenario& scenario, const RunOptions& opt) {
  if (opt.out_dir.empty()) throw std::invalid_argument("RunScenario: out_dir is required");
  Scenario sc = scenario;
  if (sc.goals.empty()) throw UserError(fmt::format("{}: the scenario has no goals", sc.source_file));
  const dynamics::VehicleParams& vehicle = dynamics::VehicleByName(opt.vehicle);
  const auto wall0 = Clock::now();
  // Ctrl-C or SIGTERM ends the run at the next step like its end time would,
  // with everything recorded so far; a second one ends the process at once.
  const InterruptScope interrupt_scope;
  fs::create_directories(opt.out_dir);
  WriteStatus(opt.out_dir, "running");
  RunContext cx(sc, opt, vehicle);
  std::string aborted;
  double end_time_s = opt.end_time_s.value_or(sc.end_time_s);
  try {
    cx.map = bridge::ReadNet(sc.network);
    if (sc.ego.auto_lane_and_pos) ResolveAutoStart(cx.map, vehicle, &sc);
    if (!opt.end_time_s && sc.end_time_source == "default") {
      double free_flow_s = 0.0;
      sc.end_time_s = DefaultEndTime(cx.map, sc, vehicle, &free_flow_s);
      fmt::print(stderr,
                 "autonovi run: {} sets no end time: the run ends when the ego arrives, at the latest at "
                 "t = {:.0f} s (3 x the route's free-flow time {:.0f} s + 120 s after departure)\n",
                 sc.source_file, sc.end_time_s, free_flow_s);
    }
    if (!sc.step_length_note.empty()) fmt::print(stderr, "autonovi run: {}\n", sc.step_length_note);
    cx.session = std::make_unique<bridge::Session>(MakeSessionConfig(cx), &cx.map);
    if (cx.session->server_pid() > 0) WriteStatus(opt.out_dir, "running", "", cx.session->server_pid());
    if (!sc.events.empty()) cx.events = std::make_unique<EventScheduler>(sc.events);
    // Background traffic runs alone until the ego departs.
    while (cx.session->time_s() + 1e-9 < sc.ego.depart_s && InterruptSignal() == 0) cx.session->Step();
    end_time_s = opt.end_time_s.value_or(sc.end_time_s);
    if (InterruptSignal() != 0) {
      // Interrupted before the ego departed: nothing of it to record.
    } else if (opt.driver == Driver::kAutonovi) {
      RunAutonovi(cx, end_time_s);
    } else {
      RunSumoDriver(cx, end_time_s);
    }
    cx.EndProgress();
    cx.session->Close();
  } catch (const bridge::SumoDied& e) {
    cx.EndProgress();
    // SUMO died mid-run: keep everything recorded so far and say why.
    if (cx.session) {
      try {
        cx.session->Close();
      } catch (...) {
      }
    }
    aborted = e.what();
  } catch (const std::exception& e) {
    cx.EndProgress();
    if (cx.session) {
      try {
        cx.session->Close();
      } catch (...) {
      }
    }
    WriteStatus(opt.out_dir, "failed", e.what());
    throw;
  }
  const fs::path ssm = fs::path(opt.out_dir) / "ssm.xml";
  if (fs::exists(ssm)) {
    try {
      cx.metrics.SetSsmMinTtc(ParseSsmMinTtc(ssm.string(), "ego"));
    } catch (const std::exception&) {
      // An empty or partial ssm.xml (no conflicts) leaves the cross-check empty.
    }
  }
  const int interrupted_by = aborted.empty() ? InterruptSignal() : 0;
  if (interrupted_by != 0) aborted = fmt::format("interrupted ({})", interrupted_by == SIGINT ? "SIGINT" : "SIGTERM");
  RunOutcome out;
  out.interrupted = interrupted_by != 0;
  out.metrics = cx.metrics.Result();
  out.metrics.aborted = aborted;
  out.metrics.bridge_warnings = opt.notes;
  if (cx.session) {
    for (const std::string& w : cx.session->warnings()) out.metrics.bridge_warnings.push_back(w);
  }
  const SumoWarnings sumo_warnings = CountSumoWarnings((fs::path(opt.out_dir) / "sumo.log").string());
  out.metrics.sumo_warnings = sumo_warnings.total;
  out.metrics.sumo_emergency_braking_warnings = sumo_warnings.emergency_braking;
  out.metrics.verdict = Judge(sc.expect, out.metrics, aborted, end_time_s);
  out.aborted = aborted;
  out.run_dir = opt.out_dir;
  out.completed = out.metrics.completed;
  out.replans = cx.replans;
  out.wall_s = MsSince(wall0) / 1000.0;
  WriteTraceCsv((fs::path(opt.out_dir) / "trace.csv").string(), cx.metrics.trace());
  if (!opt.step_profile_path.empty()) {
    cx.step_profile.steps = out.metrics.steps;
    nlohmann::json j = bridge::StepProfileToJson(cx.step_profile);
    j["driver"] = opt.driver == Driver::kAutonovi ? "autonovi" : "sumo";
    j["fcd"] = opt.fcd;
    j["ssm"] = opt.ssm;
    bridge::WriteJsonFile(opt.step_profile_path, j);
  }
  WriteMetricsJson((fs::path(opt.out_dir) / "metrics.json").string(), out.metrics);
  if (aborted.empty()) {
    WriteStatus(opt.out_dir, "done");
  } else if (out.interrupted) {
    WriteStatus(opt.out_dir, "interrupted", aborted);
  } else {
    CloseCutOffOutputs(opt.out_dir);
    WriteStatus(opt.out_dir, "failed", aborted);
  }
  return out;
}

void RecordAbnormalEnd(const std::string& run_dir, const RunInfo& info, const std::string& cause,
                       const std::string& state) {
  CloseCutOffOutputs(run_dir);
  // What the last checkpoint recorded, else a run that never departed.
  RunMetrics m;
  if (const auto last = ReadMetricsJson(run_dir)) {
    m = *last;
  } else {
    m.info = info;
    m.departed = false;
  }
  m.partial = false;
  m.aborted = cause;
  m.verdict = Verdict{false, {fmt::format("failed: {}", cause)}};
  WriteMetricsJson((fs::path(run_dir) / "metrics.json").string(), m);
  WriteStatus(run_dir, state, cause);
}

int RunScenarioSupervised(const Scenario& sc, const RunOptions& opt,
                          const std::function<void(const RunOutcome&)>& report) {
  if (opt.out_dir.empty()) throw std::invalid_argument("RunScenarioSupervised: out_dir is required");
  const SupervisedResult r = RunSupervised(
      [&] {
        const RunOutcome out = RunScenario(sc, opt);
        report(out);
        if (out.interrupted) return kExitInterrupted;
        return out.aborted.empty() ? 0 : kExitSumoDied;
      },
      "autonovi run", 4096, kSumoWarningPrefix);
  if (r.signal == 0) return r.exit_code;
  const RunInfo info{sc.FullName(), opt.vehicle, ToString(opt.driver), static_cast<unsigned>(opt.seed)};
  // The last error line SUMO or the C++ runtime printed names the cause (an
  // assertion, an uncaught exception); warnings do not.
  std::string last;
  {
    std::istringstream lines(r.stderr_tail);
    for (std::string line; std::getline(lines, line);) {
      if (line.find("Assertion") != std::string::npos || line.find("Error") != std::string::npos ||
          line.find("terminate") != std::string::npos || line.find("what()") != std::string::npos) {
        last = line;
      }
    }
  }
  const std::string sig = strsignal(r.signal) != nullptr ? strsignal(r.signal) : "unknown signal";
  const std::string cause = fmt::format("the simulation process was ended by signal {} ({}){}{}", r.signal,
                                        sig, last.empty() ? "" : ": ", last);
  const bool interrupted = r.signal == SIGINT || r.signal == SIGTERM;
  RecordAbnormalEnd(opt.out_dir, info,
                    interrupted ? fmt::format("interrupted ({})", r.signal == SIGINT ? "SIGINT" : "SIGTERM") : cause,
                    interrupted ? "interrupted" : "failed");
  if (!interrupted && opt.ssm && last.find("MSDevice_SSM") != std::string::npos) {
    const fs::path kept = fs::path(opt.out_dir) / kSsmAbortAttemptDir;
    fs::remove_all(kept);
    fs::create_directories(kept);
    // Copied, not moved: the run's inputs (a normalized configuration) and
    // the logs a parent process holds open stay where they are; the repeat
    // rewrites every output but ssm.xml, which it does not write.
    for (const fs::directory_entry& e : fs::directory_iterator(opt.out_dir)) {
      if (e.is_regular_file()) fs::copy_file(e.path(), kept / e.path().filename());
    }
    fs::remove(fs::path(opt.out_dir) / "ssm.xml");
    fmt::print(stderr, "autonovi run: SUMO's SSM device aborted the run ({}); repeating it without SSM, the "
               "aborted attempt kept in {}\n", last, kept.string());
    RunOptions again = opt;
    again.ssm = false;
    again.notes.push_back(fmt::format("SUMO's SSM device aborted the first attempt ({}); this run repeats it "
                                      "without SSM, the first attempt is in {}/", cause, kSsmAbortAttemptDir));
    return RunScenarioSupervised(sc, again, report);
  }
  fmt::print(stderr, "autonovi run: {}; metrics.json keeps what was recorded ({})\n",
             interrupted ? "interrupted" : cause, opt.out_dir);
  return interrupted ? kExitInterrupted : kExitSumoDied;
}

Scenario ScenarioFromSumocfg(const SumocfgRequest& req) {
  const SumoConfig cfg = ReadSumoConfig(req.sumocfg, req.scratch_dir);
  Scenario sc;
  sc.name = fs::path(req.sumocfg).stem().string();
  sc.source_file = cfg.file;
  sc.sumocfg = cfg.file;
  sc.network = cfg.net_file;
  sc.begin_s = cfg.begin_s.value_or(0.0);
  const double depart = req.depart_s.value_or(sc.begin_s);
  if (depart + 1e-9 < sc.begin_s) {
    throw UserError(fmt::format("--depart {} is before the configuration's begin ({} s, {})", depart,
                                sc.begin_s, cfg.file));
  }
  if (req.end_s) {
    sc.end_time_s = *req.end_s;
    sc.end_time_source = "--end";
  } else if (cfg.end_s) {
    sc.end_time_s = *cfg.end_s;
    sc.end_time_source = "configuration";
  } else {
    sc.end_time_s = 0.0;  // set by the runner once the route is known
    sc.end_time_source = "default";
  }
  if (sc.end_time_source != "default" && !(sc.end_time_s > depart)) {
    throw UserError(fmt::format("the end time {} s ({}) is not after the departure at {} s", sc.end_time_s,
                                sc.end_time_source == "--end" ? "--end" : cfg.file, depart));
  }
  // The controller's PID and physics run at the project's step; SUMO follows it.
  if (cfg.step_length_s && std::abs(*cfg.step_length_s - sc.step_length_s) > 1e-9) {
    sc.step_length_note = fmt::format(
        "the configuration's step-length {} s is overridden by the controller's {} s", *cfg.step_length_s,
        sc.step_length_s);
  }
  sc.ego.edge = req.from_edge;
  sc.ego.depart_s = depart;
  sc.ego.auto_lane_and_pos = true;
  Goal g;
  g.edge = req.to_edge;
  sc.goals.push_back(g);
  return sc;
}

}  // namespace autonovi::experiments
