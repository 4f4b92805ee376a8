#include "controller/selection.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "controller/control_obstacle.h"

namespace autonovi {

namespace {

constexpr char kStageDone = 3;
constexpr int kTierBlocked = 6, kTierFollower = 3;  // tier = 6 blocked + 3 follower + merge rank

bool Collides(const Candidate& c, int num_samples) {
  return c.hit.collides() && c.hit.sample < num_samples;
}

// Sample num_samples - 1 of traj lies in a neighbour lane from which fewer
// lane changes lead to a source lane of the next maneuver than from the
// current one (a source lane itself, LaneReference::wrong_lane false, needs
// none). Each lane change is progress: where two are needed, the first one
// ends in another wrong lane.
bool EndsNearerASourceLane(const SelectionInput& in, const dynamics::KinematicState* traj, int num_samples) {
  const dynamics::KinematicState& s = traj[num_samples - 1];
  const LaneReference& ref = *in.lanes;
  int hint = ref.ego_index;
  double lat = 0.0;
  const int idx = ref.Locate(Vec2(s.x_m, s.y_m), &hint, &lat);
  const size_t k = static_cast<size_t>(idx + 1);
  return idx != 0 && ref.lanes[k] != kNone &&
         (!ref.wrong_lane[k] || ref.changes_to_source[k] < ref.changes_to_source[1]);
}

// The ego is on a lane the route goes on from, and sample num_samples - 1
// lies in a wrong lane of the maneuver's edge nearer p_m than the least road
// from which that lane can still be left again (kLeavesRoute).
bool LeavesRoute(const SelectionInput& in, const dynamics::KinematicState* traj, int num_samples) {
  const LaneReference& ref = *in.lanes;
  if (!ref.has_maneuver || ref.wrong_lane[1]) return false;
  const dynamics::KinematicState& s = traj[num_samples - 1];
  const Vec2 p(s.x_m, s.y_m);
  int hint = ref.ego_index;
  double lat = 0.0;
  const size_t k = static_cast<size_t>(ref.Locate(p, &hint, &lat) + 1);
  return ref.wrong_lane[k] && (p - ref.maneuver_point).norm() < in.room_to_return_m[k];
}

// The front at sample num_samples - 1 is on the stop's lane beyond its point.
bool PassesStop(const SelectionInput& in, const SelectionConfig& config,
                const dynamics::KinematicState* traj, int num_samples) {
  const StopPoint& stop = *in.stop;
  if (stop.lane == kNone) return false;
  const dynamics::KinematicState& s = traj[num_samples - 1];
  const Vec2 front = in.checker->ego().BoxCenter(s) + 0.5 * in.ego_length_m * HeadingVector(s.heading_rad);
  const LanePosition lp = in.map->Project(stop.lane, front);
  return lp.s_m > stop.s_m + config.passes_stop_tolerance_m &&
         std::fabs(lp.lateral_m) < 0.5 * in.map->lane(stop.lane).width_m;
}

// A candidate whose rollout may keep the start pose whatever its steering (the
// yaw rate is v tan(phi) / L): it travels less than a micrometre over the
// horizon. Only a filter for the comparison of poses (SamePoses), which is
// exact; a standing ego's speed decays towards 0 through denormals.
bool StandsStill(const double* speeds_mps, int num_samples, double dt_s) {
  double travel_m = 0.0;
  for (int i = 0; i < num_samples; ++i) travel_m += std::fabs(speeds_mps[i]) * dt_s;
  return travel_m < 1e-6;
}

// Bitwise the same position, heading and speed at every sample: what the
// validators, the tier and the cost read of a trajectory (never its steering).
bool SamePoses(const dynamics::KinematicState* a, const dynamics::KinematicState* b, int num_samples) {
  for (int i = 0; i < num_samples; ++i) {
    if (a[i].x_m != b[i].x_m || a[i].y_m != b[i].y_m || a[i].heading_rad != b[i].heading_rad ||
        a[i].speed_mps != b[i].speed_mps)
      return false;
  }
  return true;
}

bool MergeRankActive(const SelectionInput& in, const SelectionConfig& config) {
  return config.prefer_leaving_wrong_lane && in.stop != nullptr &&
         in.stop->release == StopRelease::kLaneChange && in.lanes->has_maneuver;
}

}  // namespace

const char* ToString(CandidateFate f) {
  switch (f) {
    case CandidateFate::kInfeasible: return "infeasible";
    case CandidateFate::kCollides: return "collides";
    case CandidateFate::kLaneChangeBlocked: return "lane_change_blocked";
    case CandidateFate::kFollowerGap: return "follower_gap";
    case CandidateFate::kStaysInWrongLane: return "stays_in_wrong_lane";
    case CandidateFate::kPassesStop: return "passes_stop";
    case CandidateFate::kLeavesRoute: return "leaves_route";
    case CandidateFate::kValid: return "valid";
    case CandidateFate::kChosen: return "chosen";
  }
  return "infeasible";
}

bool TooCloseToMovingTraffic(const SelectionInput& in, const SelectionConfig& config,
                             const dynamics::KinematicState* tr, int num_samples) {
  const NeighborPrediction& pred = *in.prediction;
  const double ehl = 0.5 * in.ego_length_m, ehw = 0.5 * in.ego_width_m;
  const double e_r = std::hypot(ehl, ehw);
  // The ego's box per sample, once for every neighbour: on the stack up to
  // kStackSamples (12.7 s at dt = 0.1 s), beyond that in a scratch that grows
  // once per thread.
  constexpr size_t kStackSamples = 128;
  const size_t ns = static_cast<size_t>(std::max(0, num_samples));
  std::array<double, 4 * kStackSamples> stack;
  thread_local std::vector<double> heap;
  if (ns > kStackSamples && heap.size() < 4 * ns) heap.resize(4 * ns);
  double* ex = ns > kStackSamples ? heap.data() : stack.data();
  double* ey = ex + ns;
  double* ec = ey + ns;
  double* es = ec + ns;
  for (size_t j = 0; j < ns; ++j) {
    const Vec2 pe = in.checker->ego().BoxCenter(tr[j]);
    ex[j] = pe.x();
    ey[j] = pe.y();
    ec[j] = std::cos(tr[j].heading_rad);
    es[j] = std::sin(tr[j].heading_rad);
  }
  auto dist = [&](int n, size_t j) {
    const PredictedPose& q = pred.poses_of(n)[j];
    const BoxPair b{q.cos_h, q.sin_h, 0.5 * pred.length_m(n), 0.5 * pred.width_m(n),
                    ec[j], es[j], ehl, ehw};
    return BoxDistance(b, ex[j] - q.x_m, ey[j] - q.y_m);
  };
  for (int n = 0; n < pred.num_neighbors(); ++n) {
    // Moving traffic only: a swerve past a car stopped across the road is
    // left to the collision margins.
    if (pred.type(n) != NeighborType::kVehicle || !pred.follows_lane(n) ||
        pred.poses_of(n)[0].speed_mps < config.lane_change_clearance_min_speed_mps)
      continue;
    // Each box lies within its circumscribed circle, so centres farther apart
    // than the clearance plus both radii (and a micrometre for rounding) are
    // boxes farther apart than the clearance: the exact distance is skipped.
    const double far = config.lane_change_clearance_m + e_r + pred.radius_m(n) + 1e-6;
    const double far2 = far * far;
    const PredictedPose* q = pred.poses_of(n);
    double d0 = -1.0;  // at sample 0, when first needed
    for (size_t j = 1; j < ns; ++j) {
      const double dx = ex[j] - q[j].x_m, dy = ey[j] - q[j].y_m;
      if (dx * dx + dy * dy > far2) continue;
      const double d = dist(n, j);
      if (!(d < config.lane_change_clearance_m)) continue;
      if (d0 < 0.0) d0 = dist(n, 0);
      if (d < d0 - 0.05) return true;  // closing in
    }
  }
  return false;
}

bool FollowerKeepsGap(const SelectionConfig& config, double gap_m, double follower_speed_mps,
                      const dynamics::KinematicState* ego, int num_samples, double dt_s) {
  auto ego_speed = [&](int j) { return std::max(0.0, ego[j].speed_mps); };
  double gap = gap_m;
  double vf = std::max(0.0, follower_speed_mps);
  auto keeps = [&] { return gap >= config.follower_gap_m + config.follower_headway_s * vf; };
  if (!keeps()) return false;
  const double ve_last = num_samples > 0 ? ego_speed(num_samples - 1) : 0.0;
  // After the horizon the ego holds its last speed; the follower is no faster
  // within vf / b steps of braking.
  const int after = static_cast<int>(std::ceil(vf / (config.follower_decel_mps2 * dt_s))) + 1;
  for (int j = 1; j < num_samples + after; ++j) {
    const double ve = j < num_samples ? ego_speed(j) : ve_last;
    if (j >= num_samples && vf <= ve) break;
    const double vf_next = vf > ve ? std::max(ve, vf - config.follower_decel_mps2 * dt_s) : vf;
    const double ve_prev = ego_speed(std::min(j, num_samples) - 1);
    gap += 0.5 * ((ve_prev + ve) - (vf + vf_next)) * dt_s;
    vf = vf_next;
    if (!keeps()) return false;
  }
  return true;
}

bool CutsInFront(const SelectionInput& in, const SelectionConfig& config,
                 const dynamics::KinematicState* tr, int num_samples) {
  const LaneReference& ref = *in.lanes;
  const NeighborPrediction& pred = *in.prediction;
  int hint = ref.ego_index;
  double lat = 0.0;
  const int idx0 = ref.Locate(in.checker->ego().BoxCenter(tr[0]), &hint, &lat);
  for (int i = 1; i < num_samples; ++i) {
    const Vec2 pe = in.checker->ego().BoxCenter(tr[i]);
    const int idx = ref.Locate(pe, &hint, &lat);
    if (idx == idx0) continue;
    // Sample i enters lane idx: no moving vehicle comes too close over the
    // horizon, and every vehicle behind in that lane keeps its gap.
    if (TooCloseToMovingTraffic(in, config, tr, num_samples)) return true;
    const Vec2 h = HeadingVector(tr[i].heading_rad);
    for (int n = 0; n < pred.num_neighbors(); ++n) {
      if (pred.type(n) != NeighborType::kVehicle || !pred.follows_lane(n)) continue;
      const PredictedPose& q = pred.poses_of(n)[i];
      const Vec2 pn(q.x_m, q.y_m);
      const double ahead = (pe - pn).dot(h);
      if (ahead <= 0.0) continue;  // ahead: the collision check's
      int hn = ref.ego_index;
      double lat_n = 0.0;
      if (ref.Locate(pn, &hn, &lat_n) != idx) continue;
      const double gap = ahead - 0.5 * (in.ego_length_m + pred.length_m(n));
      if (!FollowerKeepsGap(config, gap, q.speed_mps, tr + i, num_samples - i, in.grid.dt_s)) {
        return true;
      }
    }
    return false;
  }
  return false;
}

int CandidateSelector::Tier(const SelectionInput& in, const SelectionConfig& config, int c,
                            int num_samples) {
  const size_t k = static_cast<size_t>(c);
  const dynamics::KinematicState* tr = in.candidates->traj(c);
  const CostTerms& t = costs_[k];
  int tier = 0;
  CandidateFate fate = CandidateFate::kValid;
  if (MergeRankActive(in, config)) {
    if (!(t.lane_changed && t.offroad <= 0.0 && EndsNearerASourceLane(in, tr, num_samples))) {
      const bool passes = PassesStop(in, config, tr, num_samples);
      tier += passes ? 2 : 1;
      fate = passes ? CandidateFate::kPassesStop : CandidateFate::kStaysInWrongLane;
    }
  } else if (LeavesRoute(in, tr, num_samples)) {
    tier += 1;
    fate = CandidateFate::kLeavesRoute;
  }
  if (CutsInFront(in, config, tr, num_samples) ||
      (in.changing_lanes && TooCloseToMovingTraffic(in, config, tr, num_samples))) {
    tier += kTierFollower;
    fate = CandidateFate::kFollowerGap;
  }
  if (!in.allow_lane_change && t.lane_changed) {
    tier += kTierBlocked;
    fate = CandidateFate::kLaneChangeBlocked;
  }
  tier_[k] = tier;
  fates_[k] = fate;
  return tier;
}

int CandidateSelector::ArgminDeferred() {
  int best = -1;
  for (int c : deferred_) {
    const size_t k = static_cast<size_t>(c), b = static_cast<size_t>(best);
    if (best < 0 || tier_[k] < tier_[b] ||
        (tier_[k] == tier_[b] && (costs_[k].total < costs_[b].total ||
                                  (costs_[k].total == costs_[b].total && c < best)))) {
      best = c;
    }
  }
  return best;
}

void CandidateSelector::CheckAll(const SelectionInput& in, SelectionCounts* counts) {
  CandidateSet& cs = *in.candidates;
  const int nc = cs.size(), ns = cs.num_samples();
  checked_.assign(static_cast<size_t>(nc), 0);
  // Without pruning this pass is the collision stage, timed as a whole (two
  // clock reads, whatever the number of candidates).
  const std::int64_t t0 = in.prune ? 0 : StageClockNs(in.clock);
  for (int c = 0; c < nc; ++c) {
    Candidate& cand = cs[c];
    if (!cand.feasible) continue;
    ++counts->feasible;
    if (cand.source == CandidateSource::kGuide) {  // checked by the forward projection
      checked_[static_cast<size_t>(c)] = 1;
      continue;
    }
    if (in.prune) continue;  // on demand
    cand.hit = in.checker->Check(cs.traj(c), ns);
    checked_[static_cast<size_t>(c)] = 1;
    ++counts->collision_checked;
  }
  if (!in.prune) counts->check_ms += StageMs(t0, StageClockNs(in.clock));
}

int CandidateSelector::Select(const SelectionInput& in, const SelectionConfig& config,
                              SelectionCounts* counts) {
  CheckAll(in, counts);
  const int ns = in.candidates->num_samples();
  const int k = ns - 1;
  const double dt = in.grid.dt_s;
  int best = in.prune ? SelectPruned(in, config, ns, counts) : SelectFull(in, config, ns, counts);
  if (best >= 0) return best;
  // Nothing survives the full horizon: every candidate has been checked.
  for (double f : config.shrink_fractions) {
    const int kk = static_cast<int>(std::lround(k * f));
    if (kk * dt < config.min_horizon_s - 1e-9 || kk < 1) continue;
    best = SelectFull(in, config, kk + 1, counts);
    if (best >= 0) return best;
  }
  return -1;
}

int CandidateSelector::SelectFull(const SelectionInput& in, const SelectionConfig& config,
                                  int num_samples, SelectionCounts* counts) {
  CandidateSet& cs = *in.candidates;
  const int nc = cs.size();
  costs_.resize(static_cast<size_t>(nc));
  fates_.resize(static_cast<size_t>(nc));
  tier_.assign(static_cast<size_t>(nc), 0);
  deferred_.clear();
  deferred_.reserve(static_cast<size_t>(nc));
  used_samples_ = num_samples;
  const double horizon = (num_samples - 1) * in.grid.dt_s;
  in.cost->target_displacement = in.arc->PointAt(in.guide_speed_mps * horizon) - in.start;
  counts->collision_free = 0;
  for (int c = 0; c < nc; ++c) {
    const size_t k = static_cast<size_t>(c);
    const Candidate& cand = cs[c];
    costs_[k] = CostTerms{};
    fates_[k] = !cand.feasible ? CandidateFate::kInfeasible : CandidateFate::kCollides;
    if (!cand.feasible || Collides(cand, num_samples)) continue;
    costs_[k] = EvaluateCost(*in.cost, cs.traj(c), num_samples);
    ++counts->costed;
    ++counts->collision_free;
    Tier(in, config, c, num_samples);
    deferred_.push_back(c);
  }
  const int chosen = ArgminDeferred();
  if (chosen >= 0) fates_[static_cast<size_t>(chosen)] = CandidateFate::kChosen;
  return chosen;
}

int CandidateSelector::SelectPruned(const SelectionInput& in, const SelectionConfig& config,
                                    int num_samples, SelectionCounts* counts) {
  CandidateSet& cs = *in.candidates;
  const int nc = cs.size();
  costs_.resize(static_cast<size_t>(nc));
  fates_.resize(static_cast<size_t>(nc));
  tier_.assign(static_cast<size_t>(nc), 0);
  tier_known_.assign(static_cast<size_t>(nc), 0);
  stage_.assign(static_cast<size_t>(nc), kStageDone);
  deferred_.clear();
  deferred_.reserve(static_cast<size_t>(nc));
  heap_.clear();
  // Each candidate is in one of the two at a time: no growth within an update.
  heap_.reserve(static_cast<size_t>(nc));
  fresh_.reserve(static_cast<size_t>(nc));
  used_samples_ = num_samples;
  incumbent_ = std::numeric_limits<double>::infinity();
  const double horizon = (num_samples - 1) * in.grid.dt_s;
  CostContext& cx = *in.cost;
  cx.target_displacement = in.arc->PointAt(in.guide_speed_mps * horizon) - in.start;
  const int standing = PushEntries(in, num_samples);
  std::sort(fresh_.begin(), fresh_.end(), [](const HeapEntry& a, const HeapEntry& b) { return Later(b, a); });
  next_fresh_ = 0;
  while (next_fresh_ < fresh_.size() || !heap_.empty()) {
    const HeapEntry e = PopEntry();
    const size_t k = static_cast<size_t>(e.c);
    if (e.stage == 2) {  // evaluated: the argmin if tier 0, else set aside
      if ((tier_known_[k] ? tier_[k] : Tier(in, config, e.c, num_samples)) == 0) {
        fates_[k] = CandidateFate::kChosen;
        return e.c;
      }
      deferred_.push_back(e.c);
      continue;
    }
    if (e.stage == 0) {
      cs.EnsureRollout(e.c);
      costs_[k] = EvaluateCostWithoutProximity(cx, cs.traj(e.c), num_samples);
      stage_[k] = 1;
    } else if (!EvaluateFully(in, config, e.c, num_samples, counts)) {
      continue;
    }
    heap_.push_back(HeapEntry{costs_[k].total, e.c, e.stage + 1});
    std::push_heap(heap_.begin(), heap_.end(), Later);  // "later" on top: the smallest
  }
  const int chosen = ArgminDeferred();
  if (chosen >= 0) {
    fates_[static_cast<size_t>(chosen)] = CandidateFate::kChosen;
  } else {
    ShareStandingCheck(cs, standing);
  }
  return chosen;
}

CandidateSelector::HeapEntry CandidateSelector::PopEntry() {
  if (heap_.empty() || (next_fresh_ < fresh_.size() && Later(heap_.front(), fresh_[next_fresh_]))) {
    return fresh_[next_fresh_++];
  }
  std::pop_heap(heap_.begin(), heap_.end(), Later);
  const HeapEntry e = heap_.back();
  heap_.pop_back();
  return e;
}

bool CandidateSelector::EvaluateFully(const SelectionInput& in, const SelectionConfig& config, int c,
                                      int num_samples, SelectionCounts* counts) {
  CandidateSet& cs = *in.candidates;
  Candidate& cand = cs[c];
  const size_t k = static_cast<size_t>(c);
  if (!checked_[k]) {
    const std::int64_t t0 = StageClockNs(StageClock::kWall);  // per check: the cheap clock
    cand.hit = in.checker->Check(cs.traj(c), num_samples);
    counts->check_ms += StageMs(t0, StageClockNs(StageClock::kWall));
    checked_[k] = 1;
    ++counts->collision_checked;
  }
  stage_[k] = kStageDone;
  if (Collides(cand, num_samples)) {
    fates_[k] = CandidateFate::kCollides;
    return false;
  }
  CostTerms& t = costs_[k];
  t.prox = ProximityCost(*in.cost, cs.traj(c), num_samples, ProximityLimit(t, incumbent_));
  t.total = t.Sum();
  ++counts->costed;
  ++counts->collision_free;
  // Above the incumbent (a tier-0 candidate): never the argmin, whatever its
  // tier, and its c_prox may be a partial sum.
  if (t.total > incumbent_) return false;
  if (t.total < incumbent_) {
    tier_known_[k] = 1;
    if (Tier(in, config, c, num_samples) == 0) incumbent_ = t.total;
  }
  return true;
}

int CandidateSelector::PushEntries(const SelectionInput& in, int num_samples) {
  CandidateSet& cs = *in.candidates;
  const CostContext& cx = *in.cost;
  int standing = -1;  // the first candidate whose rollout stands still
  same_as_standing_.clear();
  fresh_.clear();
  speed_bounds_.clear();  // (speed profile, SpeedCostBound, stands still): once per profile
  for (int c = 0; c < cs.size(); ++c) {
    const Candidate& cand = cs[c];
    const size_t k = static_cast<size_t>(c);
    costs_[k] = CostTerms{};
    fates_[k] = !cand.feasible ? CandidateFate::kInfeasible : CandidateFate::kCollides;
    if (!cand.feasible || (checked_[k] && Collides(cand, num_samples))) continue;
    fates_[k] = CandidateFate::kValid;
    const double* speeds = cs.rollouts().SpeedProfile(cand.speed_mps, cand.stop_distance_m, cand.brake);
    const SpeedBound* sb = nullptr;
    for (const SpeedBound& b : speed_bounds_) {
      if (b.speeds == speeds) {  // each profile is entered once: the only match
        sb = &b;
        break;
      }
    }
    if (sb == nullptr) {
      speed_bounds_.push_back(SpeedBound{speeds, SpeedCostBound(cx, speeds, num_samples),
                                         StandsStill(speeds, num_samples, in.grid.dt_s)});
      sb = &speed_bounds_.back();
    }
    if (sb->stands_still) {
      cs.EnsureRollout(c);
      // The same poses as the first such candidate, so the same validators,
      // tier and cost, and a larger index: never the argmin (see the header).
      if (standing >= 0 && SamePoses(cs.traj(standing), cs.traj(c), num_samples)) {
        same_as_standing_.push_back(c);
        continue;
      }
      if (standing < 0) standing = c;
    }
    stage_[k] = 0;
    fresh_.push_back(HeapEntry{sb->bound, c, 0});
  }
  return standing;
}

// Nothing is free over the horizon and every entry has been checked: the
// shrunk horizons re-select among all candidates' first collisions, so those
// left out share the check of the one they equal.
void CandidateSelector::ShareStandingCheck(CandidateSet& cs, int standing) {
  if (standing < 0) return;
  for (int c : same_as_standing_) {
    cs[c].hit = cs[standing].hit;
    checked_[static_cast<size_t>(c)] = 1;
    fates_[static_cast<size_t>(c)] = fates_[static_cast<size_t>(standing)];
  }
}

}  // namespace autonovi
