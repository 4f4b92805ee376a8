#include "experiments/sweep.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "bridge/net_reader.h"
#include "bridge/run_output.h"
#include "experiments/run_dir.h"
#include "dynamics/vehicle_params.h"
#include "experiments/cli_registry.h"
#include "experiments/demand.h"
#include "experiments/process_pool.h"
#include "experiments/scenario.h"
#include "experiments/suite_report.h"

namespace autonovi::experiments {

namespace fs = std::filesystem;
using nlohmann::json;

// ------------------------------------------------------------ the grid --

std::string DensityPoint::Label() const {
  std::string s = fmt::format("d{:g}", vehicles_per_km_lane);
  if (pedestrians_per_hour > 0) s += fmt::format("-p{:g}", pedestrians_per_hour);
  if (cyclists_per_hour > 0) s += fmt::format("-c{:g}", cyclists_per_hour);
  return s;
}

std::vector<DensityPoint> MakeDensityPoints(const std::vector<double>& veh, const std::vector<double>& peds,
                                            const std::vector<double>& bikes) {
  auto pick = [&](const std::vector<double>& v, size_t i, const char* what) {
    if (v.empty()) return 0.0;
    if (v.size() == 1) return v[0];
    if (v.size() != veh.size()) {
      throw UserError(fmt::format("{}: give one value or one per density ({} values for {} densities)", what,
                                  v.size(), veh.size()));
    }
    return v[i];
  };
  std::vector<DensityPoint> out;
  for (size_t i = 0; i < veh.size(); ++i) {
    out.push_back({veh[i], pick(peds, i, "pedestrians per hour"), pick(bikes, i, "cyclists per hour")});
  }
  return out;
}

namespace {

// Limits of a sweep file: a grid axis longer than this is not a sweep anyone
// runs (each entry multiplies the number of simulations), and a file larger
// than kMaxSweepFileBytes is not a sweep file.
constexpr size_t kMaxAxisLength = 10000;
// Nesting: a sweep file is 3 levels deep (densities -> object -> value).
constexpr int kMaxJsonDepth = 32;

[[noreturn]] void Bad(const std::string& where, const std::string& problem) {
  throw std::runtime_error(where + ": " + problem);
}

double DoubleOf(const json& j, const std::string& where) {
  if (!j.is_number()) Bad(where, fmt::format("expected a number, got {}", j.type_name()));
  const double v = j.get<double>();
  if (!std::isfinite(v)) Bad(where, "expected a finite number");
  return v;
}

// A whole number in int's range (seeds, candidate counts, jobs).
int IntOf(const json& j, const std::string& where) {
  const double v = DoubleOf(j, where);
  if (v != std::floor(v) || v < -2147483648.0 || v > 2147483647.0) {
    Bad(where, fmt::format("expected a whole number in int range, got {}", j.dump()));
  }
  return j.is_number_float() ? static_cast<int>(v) : static_cast<int>(j.get<long long>());
}

std::string StringOf(const json& j, const std::string& where) {
  if (!j.is_string()) Bad(where, fmt::format("expected a string, got {}", j.type_name()));
  return j.get<std::string>();
}

bool BoolOf(const json& j, const std::string& where) {
  if (!j.is_boolean()) Bad(where, fmt::format("expected true or false, got {}", j.type_name()));
  return j.get<bool>();
}

template <typename T>
T ValueOf(const json& j, const std::string& where) {
  if constexpr (std::is_same_v<T, std::string>) {
    return StringOf(j, where);
  } else if constexpr (std::is_same_v<T, int>) {
    return IntOf(j, where);
  } else {
    return DoubleOf(j, where);
  }
}

// A list: an array, one value, or (strings) a comma-separated string.
template <typename T>
std::vector<T> ListOf(const json& j, const std::string& where) {
  std::vector<T> out;
  if (j.is_array()) {
    if (j.size() > kMaxAxisLength) Bad(where, fmt::format("more than {} values", kMaxAxisLength));
    for (size_t i = 0; i < j.size(); ++i) out.push_back(ValueOf<T>(j[i], fmt::format("{}[{}]", where, i)));
    return out;
  }
  if constexpr (std::is_same_v<T, std::string>) {
    if (j.is_string()) {
      std::stringstream ss(j.get<std::string>());
      std::string item;
      while (std::getline(ss, item, ',')) {
        if (!item.empty()) out.push_back(item);
        if (out.size() > kMaxAxisLength) Bad(where, fmt::format("more than {} values", kMaxAxisLength));
      }
      return out;
    }
  }
  if (j.is_number() || j.is_string()) return {ValueOf<T>(j, where)};
  Bad(where, fmt::format("expected a list, got {}", j.type_name()));
}

}  // namespace

SweepSpec ReadSweepFile(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw std::runtime_error(fmt::format("{}: cannot open the sweep file", path));
  const json::parser_callback_t depth_limit = [&path](int depth, json::parse_event_t, json&) {
    if (depth > kMaxJsonDepth) Bad(path, fmt::format("values nested deeper than {} levels", kMaxJsonDepth));
    return true;
  };
  json j;
  try {
    j = json::parse(f, depth_limit);
  } catch (const json::exception& e) {
    throw std::runtime_error(fmt::format("{}: not valid JSON: {}", path, e.what()));
  }
  if (!j.is_object()) throw std::runtime_error(fmt::format("{}: expected an object, got {}", path, j.type_name()));
  static const std::set<std::string> kKeys = {"scenario", "vehicles", "densities", "pedestrians_per_hour",
                                              "cyclists_per_hour", "seeds", "candidates", "driver", "end_s",
                                              "replace_routes", "full_evaluation", "jobs", "out", "plots"};
  SweepSpec s;
  std::vector<double> veh, peds, bikes;
  std::vector<DensityPoint> explicit_points;
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string where = fmt::format("{}: {}", path, it.key());
    if (!kKeys.count(it.key())) throw std::runtime_error(where + ": unknown key");
    const json& v = it.value();
    if (it.key() == "scenario") s.scenario = StringOf(v, where);
    if (it.key() == "vehicles") s.vehicles = ListOf<std::string>(v, where);
    if (it.key() == "seeds") s.seeds = ListOf<int>(v, where);
    if (it.key() == "candidates") s.candidates = ListOf<int>(v, where);
    if (it.key() == "driver") s.driver = StringOf(v, where);
    if (it.key() == "end_s") s.end_s = DoubleOf(v, where);
    if (it.key() == "replace_routes") s.replace_routes = BoolOf(v, where);
    if (it.key() == "full_evaluation") s.full_evaluation = BoolOf(v, where);
    if (it.key() == "jobs") s.jobs = IntOf(v, where);
    if (it.key() == "out") s.out = StringOf(v, where);
    if (it.key() == "plots") s.plots = BoolOf(v, where);
    if (it.key() == "pedestrians_per_hour") peds = ListOf<double>(v, where);
    if (it.key() == "cyclists_per_hour") bikes = ListOf<double>(v, where);
    if (it.key() == "densities") {
      const json list = v.is_array() ? v : json::array({v});
      if (list.size() > kMaxAxisLength) Bad(where, fmt::format("more than {} values", kMaxAxisLength));
      for (size_t i = 0; i < list.size(); ++i) {
        const json& d = list[i];
        const std::string at = fmt::format("{}[{}]", where, i);
        if (d.is_number()) {
          veh.push_back(DoubleOf(d, at));
        } else if (d.is_object()) {
          DensityPoint p;
          for (auto k = d.begin(); k != d.end(); ++k) {
            const std::string kat = at + "." + k.key();
            if (k.key() == "vehicles_per_km_lane") {
              p.vehicles_per_km_lane = DoubleOf(k.value(), kat);
            } else if (k.key() == "pedestrians_per_hour") {
              p.pedestrians_per_hour = DoubleOf(k.value(), kat);
            } else if (k.key() == "cyclists_per_hour") {
              p.cyclists_per_hour = DoubleOf(k.value(), kat);
            } else {
              Bad(kat, "unknown key (valid: vehicles_per_km_lane, pedestrians_per_hour, cyclists_per_hour)");
            }
          }
          explicit_points.push_back(p);
        } else {
          Bad(at, "each density is a number or an object");
        }
      }
    }
  }
  try {
    s.densities = MakeDensityPoints(veh, peds, bikes);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(fmt::format("{}: {}", path, e.what()));
  }
  s.densities.insert(s.densities.end(), explicit_points.begin(), explicit_points.end());
  return s;
}

