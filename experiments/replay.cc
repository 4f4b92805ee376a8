// Playing a recorded run in sumo-gui through the libtraci backend.
#include "experiments/replay.h"

#include <stdlib.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <thread>
#include <unordered_map>

#include <fmt/format.h>

#include "bridge/child_process.h"
#include "bridge/net_reader.h"
#include "bridge/sumo_backend.h"
#include "experiments/replay_overlay.h"

namespace autonovi::experiments {

namespace fs = std::filesystem;
using bridge::SumoBackend;

namespace {

// The GUI settings of the replay: white background, real vehicle shapes,
// POI types (the behavior label) and polygon types shown, no delay.
const char* kGuiSettingsXml = R"(<viewsettings>
    <scheme name="autonovi replay">
        <background backgroundColor="white" showGrid="0"/>
        <vehicles vehicleQuality="2" minVehicleSize="1.00" vehicleExaggeration="1.00" vehicleName_show="0"/>
        <persons personQuality="2" person_minSize="1.00" person_exaggeration="1.50" personName_show="0"/>
        <pois poiName_show="0" poiType_show="1" poiType_size="60.00" poiType_color="255,140,0" poiType_bgColor="0,0,0,0" poiType_constantSize="1"/>
    </scheme>
    <delay value="0"/>
</viewsettings>
)";

// sumo-gui's options: the network only, the recorded step, starting one step
// before the first recorded one (stepping once shows that step at its
// recorded time; SUMO cannot begin before 0: then one step late).
std::vector<std::string> GuiArgs(const RunRecording& rec, const ReplayOptions& o, const fs::path& settings,
                                 const std::string& messages) {
  return {"-n", rec.net_file, "--step-length", fmt::format("{}", rec.step_s),
          "--begin", fmt::format("{}", std::max(0.0, rec.fcd.frames.front().time_s - rec.step_s)),
          "--gui-settings-file", settings.string(), "--start", "true", "--quit-on-end", "true",
          "--collision.action", "none", "--time-to-teleport", "-1", "--no-step-log", "true",
          "--no-warnings", "true", "--error-log", messages,
          "--window-size", fmt::format("{},{}", o.width_px + 64, o.height_px + 160), "--window-pos", "0,0"};
}

const char* kView = "View #0";

// Plays frames one by one; owns the mapping from recorded actors to SUMO's.
class Player {
 public:
  Player(const RunRecording& rec, const ReplayOptions& o, SumoBackend& sumo)
      : rec_(rec), o_(o), sumo_(sumo), map_(bridge::ReadNet(rec.net_file)), overlay_(rec, sumo) {
    for (const auto& t : rec.vtypes) vtypes_[t.id] = t;
  }

  void Frame(const FcdFrame& f) {
    std::set<std::string> seen;
    for (const FcdActor& a : f.actors) {
      seen.insert(a.id);
      Place(a);
    }
    for (auto it = present_.begin(); it != present_.end();) {
      if (seen.count(it->first)) {
        ++it;
        continue;
      }
      try {
        if (it->second == FcdKind::kVehicle) sumo_.RemoveVehicle(it->first);
        else sumo_.RemovePerson(it->first);
      } catch (const bridge::SumoError&) {
      }
      it = present_.erase(it);
    }
    overlay_.Draw(f);
  }

  void TrackEgo() {
    if (tracking_ || !o_.track_ego || !present_.count(rec_.ego_id)) return;
    try {
      sumo_.GuiTrackVehicle(kView, rec_.ego_id);
      tracking_ = true;
    } catch (const bridge::SumoError&) {
    }
  }

 private:
  // Normal edge for an actor: its recorded lane's / edge's, or the closest
  // edge allowing its class when that one is internal or unknown.
  std::string EdgeFor(const FcdActor& a, const std::string& vclass) const {
    std::string edge = a.kind == FcdKind::kPerson ? a.edge : a.lane.substr(0, a.lane.rfind('_'));
    const EdgeId e = map_.FindEdge(edge);
    if (e != kNone && map_.edge(e).function == EdgeFunction::kNormal) return edge;
    const auto lp = map_.LaneAt(Vec2(a.x_m, a.y_m), std::nullopt, vclass, false, 1e6);
    if (lp) return map_.edge(map_.lane(lp->lane).edge).id;
    for (const Edge& any : map_.edges()) {
      if (any.function == EdgeFunction::kNormal) return any.id;
    }
    throw ReplayError(fmt::format("{}: the network has no normal edge", rec_.net_file));
  }

