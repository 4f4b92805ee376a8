#include "controller/cost.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace autonovi {

double CostWeights::TypeConstant(NeighborType t) const {
  switch (t) {
    case NeighborType::kVehicle: return prox * prox_vehicle;
    case NeighborType::kCyclist: return prox * prox_cyclist;
    case NeighborType::kPedestrian: return prox * prox_pedestrian;
    case NeighborType::kObstruction: return prox * prox_obstruction;
  }
  return prox * prox_vehicle;
}

CostWeights::Proximity CostWeights::ProximityFor(double c_type) const {
  Proximity p;
  p.c_type = std::max(0.0, c_type);
  p.reach_m = p.c_type > 0.0 ? std::min(prox_cutoff_m, std::log(std::max(p.c_type / prox_epsilon, 1.0))) : 0.0;
  return p;
}

CostWeights CostWeights::Scaled(const CostWeightScale& s) const {
  CostWeights w = *this;
  w.vel *= s.vel;
  w.drift *= s.drift;
  w.prog *= s.prog;
  w.accel *= s.accel;
  w.yawr *= s.yawr;
  w.lane *= s.lane;
  w.mdist *= s.mdist;
  w.prox *= s.prox;
  return w;
}

void BuildLaneReference(const RoadMap& map, const std::vector<LaneId>& seq, double s0_m,
                        double behind_m, double ahead_m, double step_m,
                        const std::string& vclass, LaneReference* out) {
  if (seq.empty() || !(step_m > 0.0) || !(ahead_m > 0.0)) {
    throw std::invalid_argument(fmt::format(
        "controller/cost.cc: bad lane reference (lanes={}, step={} m, ahead={} m)", seq.size(),
        step_m, ahead_m));
  }
  const double start = std::max(0.0, s0_m - behind_m);
  const int n = std::max(2, static_cast<int>(std::ceil((s0_m + ahead_m - start) / step_m)) + 1);
  out->points.resize(static_cast<size_t>(n));
  out->tangents.resize(static_cast<size_t>(n));
  out->step_m = step_m;
  for (int k = 0; k < n; ++k) {
    const RoadMap::PathPoint pp = map.PointAlong(seq, 0.0, start + k * step_m);
    out->points[static_cast<size_t>(k)] = pp.point;
    out->tangents[static_cast<size_t>(k)] = HeadingVector(pp.heading_rad);
  }
  // Segment tangents from the points where they are not degenerate.
  for (int k = 0; k + 1 < n; ++k) {
    const Vec2 d = out->points[static_cast<size_t>(k + 1)] - out->points[static_cast<size_t>(k)];
    const double len = d.norm();
    if (len > 1e-9) out->tangents[static_cast<size_t>(k)] = d / len;
  }
  out->ego_index = std::clamp(static_cast<int>((s0_m - start) / step_m), 0, n - 2);
  const LaneId cur = seq.front();
  const double w0 = map.lane(cur).width_m;
  const LaneId right = map.RightLane(cur, vclass), left = map.LeftLane(cur, vclass);
  out->lanes = {right, cur, left};
  out->half_width_m = {right != kNone ? 0.5 * map.lane(right).width_m : 0.5 * w0, 0.5 * w0,
                       left != kNone ? 0.5 * map.lane(left).width_m : 0.5 * w0};
  out->offset_m = {right != kNone ? -(0.5 * w0 + out->half_width_m[0]) : 0.0, 0.0,
                   left != kNone ? 0.5 * w0 + out->half_width_m[2] : 0.0};
}

