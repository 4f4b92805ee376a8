#include "experiments/metrics.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <stdexcept>

#include <fmt/format.h>
#include <tinyxml2.h>

#include "bridge/collision_audit.h"
#include "bridge/run_output.h"
#include "experiments/run_dir.h"

namespace autonovi::experiments {
namespace {

constexpr double kEps = 1e-12;

bool Finite(double v) { return std::isfinite(v); }

void KeepMin(std::optional<double>& slot, double v) {
  if (!slot || v < *slot) slot = v;
}

// [min, max] of the box corners projected on axis n.
std::pair<double, double> Project(const OrientedBox& b, const Vec2& n) {
  double lo = 1e300, hi = -1e300;
  for (const Vec2& c : b.Corners()) {
    const double p = c.dot(n);
    lo = std::min(lo, p);
    hi = std::max(hi, p);
  }
  return {lo, hi};
}

// Edge of a SUMO lane id ("edge_3" -> "edge"); "" for internal lanes.
std::string LaneEdge(const std::string& lane_id) {
  if (lane_id.empty() || lane_id[0] == ':') return "";
  const size_t us = lane_id.rfind('_');
  return us == std::string::npos ? lane_id : lane_id.substr(0, us);
}

bool IsRed(SignalState s) { return s == SignalState::kRed || s == SignalState::kRedYellow; }

bool NeedsStop(const JunctionSample& j) {
  return j.type == JunctionType::kAllwayStop ||
         (j.type == JunctionType::kPriorityStop && !j.ego_has_priority);
}

// Nearest-rank percentile of sorted values, q in (0, 1].
double NearestRank(const std::vector<double>& sorted, double q) {
  const size_t n = sorted.size();
  size_t rank = static_cast<size_t>(std::ceil(q * static_cast<double>(n)));
  rank = std::clamp<size_t>(rank, 1, n);
  return sorted[rank - 1];
}

}  // namespace

std::optional<double> TimeToCollision(const OrientedBox& a, const Vec2& va, const OrientedBox& b,
                                      const Vec2& vb, double horizon_s) {
  const Vec2 vr = vb - va;  // b relative to a
  double t_lo = 0.0, t_hi = horizon_s;
  const Vec2 axes[4] = {HeadingVector(a.heading_rad), HeadingVector(a.heading_rad + kPi / 2),
                        HeadingVector(b.heading_rad), HeadingVector(b.heading_rad + kPi / 2)};
  for (const Vec2& n : axes) {
    const auto [amin, amax] = Project(a, n);
    const auto [bmin, bmax] = Project(b, n);
    const double r = vr.dot(n);
    // Overlap on this axis at t: bmin + r t <= amax and bmax + r t >= amin.
    if (std::abs(r) < kEps) {
      if (bmin > amax || bmax < amin) return std::nullopt;
      continue;
    }
    double t1 = (amax - bmin) / r;
    double t2 = (amin - bmax) / r;
    if (t1 > t2) std::swap(t1, t2);
    t_lo = std::max(t_lo, t1);
    t_hi = std::min(t_hi, t2);
    if (t_lo > t_hi) return std::nullopt;
  }
  return t_lo;
}

StepSample SampleFromSnapshot(const WorldSnapshot& w, const RoadMap& map) {
  StepSample s;
  s.time_s = w.time_s;
  s.ego_box = w.ego.box;
  s.speed_mps = w.ego.speed_mps;
  s.accel_mps2 = w.ego.accel_mps2;
  s.yaw_rate_radps = w.ego.yaw_rate_radps;
  const auto n_lanes = static_cast<LaneId>(map.lanes().size());
  if (w.ego.lane != kNone && w.ego.lane < n_lanes) {
    s.lane_id = map.lane(w.ego.lane).id;
    s.road_heading_rad = map.HeadingOnLane(w.ego.lane, map.Project(w.ego.lane, w.ego.box.center).s_m);
  }
  for (const Neighbor& n : w.neighbors) s.neighbors.push_back({n.id, n.type, n.box, n.velocity});
  if (w.signal) {
    s.signal = SignalSample{w.signal->tls_id, w.signal->link_index, w.signal->state,
                            w.signal->distance_m};
  }
  if (w.junction) {
    s.junction = JunctionSample{w.junction->sumo_id, w.junction->type, w.junction->ego_has_priority,
                                w.junction->distance_m};
  }
  return s;
}

MetricsAccumulator::MetricsAccumulator(RunInfo info, MetricsConfig config)
    : info_(std::move(info)), config_(config) {
  m_.info = info_;
}

void MetricsAccumulator::Add(const StepSample& s) {
  if (!Finite(s.time_s) || !Finite(s.speed_mps) || !Finite(s.ego_box.center.x()) ||
      !Finite(s.ego_box.center.y()) || !Finite(s.ego_box.heading_rad)) {
    throw std::invalid_argument("metrics: non-finite ego sample at step " +
                                std::to_string(m_.steps));
  }
  if (prev_ && s.time_s <= prev_->time_s) {
    throw std::invalid_argument("metrics: sample times must increase (got " +
                                std::to_string(s.time_s) + " after " +
                                std::to_string(prev_->time_s) + ")");
  }
  if (!prev_) first_time_s_ = s.time_s;
  {
    ComfortSample c{s.time_s, s.speed_mps, s.ego_box.heading_rad, s.planner_emergency};
    const double bound = -ComfortBounds{}.lon_accel_min_mps2;
    for (const NeighborSample& n : s.neighbors) {
      const std::optional<double> d = RequiredDeceleration(s.ego_box, s.speed_mps, n.box, n.velocity);
      if (d && *d > bound) c.emergency = true;
    }
    comfort_samples_.push_back(c);
  }
  TraceRow row{};
  row.time_s = s.time_s;
  row.x_m = s.ego_box.center.x();
  row.y_m = s.ego_box.center.y();
  row.heading_rad = s.ego_box.heading_rad;
  row.speed_mps = s.speed_mps;
  row.lane_id = s.lane_id;
  row.planner_ms = s.planner_ms;
  UpdateDynamics(s, row);
  UpdateNeighbors(s, row);
  UpdateRules(s);
  UpdateLane(s.lane_id);
  if (s.planner_ms && Finite(*s.planner_ms)) planner_samples_.push_back(*s.planner_ms);
  for (const auto& id : s.sumo_collision_ids) {
    if (sumo_colliding_.count(id) != 0) continue;
    ++m_.sumo_collisions;
    if (overlapping_.count(id) == 0) ++m_.sumo_collisions_without_contact;
  }
  // Standstill: the longest stretch below stop_speed_mps.
  if (s.speed_mps < config_.stop_speed_mps) {
    if (!standstill_since_s_) standstill_since_s_ = prev_ ? prev_->time_s : s.time_s;
    m_.max_standstill_s = std::max(m_.max_standstill_s, s.time_s - *standstill_since_s_);
    const bool at_red = s.signal && IsRed(s.signal->state);
    if (prev_ && !at_red) {
      standstill_outside_red_s_ += s.time_s - prev_->time_s;
    }
    m_.max_standstill_outside_red_s =
        std::max(m_.max_standstill_outside_red_s.value_or(0.0), standstill_outside_red_s_);
  } else {
    standstill_since_s_.reset();
    standstill_outside_red_s_ = 0.0;
    if (!m_.max_standstill_outside_red_s) m_.max_standstill_outside_red_s = 0.0;
  }
  sumo_colliding_ = {s.sumo_collision_ids.begin(), s.sumo_collision_ids.end()};
  m_.max_speed_mps = std::max(m_.max_speed_mps, s.speed_mps);
  ++m_.steps;
  trace_.push_back(row);
  prev_ = s;
}

void MetricsAccumulator::UpdateDynamics(const StepSample& s, TraceRow& row) {
  const bool accel_known = Finite(s.accel_mps2);
  const bool yaw_known = Finite(s.yaw_rate_radps);
  double accel = accel_known ? s.accel_mps2 : 0.0;
  double yaw_rate = yaw_known ? s.yaw_rate_radps : 0.0;
  double jerk = 0.0;
  double dt = 0.0;
  if (prev_) {
    dt = s.time_s - prev_->time_s;
    m_.distance_m += (s.ego_box.center - prev_->ego_box.center).norm();
    if (!accel_known) accel = (s.speed_mps - prev_->speed_mps) / dt;
    if (!yaw_known) yaw_rate = WrapAngle(s.ego_box.heading_rad - prev_->ego_box.heading_rad) / dt;
  }
  const double lat = s.speed_mps * yaw_rate;
  // The filters start at the first known value (the first sample's when
  // reported, else the first finite difference), with zero jerk there.
  if (!accel_filter_started_) {
    if (accel_known || prev_) {
      accel_filtered_ = accel;
      accel_filter_started_ = true;
      m_.max_abs_accel_mps2 = std::max(m_.max_abs_accel_mps2, std::abs(accel));
    }
  } else {
    const double alpha = dt / (config_.jerk_filter_tau_s + dt);
    const double accel_f = accel_filtered_ + alpha * (accel - accel_filtered_);
    jerk = (accel_f - accel_filtered_) / dt;
    accel_filtered_ = accel_f;
    m_.max_abs_accel_mps2 = std::max(m_.max_abs_accel_mps2, std::abs(accel));
  }
  if (!lat_filter_started_) {
    if (yaw_known || prev_) {
      lat_filtered_ = lat;
      lat_filter_started_ = true;
    }
  } else {
    lat_filtered_ += dt / (config_.jerk_filter_tau_s + dt) * (lat - lat_filtered_);
  }
  m_.max_abs_jerk_mps3 = std::max(m_.max_abs_jerk_mps3, std::abs(jerk));
  m_.max_abs_lat_accel_mps2 = std::max(m_.max_abs_lat_accel_mps2, std::abs(lat_filtered_));
  row.accel_mps2 = accel;
  row.lat_accel_mps2 = lat_filtered_;
  row.jerk_mps3 = jerk;
}

void MetricsAccumulator::UpdateNeighbors(const StepSample& s, TraceRow& row) {
  const Vec2 ego_v = s.speed_mps * HeadingVector(s.ego_box.heading_rad);
  // Along the lane only on a normal lane: on a junction's internal lanes the
  // connections and crossings overlap, and the one the ego is matched to need
  // not be the one it drives (a crossing runs across its path).
  std::optional<Vec2> road_v;
  const bool normal_lane = !s.lane_id.empty() && s.lane_id[0] != ':';
  if (normal_lane && s.road_heading_rad && Finite(*s.road_heading_rad)) {
    road_v = s.speed_mps * HeadingVector(*s.road_heading_rad);
  }
  const bridge::EnteredThisStep entered{/*ego=*/!prev_, s.entered_ids};
  std::unordered_set<std::string> overlapping;
  for (const NeighborSample& n : s.neighbors) {
    const double gap = BoxDistance(s.ego_box, n.box);
    switch (n.type) {
      case NeighborType::kVehicle:
        KeepMin(m_.min_gap_vehicle_m, gap);
        KeepMin(row.gap_vehicle_m, gap);
        break;
      case NeighborType::kPedestrian:
        KeepMin(m_.min_gap_pedestrian_m, gap);
        KeepMin(row.gap_pedestrian_m, gap);
        break;
      case NeighborType::kCyclist:
        KeepMin(m_.min_gap_cyclist_m, gap);
        KeepMin(row.gap_cyclist_m, gap);
        break;
      case NeighborType::kObstruction: KeepMin(m_.min_gap_obstruction_m, gap); break;
    }
    if (BoxesOverlap(s.ego_box, n.box)) {
      overlapping.insert(n.id);
      if (overlapping_.count(n.id) == 0) {
        ++m_.collisions;
        m_.collided_with.push_back(n.id);
        // The poses one step earlier: the contact point's velocities (bridge/collision_audit.h).
        bridge::BodyMotion ego_m, other_m;
        if (prev_) {
          const double dt = s.time_s - prev_->time_s;
          ego_m = bridge::BodyMotion{prev_->ego_box, dt};
          for (const NeighborSample& p : prev_->neighbors) {
            if (p.id == n.id) other_m = bridge::BodyMotion{p.box, dt};
          }
        }
        const bridge::CollisionCategory c =
            bridge::ClassifyContact(s.ego_box, ego_v, n.box, n.velocity, bridge::ContactAtInsertion(entered, n.id),
                                    s.road_heading_rad.value_or(s.ego_box.heading_rad), &ego_m, &other_m);
        switch (c) {
          case bridge::CollisionCategory::kEgoAtFault: ++m_.collisions_ego_at_fault; break;
          case bridge::CollisionCategory::kRearEnded: ++m_.collisions_rear_ended; break;
          case bridge::CollisionCategory::kAtInsertion: ++m_.collisions_at_insertion; break;
          case bridge::CollisionCategory::kOther: ++m_.collisions_other; break;
        }
        m_.collision_categories.push_back(bridge::ToString(c));
      }
      continue;
    }
    // The two hypotheses of the header: along the ego's heading, along its lane.
    std::optional<double> ttc = TimeToCollision(s.ego_box, ego_v, n.box, n.velocity, config_.ttc_horizon_s);
    if (road_v) {
      const auto along_lane = TimeToCollision(s.ego_box, *road_v, n.box, n.velocity, config_.ttc_horizon_s);
      if (along_lane && (!ttc || *along_lane < *ttc)) ttc = along_lane;
    }
    if (!ttc) continue;
    if (!m_.min_ttc_s || *ttc < *m_.min_ttc_s) {
      m_.min_ttc_s = *ttc;
      m_.min_ttc_actor = n.id;
      m_.min_ttc_time_s = s.time_s;
    }
    if (!row.ttc_s || *ttc < *row.ttc_s) {
      row.ttc_s = *ttc;
      row.ttc_actor = n.id;
    }
  }
  overlapping_ = std::move(overlapping);
}

void MetricsAccumulator::UpdateRules(const StepSample& s) {
  const double dt = prev_ ? s.time_s - prev_->time_s : 0.0;
  // Did the ego cross the line of the item seen ahead at the previous step?
  auto crossed = [&](double prev_d, bool still_same, double now_d) {
    if (prev_d <= 0.0) return false;
    if (still_same && now_d > 0.0) return false;
    return prev_d <= prev_->speed_mps * dt + config_.crossing_slack_m;
  };
  if (prev_ && prev_->signal) {
    const SignalSample& p = *prev_->signal;
    const bool same = s.signal && s.signal->tls_id == p.tls_id && s.signal->link_index == p.link_index;
    if (crossed(p.distance_m, same, same ? s.signal->distance_m : 0.0) && IsRed(p.state)) {
      ++m_.red_light_violations;
    }
  }
  const bool same_junction = prev_ && prev_->junction && s.junction && s.junction->id == prev_->junction->id;
  if (prev_ && prev_->junction) {
    const JunctionSample& p = *prev_->junction;
    if (crossed(p.distance_m, same_junction, same_junction ? s.junction->distance_m : 0.0) &&
        NeedsStop(p) && !stopped_near_line_) {
      ++m_.stop_sign_violations;
    }
  }
  if (!same_junction) stopped_near_line_ = false;
  if (s.junction && s.junction->distance_m <= config_.stop_window_m &&
      s.junction->distance_m >= -config_.crossing_slack_m && s.speed_mps < config_.stop_speed_mps) {
    stopped_near_line_ = true;
  }
}

void MetricsAccumulator::UpdateLane(const std::string& lane_id) {
  const std::string edge = LaneEdge(lane_id);
  if (edge.empty()) return;  // internal or off-lane: keep the last normal lane
  if (!last_normal_lane_.empty() && lane_id != last_normal_lane_ &&
      LaneEdge(last_normal_lane_) == edge) {
    ++m_.lane_changes;
  }
  last_normal_lane_ = lane_id;
}

void MetricsAccumulator::MarkCompleted(double time_s) {
  if (!completed_time_s_) completed_time_s_ = time_s;
}

RunMetrics MetricsAccumulator::Result() const { return Evaluate(true); }

RunMetrics MetricsAccumulator::CheckpointResult() const { return Evaluate(false); }

RunMetrics MetricsAccumulator::Evaluate(bool with_comfort) const {
  RunMetrics r = m_;
  r.completed = completed_time_s_.has_value();
  const double last = prev_ ? prev_->time_s : first_time_s_;
  r.travel_time_s = (completed_time_s_ ? *completed_time_s_ : last) - first_time_s_;
  if (ssm_min_ttc_) {
    r.ssm_min_ttc_s = ssm_min_ttc_->ttc_s;
    r.ssm_min_ttc_foe = ssm_min_ttc_->foe;
    r.ssm_min_ttc_time_s = ssm_min_ttc_->time_s;
  }
  if (!planner_samples_.empty()) {
    std::vector<double> v = planner_samples_;
    std::sort(v.begin(), v.end());
    r.planner_ms = Percentiles{NearestRank(v, 0.50), NearestRank(v, 0.99), v.back()};
  }
  if (with_comfort && !comfort_samples_.empty()) r.comfort = EvaluateComfort(comfort_samples_);
  return r;
}

void WriteTraceCsv(const std::string& path, const std::vector<MetricsAccumulator::TraceRow>& rows) {
  bridge::CsvWriter csv;
  csv.Open(path, TraceCsvColumns());
  // 10 significant digits; an absent value is an empty cell.
  const auto num = [](double v) { return fmt::format("{:.10g}", v); };
  const auto opt = [&num](const std::optional<double>& v) { return v ? num(*v) : std::string(); };
  for (const auto& r : rows) {
    csv.Row({num(r.time_s), num(r.x_m), num(r.y_m), num(r.heading_rad), num(r.speed_mps), num(r.accel_mps2),
             num(r.lat_accel_mps2), num(r.jerk_mps3), r.lane_id, opt(r.gap_vehicle_m), opt(r.gap_pedestrian_m),
             opt(r.gap_cyclist_m), opt(r.ttc_s), r.ttc_actor, opt(r.planner_ms)});
  }
}

std::optional<SsmMinTtc> ParseSsmMinTtc(const std::string& path, const std::string& vehicle_id) {
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(path.c_str()) != tinyxml2::XML_SUCCESS) {
    throw std::runtime_error(path + ": cannot read SSM output (" + std::string(doc.ErrorStr()) + ")");
  }
  const tinyxml2::XMLElement* root = doc.FirstChildElement("SSMLog");
  if (root == nullptr) throw std::runtime_error(path + ": not a SUMO device.ssm file (no <SSMLog>)");
  std::optional<SsmMinTtc> best;
  for (auto* c = root->FirstChildElement("conflict"); c; c = c->NextSiblingElement("conflict")) {
    const char* ego = c->Attribute("ego");
    const char* foe = c->Attribute("foe");
    const bool is_ego = ego && vehicle_id == ego;
    if (!is_ego && !(foe && vehicle_id == foe)) continue;
    const tinyxml2::XMLElement* mt = c->FirstChildElement("minTTC");
    double value = 0.0;
    if (mt == nullptr || mt->QueryDoubleAttribute("value", &value) != tinyxml2::XML_SUCCESS) {
      continue;  // "NA": no defined TTC in this conflict
    }
    if (best && value >= best->ttc_s) continue;
    SsmMinTtc r;
    r.ttc_s = value;
    mt->QueryDoubleAttribute("time", &r.time_s);
    r.foe = is_ego ? (foe ? foe : "") : (ego ? ego : "");
    r.type = mt->Attribute("type") ? mt->Attribute("type") : "";
    best = r;
  }
  return best;
}

}  // namespace autonovi::experiments