json SweepSpecJson(const SweepSpec& s) {
  json d = json::array();
  for (const auto& p : s.densities) {
    d.push_back({{"vehicles_per_km_lane", p.vehicles_per_km_lane},
                 {"pedestrians_per_hour", p.pedestrians_per_hour},
                 {"cyclists_per_hour", p.cyclists_per_hour}});
  }
  json j{{"scenario", s.scenario}, {"vehicles", s.vehicles},     {"densities", d},
         {"seeds", s.seeds},       {"candidates", s.candidates}, {"driver", s.driver},
         {"replace_routes", s.replace_routes}, {"full_evaluation", s.full_evaluation},
         {"jobs", s.jobs},         {"out", s.out},               {"plots", s.plots}};
  if (s.end_s) j["end_s"] = *s.end_s;
  return j;
}

// ------------------------------------------------------ preparing runs --

namespace {

struct PlannedRun {
  SweepRunResult r;
  json params;  // what makes the run: compared on resume
};

std::string AbsoluteData(const std::string& p, const std::string& scenario_file) {
  if (p.empty() || fs::path(p).is_absolute()) return p;
  const fs::path in_data = fs::path(DataDir()) / p;
  if (bridge::PathExists(in_data.string())) return fs::absolute(in_data).lexically_normal().string();
  const fs::path beside = fs::path(scenario_file).parent_path() / p;
  if (bridge::PathExists(beside.string())) return fs::absolute(beside).lexically_normal().string();
  return p;  // the loader will report it
}

// Rewrites the file paths of one scenario document level to absolute ones and
// adds (or substitutes) the demand file.
void RewriteLevel(json& level, const std::string& source, const std::string& demand, bool replace, bool top) {
  if (level.contains("network") && level["network"].is_string()) {
    level["network"] = AbsoluteData(level["network"].get<std::string>(), source);
  }
  for (const char* key : {"route_files", "additional_files"}) {
    if (!level.contains(key) || !level[key].is_array()) continue;
    for (auto& p : level[key]) {
      if (p.is_string()) p = AbsoluteData(p.get<std::string>(), source);
    }
  }
  if (replace) {
    if (top || level.contains("route_files")) level["route_files"] = json::array({demand});
  } else if (top || level.contains("route_files")) {
    if (!level.contains("route_files") || !level["route_files"].is_array()) level["route_files"] = json::array();
    level["route_files"].push_back(demand);
  }
}

// RUN_DIR/<name>.json: the scenario document with the generated demand.
std::string WriteRunScenario(const Scenario& sc, const std::string& run_dir, const std::string& demand, bool replace) {
  std::ifstream f(sc.source_file);
  if (!f) throw std::runtime_error(fmt::format("{}: cannot read the scenario file", sc.source_file));
  json doc = json::parse(f);
  RewriteLevel(doc, sc.source_file, demand, replace, true);
  if (doc.contains("variants") && doc["variants"].is_array()) {
    for (auto& v : doc["variants"]) RewriteLevel(v, sc.source_file, demand, replace, false);
  }
  const std::string path = (fs::path(run_dir) / (sc.name + ".json")).string();
  bridge::WriteJsonFile(path, doc);
  return path;
}

DemandSpec DemandFor(const Scenario& sc, const SweepSpec& spec, const DensityPoint& d, int seed) {
  DemandSpec ds;
  ds.vehicles_per_km_lane = d.vehicles_per_km_lane;
  ds.pedestrians_per_hour = d.pedestrians_per_hour;
  ds.cyclists_per_hour = d.cyclists_per_hour;
  ds.begin_s = 0.0;
  ds.end_s = spec.end_s.value_or(sc.end_time_s);
  ds.seed = static_cast<unsigned long>(seed) * 1000003UL + 17UL;
  ds.keep_clear.push_back(EgoKeepClear(fmt::format("{}_{}", sc.ego.edge, sc.ego.lane), sc.ego.pos_m, sc.ego.speed_mps));
  return ds;
}

json RunParams(const SweepSpec& spec, const Scenario& sc, const std::string& vehicle, const DensityPoint& d, int seed,
               int candidates) {
  json p{{"scenario", sc.FullName()},
         {"candidates", candidates},
         {"vehicle", vehicle},
         {"driver", spec.driver},
         {"seed", seed},
         {"vehicles_per_km_lane", d.vehicles_per_km_lane},
         {"pedestrians_per_hour", d.pedestrians_per_hour},
         {"cyclists_per_hour", d.cyclists_per_hour},
         {"replace_routes", spec.replace_routes},
         {"full_evaluation", spec.full_evaluation},
         {"end_s", spec.end_s.value_or(sc.end_time_s)}};
  return p;
}

// Finished earlier with the same parameters.
bool AlreadyDone(const PlannedRun& p) {
  if (!RunFinished(p.r.run_dir)) return false;
  try {
    const std::optional<SweepRunRecord> rec = ReadSweepRun(p.r.run_dir);
    return !rec || rec->params == p.params;  // without bookkeeping (a pre-existing result): trust it
  } catch (const RunDirError&) {
    return false;
  }
}

// Writes demand, scenario and bookkeeping; returns the child's command line.
std::vector<std::string> Prepare(const PlannedRun& p, const Scenario& sc, const RoadMap& map,
                                 const SweepSpec& spec, const std::string& exe) {
  const fs::path dir(p.r.run_dir);
  fs::create_directories(dir);
  for (const char* stale : {"status.json", "metrics.json"}) fs::remove(dir / stale);
  const std::string demand = fs::absolute(dir / "demand.rou.xml").string();
  const DemandSummary ds = WriteDemand(map, DemandFor(sc, spec, p.r.density, p.r.seed), demand);
  const std::string scenario_file = WriteRunScenario(sc, dir.string(), demand, spec.replace_routes);
  WriteSweepRun(dir.string(), {p.params, ds});
  std::vector<std::string> cmd = {exe, "sweep-child", dir.string(), "--", exe, "run", scenario_file + (sc.variant.empty() ? "" : ":" + sc.variant),
                                  "--vehicle", p.r.vehicle, "--seed", std::to_string(p.r.seed),
                                  "--driver", spec.driver, "--out", dir.string(), "--force"};
  if (spec.end_s) cmd.insert(cmd.end(), {"--end", fmt::format("{}", *spec.end_s)});
  if (p.r.candidates > 0) cmd.insert(cmd.end(), {"--candidates", std::to_string(p.r.candidates)});
  if (spec.full_evaluation) cmd.push_back("--full-evaluation");
  // The timing figures count the planner's own work, not the time the other
  // runs of the sweep held the core.
  if (spec.driver == "autonovi") cmd.push_back("--cpu-timing");
  return cmd;
}

std::vector<PlannedRun> Plan(const SweepSpec& spec, const Scenario& sc) {
  std::vector<PlannedRun> runs;
  for (const auto& v : spec.vehicles) {
    for (const auto& d : spec.densities) {
      for (int seed : spec.seeds) {
        for (int c : spec.candidates) {
          PlannedRun p;
          p.r.vehicle = v;
          p.r.density = d;
          p.r.seed = seed;
          p.r.candidates = c;
          p.r.id = fmt::format("{}-{}-{}-s{}", sc.RunId(), v, d.Label(), seed);
          if (c > 0) p.r.id += fmt::format("-c{}", c);
          p.r.run_dir = (fs::path(spec.out) / "runs" / p.r.id).string();
          p.params = RunParams(spec, sc, v, d, seed, c);
          runs.push_back(std::move(p));
        }
      }
    }
  }
  return runs;
}

void Validate(const SweepSpec& spec) {
  if (spec.scenario.empty()) throw UserError("no scenario given (--scenario)");
  if (spec.vehicles.empty() || spec.densities.empty() || spec.seeds.empty()) {
    throw UserError("empty grid: give at least one vehicle, density and seed");
  }
  for (const auto& v : spec.vehicles) {
    try {
      dynamics::VehicleByName(v);
    } catch (const std::invalid_argument& e) {
      throw UserError(e.what());
    }
  }
  for (const auto& d : spec.densities) {
    for (double x : {d.vehicles_per_km_lane, d.pedestrians_per_hour, d.cyclists_per_hour}) {
      if (!std::isfinite(x) || x < 0) throw UserError(fmt::format("density {} must be finite and >= 0", d.Label()));
    }
  }
  if (spec.driver != "autonovi" && spec.driver != "sumo") {
    throw UserError(fmt::format("unknown driver '{}' (valid: autonovi, sumo)", spec.driver));
  }
  if (spec.end_s && !(*spec.end_s > 0)) throw UserError("--end must be positive");
  if (spec.candidates.empty()) throw UserError("empty grid: give at least one candidate count");
  for (int c : spec.candidates) {
    if (c < 0) throw UserError(fmt::format("candidate count {} must be >= 0 (0: default)", c));
  }
}

// ------------------------------------------------------------ locking --

std::string LockPath(const std::string& run_dir) { return (fs::path(run_dir) / ".sweep.lock").string(); }

// True when a process holds the run directory's lock right now.
bool Locked(const std::string& run_dir) {
  const int fd = open(LockPath(run_dir).c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  const bool locked = flock(fd, LOCK_EX | LOCK_NB) != 0;
  close(fd);
  return locked;
}

// ------------------------------------------------------------ progress --

std::string Duration(double s) {
  if (!std::isfinite(s)) return "?";
  const long t = std::lround(s);
  if (t >= 3600) return fmt::format("{}h{:02d}m", t / 3600, (t % 3600) / 60);
  if (t >= 60) return fmt::format("{}m{:02d}s", t / 60, t % 60);
  return fmt::format("{}s", t);
}

class Progress {
 public:
  Progress(size_t total, bool tty) : total_(total), tty_(tty), t0_(std::chrono::steady_clock::now()) {}
  void Done(const SweepRunResult& r, double wall_s) {
    ++done_;
    if (r.state != "done") ++failed_;
    const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
    const double eta = done_ > 0 ? el / static_cast<double>(done_) * static_cast<double>(total_ - done_) : NAN;
    if (tty_) {
      constexpr int kWidth = 30;
      const int fill = total_ == 0 ? kWidth : static_cast<int>(kWidth * done_ / total_);
      if (r.state != "done") fmt::print("\r\033[K{} {}: {}\n", r.state == "busy" ? "BUSY" : "FAILED", r.id, r.error);
      fmt::print("\r\033[K[{}{}] {}/{} done, {} failed, ETA {}", std::string(static_cast<size_t>(fill), '#'),
                 std::string(static_cast<size_t>(kWidth - fill), '.'), done_, total_, failed_, Duration(eta));
      if (done_ == total_) fmt::print("\n");
    } else {
      fmt::print("[{}/{}] {}: {} ({:.1f} s){}; {} failed, ETA {}\n", done_, total_, r.id,
                 r.state == "done" ? "ok" : r.state == "busy" ? "BUSY" : "FAILED", wall_s,
                 r.error.empty() ? "" : ": " + r.error, failed_, Duration(eta));
    }
    std::fflush(stdout);
  }

 private:
  size_t total_, done_ = 0, failed_ = 0;
  bool tty_;
  std::chrono::steady_clock::time_point t0_;
};

// Last non-empty lines of a child's log, joined with " | ".
std::string LogTail(const std::string& path, int lines = 3) {
  std::ifstream f(path);
  std::vector<std::string> all;
  for (std::string l; std::getline(f, l);) {
    while (!l.empty() && (l.back() == '\r' || l.back() == ' ')) l.pop_back();
    const size_t cr = l.rfind('\r');
    if (cr != std::string::npos) l = l.substr(cr + 1);  // progress lines
    if (!l.empty()) all.push_back(l);
  }
  std::string out;
  for (size_t i = all.size() > static_cast<size_t>(lines) ? all.size() - static_cast<size_t>(lines) : 0; i < all.size(); ++i) {
    out += (out.empty() ? "" : " | ") + all[i];
  }
  return out.empty() ? "(empty log)" : out;
}

// Why a run failed: status.json's error, else the tail of its log.
std::string FailureReason(const std::string& run_dir, const ChildResult& c) {
  std::string why;
  if (const auto s = ReadRunStatus(run_dir)) why = s->error;
  const std::string how = c.signal != 0 ? fmt::format("killed by signal {}", c.signal)
                                        : fmt::format("exit code {}", c.exit_code);
  if (why.empty()) why = LogTail((fs::path(run_dir) / "stdout.log").string());
  return fmt::format("{} ({})", why, how);
}

// The state of a run whose process ended with `c` (local: the child; Slurm:
// its task_exit.json).
void ClassifyEnded(SweepRunResult& r, const ChildResult& c) {
  if (c.exit_code == kRunBusyExitCode) {
    r.state = "busy";
    r.error = "run directory locked by another process";
  } else if (c.exit_code == 0 && RunFinished(r.run_dir)) {
    r.state = "done";
  } else {
    r.state = "failed";
    r.error = c.exit_code == 0 ? "exited 0 without status.json \"done\" and metrics.json" : FailureReason(r.run_dir, c);
  }
}

void DrawPlots(const SweepSpec& spec, const std::string& csv_path) {
  // Debian's interpreter: it has python3-matplotlib (a PATH python3 may not).
  const char* py = fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  const std::string cmd = fmt::format("{} '{}/scripts/plot_timing.py' '{}' > '{}/plots.log' 2>&1", py, DataDir(),
                                      csv_path, spec.out);
  if (std::system(cmd.c_str()) != 0) fmt::print("sweep: plotting failed, see {}/plots.log\n", spec.out);
}

void Count(SweepOutcome& out, const std::vector<PlannedRun>& plan) {
  out.runs.clear();
  out.done = out.skipped = out.failed = out.busy = out.submitted = 0;
  for (const auto& p : plan) {
    out.runs.push_back(p.r);
    out.done += p.r.state == "done";
    out.skipped += p.r.state == "skipped";
    out.failed += p.r.state == "failed";
    out.busy += p.r.state == "busy";
    out.submitted += p.r.state == "submitted";
  }
}

}  // namespace

namespace {

json SweepRunJson(const SweepRunRecord& r) {
  json j{{"params", r.params}};
  if (r.demand) {
    const DemandSummary& ds = *r.demand;
    j["demand"] = bridge::RoundByUnit({{"initial_vehicles", ds.initial_vehicles},
                                       {"flow_vehicles", ds.flow_vehicles},
                                       {"pedestrians", ds.pedestrians},
                                       {"cyclists", ds.cyclists},
                                       {"drivable_lane_km", ds.drivable_lane_km},
                                       {"entry_lanes", ds.entry_lanes},
                                       {"warnings", ds.warnings}});
  }
  return j;
}

void KeysInto(const json& j, const std::string& prefix, std::vector<std::string>* out) {
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string key = prefix.empty() ? it.key() : prefix + "." + it.key();
    if (it->is_object()) {
      KeysInto(*it, key, out);
    } else {
      out->push_back(key);
    }
  }
}

}  // namespace