namespace {

// Sum over neighbours and samples of C_type exp(-d) for the pairs whose
// bounding circles come within the type's reach (see cost.h). `sw` holds the
// ego's footprint centres and the bounds of its box.
double ProximitySum(const CostContext& cx, const EgoSweep& sw, double stop_above) {
  const NeighborPrediction& pred = *cx.prediction;
  const double e_hl = 0.5 * cx.ego.length_m, e_hw = 0.5 * cx.ego.width_m;
  const double e_r = std::hypot(e_hl, e_hw);
  double sum = 0.0;
  for (int n = 0; n < pred.num_neighbors(); ++n) {
    const CostWeights::Proximity& pt = (*cx.proximity)[static_cast<size_t>(n)];
    const double c_type = pt.c_type;
    if (c_type <= 0.0) continue;
    // Centre distance at which the pair enters, and the footprint-bounds gap
    // beyond which the centres are farther apart than that: every footprint
    // reaches at least its smaller half size beyond its centre along x and y.
    const double reach = e_r + pred.radius_m(n) + pt.reach_m, reach2 = reach * reach;
    const double cull =
        reach - std::min(e_hl, e_hw) - 0.5 * std::min(pred.length_m(n), pred.width_m(n));
    if (!sw.bounds.OverlapsWithin(pred.swept_bounds(n), cull)) continue;
    const PredictedPose* q = pred.poses_of(n);
    const Aabb* nbc = pred.chunk_bounds(n);
    BoxPair bp{1.0, 0.0, 0.5 * pred.length_m(n), 0.5 * pred.width_m(n), 1.0, 0.0, e_hl, e_hw};
    for (int i = 1; i < sw.n; ++i) {
      if (i % kChunkSamples == 0 || i == 1) {
        // No sample of this chunk within reach: skip to the next chunk.
        const int ck = i / kChunkSamples;
        if (!sw.chunk_bounds[static_cast<size_t>(ck)].OverlapsWithin(nbc[ck], cull)) {
          i = (ck + 1) * kChunkSamples - 1;
          continue;
        }
      }
      const size_t k = static_cast<size_t>(i);
      const double dx = sw.x[k] - q[i].x_m, dy = sw.y[k] - q[i].y_m;
      if (dx * dx + dy * dy > reach2) continue;
      // d_n(i): box-to-box distance, equal to the distance from p_en to O_en.
      bp.nc = q[i].cos_h;
      bp.ns = q[i].sin_h;
      bp.ec = sw.c[k];
      bp.es = sw.s[k];
      sum += c_type * std::exp(-BoxDistance(bp, dx, dy));
    }
    if (sum > stop_above) return sum;
  }
  return sum;
}

}  // namespace

double CostTerms::Sum() const {
  return vel + drift + prog + accel + yawr + lane + mdist + prox + offroad;
}

CostTerms EvaluateCost(const CostContext& cx, const dynamics::KinematicState* traj,
                       int num_samples) {
  CostTerms t = EvaluateCostWithoutProximity(cx, traj, num_samples);
  t.prox = ProximityCost(cx, traj, num_samples);
  t.total = t.Sum();
  return t;
}

double ProximityCost(const CostContext& cx, const dynamics::KinematicState* traj,
                     int num_samples, double stop_above) {
  if (cx.prediction == nullptr || cx.proximity == nullptr || cx.prediction->num_neighbors() == 0)
    return 0.0;
  thread_local EgoSweep sweep;  // scratch, reused: no allocation after warm-up
  sweep.Compute(cx.ego, traj, num_samples, 1, 0.5 * cx.ego.length_m, 0.5 * cx.ego.width_m, 0.0);
  return ProximitySum(cx, sweep, stop_above);
}

double ProximityLimit(const CostTerms& t, double total) {
  if (!(total < std::numeric_limits<double>::infinity())) return total;
  const double rest = t.vel + t.drift + t.prog + t.accel + t.yawr + t.lane + t.mdist;
  return total - rest - t.offroad + 1e-9 * (std::fabs(total) + rest + t.offroad);
}

namespace {

// v'_i sample by sample (header): v' without a stop, else the braking curve
// at the distance covered so far.
class SpeedReference {
 public:
  explicit SpeedReference(const CostContext& cx)
      : v_(cx.target_speed_mps), d_(cx.stop_distance_m), curve_(cx.stop_braking),
        half_dt_(0.5 * cx.dt_s), stop_(std::isfinite(cx.stop_distance_m)) {}
  double Next(double v_prev, double v_i) {
    if (!stop_) return v_;
    const double ref = std::min(v_, curve_.NextSpeed(d_ - s_, v_prev, 2.0 * half_dt_));
    s_ += half_dt_ * (v_prev + v_i);
    return ref;
  }

