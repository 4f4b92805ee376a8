#include "bridge/collision_audit.h"

namespace autonovi::bridge {

std::vector<AuditHit> CollisionAudit::Check(double time_s, const OrientedBox& ego,
                                            double ego_speed_mps,
                                            const std::vector<Neighbor>& neighbors) {
  std::vector<AuditHit> hits;
  std::unordered_set<std::string> now;
  for (const Neighbor& n : neighbors) {
    if (!BoxesOverlap(ego, n.box)) continue;
    AuditHit h;
    h.time_s = time_s;
    h.other_id = n.id;
    h.other_type = n.type;
    h.new_contact = in_contact_.count(n.id) == 0;
    h.ego_speed_mps = ego_speed_mps;
    h.other_speed_mps = n.speed_mps;
    if (h.new_contact) ++contacts_;
    now.insert(n.id);
    hits.push_back(std::move(h));
  }
  in_contact_.swap(now);
  return hits;
}

}  // namespace autonovi::bridge