void WriteSweepRun(const std::string& run_dir, const SweepRunRecord& record) {
  bridge::WriteJsonFile((fs::path(run_dir) / "sweep_run.json").string(), SweepRunJson(record));
}

std::optional<SweepRunRecord> ReadSweepRun(const std::string& run_dir) {
  const fs::path p = fs::path(run_dir) / "sweep_run.json";
  std::ifstream f(p);
  if (!f) return std::nullopt;
  const auto bad = [&p](const std::string& what) { return RunDirError(fmt::format("{}: {}", p.string(), what)); };
  json j;
  try {
    j = json::parse(f);
  } catch (const json::exception& e) {
    throw bad(fmt::format("not valid JSON: {}", e.what()));
  }
  if (!j.is_object() || !j.contains("params") || !j["params"].is_object()) throw bad("no \"params\" object");
  SweepRunRecord r;
  r.params = j["params"];
  if (!j.contains("demand")) return r;
  const json& d = j["demand"];
  if (!d.is_object()) throw bad(fmt::format("demand: expected an object, got {}", d.dump()));
  DemandSummary ds;
  const std::pair<const char*, int*> counts[] = {{"initial_vehicles", &ds.initial_vehicles},
                                                 {"flow_vehicles", &ds.flow_vehicles},
                                                 {"pedestrians", &ds.pedestrians},
                                                 {"cyclists", &ds.cyclists},
                                                 {"entry_lanes", &ds.entry_lanes}};
  for (const auto& [key, field] : counts) {
    if (!d.contains(key)) continue;
    if (!d[key].is_number_integer()) throw bad(fmt::format("demand.{}: expected an integer, got {}", key, d[key].dump()));
    *field = d[key].get<int>();
  }
  if (d.contains("drivable_lane_km")) {
    if (!d["drivable_lane_km"].is_number()) {
      throw bad(fmt::format("demand.drivable_lane_km: expected a number, got {}", d["drivable_lane_km"].dump()));
    }
    ds.drivable_lane_km = d["drivable_lane_km"].get<double>();
  }
  if (d.contains("warnings")) {
    if (!d["warnings"].is_array()) throw bad("demand.warnings: expected an array of strings");
    for (const json& w : d["warnings"]) {
      if (!w.is_string()) throw bad("demand.warnings: expected an array of strings");
      ds.warnings.push_back(w.get<std::string>());
    }
  }
  r.demand = ds;
  return r;
}