 private:
  double v_, d_;
  BrakingCurve curve_;
  double half_dt_;
  bool stop_;
  double s_ = 0.0;
};

}  // namespace

double SpeedCostBound(const CostContext& cx, const double* speeds_mps, int num_samples) {
  const double inv_dt = 1.0 / cx.dt_s;
  double vel = 0.0, accel = 0.0;
  SpeedReference ref(cx);
  for (int i = 1; i < num_samples; ++i) {
    const double dv = ref.Next(speeds_mps[i - 1], speeds_mps[i]) - speeds_mps[i];
    vel += dv * dv;
    accel += std::abs(speeds_mps[i] - speeds_mps[i - 1]) * inv_dt;
  }
  return cx.weights.vel * vel + cx.weights.accel * accel;
}

CostTerms EvaluateCostWithoutProximity(const CostContext& cx, const dynamics::KinematicState* traj,
                                       int num_samples) {
  CostTerms t;
  const LaneReference& lr = *cx.lanes;
  const CostWeights& w = cx.weights;
  const double inv_dt = 1.0 / cx.dt_s;
  int hint = lr.ego_index;
  double vel = 0, drift = 0, accel = 0, yawr = 0, lane = 0, mdist = 0, offroad = 0;
  // Road edges (left positive) the ego's centre must stay within.
  const double margin = 0.5 * cx.ego.width_m - w.road_edge_tolerance_m;
  const double left_edge = lr.offset_m[2] + lr.half_width_m[2] - margin;
  const double right_edge = lr.offset_m[0] - lr.half_width_m[0] + margin;
  SpeedReference ref(cx);
  for (int i = 1; i < num_samples; ++i) {
    const dynamics::KinematicState& s = traj[i];
    const Vec2 p(s.x_m, s.y_m);
    const double dv = ref.Next(traj[i - 1].speed_mps, s.speed_mps) - s.speed_mps;
    vel += dv * dv;
    double lat = 0.0;
    const int idx = lr.Locate(p, &hint, &lat);
    const double off = lat - lr.offset_m[static_cast<size_t>(idx + 1)];
    drift += off * off;
    if (lat > left_edge || lat < right_edge) offroad += 1.0;
    accel += std::abs(s.speed_mps - traj[i - 1].speed_mps) * inv_dt;
    yawr += std::abs(WrapAngle(s.heading_rad - traj[i - 1].heading_rad)) * inv_dt;
    if (idx != lr.intended) {
      lane += 1.0;
      if (!t.lane_changed) t.first_changed_index = idx;
      t.lane_changed = true;
    }
    if (lr.has_maneuver && lr.wrong_lane[static_cast<size_t>(idx + 1)]) {
      mdist += 1.0 / std::max((p - lr.maneuver_point).norm(), w.min_maneuver_distance_m);
    }
  }
  // c_prog at the final sample.
  const Vec2 disp(traj[num_samples - 1].x_m - traj[0].x_m, traj[num_samples - 1].y_m - traj[0].y_m);
  const double tar_norm = cx.target_displacement.norm();
  const double denom = std::max(tar_norm, w.min_progress_norm_m);
  const Vec2 dir = tar_norm > 1e-9 ? Vec2(cx.target_displacement / tar_norm)
                                   : HeadingVector(traj[0].heading_rad);
  const Vec2 proj = disp.dot(dir) * dir;  // p_I,tar
  t.prog = w.prog * (cx.target_displacement - proj).norm() / denom;
  t.vel = w.vel * vel;
  t.drift = w.drift * drift;
  t.accel = w.accel * accel;
  t.yawr = w.yawr * yawr;
  t.lane = w.lane * lane;
  t.mdist = w.mdist * mdist;
  t.offroad = w.offroad * offroad;
  t.total = t.Sum();  // prox = 0
  return t;
}

}  // namespace autonovi
