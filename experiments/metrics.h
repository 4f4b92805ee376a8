// Run metrics (issue 5): an accumulator fed once per simulation step with the
// ego's state and its surroundings, producing metrics.json (and trace.csv for
// the plots). SUMO-free; the runner fills StepSample from the bridge.
//
// Definitions (k = step index, dt_k = t_k - t_{k-1}):
//   * distance_m = sum_k |p_k - p_{k-1}| of the ego's box centre.
//   * travel_time_s = t_completed - t_0 when all goals were reached (see
//     MarkCompleted), else t_last - t_0.
//   * longitudinal acceleration a_k: the sample's accel_mps2 when finite, else
//     (v_k - v_{k-1}) / dt_k. max_abs_accel_mps2 = max_k |a_k|.
//   * jerk (filtered finite difference): a is first smoothed by a first-order
//     low-pass (exponential moving average) with time constant
//     jerk_filter_tau_s, af_k = af_{k-1} + (dt_k / (tau + dt_k)) (a_k - af_{k-1}),
//     starting at the first known a (reported, else the first finite
//     difference) with j = 0 there; then j_k = (af_k - af_{k-1}) / dt_k. A constant
//     acceleration gives j = 0; a ramp a = a0 + J t gives j -> J (after a lag
//     of ~tau). max_abs_jerk_mps3 = max_k |j_k|.
//   * lateral acceleration a_lat,k = v_k * omega_k, omega_k = the sample's
//     yaw_rate_radps when finite, else WrapAngle(theta_k - theta_{k-1}) / dt_k;
//     smoothed by the same low-pass; on a circle of radius R at constant speed
//     it is v^2 / R. max_abs_lat_accel_mps2 = max_k |filtered a_lat,k|.
//   * gaps: the closest box-to-box distance (BoxDistance, 0 when touching) to
//     each neighbour, minimum over the run per type (vehicle, pedestrian,
//     cyclist, obstruction); null when no such neighbour was ever reported.
//   * TTC (time to collision) of a neighbour at step k: both boxes keep
//     their orientation and move at constant velocity, the neighbour at its
//     reported velocity, the ego at its speed under two hypotheses: (a) along
//     its own heading (it keeps steering straight), (b) along its lane's
//     direction at its position, road_heading_rad (it follows the road and
//     keeps its lateral place; only on a normal lane, not off-lane nor on a
//     junction's internal lanes, where connections and crossings overlap and
//     the one the ego is matched to need not be the one it drives). TTC is
//     the smaller of the
//     two first times t in [0, ttc_horizon_s] at which the boxes overlap,
//     found exactly with the separating-axis theorem on the four box axes
//     (each axis gives the interval of t during which the projections
//     overlap; the boxes overlap when all four intervals do). (b) keeps a
//     swerve's TTC finite while the ego still shares a lane with what it
//     swerves around (under (a) alone it points off that lane, and the TTC
//     was undefined); (a) sees a lateral approach before the boxes share a
//     lane. Boxes already overlapping: the step counts as a collision
//     instead. min_ttc_s = min over steps and neighbours of the TTC of
//     non-overlapping pairs (null when never finite); min_ttc_actor and
//     min_ttc_time_s say whom and when. SUMO's device.ssm TTC
//     (ssm_min_ttc_s) is lane-based and differs; README "Two times to
//     collision".
//   * collisions (geometric audit): number of collision events: a neighbour
//     whose box overlaps the ego's box at step k but did not at step k-1.
//     sumo_collisions: same rising-edge count over the ids SUMO reported as
//     colliding with the ego (StepSample::sumo_collision_ids).
//   * red_light_violations: the ego crosses the stop line of the signal ahead
//     while the light shows red (r) or red-yellow (u). "Crosses" = at step k-1
//     the signal was ahead at distance d > 0 and at step k it is at d <= 0 or
//     no longer reported, while d_{k-1} <= v_{k-1} dt_k + crossing_slack_m
//     (so a signal that vanishes far away, e.g. on a re-route, does not count);
//     the state used is the one observed at step k-1.
//   * stop_sign_violations: the ego enters (crosses the stop line of) an
//     allway_stop junction, or a priority_stop junction on an approach without
//     priority, without having been below stop_speed_mps (0.1 m/s) while
//     within stop_window_m (default 10 m) before that line. Crossing as above.
//   * lane_changes: the ego's SUMO lane changes between two normal lanes of
//     the same edge (internal ':...' lanes and edge changes do not count).
//   * planner_ms: nearest-rank percentiles p50, p99 and the max of the planner
//     update times reported (null when none, e.g. for --driver sumo).
//   * comfort: nuPlan's comfort measures and the time outside their bounds,
//     split into normal driving and emergencies (experiments/comfort.h), from
//     each sample's speed and heading; a sample is an emergency when the
//     planner flagged it or when the actor in the ego's path needs a braking
//     beyond the comfort bound (RequiredDeceleration > 4.05 m/s^2). The same
//     for every driver. null in the checkpoint metrics.json ("partial": true,
//     CheckpointResult) and without samples.
//   * steps: number of samples.
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <unordered_set>
#include <vector>

