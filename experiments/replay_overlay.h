// What replay (experiments/replay.h) draws over the recorded actors: the
// planner's guiding arc (cyan) and chosen trajectory (green) of
// plan_overlay.csv as polygons, replaced at each planning update, and the
// ego's behavior state with the sim time as the type of a transparent POI 7 m
// to the ego's left (the replay's GUI settings show POI types). Without
// plan_overlay.csv the state comes from ego_log.csv's behavior column.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "bridge/sumo_backend.h"
#include "experiments/run_dir.h"

namespace autonovi::experiments {

// The label shown beside the ego: its behavior state (if recorded) and the
// sim time ("lane_follow  t = 12.35 s").
std::string ReplayLabel(const std::string& behavior, double time_s);

class ReplayOverlay {
 public:
  // `rec` and `sumo` outlive the overlay.
  ReplayOverlay(const RunRecording& rec, bridge::SumoBackend& sumo) : rec_(rec), sumo_(sumo) {}

  // Shows the plan and behavior of the latest update at or before f's time,
  // beside the ego's pose in `f` (no label when the ego is not in it).
  // Frames come in increasing time.
  void Draw(const FcdFrame& f);

 private:
  const OverlayFrame* OverlayAt(double t);
  std::string BehaviorAt(double t, const OverlayFrame* ov);
  // Polygon `id` with `pts` (removed when fewer than two points).
  void Shape(const char* id, const std::vector<Vec2>& pts, const std::array<int, 4>& rgba, double width, int layer,
             bool* exists);

  const RunRecording& rec_;
  bridge::SumoBackend& sumo_;
  size_t next_overlay_ = 0, next_behavior_ = 0;
  bool guide_ = false, traj_ = false, poi_ = false;
  std::string shown_behavior_;
};

}  // namespace autonovi::experiments
