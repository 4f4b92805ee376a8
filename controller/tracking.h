// Neighbour tracking across updates (the planner's side of the paper's
// "Sensing and Perception"). The velocity of a neighbour is measured by
// differencing its box centre between consecutive snapshots,
//     v_fd = (c_t - c_{t-dt}) / dt,
// and replaces the reported one (speed along the heading) when they differ by
// more than velocity_mismatch_mps: a road user moved by a script (SUMO
// moveToXY) reports speed 0 or a heading that is not its direction of
// motion. Such a neighbour is then predicted free (constant velocity and turn
// rate), not along its lane. A difference above teleport_mps is a jump (a
// lane change reported as a jump, a re-insertion), not motion, and is
// ignored. A neighbour that drops out of the snapshot for at most
// ghost_keep_s is kept, moved on at its last velocity: a sensing gap must not
// blank out a close obstacle.
#pragma once

#include <string>
#include <vector>

#include "controller/geometry.h"
#include "controller/world_snapshot.h"

namespace autonovi {

struct TrackingConfig {
  bool measure_velocity = true;
  double velocity_mismatch_mps = 0.5;  // above sensing noise of a box centre over one step
  double teleport_mps = 20.0;          // no road user changes velocity by this in one step
  double max_track_gap_s = 0.5;        // older tracks give no velocity
  double ghost_keep_s = 0.6;
  double ghost_range_m = 80.0;         // only ghosts this close to the ego
};

struct NeighborTrack {
  std::string id;
  double time_s = 0.0;  // last seen
  Neighbor last;        // as last used by the planner (velocity possibly measured)
};

// Tracks `neighbors` (the snapshot's, in place: measured velocities, ghosts
// appended) at time_s with the ego at ego_p; updates `tracks`.
void TrackNeighbors(const TrackingConfig& config, double time_s, const Vec2& ego_p,
                    std::vector<Neighbor>* neighbors, std::vector<NeighborTrack>* tracks);

}  // namespace autonovi