std::vector<std::string> SweepRunKeys() {
  const SweepRunRecord r{RunParams(SweepSpec{}, Scenario{}, "", DensityPoint{}, 0, 0), DemandSummary{}};
  std::vector<std::string> keys;
  KeysInto(SweepRunJson(r), "", &keys);
  std::sort(keys.begin(), keys.end());
  return keys;
}

// ------------------------------------------------------------ RunSweep --

SweepOutcome RunSweep(const SweepSpec& spec_in) {
  Validate(spec_in);
  ValidateExecutor({spec_in.executor, spec_in.jobs, spec_in.slurm});
  SweepSpec spec = spec_in;
  const bool slurm = spec.executor == "slurm";
  // Every node sees the shared filesystem from its own working directory.
  if (slurm) spec.out = fs::absolute(spec.out).lexically_normal().string();
  Scenario sc;
  try {
    sc = LoadScenario(spec.scenario, DataDir());
  } catch (const ScenarioError& e) {
    throw UserError(e.what());
  }
  const RoadMap map = bridge::ReadNet(sc.network);
  std::vector<PlannedRun> plan = Plan(spec, sc);
  fs::create_directories(fs::path(spec.out) / "runs");
  // The child is `<autonovi> sweep-child DIR -- <autonovi> run ...`.
  const std::string exe = spec.run_executable.empty() ? SelfExecutable() : spec.run_executable;
  SweepOutcome out;
  std::vector<Task> tasks;
  std::vector<size_t> job_run;
  for (size_t i = 0; i < plan.size(); ++i) {
    PlannedRun& p = plan[i];
    if (AlreadyDone(p)) {
      p.r.state = "skipped";
      ++out.skipped;
    } else if (Locked(p.r.run_dir)) {
      p.r.state = "busy";
      p.r.error = "run directory locked by a process of an earlier sweep that is still running";
      ++out.busy;
    } else {
      tasks.push_back({p.r.id, Prepare(p, sc, map, spec, exe), p.r.run_dir,
                       (fs::path(p.r.run_dir) / "stdout.log").string(), ""});
      job_run.push_back(i);
    }
  }
  if (slurm) {
    const std::string dir = NewSubmissionDir(spec.out);
    bridge::WriteJsonFile((fs::path(dir) / "sweep.json").string(), SweepSpecJson(spec));
    SlurmOptions so = spec.slurm;
    if (so.job_name == "autonovi") so.job_name = "autonovi-sweep";
    if (so.self_executable.empty()) so.self_executable = exe;
    out.submission = SubmitToSlurm(dir, tasks, {exe, "sweep", "collect", spec.out, "--submission", dir}, so);
    for (size_t k : job_run) plan[k].r.state = "submitted";
    Count(out, plan);
    fmt::print("sweep {}: {} runs ({} vehicles x {} densities x {} seeds): {} finished earlier, {} busy, {} submitted "
               "to Slurm -> {}\n",
               sc.FullName(), plan.size(), spec.vehicles.size(), spec.densities.size(), spec.seeds.size(), out.skipped,
               out.busy, tasks.size(), spec.out);
    return out;
  }
  const int n = spec.jobs > 0 ? spec.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  fmt::print("sweep {}: {} runs ({} vehicles x {} densities x {} seeds): {} finished earlier, {} busy, {} to run, "
             "{} at a time -> {}\n",
             sc.FullName(), plan.size(), spec.vehicles.size(), spec.densities.size(), spec.seeds.size(), out.skipped,
             out.busy, tasks.size(), n, spec.out);
  std::fflush(stdout);
  Progress progress(tasks.size(), isatty(STDOUT_FILENO) != 0);
  RunTasksLocally(tasks, n, [&](size_t k, const ChildResult& c) {
    SweepRunResult& r = plan[job_run[k]].r;
    ClassifyEnded(r, c);
    progress.Done(r, c.wall_s);
  });
  Count(out, plan);
  std::tie(out.csv_path, out.summary_path) = WriteSweepResults(spec.out, out.runs);
  if (spec.plots) DrawPlots(spec, out.csv_path);
  return out;
}

