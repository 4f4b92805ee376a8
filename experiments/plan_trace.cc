#include "experiments/plan_trace.h"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace autonovi::experiments {

namespace {

// JSON has no infinity: unbounded values are written as null.
nlohmann::json Num(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

const char* OccupantName(StopOccupant o) { return o == StopOccupant::kLine ? "line" : "object"; }
const char* ReleaseName(StopRelease r) {
  switch (r) {
    case StopRelease::kSourceClears: return "source_clears";
    case StopRelease::kGap: return "gap";
    case StopRelease::kLaneChange: return "lane_change";
  }
  return "source_clears";
}

nlohmann::json Pose(const PredictedPose& p) { return {p.x_m, p.y_m, p.heading_rad, p.speed_mps}; }

}  // namespace

PlanTraceWindow ParsePlanTraceWindow(const std::string& option, const std::string& value) {
  const size_t colon = value.find(':');
  PlanTraceWindow w;
  bool ok = colon != std::string::npos;
  if (ok) {
    try {
      size_t a = 0, b = 0;
      const std::string lo = value.substr(0, colon), hi = value.substr(colon + 1);
      w.from_s = std::stod(lo, &a);
      w.to_s = std::stod(hi, &b);
      ok = a == lo.size() && b == hi.size() && std::isfinite(w.from_s) && std::isfinite(w.to_s) &&
           w.from_s >= 0.0 && w.to_s >= w.from_s;
    } catch (const std::exception&) {
      ok = false;
    }
  }
  if (!ok) {
    throw std::invalid_argument(
        fmt::format("{} {}: expected FROM:TO in seconds with 0 <= FROM <= TO", option, value));
  }
  return w;
}

PlanTraceWriter::~PlanTraceWriter() {
  if (f_ != nullptr) std::fclose(f_);
}

void PlanTraceWriter::Open(const std::string& path) {
  path_ = path;
  f_ = std::fopen(path.c_str(), "w");
  if (f_ == nullptr) throw std::runtime_error(fmt::format("{}: cannot create", path));
}

void PlanTraceWriter::Write(const RoadMap& map, double time_s, const dynamics::KinematicState& ego, const PlanResult& plan) {
  if (f_ == nullptr || !plan.has_trace) return;
  const PlanTrace& tr = plan.trace;
  nlohmann::json j;
  j["time_s"] = time_s;
  j["ego"] = {{"x_m", ego.x_m}, {"y_m", ego.y_m}, {"heading_rad", ego.heading_rad},
              {"speed_mps", ego.speed_mps}, {"steer_rad", ego.steer_rad}};
  j["behavior"] = ToString(plan.behavior);
  j["behavior_reason"] = plan.behavior_reason;
  j["emergency"] = plan.emergency;
  j["horizon_used_s"] = plan.horizon_used_s;
  j["rule"] = ToString(plan.rule);
  nlohmann::json stops = nlohmann::json::array();
  for (int i = 0; i < tr.stops.size(); ++i) {
    const StopPoint& s = tr.stops[i];
    stops.push_back({{"reason", ToString(s.reason)}, {"lane", s.lane != kNone ? map.lane(s.lane).id : ""}, {"s_m", s.s_m},
                     {"distance_m", Num(s.distance_m)}, {"speed_cap_mps", Num(s.speed_cap_mps)},
                     {"hold", s.hold}, {"occupant", OccupantName(s.occupant)},
                     {"release", ReleaseName(s.release)}, {"leave_speed_mps", s.leave_speed_mps},
                     {"binding", i == tr.binding_stop}});
  }
  j["stops"] = std::move(stops);
  nlohmann::json edges = nlohmann::json::array(), sources = nlohmann::json::array();
  for (EdgeId e : tr.route.edges_ahead) edges.push_back(map.edge(e).id);
  for (LaneId l : tr.route.source_lanes) sources.push_back(map.lane(l).id);
  j["route"] = {{"edges_ahead", std::move(edges)}, {"source_lanes", std::move(sources)},
                {"wrong_lane", tr.route.wrong_lane},
                {"distance_to_maneuver_m", Num(tr.route.distance_to_maneuver_m)},
                {"replans", tr.route.replans}};
  const PathClearTrace& pc = tr.path;
  nlohmann::json gap = nullptr;
  if (pc.gap_refused) {
    gap = {{"foe", pc.refusal.neighbor},
           {"foe_lane", pc.refusal.foe_lane != kNone ? map.lane(pc.refusal.foe_lane).id : ""},
           {"arrival_s", pc.refusal.arrival_s}, {"needed_s", pc.refusal.needed_s}};
  }
  j["path_clear"] = {{"clear", pc.clear}, {"guide_free", pc.guide_free},
                     {"probe_speed_mps", pc.probe_speed_mps}, {"probe_hit", pc.probe_hit},
                     {"gap_checked", pc.gap_checked}, {"gap_refused_by", std::move(gap)}};
  j["guide"] = {{"speed_mps", plan.guide_speed_mps}, {"steer_rad", plan.guide_steer_rad},
                {"radius_m", Num(plan.guide_arc.radius_m)}, {"length_m", plan.guide_arc.length_m}};
  j["chosen"] = {{"speed_mps", plan.target_speed_mps}, {"steer_rad", plan.target_steer_rad},
                 {"source", ToString(plan.source)}};
  nlohmann::json cands = nlohmann::json::array();
  for (const CandidateTrace& c : tr.candidates) {
    const CostTerms& t = c.cost;
    nlohmann::json cj{{"speed_mps", c.speed_mps}, {"stop_distance_m", std::isfinite(c.stop_distance_m) ? nlohmann::json(c.stop_distance_m) : nlohmann::json(nullptr)}, {"steer_rad", c.steer_rad},
                      {"source", ToString(c.source)}, {"fate", ToString(c.fate)},
                      {"hit", c.hit_neighbor}, {"hit_time_s", c.hit_time_s},
                      {"cost", {{"vel", t.vel}, {"drift", t.drift}, {"prog", t.prog}, {"accel", t.accel},
                                {"yawr", t.yawr}, {"lane", t.lane}, {"mdist", t.mdist}, {"prox", t.prox},
                                {"offroad", t.offroad}, {"total", t.total}}}};
    if (!c.trajectory.empty()) cj["end"] = {c.trajectory.back().x_m, c.trajectory.back().y_m};
    cands.push_back(std::move(cj));
  }
  j["candidates"] = std::move(cands);
  nlohmann::json nbs = nlohmann::json::array();
  for (const PredictedNeighborTrace& n : tr.predictions) {
    nlohmann::json nj{{"id", n.id}, {"type", ToString(n.type)}, {"length_m", n.length_m},
                      {"width_m", n.width_m}, {"follows_lane", n.follows_lane}};
    if (!n.poses.empty()) {
      nj["start"] = Pose(n.poses.front());
      nj["end"] = Pose(n.poses.back());
    }
    nbs.push_back(std::move(nj));
  }
  j["neighbors"] = std::move(nbs);
  const std::string line = j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
  if (std::fwrite(line.data(), 1, line.size(), f_) != line.size() || std::fflush(f_) != 0) {
    throw std::runtime_error(fmt::format("{}: write failed", path_));
  }
}

}  // namespace autonovi::experiments