#include <nlohmann/json.hpp>

#include "controller/geometry.h"
#include "controller/world_snapshot.h"
#include "experiments/comfort.h"

namespace autonovi::experiments {

struct MetricsConfig {
  double jerk_filter_tau_s = 0.1;   // low-pass time constant for jerk and lateral accel
  double ttc_horizon_s = 10.0;      // TTC beyond this is treated as none
  double stop_speed_mps = 0.1;      // "stopped" below this speed
  double stop_window_m = 10.0;      // a stop counts within this distance of the line
  double crossing_slack_m = 1.0;    // see red_light_violations
};

struct NeighborSample {
  std::string id;
  NeighborType type = NeighborType::kVehicle;
  OrientedBox box;
  Vec2 velocity = Vec2::Zero();  // m/s, world frame
};

// The signal / junction ahead of the ego on its route, as perception reports it.
struct SignalSample {
  std::string tls_id;
  int link_index = -1;
  SignalState state = SignalState::kOff;
  double distance_m = 0.0;  // ego front to stop line along the route
};
struct JunctionSample {
  std::string id;
  JunctionType type = JunctionType::kOther;
  bool ego_has_priority = true;
  double distance_m = 0.0;  // ego front to stop line along the route
};

struct StepSample {
  double time_s = 0.0;
  OrientedBox ego_box;          // centre, heading (rad), length, width
  double speed_mps = 0.0;
  double accel_mps2 = std::numeric_limits<double>::quiet_NaN();     // NaN: from speed
  double yaw_rate_radps = std::numeric_limits<double>::quiet_NaN(); // NaN: from heading
  std::string lane_id;          // SUMO lane id, "" when off-lane
  std::optional<double> road_heading_rad;  // the ego lane's direction at the ego (collision categories)
  std::vector<NeighborSample> neighbors;
  std::optional<SignalSample> signal;
  std::optional<JunctionSample> junction;
  std::vector<std::string> sumo_collision_ids;  // SUMO's collisions involving the ego
  // Actors that entered the simulation this step (bridge::Session::entered_ids):
  // a contact with one of them is at_insertion.
  std::vector<std::string> entered_ids;
  std::optional<double> planner_ms;             // this step's planner update time
  bool planner_emergency = false;               // the planner's emergency flag (AutonoVi)
};

// A sample from what perception reports (ego, neighbours, signal and junction
// ahead); lane ids are the map's SUMO ids. The caller adds planner_ms,
// sumo_collision_ids and entered_ids.
StepSample SampleFromSnapshot(const WorldSnapshot& w, const RoadMap& map);

struct RunInfo {
  std::string scenario;  // full name, e.g. "car_entering:30mph_right"
  std::string vehicle;   // hatchback | sports | suv
  std::string driver;    // autonovi | sumo
  unsigned seed = 0;
};

struct Percentiles {
  double p50 = 0.0, p99 = 0.0, max = 0.0;
};

// A run judged against its declared outcome (experiments/outcome.h).
struct Verdict {
  bool passed = true;
  // One line per check, "ok: ..." or "failed: ...".
  std::vector<std::string> reasons;
};

struct RunMetrics {
  RunInfo info;
  // SUMO's warnings in the run's sumo.log (experiments/runner.h); the
  // emergency-braking ones (of any vehicle) also on their own.
  // (Unknown, nullopt, only in a metrics.json of schema version 1.)
  std::optional<int> sumo_warnings = 0;
  std::optional<int> sumo_emergency_braking_warnings = 0;
  bool completed = false;
  double travel_time_s = 0.0;
  double distance_m = 0.0;
  int collisions = 0;
  // collisions by category (bridge/collision_audit.h ClassifyContact); the
  // category is decided at the contact's first step; "at_insertion" = the
  // run's first sample, or the other actor is in that step's entered_ids
  // (bridge::ContactAtInsertion). collisions_at_fault in metrics.json = ego_at_fault.
  int collisions_ego_at_fault = 0, collisions_rear_ended = 0, collisions_at_insertion = 0,
      collisions_other = 0;
  std::vector<std::string> collision_categories;  // parallel to collided_with
  int sumo_collisions = 0;
  // SUMO-reported contacts the geometric audit does not see at that step
  // (SUMO's along-lane gap check, e.g. an actor standing off its lane).
  int sumo_collisions_without_contact = 0;
  bool departed = true;        // false: the ego was never inserted
  double depart_delay_s = 0.0; // insertion time - requested departure
  // Longest stretch with speed below stop_speed_mps (from the first sample).
  double max_standstill_s = 0.0;
  // The same stretches, less the time in them during which the signal ahead
  // on the ego's route (SUMO's next traffic light, both drivers alike) showed
  // red or red-yellow: waiting at a red light is the rule, not being stuck
  // (a signal's red lasts up to its cycle, 90 s in netgenerate's programs).
  // A standstill that spans green phases still counts their time. nullopt in
  // a metrics.json written before it existed.
  std::optional<double> max_standstill_outside_red_s;
  std::string aborted;         // SUMO's cause of death; "" when the run ended normally
  std::vector<std::string> bridge_warnings;  // Session::warnings(): survived SUMO refusals
  std::optional<Verdict> verdict;  // declared outcome (experiments/outcome.h)
  std::optional<double> min_gap_vehicle_m, min_gap_pedestrian_m, min_gap_cyclist_m,
      min_gap_obstruction_m;
  std::optional<double> min_ttc_s;
  // Whom and when of min_ttc_s and ssm_min_ttc_s: set with them (nullopt
  // when they are, or in a metrics.json of schema version 1).
  std::optional<std::string> min_ttc_actor;   // the neighbour of min_ttc_s
  std::optional<double> min_ttc_time_s;       // the step of min_ttc_s
  std::optional<double> ssm_min_ttc_s;        // SUMO device.ssm cross-check, when available
  std::optional<std::string> ssm_min_ttc_foe; // its conflict's other vehicle
  std::optional<double> ssm_min_ttc_time_s;   // its time
  int red_light_violations = 0;
  int stop_sign_violations = 0;
  int lane_changes = 0;
  double max_abs_accel_mps2 = 0.0;
  double max_abs_lat_accel_mps2 = 0.0;
  double max_abs_jerk_mps3 = 0.0;
  double max_speed_mps = 0.0;
  std::optional<Percentiles> planner_ms;
  int steps = 0;
  std::vector<std::string> collided_with;  // ids of the geometric collision events
  std::optional<ComfortReport> comfort;    // none without samples
  bool partial = false;  // a checkpoint of a run still going (metrics.json "partial")
};

// The minimum TTC of one vehicle in SUMO's device.ssm output (ParseSsmMinTtc).
struct SsmMinTtc {
  double ttc_s = 0.0;
  double time_s = 0.0;
  std::string foe;   // the other vehicle of that conflict
  std::string type;  // SUMO's encounter type code
};

// First time in [0, horizon_s] at which box a (moving at va) and box b (at vb)
// overlap, headings fixed; nullopt when they do not within the horizon.
std::optional<double> TimeToCollision(const OrientedBox& a, const Vec2& va, const OrientedBox& b,
                                      const Vec2& vb, double horizon_s);

class MetricsAccumulator {
 public:
  MetricsAccumulator(RunInfo info, MetricsConfig config = {});