SweepOutcome CollectSweep(const std::string& out_dir, const std::string& submission_dir) {
  std::string dir = submission_dir;
  if (dir.empty()) {
    const auto subs = SubmissionDirs(out_dir);
    if (subs.empty()) throw UserError(fmt::format("{}: no Slurm submission (no slurm/<n>/tasks.jsonl)", out_dir));
    dir = subs.back();
  }
  SweepSpec spec;
  try {
    spec = ReadSweepFile((fs::path(dir) / "sweep.json").string());
  } catch (const std::runtime_error& e) {
    throw UserError(e.what());
  }
  Validate(spec);
  Scenario sc;
  try {
    sc = LoadScenario(spec.scenario, DataDir());
  } catch (const ScenarioError& e) {
    throw UserError(e.what());
  }
  std::vector<PlannedRun> plan = Plan(spec, sc);
  std::set<std::string> ran;
  for (const Task& t : ReadTasks(dir)) ran.insert(t.run_dir);
  for (PlannedRun& p : plan) {
    const bool mine = ran.count(p.r.run_dir) > 0;
    if (AlreadyDone(p)) {
      p.r.state = mine ? "done" : "skipped";
    } else if (Locked(p.r.run_dir)) {
      p.r.state = "busy";
      p.r.error = "run directory locked by a process that is still running";
    } else if (!mine) {
      p.r.state = "failed";
      p.r.error = "not run: it was busy (locked) when the sweep was submitted";
    } else if (const auto exit = ReadTaskExit(p.r.run_dir)) {
      ClassifyEnded(p.r, *exit);
    } else {
      p.r.state = "failed";
      p.r.error = "its task left no exit record: cancelled before it started, or killed with its task (scancel, "
                  "time limit, node failure); see " + (fs::path(dir) / "logs").string();
    }
  }
  SweepOutcome out;
  Count(out, plan);
  std::tie(out.csv_path, out.summary_path) = WriteSweepResults(spec.out, out.runs);
  if (spec.plots) DrawPlots(spec, out.csv_path);
  return out;
}

