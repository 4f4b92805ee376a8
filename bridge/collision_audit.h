// Geometric collision audit of the ego, independent of SUMO's own (gap based)
// collision detection: each step the ego's footprint box is tested against
// every neighbour's box with the separating-axis test (controller/geometry.h
// BoxesOverlap; touching counts as contact).
#pragma once

#include <string>
#include <unordered_set>
#include <vector>

#include "controller/geometry.h"
#include "controller/world_snapshot.h"

namespace autonovi::bridge {

struct AuditHit {
  double time_s = 0.0;
  std::string other_id;
  NeighborType other_type = NeighborType::kVehicle;
  bool new_contact = true;  // false when the pair already overlapped the step before
  double ego_speed_mps = 0.0;
  double other_speed_mps = 0.0;
};

class CollisionAudit {
 public:
  // Every neighbour whose box overlaps `ego` at time_s.
  std::vector<AuditHit> Check(double time_s, const OrientedBox& ego, double ego_speed_mps,
                              const std::vector<Neighbor>& neighbors);
  // Number of distinct contacts so far (a contact lasting several steps counts once).
  long contacts() const { return contacts_; }

 private:
  std::unordered_set<std::string> in_contact_;
  long contacts_ = 0;
};

}  // namespace autonovi::bridge