  std::string TypeFor(const FcdActor& a, std::string* vclass) {
    if (a.id == rec_.ego_id) {
      *vclass = "passenger";
      return Type(a.type.empty() ? "autonovi_ego" : a.type, "DEFAULT_VEHTYPE", rec_.ego_length_m, rec_.ego_width_m, "passenger");
    }
    if (a.kind == FcdKind::kPerson) {
      *vclass = "pedestrian";
      return a.type.empty() || a.type == "DEFAULT_PEDTYPE" ? "DEFAULT_PEDTYPE" : Type(a.type, "DEFAULT_PEDTYPE", -1, -1, "");
    }
    auto it = vtypes_.find(a.type);
    std::string vc = it != vtypes_.end() ? it->second.vclass : "passenger";
    if (it == vtypes_.end() && a.type.find("BIKE") != std::string::npos) vc = "bicycle";
    *vclass = vc;
    if (a.type.empty() || a.type.rfind("DEFAULT_", 0) == 0) return a.type.empty() ? "DEFAULT_VEHTYPE" : a.type;
    const bool bike = vc == "bicycle";
    return Type(a.type, bike ? "DEFAULT_BIKETYPE" : "DEFAULT_VEHTYPE", it != vtypes_.end() ? it->second.length_m : -1,
                it != vtypes_.end() ? it->second.width_m : -1, bike ? "" : vc);
  }

  // Creates a vType (copy of `base` with the recorded size) once.
  std::string Type(const std::string& id, const std::string& base, double length, double width, const std::string& vclass) {
    if (created_types_.insert(id).second) sumo_.CopyVehicleType(base, id, length, width, vclass);
    return id;
  }

  void Add(const FcdActor& a) {
    std::string vclass;
    const std::string type = TypeFor(a, &vclass);
    const std::string edge = EdgeFor(a, vclass);
    if (a.kind == FcdKind::kPerson) {
      sumo_.AddPerson(a.id, {edge}, 0.0, -1.0, type);
    } else {
      const std::string route = "autonovi_r_" + edge;
      if (routes_.insert(route).second) sumo_.AddRoute(route, {edge});
      sumo_.AddVehicle(a.id, route, type, "first", "base", "0");
      if (a.id == rec_.ego_id) sumo_.SetVehicleColor(a.id, {kReplayEgoRgb[0], kReplayEgoRgb[1], kReplayEgoRgb[2], 255});
    }
    present_[a.id] = a.kind;
  }

  void Move(const FcdActor& a) {
    if (a.kind == FcdKind::kPerson) {
      sumo_.MovePersonToXY(a.id, a.x_m, a.y_m, a.angle_deg, 2);
    } else {
      sumo_.MoveToXY(a.id, "", -1, a.x_m, a.y_m, a.angle_deg, 2);
      sumo_.SetSpeed(a.id, a.speed_mps);
    }
  }

  void Place(const FcdActor& a) {
    try {
      if (!present_.count(a.id)) Add(a);
      Move(a);
    } catch (const bridge::SumoError&) {
      // SUMO dropped it (e.g. it arrived on its own): add it again once.
      present_.erase(a.id);
      try {
        Add(a);
        Move(a);
      } catch (const bridge::SumoError& e2) {
        if (warned_.insert(a.id).second && o_.log) o_.log(fmt::format("warning: cannot place '{}': {}", a.id, e2.what()));
        present_.erase(a.id);
      }
    }
  }

 public:
  // The network's extent (bounding box of its lanes), for the default zoom.
  std::pair<double, double> NetworkExtent() const {
    double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
    for (const Lane& l : map_.lanes()) {
      for (const Vec2& q : l.center.points()) {
        x0 = std::min(x0, q.x()), y0 = std::min(y0, q.y());
        x1 = std::max(x1, q.x()), y1 = std::max(y1, q.y());
      }
    }
    return x1 < x0 ? std::make_pair(0.0, 0.0) : std::make_pair(x1 - x0, y1 - y0);
  }

 private:
  const RunRecording& rec_;
  const ReplayOptions& o_;
  SumoBackend& sumo_;
  RoadMap map_;
  std::unordered_map<std::string, RecordedVType> vtypes_;
  std::map<std::string, FcdKind> present_;
  std::set<std::string> created_types_, routes_, warned_;
  ReplayOverlay overlay_;
  bool tracking_ = false;
};

}  // namespace

std::string ReplayFrameName(double time_s) { return fmt::format("frame_{:010.3f}s.png", time_s); }

double ReplayZoom(double network_width_m, double network_height_m, double span_m) {
  if (!(span_m > 0.0)) throw std::invalid_argument(fmt::format("ReplayZoom: span {} m is not positive", span_m));
  return std::max(100.0, 100.0 * std::max(network_width_m, network_height_m) / span_m);
}