// --------------------------------------------------------- SweepChild --

int SweepChild(const std::string& run_dir, const std::vector<std::string>& command) {
  if (command.empty()) throw UserError("sweep-child: no command after --");
  fs::create_directories(run_dir);
  // No O_CLOEXEC: the lock must survive the exec and live as long as the run.
  const int fd = open(LockPath(run_dir).c_str(), O_RDWR | O_CREAT, 0644);
  if (fd < 0) throw std::runtime_error(fmt::format("{}: cannot open: {}", LockPath(run_dir), std::strerror(errno)));
  if (flock(fd, LOCK_EX | LOCK_NB) != 0) {
    fmt::print(stderr, "{}: in use by another process (a run of an earlier sweep?)\n", run_dir);
    return kRunBusyExitCode;
  }
  std::vector<char*> argv;
  std::vector<std::string> args = command;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  execv(argv[0], argv.data());
  throw std::runtime_error(fmt::format("cannot execute {}: {}", command[0], std::strerror(errno)));
}

// ------------------------------------------------------------- results --

namespace {

double Percentile(std::vector<double> v, double q) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const size_t k = static_cast<size_t>(std::ceil(q * static_cast<double>(v.size()))) ;
  return v[std::min(v.size() - 1, k == 0 ? 0 : k - 1)];  // nearest rank
}

}  // namespace

