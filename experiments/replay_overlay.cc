// The replay's overlay: polygons of the plan, the behavior label.
#include "experiments/replay_overlay.h"

#include <cmath>

#include <fmt/format.h>

namespace autonovi::experiments {

namespace {

const char* kGuidePoly = "autonovi_guide";
const char* kTrajPoly = "autonovi_trajectory";
const char* kBehaviorPoi = "autonovi_behavior";

std::vector<std::array<double, 2>> ToShape(const std::vector<Vec2>& pts) {
  std::vector<std::array<double, 2>> v;
  for (const Vec2& p : pts) v.push_back({p.x(), p.y()});
  return v;
}

}  // namespace

std::string ReplayLabel(const std::string& behavior, double time_s) {
  const std::string t = fmt::format("t = {:.2f} s", time_s);
  return behavior.empty() ? t : behavior + "  " + t;
}

const OverlayFrame* ReplayOverlay::OverlayAt(double t) {
  while (next_overlay_ < rec_.overlay.size() && rec_.overlay[next_overlay_].time_s <= t + 1e-6) ++next_overlay_;
  return next_overlay_ == 0 ? nullptr : &rec_.overlay[next_overlay_ - 1];
}

std::string ReplayOverlay::BehaviorAt(double t, const OverlayFrame* ov) {
  if (ov != nullptr) return ov->behavior;
  while (next_behavior_ < rec_.behaviors.size() && rec_.behaviors[next_behavior_].first <= t + 1e-6) ++next_behavior_;
  return next_behavior_ == 0 ? "" : rec_.behaviors[next_behavior_ - 1].second;
}

void ReplayOverlay::Shape(const char* id, const std::vector<Vec2>& pts, const std::array<int, 4>& rgba, double width,
                          int layer, bool* exists) {
  if (pts.size() < 2) {
    if (*exists) sumo_.RemovePolygon(id);
    *exists = false;
  } else if (*exists) {
    sumo_.SetPolygonShape(id, ToShape(pts));
  } else {
    sumo_.AddPolygon(id, ToShape(pts), rgba, id, layer, width);
    *exists = true;
  }
}

void ReplayOverlay::Draw(const FcdFrame& f) {
  const OverlayFrame* ov = OverlayAt(f.time_s);
  Shape(kGuidePoly, ov ? ov->guide : std::vector<Vec2>{}, {0, 200, 255, 255}, 0.35, 100, &guide_);
  Shape(kTrajPoly, ov ? ov->trajectory : std::vector<Vec2>{}, {0, 170, 0, 255}, 0.25, 101, &traj_);  // over the arc
  const std::string behavior = BehaviorAt(f.time_s, ov);
  const std::string label = ReplayLabel(behavior, f.time_s);
  const FcdActor* ego = nullptr;
  for (const auto& a : f.actors) {
    if (a.id == rec_.ego_id) ego = &a;
  }
  if (ego == nullptr) return;
  // The label sits 7 m to the ego's left (SUMO angle: clockwise from north).
  const double h = kPi / 2 - ego->angle_deg * kPi / 180.0;
  const double x = ego->x_m - 7.0 * std::sin(h), y = ego->y_m + 7.0 * std::cos(h);
  if (!poi_) {
    // Transparent marker: only its type (the label) is visible.
    sumo_.AddPoi(kBehaviorPoi, x, y, {255, 140, 0, 0}, label, 110, 0.5, 0.5);
    poi_ = true;
  } else {
    sumo_.SetPoiPosition(kBehaviorPoi, x, y);
    sumo_.SetPoiType(kBehaviorPoi, label);
  }
  if (behavior != shown_behavior_) {
    if (traj_) sumo_.SetPolygonType(kTrajPoly, behavior);
    shown_behavior_ = behavior;
  }
}

}  // namespace autonovi::experiments