namespace {

std::string MakeTempDir() {
  std::string tmpl = (fs::temp_directory_path() / "autonovi-replay-XXXXXX").string();
  if (mkdtemp(tmpl.data()) == nullptr) throw ReplayError("cannot create a temporary directory");
  return tmpl;
}

// Every recorded frame: placed, shown, optionally photographed, paced.
void Play(const RunRecording& rec, const ReplayOptions& o, SumoBackend& sumo, ReplayResult* result) {
  Player player(rec, o, sumo);
  const bool shots = !o.screenshot_dir.empty();
  const auto [net_w, net_h] = player.NetworkExtent();
  sumo.GuiSetZoom(kView, o.zoom > 0.0 ? o.zoom : ReplayZoom(net_w, net_h, o.view_span_m));
  const auto t0 = std::chrono::steady_clock::now();
  for (size_t k = 0; k < rec.fcd.frames.size(); ++k) {
    const FcdFrame& f = rec.fcd.frames[k];
    player.Frame(f);
    player.TrackEgo();
    if (shots && k % static_cast<size_t>(o.screenshot_every) == 0) {
      // sumo-gui writes the picture while drawing the next step.
      const std::string png = (fs::path(o.screenshot_dir) / ReplayFrameName(f.time_s)).string();
      sumo.GuiScreenshot(kView, png, o.width_px, o.height_px);
      result->screenshots.push_back(png);
    }
    sumo.Step();
    ++result->frames;
    if (o.speed > 0.0) {
      std::this_thread::sleep_until(t0 + std::chrono::duration<double>((f.time_s - rec.fcd.frames.front().time_s) / o.speed));
    }
  }
  if (shots) sumo.Step();  // flush the last screenshot
}

}  // namespace

ReplayResult Replay(const RunRecording& rec, const ReplayOptions& o) {
  if (rec.fcd.frames.empty()) throw ReplayError(fmt::format("{}: nothing to replay", rec.run_dir));
  if (o.screenshot_every < 1) throw ReplayError("screenshot_every must be >= 1");
  if (!(o.speed >= 0.0)) throw ReplayError("speed must be >= 0");
  const bool shots = !o.screenshot_dir.empty();
  if (shots) fs::create_directories(o.screenshot_dir);
  const char* env_display = std::getenv("DISPLAY");
  const bool have_display = env_display != nullptr && *env_display != '\0';
  if (!have_display && !shots && !o.headless) {
    throw ReplayError("no display (DISPLAY is unset): use --screenshot DIR to render frames under Xvfb");
  }
  std::unique_ptr<bridge::Xvfb> xvfb;
  try {
    if (o.headless || !have_display) xvfb = std::make_unique<bridge::Xvfb>(o.width_px, o.height_px);
  } catch (const std::runtime_error& e) {
    throw ReplayError(e.what());
  }
  const fs::path tmp = MakeTempDir();
  const fs::path settings = tmp / "replay.view.xml", log = tmp / "sumo-gui.log", messages = tmp / "sumo-gui.errors.log";
  bridge::WriteFileAtomically(settings.string(), kGuiSettingsXml);
  bridge::LibtraciOptions lo;
  lo.binary = o.binary;
  lo.connect_timeout_s = o.connect_timeout_s;
  lo.stdout_path = log.string();
  lo.env = {{"DISPLAY", xvfb ? xvfb->display() : std::string(env_display)}};
  ReplayResult result;
  {
    const auto sumo = bridge::MakeLibtraciBackend(lo);
    const auto why = [&] { return bridge::FileTail(messages.string(), 800) + bridge::FileTail(log.string(), 800); };
    try {
      sumo->Start(GuiArgs(rec, o, settings, messages.string()), messages.string());
      Play(rec, o, *sumo, &result);
    } catch (const bridge::SumoError& e) {
      sumo->Close();
      throw ReplayError(fmt::format("sumo-gui refused a command: {} ({})", e.what(), why()));
    } catch (const bridge::SumoDied& e) {
      sumo->Close();
      throw ReplayError(fmt::format("connection to sumo-gui lost: {} ({})", e.what(), why()));
    } catch (const std::runtime_error& e) {
      if (dynamic_cast<const ReplayError*>(&e)) throw;
      sumo->Close();
      throw ReplayError(e.what());  // could not start it (message with its output)
    }
    sumo->Close();
    result.sumo_log = bridge::FileTail(log.string(), 4000);
  }
  std::error_code ec;
  fs::remove_all(tmp, ec);
  return result;
}

}  // namespace autonovi::experiments