PlannerStats ReadPlannerStats(const std::string& path) {
  std::vector<double> total, neighbors;
  double coll_ms = 0, coll_n = 0, cost_ms = 0, cost_n = 0, cand = 0, costed = 0;
  for (const PlannerRow& row : ReadPlannerCsv(path)) {
    const PlanTiming& r = row.timing;
    total.push_back(r.total_ms);
    neighbors.push_back(r.neighbors);
    coll_ms += r.collision_ms;
    coll_n += r.collision_checked;
    cost_ms += r.cost_ms;
    cost_n += r.costed;
    cand += r.candidates;
    costed += r.costed;
  }
  PlannerStats s;
  s.updates = static_cast<int>(total.size());
  if (total.empty()) return s;
  const double n = static_cast<double>(total.size());
  s.total_ms_p50 = Percentile(total, 0.50);
  s.total_ms_p99 = Percentile(total, 0.99);
  s.total_ms_max = *std::max_element(total.begin(), total.end());
  for (double t : total) s.total_ms_mean += t / n;
  s.collision_ms_per_trajectory = coll_n > 0 ? coll_ms / coll_n : NAN;
  s.cost_ms_per_candidate = cost_n > 0 ? cost_ms / cost_n : NAN;
  for (double x : neighbors) s.neighbors_mean += x / n;
  s.neighbors_max = *std::max_element(neighbors.begin(), neighbors.end());
  s.candidates_mean = cand / n;
  s.costed_mean = costed / n;
  s.collision_checked_mean = coll_n / n;
  return s;
}

