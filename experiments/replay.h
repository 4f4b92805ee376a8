// Replay of a saved run directory in sumo-gui (issue 6, "Replay in sumo-gui").
//
// Nothing is re-simulated: sumo-gui is started through the libtraci backend
// (bridge/sumo_backend.h) with only the run's network (no demand), with the
// recorded step length, and every recorded step every vehicle, cyclist and
// pedestrian of fcd.xml is placed at its recorded pose (MoveToXY /
// MovePersonToXY, keepRoute=2, exact placement; SUMO's positions are
// front-bumper positions and SUMO angles, so the recorded values are passed
// through unchanged). Actors appear (AddVehicle with a one-edge route /
// AddPerson with a walking stage) and vanish (Remove*) with the record. The
// ego is coloured magenta and, by default, tracked by the view; the planner's
// guiding arc (cyan) and chosen trajectory (green) from plan_overlay.csv are
// polygons updated each step, and the behavior state is a POI labelled with
// the state name (shown as the POI type, which the generated GUI settings
// display; experiments/replay_overlay.h). The recording is read by
// experiments/run_dir.h.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "experiments/replay_overlay.h"  // ReplayLabel
#include "experiments/run_dir.h"

namespace autonovi::experiments {

// Loading and playing fail with the same error type (its message names the
// file, or says why sumo-gui could not play).
using ReplayError = RunDirError;

struct ReplayOptions {
  double speed = 1.0;                  // x real time; 0 = as fast as possible
  std::string screenshot_dir;          // non-empty: PNG frames named by sim time (ReplayFrameName) here
  int screenshot_every = 1;            // every k-th recorded step
  int width_px = 1024;                 // screenshot size
  int height_px = 768;
  std::string binary = "sumo-gui";
  bool track_ego = true;
  double zoom = 0.0;                   // sumo-gui zoom (percent; larger = closer); 0: ReplayZoom of view_span_m
  double view_span_m = 80.0;           // with zoom 0: metres across the view around the ego
  bool headless = false;               // run under a private Xvfb even if DISPLAY is set
  double connect_timeout_s = 30.0;
  std::function<void(const std::string&)> log;  // progress / warnings (may be empty)
};

struct ReplayResult {
  int frames = 0;
  std::vector<std::string> screenshots;  // paths written
  std::string sumo_log;                  // sumo-gui's own messages
};

// Plays the recording. Throws ReplayError when there is nothing to play or
// sumo-gui cannot be started (message with sumo-gui's output), when no display
// is available without screenshots, or when the connection is lost.
ReplayResult Replay(const RunRecording& rec, const ReplayOptions& options);

// A frame's file name: its sim time in seconds, zero-padded so that names
// sort in time order ("frame_000012.350s.png" at t = 12.35 s).
std::string ReplayFrameName(double time_s);

// The sumo-gui zoom that shows span_m metres across the view. sumo-gui's
// zoom is the width of its first view (the whole network, fitted to its
// larger side) over the current view's width, in percent
// (GUIDanielPerspectiveChanger::getZoom), so zoom = 100 * extent / span.
// Never below 100 (the whole network). Throws std::invalid_argument for
// a span that is not positive.
double ReplayZoom(double network_width_m, double network_height_m, double span_m);

// 0-255 RGB of the ego in the replay (tests look for it in screenshots).
constexpr int kReplayEgoRgb[3] = {255, 0, 255};

}  // namespace autonovi::experiments
