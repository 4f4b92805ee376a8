#include "controller/world_model.h"

#include <algorithm>
#include <cmath>

namespace autonovi {

namespace {

void AddHesitation(const RoadMap& map, const WorldModelConfig& cfg, const PredictionConfig& prediction,
                   double ego_heading_rad, std::vector<Neighbor>* neighbors, std::vector<char>* no_prox) {
  const size_t n0 = neighbors->size();
  no_prox->assign(n0, 0);
  const Vec2 e = HeadingVector(ego_heading_rad);
  const double min_sin = std::sin(cfg.crossing_min_angle_rad);
  for (size_t k = 0; k < n0; ++k) {
    const Neighbor& nb = (*neighbors)[k];
    const double v = nb.velocity.norm();
    if (v < cfg.hesitation_min_speed_mps) continue;
    if (nb.type != NeighborType::kPedestrian) {
      if (!cfg.hesitate_crossing_vehicles || nb.type == NeighborType::kObstruction) continue;
      if (FollowsLane(map, nb, prediction)) continue;
      const double cross = std::fabs(e.x() * nb.velocity.y() - e.y() * nb.velocity.x()) / v;
      if (cross < min_sin) continue;  // moving along the ego's direction
    }
    for (double f : cfg.hesitation_speed_fractions) {
      Neighbor g = (*neighbors)[k];  // a copy: push_back may reallocate
      g.velocity = f * g.velocity;
      g.speed_mps = f * g.speed_mps;
      g.accel_mps2 = 0.0;
      g.yaw_rate_radps = 0.0;
      g.lane = kNone;
      neighbors->push_back(g);
      no_prox->push_back(1);
    }
  }
}

void AddStopWall(const RoadMap& map, const WorldModelConfig& cfg, const StopPoint* stop,
                 std::vector<Neighbor>* neighbors) {
  if (!cfg.stop_wall || stop == nullptr || stop->lane == kNone) return;
  if (stop->occupant == StopOccupant::kObject) return;  // the object itself is the obstacle
  if (!(stop->WallDistance() > 0.2)) return;            // front at / past it
  Neighbor nb;
  nb.id = kStopWallId;
  nb.type = NeighborType::kObstruction;
  const double s = std::min(stop->wall_s_m + 0.5 * cfg.wall_depth_m, map.lane_length(stop->lane));
  const double h = map.HeadingOnLane(stop->lane, s);
  nb.box.center = map.PointOnLane(stop->lane, s);
  nb.box.heading_rad = h;
  nb.box.length_m = cfg.wall_depth_m;
  nb.box.width_m = map.lane(stop->lane).width_m;
  nb.lane = kNone;  // static: no lane following
  neighbors->push_back(nb);
}

}  // namespace

void AddVirtualObstacles(const RoadMap& map, const WorldModelConfig& config,
                         const PredictionConfig& prediction, double ego_heading_rad,
                         const StopPoint* stop, std::vector<Neighbor>* neighbors,
                         std::vector<char>* no_proximity) {
  AddHesitation(map, config, prediction, ego_heading_rad, neighbors, no_proximity);
  AddStopWall(map, config, stop, neighbors);
  no_proximity->resize(neighbors->size(), 1);  // the wall
}

}  // namespace autonovi
