#include "controller/prediction.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

namespace autonovi {

double TravelledDistance(double speed_mps, double accel_mps2, double t_s) {
  const double v = std::max(0.0, speed_mps);
  if (accel_mps2 < 0.0) {
    const double t_stop = v / -accel_mps2;
    if (t_s >= t_stop) return v * t_stop / 2.0;  // v^2 / (2|a|)
  }
  return v * t_s + 0.5 * accel_mps2 * t_s * t_s;
}

namespace {

// nb's box lies on `lane`, aligned with it (see the header comment); sets
// *before_start when its centre projects onto the lane's start from behind.
bool OnLaneShape(const RoadMap& map, LaneId lane_id, const Neighbor& nb, const PredictionConfig& config,
                 bool* before_start = nullptr) {
  const Lane& lane = map.lane(lane_id);
  if (lane.center.empty()) return false;
  const PolylineProjection pr = lane.center.Project(nb.box.center);
  // Beyond an end of the centre line the projection clamps: the remaining
  // distance is the longitudinal overshoot (the box centre of a vehicle whose
  // front just entered the lane lies up to half its length before the start).
  const double lat = std::fabs(pr.lateral_m);
  const double over = std::sqrt(std::max(0.0, pr.distance_m * pr.distance_m - lat * lat));
  if (before_start != nullptr) *before_start = pr.s_m <= 1e-9 && over > 1e-6;
  if (std::fabs(WrapAngle(nb.box.heading_rad - pr.heading_rad)) > config.max_lane_heading_error_rad)
    return false;
  return lat <= 0.5 * lane.width_m + config.lane_tolerance_m &&
         over <= 0.5 * nb.box.length_m + config.lane_tolerance_m;
}

// The lane just before `lane` on which nb's box lies: the approach lane of a
// connection running via it, or the lane (the last internal one) before it.
LaneId LaneBehind(const RoadMap& map, LaneId lane_id, const Neighbor& nb, const PredictionConfig& config) {
  const Lane& lane = map.lane(lane_id);
  for (ConnectionId c : lane.entered_via) {
    const LaneId from = map.connection(c).from_lane;
    if (OnLaneShape(map, from, nb, config)) return from;
  }
  for (ConnectionId c : lane.incoming) {
    const Connection& con = map.connection(c);
    const std::vector<LaneId> via = map.ViaChain(c);
    const LaneId before = via.empty() ? con.from_lane : via.back();
    if (before != lane_id && OnLaneShape(map, before, nb, config)) return before;
  }
  return kNone;
}

}  // namespace

PredictedLanes LaneToFollow(const RoadMap& map, const Neighbor& nb, const PredictionConfig& config) {
  if (nb.type == NeighborType::kPedestrian) return {};
  if (nb.lane < 0 || static_cast<size_t>(nb.lane) >= map.lanes().size()) return {};
  bool before_start = false;
  const bool on = OnLaneShape(map, nb.lane, nb, config, &before_start);
  if (before_start || !on) {
    const LaneId behind = LaneBehind(map, nb.lane, nb, config);
    if (behind != kNone) return {behind, nb.lane};
  }
  if (on) return {nb.lane, kNone};
  return {};
}

bool FollowsLane(const RoadMap& map, const Neighbor& nb, const PredictionConfig& config) {
  return LaneToFollow(map, nb, config).first != kNone;
}

namespace {

void CheckNeighbor(const Neighbor& nb) {
  const bool finite = std::isfinite(nb.box.center.x()) && std::isfinite(nb.box.center.y()) &&
                      std::isfinite(nb.box.heading_rad) && std::isfinite(nb.velocity.x()) &&
                      std::isfinite(nb.velocity.y()) && std::isfinite(nb.speed_mps) &&
                      std::isfinite(nb.accel_mps2) && std::isfinite(nb.yaw_rate_radps);
  if (!finite) {
    throw std::invalid_argument(
        fmt::format("controller/prediction.cc: neighbour '{}' has a non-finite state", nb.id));
  }
  if (!(nb.box.length_m >= 0.0) || !(nb.box.width_m >= 0.0)) {
    throw std::invalid_argument(
        fmt::format("controller/prediction.cc: neighbour '{}' has a negative size", nb.id));
  }
}

// Bounds of the footprints of poses p[0..n).
Aabb FootprintBounds(const PredictedPose* p, int n) {
  Aabb b{p[0].x_m - p[0].half_x_m, p[0].y_m - p[0].half_y_m, p[0].x_m + p[0].half_x_m,
         p[0].y_m + p[0].half_y_m};
  for (int i = 1; i < n; ++i) {
    b.min_x = std::min(b.min_x, p[i].x_m - p[i].half_x_m);
    b.max_x = std::max(b.max_x, p[i].x_m + p[i].half_x_m);
    b.min_y = std::min(b.min_y, p[i].y_m - p[i].half_y_m);
    b.max_y = std::max(b.max_y, p[i].y_m + p[i].half_y_m);
  }
  return b;
}

}  // namespace

bool IsFootway(const RoadMap& map, LaneId lane) {
  if (lane == kNone) return false;
  const Lane& l = map.lane(lane);
  if (map.edge(l.edge).function == EdgeFunction::kWalkingArea) return true;
  if (map.edge(l.edge).function != EdgeFunction::kNormal) return false;  // a crossing is carriageway
  return !l.allow.empty() && std::all_of(l.allow.begin(), l.allow.end(),
                                         [](const std::string& c) { return c == "pedestrian"; });
}

bool OnFootway(const RoadMap& map, const Neighbor& nb, const PredictionConfig& config) {
  if (IsFootway(map, nb.lane)) return true;
  if (nb.lane == kNone || map.edge(map.lane(nb.lane).edge).function != EdgeFunction::kCrossing)
    return false;
  const double reach = config.crossing_kerb_reach_m;
  return nb.lane_s_m <= reach || nb.lane_s_m >= map.lane_length(nb.lane) - reach;
}

void NeighborPrediction::Predict(const RoadMap& map, const std::vector<Neighbor>& neighbors,
                                 double dt_s, int num_intervals, const PredictionConfig& config) {
  if (!(dt_s > 0.0) || num_intervals < 1) {
    throw std::invalid_argument(fmt::format(
        "controller/prediction.cc: bad sample grid dt={} s, intervals={}", dt_s, num_intervals));
  }
  num_neighbors_ = static_cast<int>(neighbors.size());
  num_samples_ = num_intervals + 1;
  dt_s_ = dt_s;
  poses_.resize(neighbors.size() * static_cast<size_t>(num_samples_));
  dims_.resize(neighbors.size());
  num_chunks_ = (num_samples_ + kChunkSamples - 1) / kChunkSamples;
  chunks_.resize(neighbors.size() * static_cast<size_t>(num_chunks_));
  for (int n = 0; n < num_neighbors_; ++n) {
    const Neighbor& nb = neighbors[static_cast<size_t>(n)];
    CheckNeighbor(nb);
    Dims& d = dims_[static_cast<size_t>(n)];
    d.length_m = nb.box.length_m;
    d.width_m = nb.box.width_m;
    d.radius_m = 0.5 * std::hypot(nb.box.length_m, nb.box.width_m);
    d.type = nb.type;
    d.footway = nb.type == NeighborType::kPedestrian && OnFootway(map, nb, config);
    PredictedPose* out = poses_.data() + static_cast<size_t>(n * num_samples_);
    const PredictedLanes track = LaneToFollow(map, nb, config);
    d.on_lane = track.first != kNone;
    if (d.on_lane) {
      PredictOnLane(map, nb, track, config, out);
    } else {
      PredictFree(nb, config, out);
    }
    const double hl = 0.5 * d.length_m, hw = 0.5 * d.width_m;
    for (int i = 0; i < num_samples_; ++i) {
      PredictedPose& o = out[i];
      if (i > 0 && o.heading_rad == out[i - 1].heading_rad) {  // the same heading: reuse
        o.cos_h = out[i - 1].cos_h;
        o.sin_h = out[i - 1].sin_h;
      } else {
        o.cos_h = std::cos(o.heading_rad);
        o.sin_h = std::sin(o.heading_rad);
      }
      const double ac = std::fabs(o.cos_h), as = std::fabs(o.sin_h);
      o.half_x_m = ac * hl + as * hw;
      o.half_y_m = as * hl + ac * hw;
    }
    d.swept = FootprintBounds(out, num_samples_);
    Aabb* ch = chunks_.data() + static_cast<size_t>(n) * static_cast<size_t>(num_chunks_);
    for (int k = 0; k < num_chunks_; ++k) {
      const int i0 = k * kChunkSamples, i1 = std::min(num_samples_, i0 + kChunkSamples);
      ch[k] = FootprintBounds(out + i0, i1 - i0);
    }
  }
}

bool NeighborPrediction::ExtendSequence(const RoadMap& map) {
  const Lane& last = map.lane(seq_.back());
  if (last.outgoing.empty()) return false;
  // Prefer the straight connection; otherwise the first one listed.
  ConnectionId pick = last.outgoing.front();
  for (ConnectionId c : last.outgoing) {
    if (map.connection(c).dir == TurnDirection::kStraight) {
      pick = c;
      break;
    }
  }
  const Connection& c = map.connection(pick);
  // Internal lanes crossing the junction (SUMO may split them), then the target.
  LaneId cur = c.via_lane;
  for (int guard = 0; cur != kNone && map.lane(cur).internal && guard < 16; ++guard) {
    seq_.push_back(cur);
    const Lane& il = map.lane(cur);
    if (il.outgoing.empty()) break;
    const Connection& oc = map.connection(il.outgoing.front());
    cur = oc.via_lane != kNone ? oc.via_lane : oc.to_lane;
  }
  if (seq_.back() != c.to_lane) seq_.push_back(c.to_lane);
  return true;
}

void NeighborPrediction::PredictOnLane(const RoadMap& map, const Neighbor& nb, const PredictedLanes& track,
                                       const PredictionConfig& config, PredictedPose* out) {
  seq_.clear();
  seq_.push_back(track.first);
  if (track.next != kNone) seq_.push_back(track.next);
  const PolylineProjection pr = map.lane(track.first).center.Project(nb.box.center);
  const double speed = std::max(0.0, nb.speed_mps);
  size_t j = 0;
  double s_base = 0.0;  // arc length of seq_[j]'s start along the sequence
  int extensions = 0;
  Vec2 ref0 = Vec2::Zero();
  double h0 = 0.0;
  for (int i = 0; i < num_samples_; ++i) {
    const double t = i * dt_s_;
    const double s = pr.s_m + TravelledDistance(speed, nb.accel_mps2, t);
    while (s - s_base > map.lane_length(seq_[j])) {
      if (j + 1 >= seq_.size()) {
        if (extensions >= config.max_successor_lanes || !ExtendSequence(map)) break;
        ++extensions;
        if (j + 1 >= seq_.size()) break;
      }
      s_base += map.lane_length(seq_[j]);
      ++j;
    }
    const Polyline& c = map.lane(seq_[j]).center;
    const double local = s - s_base;
    double h = 0.0;
    Vec2 point, left;
    c.Sample(local, &point, &h, &left);
    const Vec2 q = point + pr.lateral_m * left;
    if (i == 0) {
      ref0 = q;
      h0 = h;
    }
    // The observed pose carried rigidly along the lane (sample 0: the observation).
    const Vec2 p = nb.box.center + (q - ref0);
    PredictedPose& o = out[i];
    o.x_m = p.x();
    o.y_m = p.y();
    o.heading_rad = nb.box.heading_rad + WrapAngle(h - h0);
    o.speed_mps = std::max(0.0, speed + nb.accel_mps2 * t);
  }
}

void NeighborPrediction::PredictFree(const Neighbor& nb, const PredictionConfig& config,
                                     PredictedPose* out) const {
  const double vel_norm = nb.velocity.norm();
  const double speed = vel_norm > 1e-6 ? vel_norm : std::max(0.0, nb.speed_mps);
  const double motion_heading =
      vel_norm > 1e-6 ? std::atan2(nb.velocity.y(), nb.velocity.x()) : nb.box.heading_rad;
  const bool pedestrian = nb.type == NeighborType::kPedestrian;
  // Pedestrians: straight line, constant velocity.
  const double accel = pedestrian ? 0.0 : nb.accel_mps2;
  const double omega = pedestrian ? 0.0 : nb.yaw_rate_radps;
  const double max_turn = std::max(0.0, config.max_free_turn_rad);
  double x = nb.box.center.x(), y = nb.box.center.y();
  double v = speed, turned = 0.0;  // heading change so far, |turned| <= max_turn
  out[0] = PredictedPose{x, y, nb.box.heading_rad, v, 1.0, 0.0};
  constexpr int kSub = 4;  // midpoint substeps per sample interval
  const double h = dt_s_ / kSub;
  // cos / sin of the last midpoint heading: without turning it never changes.
  double psi_last = std::numeric_limits<double>::quiet_NaN(), c_mid = 1.0, s_mid = 0.0;
  for (int i = 1; i < num_samples_; ++i) {
    for (int k = 0; k < kSub; ++k) {
      const double next = std::clamp(turned + omega * h, -max_turn, max_turn);
      const double v_mid = std::max(0.0, v + 0.5 * accel * h);
      const double psi_mid = motion_heading + 0.5 * (turned + next);
      if (psi_mid != psi_last) {
        c_mid = std::cos(psi_mid);
        s_mid = std::sin(psi_mid);
        psi_last = psi_mid;
      }
      x += v_mid * h * c_mid;
      y += v_mid * h * s_mid;
      v = std::max(0.0, v + accel * h);
      turned = next;
    }
    out[i] = PredictedPose{x, y, nb.box.heading_rad + turned, v, 1.0, 0.0};
  }
}

OrientedBox NeighborPrediction::Box(int n, int i) const {
  const PredictedPose& p = pose(n, i);
  OrientedBox b;
  b.center = Vec2(p.x_m, p.y_m);
  b.heading_rad = p.heading_rad;
  b.length_m = length_m(n);
  b.width_m = width_m(n);
  return b;
}

}  // namespace autonovi
