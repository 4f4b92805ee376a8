// Replay of a saved run directory in sumo-gui (issue 6, "Replay in sumo-gui").
//
// Nothing is re-simulated: sumo-gui is started over libtraci with only the
// run's network (no demand), with the recorded step length, and every
// recorded step every vehicle, cyclist and pedestrian of fcd.xml is placed at
// its recorded pose (Vehicle::moveToXY / Person::moveToXY, keepRoute=2, exact
// placement; SUMO's positions are front-bumper positions and SUMO angles, so
// the recorded values are passed through unchanged). Actors appear
// (Vehicle::add with a one-edge route / Person::add with a walking stage) and
// vanish (remove) with the record. The ego is coloured magenta and, by
// default, tracked by the view; the planner's guiding arc (cyan) and chosen
// trajectory (green) from plan_overlay.csv are polygons updated each step,
// and the behavior state is a POI labelled with the state name (shown as the
// POI type, which the generated GUI settings display).
//
// Run directory files used (see bridge/session.h, experiments/runner.h):
//   config.json        required: session.net_file (or -n in sumo_args),
//                      session.step_s, session.route_files (vTypes), ego
//   fcd.xml            required: SUMO FCD output
//   plan_overlay.csv   optional (warning when missing): time_s,behavior,
//                      guide_points,trajectory_points ("x y;x y;...")
//   ego_log.csv        optional: behavior per step when there is no overlay
//
// Failure contract: a missing, empty, truncated or malformed required file
// throws ReplayError whose message starts with the file's path (and line);
// a truncated fcd.xml (a run killed while writing) is an error unless
// LoadOptions::allow_truncated, which keeps its complete steps. Missing
// optional files become warnings. No SUMO header is included here.
#pragma once

#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "controller/geometry.h"

namespace autonovi::bridge {

class ReplayError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class FcdKind { kVehicle, kPerson };

// One actor of one FCD timestep, as SUMO wrote it.
struct FcdActor {
  std::string id;
  FcdKind kind = FcdKind::kVehicle;
  double x_m = 0.0;        // front-bumper centre (vehicles), centre (persons)
  double y_m = 0.0;
  double angle_deg = 0.0;  // SUMO angle: degrees clockwise from north
  double speed_mps = 0.0;
  std::string type;        // vType id ("" when not recorded)
  std::string lane;        // vehicles: lane id
  std::string edge;        // persons: edge id
};

struct FcdFrame {
  double time_s = 0.0;
  std::vector<FcdActor> actors;
};

struct FcdData {
  std::vector<FcdFrame> frames;  // in file order (increasing time)
  bool truncated = false;        // the file ended inside the document
};

// Reads the timesteps of an FCD file with from_s <= time <= to_s.
FcdData ReadFcd(const std::string& path, bool allow_truncated = false,
                double from_s = -std::numeric_limits<double>::infinity(),
                double to_s = std::numeric_limits<double>::infinity());

struct OverlayFrame {
  double time_s = 0.0;
  std::string behavior;
  std::vector<Vec2> guide;       // guiding arc, world metres
  std::vector<Vec2> trajectory;  // chosen trajectory, world metres
};

// Reads plan_overlay.csv. A last line without a newline (a run killed while
// writing) is dropped with a warning; any other malformed row throws.
std::vector<OverlayFrame> ReadPlanOverlay(const std::string& path, std::vector<std::string>* warnings);

// A vType the recorded actors used (from the run's route files).
struct RecordedVType {
  std::string id;
  std::string vclass = "passenger";
  double length_m = -1.0;  // < 0: SUMO default
  double width_m = -1.0;
};

struct RunRecording {
  std::string run_dir;
  std::string net_file;   // absolute
  double step_s = 0.05;
  std::string ego_id = "ego";
  double ego_length_m = 4.5;
  double ego_width_m = 1.8;
  std::vector<RecordedVType> vtypes;
  FcdData fcd;
  std::vector<OverlayFrame> overlay;  // may be empty
  std::vector<std::pair<double, std::string>> behaviors;  // (time, state) from ego_log.csv
  std::vector<std::string> warnings;
};

struct LoadOptions {
  bool allow_truncated = false;
  double from_s = -std::numeric_limits<double>::infinity();
  double to_s = std::numeric_limits<double>::infinity();
};

RunRecording LoadRunRecording(const std::string& run_dir, const LoadOptions& options = {});

struct ReplayOptions {
  double speed = 1.0;                  // x real time; 0 = as fast as possible
  std::string screenshot_dir;          // non-empty: PNG frames frame_<NNNNN>.png here
  int screenshot_every = 1;            // every k-th recorded step
  int width_px = 1024;                 // screenshot size
  int height_px = 768;
  std::string binary = "sumo-gui";
  bool track_ego = true;
  double zoom = 500.0;                 // sumo-gui zoom (percent; larger = closer)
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

// 0-255 RGB of the ego in the replay (tests look for it in screenshots).
constexpr int kReplayEgoRgb[3] = {255, 0, 255};

}  // namespace autonovi::bridge
