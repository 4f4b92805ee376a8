#include "controller/tracking.h"

#include <algorithm>

namespace autonovi {

namespace {

NeighborTrack* Find(std::vector<NeighborTrack>* tracks, const std::string& id) {
  for (NeighborTrack& t : *tracks) {
    if (t.id == id) return &t;
  }
  return nullptr;
}

// Replaces the reported velocity by the measured one where they disagree.
void MeasureVelocities(const TrackingConfig& tc, double time_s, std::vector<Neighbor>* neighbors,
                       std::vector<NeighborTrack>* tracks) {
  for (Neighbor& nb : *neighbors) {
    const NeighborTrack* t = Find(tracks, nb.id);
    if (!tc.measure_velocity || t == nullptr) continue;
    const double dt = time_s - t->time_s;
    if (!(dt > 1e-6) || dt > tc.max_track_gap_s) continue;
    const Vec2 v_fd = (nb.box.center - t->last.box.center) / dt;
    const double mismatch = (v_fd - nb.velocity).norm();
    if (mismatch <= tc.velocity_mismatch_mps || mismatch > tc.teleport_mps) continue;
    nb.velocity = v_fd;
    nb.speed_mps = v_fd.norm();
    nb.accel_mps2 = 0.0;
    nb.lane = kNone;  // not moving with its lane: predicted free
  }
}

}  // namespace

void TrackNeighbors(const TrackingConfig& tc, double time_s, const Vec2& ego_p,
                    std::vector<Neighbor>* neighbors, std::vector<NeighborTrack>* tracks) {
  const size_t observed = neighbors->size();
  MeasureVelocities(tc, time_s, neighbors, tracks);
  // Ghosts: recently seen, now missing, close to the ego.
  for (const NeighborTrack& t : *tracks) {
    const double age = time_s - t.time_s;
    if (!(age > 1e-6) || age > tc.ghost_keep_s) continue;
    bool present = false;
    for (size_t k = 0; k < observed && !present; ++k) present = (*neighbors)[k].id == t.id;
    if (present) continue;
    Neighbor g = t.last;
    g.box.center = g.box.center + age * g.velocity;
    g.lane = kNone;
    if ((g.box.center - ego_p).norm() > tc.ghost_range_m) continue;
    neighbors->push_back(g);
  }
  // Update: observed neighbours get a fresh track; ghosts keep their old one.
  for (size_t k = 0; k < observed; ++k) {
    NeighborTrack* t = Find(tracks, (*neighbors)[k].id);
    if (t == nullptr) {
      tracks->push_back(NeighborTrack{});
      t = &tracks->back();
      t->id = (*neighbors)[k].id;
    }
    t->time_s = time_s;
    t->last = (*neighbors)[k];
  }
  tracks->erase(std::remove_if(tracks->begin(), tracks->end(),
                               [&](const NeighborTrack& t) { return time_s - t.time_s > tc.ghost_keep_s; }),
                tracks->end());
}

}  // namespace autonovi