namespace {

// A metrics.json value as a sweep.csv cell (booleans 1/0, null empty).
std::string MetricCell(const json& v) {
  if (v.is_boolean()) return v.get<bool>() ? "1" : "0";
  if (v.is_number_integer()) return std::to_string(v.get<long long>());
  if (v.is_number()) return fmt::format("{:.6g}", v.get<double>());
  if (v.is_string()) return v.get<std::string>();
  return "";
}

std::string Num(double v) { return std::isfinite(v) ? fmt::format("{:.6g}", v) : ""; }

struct RunRow {
  const SweepRunResult* run;
  std::optional<PlannerStats> stats;
  std::optional<DemandSummary> demand;
  std::optional<RunMetrics> metrics;
};

RunRow Collect(const SweepRunResult& r) {
  RunRow row{&r, std::nullopt, std::nullopt, std::nullopt};
  const fs::path dir(r.run_dir);
  try {
    if (const auto rec = ReadSweepRun(r.run_dir)) row.demand = rec->demand;
  } catch (const RunDirError&) {
    // An unreadable sweep_run.json leaves the demand cells empty.
  }
  if (r.state == "done" || r.state == "skipped") {
    row.metrics = ReadMetricsJson(r.run_dir);
    if (fs::exists(dir / "planner.csv")) {
      try {
        row.stats = ReadPlannerStats((dir / "planner.csv").string());
      } catch (const std::exception&) {
      }
    }
  }
  return row;
}

constexpr const char* kStatColumns[] = {"planner_updates", "total_ms_p50", "total_ms_p99", "total_ms_mean", "total_ms_max",
                              "collision_ms_per_trajectory", "cost_ms_per_candidate", "neighbors_mean",
                              "neighbors_max", "candidates_mean", "costed_mean", "collision_checked_mean"};

std::vector<std::string> StatCells(const std::optional<PlannerStats>& s) {
  if (!s) return std::vector<std::string>(std::size(kStatColumns));
  return {std::to_string(s->updates), Num(s->total_ms_p50), Num(s->total_ms_p99), Num(s->total_ms_mean),
          Num(s->total_ms_max), Num(s->collision_ms_per_trajectory), Num(s->cost_ms_per_candidate),
          Num(s->neighbors_mean), Num(s->neighbors_max), Num(s->candidates_mean), Num(s->costed_mean),
          Num(s->collision_checked_mean)};
}

std::string Csv(const std::string& s) { return bridge::CsvField(s); }

void WriteCsv(const fs::path& path, const std::vector<RunRow>& rows) {
  std::vector<std::string> metric_keys;
  std::vector<std::map<std::string, std::string>> metric_cells(rows.size());
  for (size_t i = 0; i < rows.size(); ++i) {
    if (!rows[i].metrics) continue;
    for (const MetricColumn& c : MetricColumns(*rows[i].metrics)) {
      if (std::find(metric_keys.begin(), metric_keys.end(), c.key) == metric_keys.end()) metric_keys.push_back(c.key);
      metric_cells[i][c.key] = MetricCell(c.value);
    }
  }
  std::ostringstream f;
  {
    const std::vector<std::string>& columns = SweepCsvColumns();
    for (size_t c = 0; c < columns.size(); ++c) f << (c ? "," : "") << columns[c];
    for (const auto& k : metric_keys) f << "," << Csv("m." + k);
    f << "\n";
    for (size_t i = 0; i < rows.size(); ++i) {
      const SweepRunResult& r = *rows[i].run;
      const std::optional<DemandSummary>& d = rows[i].demand;
      f << Csv(r.id) << "," << r.vehicle << "," << Num(r.density.vehicles_per_km_lane) << ","
        << Num(r.density.pedestrians_per_hour) << "," << Num(r.density.cyclists_per_hour) << "," << r.seed << "," << r.candidates << ","
        << r.state << "," << Csv(r.error) << "," << Csv(r.run_dir);
      for (const int n : {d ? d->initial_vehicles : 0, d ? d->flow_vehicles : 0, d ? d->pedestrians : 0,
                          d ? d->cyclists : 0}) {
        f << "," << (d ? std::to_string(n) : "");
      }
      for (const auto& c : StatCells(rows[i].stats)) f << "," << c;
      for (const auto& k : metric_keys) {
        auto it = metric_cells[i].find(k);
        f << "," << (it == metric_cells[i].end() ? "" : Csv(it->second));
      }
      f << "\n";
    }
  }
  bridge::WriteFileAtomically(path.string(), f.str());
}

double MeanOf(const std::vector<double>& v) {
  double s = 0;
  int n = 0;
  for (double x : v) {
    if (std::isfinite(x)) {
      s += x;
      ++n;
    }
  }
  return n > 0 ? s / n : NAN;
}

std::string Cell(double v, const char* fmtstr = "{:.3g}") {
  return std::isfinite(v) ? fmt::format(fmt::runtime(fmtstr), v) : "-";
}

void WriteSummary(const fs::path& path, const std::vector<RunRow>& rows) {
  // Group by vehicle and density point, in grid order.
  std::vector<std::pair<std::string, std::string>> order;
  std::map<std::pair<std::string, std::string>, std::vector<const RunRow*>> groups;
  for (const RunRow& row : rows) {
    const auto key = std::make_pair(row.run->vehicle, row.run->density.Label());
    if (!groups.count(key)) order.push_back(key);
    groups[key].push_back(&row);
  }
  std::ostringstream f;
  int failed = 0;
  for (const RunRow& row : rows) failed += row.run->state == "failed" || row.run->state == "busy";
  f << "# Density sweep\n\n" << rows.size() << " runs, " << failed << " failed or busy. Per vehicle and density, "
    << "averaged over seeds; planner times are per planning update (planner.csv).\n\n";
  f << "| vehicle | veh/km/lane | peds/h | cyclists/h | runs | failed | completed | collisions | mean neighbors "
       "| mean candidates | total p50 ms | total p99 ms | collision ms/trajectory | cost ms/candidate |\n";
  f << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& key : order) {
    const auto& g = groups[key];
    const DensityPoint& d = g.front()->run->density;
    int nfail = 0, completed = 0, ok = 0;
    long collisions = 0;
    std::vector<double> nb, cand, p50, p99, coll, cost;
    for (const RunRow* r : g) {
      if (r->run->state != "done" && r->run->state != "skipped") {
        ++nfail;
        continue;
      }
      ++ok;
      if (r->metrics) {
        completed += r->metrics->completed ? 1 : 0;
        collisions += r->metrics->collisions;
      }
      if (!r->stats) continue;
      nb.push_back(r->stats->neighbors_mean);
      cand.push_back(r->stats->candidates_mean);
      p50.push_back(r->stats->total_ms_p50);
      p99.push_back(r->stats->total_ms_p99);
      coll.push_back(r->stats->collision_ms_per_trajectory);
      cost.push_back(r->stats->cost_ms_per_candidate);
    }
    f << fmt::format("| {} | {:g} | {:g} | {:g} | {} | {} | {}/{} | {} | {} | {} | {} | {} | {} | {} |\n", key.first,
                     d.vehicles_per_km_lane, d.pedestrians_per_hour, d.cyclists_per_hour, g.size(), nfail, completed,
                     ok, collisions, Cell(MeanOf(nb)), Cell(MeanOf(cand)), Cell(MeanOf(p50)), Cell(MeanOf(p99)),
                     Cell(MeanOf(coll), "{:.4f}"), Cell(MeanOf(cost), "{:.4f}"));
  }
  if (failed > 0) {
    f << "\n## Failed runs\n\n";
    for (const RunRow& row : rows) {
      if (row.run->state == "failed" || row.run->state == "busy") {
        f << "- `" << row.run->id << "` (" << row.run->state << "): " << row.run->error << " — `" << row.run->run_dir
          << "`\n";
      }
    }
  }
  bridge::WriteFileAtomically(path.string(), f.str());
}

}  // namespace

const std::vector<std::string>& SweepCsvColumns() {
  static const std::vector<std::string> c = [] {
    std::vector<std::string> v = {"run_id", "vehicle", "vehicles_per_km_lane", "pedestrians_per_hour",
                                  "cyclists_per_hour", "seed", "candidates", "state", "error", "run_dir",
                                  "demand_initial_vehicles", "demand_flow_vehicles", "demand_pedestrians",
                                  "demand_cyclists"};
    v.insert(v.end(), std::begin(kStatColumns), std::end(kStatColumns));
    return v;
  }();
  return c;
}

std::pair<std::string, std::string> WriteSweepResults(const std::string& out_dir,
                                                      const std::vector<SweepRunResult>& runs) {
  std::vector<RunRow> rows;
  rows.reserve(runs.size());
  for (const auto& r : runs) rows.push_back(Collect(r));
  const fs::path csv = fs::path(out_dir) / "sweep.csv", md = fs::path(out_dir) / "summary.md";
  WriteCsv(csv, rows);
  WriteSummary(md, rows);
  return {csv.string(), md.string()};
}

}  // namespace autonovi::experiments