  // Samples must come in increasing time order (throws std::invalid_argument
  // otherwise, or on a non-finite pose / speed).
  void Add(const StepSample& s);
  // All goals reached at time_s (the first call counts).
  void MarkCompleted(double time_s);
  // SUMO device.ssm's minimum TTC of the ego (ParseSsmMinTtc), nullopt: none.
  void SetSsmMinTtc(std::optional<SsmMinTtc> ttc) { ssm_min_ttc_ = std::move(ttc); }
  // Whether and how late the ego entered the simulation (bridge Session::AddEgo).
  void SetDeparture(bool departed, double delay_s) {
    m_.departed = departed;
    m_.depart_delay_s = delay_s;
  }

  RunMetrics Result() const;
  // Result() without `comfort`, for the checkpoint metrics.json written once
  // per simulated second: the comfort smoothing runs over the whole run, so
  // evaluating it at every checkpoint made a run's cost grow with the square of
  // its length (1.2 ms per step in a 2-minute city run). A run that ends
  // normally, or whose SUMO dies while the process lives, gets the full Result().
  RunMetrics CheckpointResult() const;

  // Per-step trace kept for trace.csv: time, ego pose, speed, accels, gaps.
  struct TraceRow {
    double time_s, x_m, y_m, heading_rad, speed_mps, accel_mps2, lat_accel_mps2, jerk_mps3;
    std::string lane_id;
    std::optional<double> gap_vehicle_m, gap_pedestrian_m, gap_cyclist_m, ttc_s, planner_ms;
    std::string ttc_actor;  // the neighbour of ttc_s
  };
  const std::vector<TraceRow>& trace() const { return trace_; }

