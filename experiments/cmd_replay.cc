// `autonovi replay`: play a saved run directory back in sumo-gui
// (experiments/replay.h): recorded poses, not re-simulated.
//
//   autonovi replay RUN_DIR [--speed X] [--from T] [--to T] [--screenshot DIR]
//                   [--every K] [--size WxH] [--zoom Z | --span M] [--no-track]
//                   [--allow-truncated] [--headless] [--backend-binary sumo-gui]
#include <cstdio>
#include <limits>
#include <memory>

#include <fmt/format.h>

#include "experiments/replay.h"
#include "experiments/cli_registry.h"

namespace autonovi::experiments {
namespace {

struct ReplayArgs {
  std::string run_dir;
  double speed = 1.0;
  double from_s = -std::numeric_limits<double>::infinity();
  double to_s = std::numeric_limits<double>::infinity();
  std::string screenshot_dir;
  int every = 1;
  std::string size = "1024x768";
  double zoom = 0.0;
  double span_m = 80.0;
  bool no_track = false;
  bool allow_truncated = false;
  bool headless = false;
  std::string binary = "sumo-gui";
};

void ParseSize(const std::string& s, int* w, int* h) {
  if (std::sscanf(s.c_str(), "%dx%d", w, h) != 2 || *w < 64 || *h < 64 || *w > 8192 || *h > 8192) {
    throw UserError(fmt::format("--size '{}': expected WIDTHxHEIGHT in pixels, e.g. 1024x768", s));
  }
}

int Replay(const ReplayArgs& a) {
  RequireNonNegative("--speed", a.speed);
  RequireAtLeast("--every", a.every, 1);
  RequireNonNegative("--zoom", a.zoom);
  RequirePositive("--span", a.span_m);
  if (a.from_s > a.to_s) {
    throw BadArgument("--from", fmt::format("{}", a.from_s), fmt::format("is after --to {}", a.to_s));
  }
  LoadOptions lo;
  lo.allow_truncated = a.allow_truncated;
  lo.from_s = a.from_s;
  lo.to_s = a.to_s;
  RunRecording rec;
  try {
    rec = LoadRunRecording(a.run_dir, lo);
  } catch (const ReplayError& e) {
    throw UserError(e.what());
  }
  for (const auto& w : rec.warnings) fmt::print(stderr, "replay: warning: {}\n", w);
  ReplayOptions o;
  // Rendering frames needs no pacing unless a speed was given explicitly.
  o.speed = a.screenshot_dir.empty() ? a.speed : 0.0;
  o.screenshot_dir = a.screenshot_dir;
  o.screenshot_every = a.every;
  ParseSize(a.size, &o.width_px, &o.height_px);
  o.zoom = a.zoom;
  o.view_span_m = a.span_m;
  o.track_ego = !a.no_track;
  o.headless = a.headless;
  o.binary = a.binary;
  o.log = [](const std::string& m) { fmt::print(stderr, "replay: {}\n", m); };
  fmt::print("replay: {} steps of {} ({:.2f}-{:.2f} s, step {} s), {} overlay rows\n", rec.fcd.frames.size(),
             a.run_dir, rec.fcd.frames.front().time_s, rec.fcd.frames.back().time_s, rec.step_s,
             rec.overlay.size());
  std::fflush(stdout);
  const ReplayResult r = Replay(rec, o);
  fmt::print("replay: played {} steps", r.frames);
  if (!r.screenshots.empty()) fmt::print(", {} frames in {}", r.screenshots.size(), a.screenshot_dir);
  fmt::print("\n");
  return 0;
}

const CommandRegistrar kRegistrar(
    "replay", "Play a saved run directory back in sumo-gui (recorded poses, planner overlay)",
    [](CLI::App& app) -> CommandAction {
      auto a = std::make_shared<ReplayArgs>();
      app.add_option("run_dir", a->run_dir, "Run directory (config.json, fcd.xml, plan_overlay.csv)")->required();
      app.add_option("--speed", a->speed, "Playback speed, x real time (0: as fast as possible)")
          ->capture_default_str();
      app.add_option("--from", a->from_s, "First recorded time to play (s)");
      app.add_option("--to", a->to_s, "Last recorded time to play (s)");
      app.add_option("--screenshot", a->screenshot_dir,
                     "Write PNG frames to DIR (under a private Xvfb when DISPLAY is unset)");
      app.add_option("--every", a->every, "With --screenshot: every K-th recorded step")->capture_default_str();
      app.add_option("--size", a->size, "Screenshot size WIDTHxHEIGHT")->capture_default_str();
      app.add_option("--zoom", a->zoom, "sumo-gui zoom in percent (larger = closer); 0: frame --span metres")
          ->capture_default_str();
      app.add_option("--span", a->span_m, "with --zoom 0: metres across the view around the ego")->capture_default_str();
      app.add_flag("--no-track", a->no_track, "Do not make the view follow the ego");
      app.add_flag("--allow-truncated", a->allow_truncated, "Replay the complete steps of a cut fcd.xml");
      app.add_flag("--headless", a->headless, "Run sumo-gui under a private Xvfb even if DISPLAY is set");
      app.add_option("--backend-binary", a->binary, "The GUI binary")->capture_default_str();
      return [a] { return Replay(*a); };
    });

}  // namespace
}  // namespace autonovi::experiments