 private:
  RunMetrics Evaluate(bool with_comfort) const;
  void UpdateDynamics(const StepSample& s, TraceRow& row);
  void UpdateNeighbors(const StepSample& s, TraceRow& row);
  void UpdateRules(const StepSample& s);
  void UpdateLane(const std::string& lane_id);

  RunInfo info_;
  MetricsConfig config_;
  RunMetrics m_;
  std::optional<StepSample> prev_;
  double first_time_s_ = 0.0;
  std::optional<double> completed_time_s_;
  double accel_filtered_ = 0.0;
  double lat_filtered_ = 0.0;
  bool accel_filter_started_ = false;
  bool lat_filter_started_ = false;
  std::unordered_set<std::string> overlapping_, sumo_colliding_;
  bool stopped_near_line_ = false;  // for the junction currently ahead
  std::string last_normal_lane_;
  std::vector<double> planner_samples_;
  std::optional<SsmMinTtc> ssm_min_ttc_;
  std::optional<double> standstill_since_s_;
  double standstill_outside_red_s_ = 0.0;  // of the current standstill
  std::vector<TraceRow> trace_;
  std::vector<ComfortSample> comfort_samples_;
};

// metrics.json (MetricsToJson, WriteMetricsJson, ReadMetricsJson) is in
// experiments/run_dir.h.
// Writes the per-step trace as CSV (header row first; empty cells for none).
void WriteTraceCsv(const std::string& path, const std::vector<MetricsAccumulator::TraceRow>& rows);

// --- SUMO device.ssm cross-check -------------------------------------------

// Minimum TTC of one vehicle in a SUMO device.ssm output file (the
// <conflict ego="..."> or foe="..." entries with a <minTTC value=...>;
// SUMO writes value="NA" when undefined). Parsed with tinyxml2, no SUMO.
// SsmMinTtc is above.
// nullopt when the file has no defined TTC for that vehicle. Throws
// std::runtime_error naming the file when it is missing or not an SSM log.
std::optional<SsmMinTtc> ParseSsmMinTtc(const std::string& path, const std::string& vehicle_id);

}  // namespace autonovi::experiments
