// The run-directory file list and the readers of a saved run (SUMO-free).
#include "experiments/run_dir.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <tinyxml2.h>

#include "bridge/run_output.h"
#include "bridge/run_config.h"
#include "bridge/session_files.h"

namespace autonovi::experiments {

namespace fs = std::filesystem;

const std::vector<RunDirFile>& RunDirFiles() {
  static const std::vector<RunDirFile> files = {
      {"config.json", "bridge/session.cc", "always",
       "the exact configuration: schema_version, session, SUMO command line, ego, run_info"},
      {"status.json", "experiments/runner.cc", "always", "state: running, done or failed (with the error)"},
      {"ego_log.csv", "bridge/session.cc", "always",
       "per step: pose, speed, steering, behavior, planner time, targets, PID outputs"},
      {"planner.csv", "experiments/runner.cc", "AutonoVi driver",
       "per planning update: neighbour and candidate counts and stage timings"},
      {"plan_overlay.csv", "experiments/runner.cc", "AutonoVi driver",
       "per planning update: guiding arc and chosen trajectory (for replay)"},
      {"plan_trace.jsonl", "experiments/plan_trace.cc", "--plan-trace runs",
       "per planning update in the window: route, stops, the path-clear check (guide free, the probe's "
       "speed and the road user it met first, and at a yield the foe that refused the gap: its arrival "
       "and the gap needed), guide, every candidate's fate and cost, predictions"},
      {"attempt-1-ssm-abort/", "experiments/runner.cc", "runs SUMO's SSM device aborted",
       "the aborted attempt's files, kept; the run directory holds its repeat without SSM"},
      {"trace.csv", "experiments/metrics.cc", "always",
       "per step: pose, accelerations, jerk, gaps by actor kind, TTC, planner time"},
      {"collisions.csv", "bridge/session.cc", "always", "the geometric collision audit, one row per contact, with category"},
      {"sumo_collisions.csv", "bridge/session.cc", "always",
       "SUMO's own collision reports per step, with geometric_contact"},
      {"metrics.json", "experiments/runner.cc", "always",
       "the run's metrics, passed and verdict (checkpointed once per simulated second)"},
      {"summary.json", "bridge/session.cc", "always", "steps, end time, API calls, contact counts of the session"},
      {"fcd.xml", "SUMO", "unless --no-fcd (run, corpus run)", "SUMO's floating-car data: every actor's pose per step"},
      {"collisions.xml", "SUMO", "always", "SUMO's collision output"},
      {"ssm.xml", "SUMO", "unless --no-ssm", "SUMO's SSM device output (TTC, DRAC, PET of the ego)"},
      {"sumo.log", "SUMO", "always", "SUMO's messages and warnings"},
      {"sumo_stdout.log", "SUMO", "--backend libtraci runs", "the SUMO server's terminal output"},
      {"normalized.sumocfg", "experiments/sumocfg.cc", "--sumocfg runs",
       "the configuration as SUMO normalised it (--save-configuration)"},
      {"demand.rou.xml", "experiments/demand.cc", "sweep runs", "the generated density demand"},
      {"<scenario>.json", "experiments/sweep.cc", "sweep runs", "the copy of the scenario that loads the demand"},
      {"sweep_run.json", "experiments/sweep.cc", "sweep runs", "the run's sweep parameters and demand counts"},
      {"stdout.log", "experiments/process_pool.cc", "suite, sweep and corpus runs", "the run's terminal output"},
      {"exit.json", "experiments/cmd_corpus.cc", "corpus runs", "how the run's process ended"},
      {"task_exit.json", "experiments/executor.cc", "Slurm runs", "how the array task's process ended"},
  };
  return files;
}

const RunDirFile* FindRunDirFile(const std::string& name) {
  for (const RunDirFile& f : RunDirFiles()) {
    if (name == f.name) return &f;
  }
  return nullptr;
}


// ------------------------------------------------------------- status.json --

void WriteRunStatus(const std::string& run_dir, const RunStatus& s) {
  nlohmann::json j{{"state", s.state}};
  if (s.sumo_pid > 0) j["sumo_pid"] = s.sumo_pid;
  if (!s.error.empty()) j["error"] = s.error;
  if (s.pid > 0) j["pid"] = s.pid;
  // The error may quote bytes of a broken input file: invalid UTF-8 is
  // written as U+FFFD instead of failing (and losing the error).
  bridge::WriteJsonFile((fs::path(run_dir) / "status.json").string(), j);
}

std::optional<RunStatus> ReadRunStatus(const std::string& run_dir) {
  std::ifstream f(fs::path(run_dir) / "status.json");
  if (!f) return std::nullopt;
  const nlohmann::json j = nlohmann::json::parse(f, nullptr, /*allow_exceptions=*/false);
  if (!j.is_object()) return std::nullopt;
  RunStatus s;
  const auto str = [&](const char* k) { return j.contains(k) && j[k].is_string() ? j[k].get<std::string>() : ""; };
  const auto num = [&](const char* k) { return j.contains(k) && j[k].is_number_integer() ? j[k].get<long>() : -1L; };
  s.state = str("state");
  s.error = str("error");
  s.pid = num("pid");
  s.sumo_pid = static_cast<int>(num("sumo_pid"));
  return s;
}

// ------------------------------------------------------------ metrics.json --

namespace {

template <typename T>
nlohmann::json OrNull(const std::optional<T>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

// The keys metrics.json gained after schema version 1, with the version that
// added each (bridge/run_output.h lists the versions); a nested key is named
// by its top-level one.
constexpr std::pair<const char*, int> kMetricsKeysSince[] = {
    {"sumo_warnings", 2},   {"sumo_emergency_braking_warnings", 2}, {"min_ttc_actor", 2}, {"min_ttc_time_s", 2},
    {"ssm_min_ttc_foe", 2}, {"ssm_min_ttc_time_s", 2},              {"comfort", 2},
};

int MetricsKeySince(const std::string& key) {
  const std::string top = key.substr(0, key.find('.'));
  for (const auto& [k, v] : kMetricsKeysSince) {
    if (top == k) return v;
  }
  return 1;
}

// Typed access to a metrics.json object: a missing required key or a value
// of the wrong type throws RunDirError "<path>: <key>: <problem>".
struct MetricsReader {
  const nlohmann::json& root;
  const std::string& path;
  int version;  // the run directory's schema_version

  [[noreturn]] void Fail(const std::string& key, const std::string& problem) const {
    throw RunDirError(fmt::format("{}: {}: {}", path, key, problem));
  }
  // The value at dotted `key` ("min_gap_m.vehicle"); nullptr when absent.
  const nlohmann::json* Find(const std::string& key) const {
    const nlohmann::json* j = &root;
    size_t start = 0;
    while (true) {
      const size_t dot = key.find('.', start);
      const std::string part = key.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
      if (!j->is_object()) Fail(key.substr(0, start == 0 ? 0 : start - 1), "expected an object");
      const auto it = j->find(part);
      if (it == j->end()) return nullptr;
      j = &*it;
      if (dot == std::string::npos) return j;
      start = dot + 1;
    }
  }
  // A key added after the directory's version, absent there: unknown (n/a).
  bool Late(const std::string& key) const { return MetricsKeySince(key) > version && Find(key) == nullptr; }
  const nlohmann::json& Need(const std::string& key) const {
    const nlohmann::json* j = Find(key);
    if (j == nullptr) Fail(key, "missing");
    return *j;
  }
  bool Bool(const std::string& key) const {
    const auto& j = Need(key);
    if (!j.is_boolean()) Fail(key, fmt::format("expected true or false, got {}", j.dump()));
    return j.get<bool>();
  }
  long long Integer(const std::string& key) const {
    const auto& j = Need(key);
    if (!j.is_number_integer()) Fail(key, fmt::format("expected an integer, got {}", j.dump()));
    return j.get<long long>();
  }
  int Int(const std::string& key) const {
    const long long v = Integer(key);
    if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max()) Fail(key, "out of range");
    return static_cast<int>(v);
  }
  double Number(const nlohmann::json& j, const std::string& key) const {
    if (!j.is_number()) Fail(key, fmt::format("expected a number, got {}", j.dump()));
    return j.get<double>();
  }
  double Number(const std::string& key) const { return Number(Need(key), key); }
  // A number or null (the key must be there: MetricsToJson writes null).
  std::optional<double> NumberOrNull(const std::string& key) const {
    const auto& j = Need(key);
    if (j.is_null()) return std::nullopt;
    return Number(j, key);
  }
  std::string String(const nlohmann::json& j, const std::string& key) const {
    if (!j.is_string()) Fail(key, fmt::format("expected a string, got {}", j.dump()));
    return j.get<std::string>();
  }
  std::string String(const std::string& key) const { return String(Need(key), key); }
  // A string or null (the key must be there).
  std::optional<std::string> StringOrNull(const std::string& key) const {
    const auto& j = Need(key);
    if (j.is_null()) return std::nullopt;
    return String(j, key);
  }
  std::vector<std::string> Strings(const nlohmann::json& j, const std::string& key) const {
    if (!j.is_array()) Fail(key, fmt::format("expected an array of strings, got {}", j.type_name()));
    std::vector<std::string> out;
    for (size_t i = 0; i < j.size(); ++i) out.push_back(String(j[i], fmt::format("{}[{}]", key, i)));
    return out;
  }
  std::vector<std::string> Strings(const std::string& key) const { return Strings(Need(key), key); }
};

void FlattenInto(const nlohmann::json& j, const std::string& prefix, std::vector<MetricColumn>* out) {
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string key = prefix.empty() ? it.key() : prefix + "." + it.key();
    if (it->is_object()) {
      FlattenInto(*it, key, out);
    } else if (!it->is_array()) {
      out->push_back({key, *it});
    }
  }
}

// metrics.json "comfort" (ComfortToJson, experiments/comfort.h) back into
// its report. The file holds a symmetric quantity's largest magnitude only:
// it reads back as min = -max_abs, max = max_abs. The bounds and filter
// settings are ComfortConfig's defaults, the ones MetricsToJson writes.
ComfortReport ReadComfort(const MetricsReader& r) {
  ComfortReport c;
  c.accel_window_samples = r.Int("comfort.filter.accel_window_samples");
  c.jerk_window_samples = r.Int("comfort.filter.jerk_window_samples");
  const auto quantity = [&r](const std::string& name, bool symmetric) {
    const std::string k = "comfort." + name;
    ComfortQuantity q;
    if (symmetric) {
      q.max = r.Number(k + ".max_abs");
      q.min = -q.max;
    } else {
      q.min = r.Number(k + ".min");
      q.max = r.Number(k + ".max");
    }
    q.outside_normal_s = r.Number(k + ".outside_normal_s");
    q.outside_emergency_s = r.Number(k + ".outside_emergency_s");
    return q;
  };
  c.lon_accel = quantity("lon_accel_mps2", false);
  c.lat_accel = quantity("lat_accel_mps2", true);
  c.yaw_rate = quantity("yaw_rate_radps", true);
  c.yaw_accel = quantity("yaw_accel_radps2", true);
  c.lon_jerk = quantity("lon_jerk_mps3", true);
  c.jerk_mag = quantity("jerk_mag_mps3", true);
  c.time_outside_normal_s = r.Number("comfort.time_outside_normal_s");
  c.time_outside_emergency_s = r.Number("comfort.time_outside_emergency_s");
  c.emergency_s = r.Number("comfort.emergency_s");
  return c;
}

}  // namespace

nlohmann::json MetricsToJson(const RunMetrics& m) {
  nlohmann::json j;
  j["scenario"] = m.info.scenario;
  j["vehicle"] = m.info.vehicle;
  j["driver"] = m.info.driver;
  j["seed"] = m.info.seed;
  j["completed"] = m.completed;
  j["travel_time_s"] = m.travel_time_s;
  j["distance_m"] = m.distance_m;
  j["collisions"] = m.collisions;
  j["collided_with"] = m.collided_with;
  j["collisions_at_fault"] = m.collisions_ego_at_fault;
  j["collisions_by_category"] = {{"ego_at_fault", m.collisions_ego_at_fault},
                                 {"rear_ended", m.collisions_rear_ended},
                                 {"at_insertion", m.collisions_at_insertion},
                                 {"other", m.collisions_other}};
  j["collision_categories"] = m.collision_categories;
  j["sumo_collisions"] = m.sumo_collisions;
  j["sumo_collisions_without_contact"] = m.sumo_collisions_without_contact;
  j["departed"] = m.departed;
  j["depart_delay_s"] = m.depart_delay_s;
  j["max_standstill_s"] = m.max_standstill_s;
  j["max_standstill_outside_red_s"] = OrNull(m.max_standstill_outside_red_s);
  j["min_gap_m"] = {{"vehicle", OrNull(m.min_gap_vehicle_m)},
                    {"pedestrian", OrNull(m.min_gap_pedestrian_m)},
                    {"cyclist", OrNull(m.min_gap_cyclist_m)},
                    {"obstruction", OrNull(m.min_gap_obstruction_m)}};
  j["min_ttc_s"] = OrNull(m.min_ttc_s);
  j["min_ttc_actor"] = m.min_ttc_s ? OrNull(m.min_ttc_actor) : nlohmann::json(nullptr);
  j["min_ttc_time_s"] = m.min_ttc_s ? OrNull(m.min_ttc_time_s) : nlohmann::json(nullptr);
  j["ssm_min_ttc_s"] = OrNull(m.ssm_min_ttc_s);
  j["ssm_min_ttc_foe"] = m.ssm_min_ttc_s ? OrNull(m.ssm_min_ttc_foe) : nlohmann::json(nullptr);
  j["ssm_min_ttc_time_s"] = m.ssm_min_ttc_s ? OrNull(m.ssm_min_ttc_time_s) : nlohmann::json(nullptr);
  j["red_light_violations"] = m.red_light_violations;
  j["stop_sign_violations"] = m.stop_sign_violations;
  j["lane_changes"] = m.lane_changes;
  j["max_abs_accel_mps2"] = m.max_abs_accel_mps2;
  j["max_abs_lat_accel_mps2"] = m.max_abs_lat_accel_mps2;
  j["max_abs_jerk_mps3"] = m.max_abs_jerk_mps3;
  j["max_speed_mps"] = m.max_speed_mps;
  if (m.planner_ms) {
    j["planner_ms"] = {{"p50", m.planner_ms->p50}, {"p99", m.planner_ms->p99},
                       {"max", m.planner_ms->max}};
  } else {
    j["planner_ms"] = {{"p50", nullptr}, {"p99", nullptr}, {"max", nullptr}};
  }
  j["comfort"] = m.comfort ? ComfortToJson(*m.comfort) : nlohmann::json(nullptr);
  j["steps"] = m.steps;
  if (!m.aborted.empty()) j["aborted"] = m.aborted;
  j["bridge_warnings"] = m.bridge_warnings;
  j["sumo_warnings"] = OrNull(m.sumo_warnings);
  j["sumo_emergency_braking_warnings"] = OrNull(m.sumo_emergency_braking_warnings);
  if (m.verdict) {
    j["passed"] = m.verdict->passed;
    j["verdict"] = m.verdict->reasons;
  }
  if (m.partial) j["partial"] = true;
  return bridge::RoundByUnit(j);
}

void WriteMetricsJson(const std::string& path, const RunMetrics& m) {
  bridge::WriteJsonFile(path, MetricsToJson(m));
}

RunMetrics MetricsFromJson(const nlohmann::json& j, const std::string& path, int schema_version) {
  if (!j.is_object()) throw RunDirError(fmt::format("{}: expected an object, got {}", path, j.type_name()));
  const MetricsReader r{j, path, schema_version};
  RunMetrics m;
  m.info.scenario = r.String("scenario");
  m.info.vehicle = r.String("vehicle");
  m.info.driver = r.String("driver");
  const long long seed = r.Integer("seed");
  if (seed < 0 || seed > std::numeric_limits<unsigned>::max()) r.Fail("seed", "out of range");
  m.info.seed = static_cast<unsigned>(seed);
  m.completed = r.Bool("completed");
  m.travel_time_s = r.Number("travel_time_s");
  m.distance_m = r.Number("distance_m");
  m.collisions = r.Int("collisions");
  m.collided_with = r.Strings("collided_with");
  m.collisions_ego_at_fault = r.Int("collisions_by_category.ego_at_fault");
  m.collisions_rear_ended = r.Int("collisions_by_category.rear_ended");
  m.collisions_at_insertion = r.Int("collisions_by_category.at_insertion");
  m.collisions_other = r.Int("collisions_by_category.other");
  if (r.Int("collisions_at_fault") != m.collisions_ego_at_fault) {
    r.Fail("collisions_at_fault", "differs from collisions_by_category.ego_at_fault");
  }
  m.collision_categories = r.Strings("collision_categories");
  m.sumo_collisions = r.Int("sumo_collisions");
  m.sumo_collisions_without_contact = r.Int("sumo_collisions_without_contact");
  m.departed = r.Bool("departed");
  m.depart_delay_s = r.Number("depart_delay_s");
  m.max_standstill_s = r.Number("max_standstill_s");
  m.max_standstill_outside_red_s = r.NumberOrNull("max_standstill_outside_red_s");
  m.min_gap_vehicle_m = r.NumberOrNull("min_gap_m.vehicle");
  m.min_gap_pedestrian_m = r.NumberOrNull("min_gap_m.pedestrian");
  m.min_gap_cyclist_m = r.NumberOrNull("min_gap_m.cyclist");
  m.min_gap_obstruction_m = r.NumberOrNull("min_gap_m.obstruction");
  m.min_ttc_s = r.NumberOrNull("min_ttc_s");
  m.ssm_min_ttc_s = r.NumberOrNull("ssm_min_ttc_s");
  // Who and when of the two minimums: null when the minimum is (or unknown).
  if (m.min_ttc_s && !r.Late("min_ttc_actor")) m.min_ttc_actor = r.StringOrNull("min_ttc_actor");
  if (m.min_ttc_s && !r.Late("min_ttc_time_s")) m.min_ttc_time_s = r.NumberOrNull("min_ttc_time_s");
  if (m.ssm_min_ttc_s && !r.Late("ssm_min_ttc_foe")) m.ssm_min_ttc_foe = r.StringOrNull("ssm_min_ttc_foe");
  if (m.ssm_min_ttc_s && !r.Late("ssm_min_ttc_time_s")) m.ssm_min_ttc_time_s = r.NumberOrNull("ssm_min_ttc_time_s");
  m.red_light_violations = r.Int("red_light_violations");
  m.stop_sign_violations = r.Int("stop_sign_violations");
  m.lane_changes = r.Int("lane_changes");
  m.max_abs_accel_mps2 = r.Number("max_abs_accel_mps2");
  m.max_abs_lat_accel_mps2 = r.Number("max_abs_lat_accel_mps2");
  m.max_abs_jerk_mps3 = r.Number("max_abs_jerk_mps3");
  m.max_speed_mps = r.Number("max_speed_mps");
  const auto p50 = r.NumberOrNull("planner_ms.p50"), p99 = r.NumberOrNull("planner_ms.p99"),
             pmax = r.NumberOrNull("planner_ms.max");
  if (p50.has_value() != p99.has_value() || p50.has_value() != pmax.has_value()) {
    r.Fail("planner_ms", "p50, p99 and max must all be numbers or all null");
  }
  if (p50) m.planner_ms = Percentiles{*p50, *p99, *pmax};
  if (!r.Late("comfort") && !r.Need("comfort").is_null()) m.comfort = ReadComfort(r);
  m.steps = r.Int("steps");
  if (r.Find("aborted") != nullptr) m.aborted = r.String("aborted");
  m.bridge_warnings = r.Strings("bridge_warnings");
  for (const auto& [key, field] : {std::pair{"sumo_warnings", &m.sumo_warnings},
                                   std::pair{"sumo_emergency_braking_warnings", &m.sumo_emergency_braking_warnings}}) {
    *field = r.Late(key) ? std::nullopt : std::optional<int>(r.Int(key));
  }
  const bool has_passed = r.Find("passed") != nullptr, has_verdict = r.Find("verdict") != nullptr;
  if (has_passed != has_verdict) r.Fail(has_passed ? "verdict" : "passed", "missing (passed and verdict go together)");
  if (has_passed) m.verdict = Verdict{r.Bool("passed"), r.Strings("verdict")};
  if (r.Find("partial") != nullptr) m.partial = r.Bool("partial");
  return m;
}

int ReadRunDirSchemaVersion(const std::string& run_dir) {
  const fs::path p = fs::path(run_dir) / "config.json";
  std::ifstream f(p);
  if (!f) return bridge::kRunDirSchemaVersion;
  const nlohmann::json j = nlohmann::json::parse(f, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) throw RunDirError(fmt::format("{}: not valid JSON (truncated?)", p.string()));
  try {
    return bridge::CheckRunDirSchemaVersion(j, p.string());
  } catch (const std::runtime_error& e) {
    throw RunDirError(e.what());
  }
}

std::optional<RunMetrics> ReadMetricsJson(const std::string& run_dir, std::string* error) {
  const std::string path = (fs::path(run_dir) / "metrics.json").string();
  std::string why;
  try {
    std::ifstream f(path);
    if (!f) throw RunDirError(fmt::format("{}: cannot open", path));
    const nlohmann::json j = nlohmann::json::parse(f, nullptr, /*allow_exceptions=*/false);
    if (j.is_discarded()) throw RunDirError(fmt::format("{}: not valid JSON (truncated?)", path));
    return MetricsFromJson(j, path, ReadRunDirSchemaVersion(run_dir));
  } catch (const std::exception& e) {
    why = e.what();
  }
  if (const auto s = ReadRunStatus(run_dir); s && !s->error.empty()) why = s->error;
  if (error != nullptr) *error = why;
  return std::nullopt;
}

std::vector<MetricColumn> MetricColumns(const RunMetrics& m) {
  std::vector<MetricColumn> out;
  FlattenInto(MetricsToJson(m), "", &out);
  return out;
}

const nlohmann::json* FindMetric(const std::vector<MetricColumn>& columns, const std::string& key) {
  for (const MetricColumn& c : columns) {
    if (c.key == key) return &c.value;
  }
  return nullptr;
}

// ------------------------------------------------------------- CSV columns --

namespace {

const std::vector<std::string>& PlannerColumns() {
  static const std::vector<std::string> c = {
      "time_s",       "neighbors",     "candidates",  "feasible",         "collision_checked", "collision_free",
      "costed",       "guide_ms",      "prediction_ms", "sampling_ms",    "collision_ms",      "cost_ms",
      "total_ms",     "behavior",      "target_speed_mps", "target_steer_rad", "horizon_used_s", "emergency"};
  return c;
}

const std::vector<std::string>& EgoLogColumns() {
  static const std::vector<std::string> c = [] {
    std::vector<std::string> v = bridge::EgoLogBaseColumns();
    v.insert(v.end(), EgoLogExtraColumns().begin(), EgoLogExtraColumns().end());
    return v;
  }();
  return c;
}

const std::vector<std::pair<std::string, const std::vector<std::string>&>>& AllCsvColumns() {
  static const std::vector<std::string> overlay = {"time_s", "behavior", "guide_points", "trajectory_points"};
  static const std::vector<std::pair<std::string, const std::vector<std::string>&>> all = {
      {"ego_log.csv", EgoLogColumns()},
      {"planner.csv", PlannerColumns()},
      {"plan_overlay.csv", overlay},
      {"trace.csv", TraceCsvColumns()},
      {"collisions.csv", bridge::CollisionsCsvColumns()},
      {"sumo_collisions.csv", bridge::SumoCollisionsCsvColumns()},
  };
  return all;
}

}  // namespace

const std::vector<std::string>& TraceCsvColumns() {
  static const std::vector<std::string> c = {
      "time_s",         "x_m",           "y_m",           "heading_rad",      "speed_mps",
      "accel_mps2",     "lat_accel_mps2", "jerk_mps3",    "lane_id",          "gap_vehicle_m",
      "gap_pedestrian_m", "gap_cyclist_m", "ttc_s",       "ttc_actor",        "planner_ms"};
  return c;
}

const std::vector<std::string>& CsvColumns(const std::string& file) {
  for (const auto& [name, cols] : AllCsvColumns()) {
    if (name == file) return cols;
  }
  throw std::invalid_argument(fmt::format("'{}' is not a CSV file of a run directory", file));
}

std::vector<std::string> CsvFiles() {
  std::vector<std::string> out;
  for (const auto& kv : AllCsvColumns()) out.push_back(kv.first);
  return out;
}

const std::vector<std::string>& EgoLogExtraColumns() {
  static const std::vector<std::string> c = {"target_speed_mps", "target_steer_rad", "u_t",       "u_phi",
                                             "rule",             "emergency",        "goal_index"};
  return c;
}

std::vector<std::string> EgoLogExtraCells(const EgoLogExtra& e) {
  if (!e.planned) return {"", "", "", "", "", "0", std::to_string(e.goal_index)};
  return {fmt::format("{:.4f}", e.target_speed_mps), fmt::format("{:.5f}", e.target_steer_rad),
          fmt::format("{:.4f}", e.u_t), fmt::format("{:.4f}", e.u_phi), e.rule, e.emergency ? "1" : "0",
          std::to_string(e.goal_index)};
}

// --------------------------------------------------------------- planner.csv --

PlannerCsvWriter::PlannerCsvWriter(const std::string& path) { csv_.Open(path, PlannerColumns()); }

void PlannerCsvWriter::Write(const PlannerRow& r) {
  const PlanTiming& m = r.timing;
  const auto n = [](int v) { return std::to_string(v); };
  const auto ms = [](double v) { return fmt::format("{:.5f}", v); };
  csv_.Row({fmt::format("{:.3f}", r.time_s), n(m.neighbors), n(m.candidates), n(m.feasible), n(m.collision_checked),
            n(m.collision_free), n(m.costed), ms(m.guide_ms), ms(m.prediction_ms), ms(m.sampling_ms),
            ms(m.collision_ms), ms(m.cost_ms), ms(m.total_ms), r.behavior, fmt::format("{:.4f}", r.target_speed_mps),
            fmt::format("{:.5f}", r.target_steer_rad), fmt::format("{:.2f}", r.horizon_used_s), r.emergency ? "1" : "0"});
}

std::vector<PlannerRow> ReadPlannerCsv(const std::string& path) {
  const bridge::CsvTable t = bridge::ReadCsvTable(path);
  std::vector<size_t> col;
  for (const std::string& need : PlannerColumns()) col.push_back(t.Col(need));
  std::vector<PlannerRow> rows;
  for (const std::vector<std::string>& c : t.rows) {
    size_t k = 0;
    const auto num = [&] { return std::strtod(c[col[k++]].c_str(), nullptr); };
    const auto count = [&] {  // a count; anything else (never written) reads as 0
      const double v = num();
      return std::isfinite(v) && std::fabs(v) < 2e9 ? static_cast<int>(v) : 0;
    };
    PlannerRow r;
    PlanTiming& m = r.timing;
    r.time_s = num();  // in PlannerColumns() order
    for (int* n : {&m.neighbors, &m.candidates, &m.feasible, &m.collision_checked, &m.collision_free, &m.costed}) {
      *n = count();
    }
    for (double* ms : {&m.guide_ms, &m.prediction_ms, &m.sampling_ms, &m.collision_ms, &m.cost_ms, &m.total_ms}) {
      *ms = num();
    }
    r.behavior = c[col[k++]];
    r.target_speed_mps = num();
    r.target_steer_rad = num();
    r.horizon_used_s = num();
    r.emergency = num() != 0.0;
    rows.push_back(std::move(r));
  }
  return rows;
}

// ------------------------------------------------------ PlanOverlayWriter --

PlanOverlayWriter::PlanOverlayWriter(const std::string& path) { csv_.Open(path, CsvColumns("plan_overlay.csv")); }

namespace {

// "x y;x y;..." in centimetres.
std::string PointsCell(const std::vector<Vec2>& pts) {
  std::string cell;
  for (size_t i = 0; i < pts.size(); ++i) cell += fmt::format("{}{:.2f} {:.2f}", i == 0 ? "" : ";", pts[i].x(), pts[i].y());
  return cell;
}

}  // namespace

void PlanOverlayWriter::Write(const OverlayFrame& row) {
  csv_.Row({fmt::format("{:.3f}", row.time_s), row.behavior, PointsCell(row.guide), PointsCell(row.trajectory)});
}

namespace {

// ---------------------------------------------------------------- reading --

std::string ReadAll(const fs::path& p, const char* what) {
  std::ifstream f(p, std::ios::binary);
  if (!f) {
    throw RunDirError(fmt::format("{}: missing or unreadable ({})", p.string(), what));
  }
  std::ostringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

double AttrDouble(const tinyxml2::XMLElement* e, const char* name, const std::string& where) {
  const char* v = e->Attribute(name);
  if (v == nullptr) throw RunDirError(fmt::format("{}: <{}> without '{}'", where, e->Name(), name));
  char* end = nullptr;
  const double d = std::strtod(v, &end);
  if (end == v || *end != '\0' || !std::isfinite(d)) {
    throw RunDirError(fmt::format("{}: <{}> {}=\"{}\" is not a number", where, e->Name(), name, v));
  }
  return d;
}

std::string AttrString(const tinyxml2::XMLElement* e, const char* name) {
  const char* v = e->Attribute(name);
  return v == nullptr ? "" : v;
}

// The value of time="..." inside a start tag, NaN if absent.
double StartTagTime(const std::string& s, size_t begin, size_t end) {
  const size_t k = s.find("time=\"", begin);
  if (k == std::string::npos || k > end) return std::nan("");
  return std::strtod(s.c_str() + k + 6, nullptr);
}

FcdFrame ParseTimestep(const std::string& s, size_t begin, size_t end, const std::string& where) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(s.data() + begin, end - begin) != tinyxml2::XML_SUCCESS) {
    throw RunDirError(fmt::format("{}: malformed <timestep>: {}", where, doc.ErrorStr()));
  }
  const tinyxml2::XMLElement* ts = doc.RootElement();
  FcdFrame f;
  f.time_s = AttrDouble(ts, "time", where);
  for (const auto* e = ts->FirstChildElement(); e != nullptr; e = e->NextSiblingElement()) {
    const std::string name = e->Name();
    if (name != "vehicle" && name != "person") continue;  // containers are not replayed
    FcdActor a;
    a.id = AttrString(e, "id");
    if (a.id.empty()) throw RunDirError(fmt::format("{}: <{}> without id", where, name));
    a.kind = name == "vehicle" ? FcdKind::kVehicle : FcdKind::kPerson;
    a.x_m = AttrDouble(e, "x", where);
    a.y_m = AttrDouble(e, "y", where);
    a.angle_deg = AttrDouble(e, "angle", where);
    a.speed_mps = e->Attribute("speed") ? AttrDouble(e, "speed", where) : 0.0;
    a.type = AttrString(e, "type");
    a.lane = AttrString(e, "lane");
    a.edge = AttrString(e, "edge");
    f.actors.push_back(std::move(a));
  }
  return f;
}

// Lines before offset `pos` (1-based line of pos), counted incrementally.
struct LineCounter {
  const std::string& s;
  size_t at = 0;
  int line = 1;
  int LineOf(size_t pos) {
    line += static_cast<int>(std::count(s.begin() + static_cast<long>(at), s.begin() + static_cast<long>(pos), '\n'));
    at = pos;
    return line;
  }
};

// ------------------------------------------------------------ CSV helpers --

std::vector<Vec2> ParsePoints(const std::string& cell, const std::string& where) {
  std::vector<Vec2> pts;
  std::stringstream ss(cell);
  std::string item;
  while (std::getline(ss, item, ';')) {
    if (item.empty()) continue;
    std::istringstream is(item);
    double x = 0.0, y = 0.0;
    if (!(is >> x >> y) || !std::isfinite(x) || !std::isfinite(y)) {
      throw RunDirError(fmt::format("{}: bad point '{}' (expected \"x y\")", where, item));
    }
    pts.emplace_back(x, y);
  }
  return pts;
}

// Lines of a CSV file; a last line without '\n' is dropped with a warning.
std::vector<std::string> CsvLines(const fs::path& p, std::vector<std::string>* warnings) {
  const std::string all = ReadAll(p, "CSV");
  std::vector<std::string> lines;
  size_t start = 0;
  while (start < all.size()) {
    const size_t nl = all.find('\n', start);
    if (nl == std::string::npos) {
      if (warnings) warnings->push_back(fmt::format("{}: last line is incomplete (run killed while writing): ignored", p.string()));
      break;
    }
    lines.push_back(all.substr(start, nl - start));
    start = nl + 1;
  }
  return lines;
}

int Column(const std::vector<std::string>& header, const std::string& name) {
  for (size_t i = 0; i < header.size(); ++i) {
    if (header[i] == name) return static_cast<int>(i);
  }
  return -1;
}

// config.json is written by the runner; nested deeper than this it is not one.
constexpr int kMaxConfigDepth = 32;

// config.json through its one reader (bridge/run_config.h); every problem is
// a RunDirError naming the file.
bridge::RunConfig ReadConfig(const fs::path& p) {
  const std::string text = ReadAll(p, "run configuration, written when the run starts");
  const nlohmann::json::parser_callback_t depth_limit = [&p](int depth, nlohmann::json::parse_event_t,
                                                             nlohmann::json&) {
    if (depth > kMaxConfigDepth) {
      throw RunDirError(fmt::format("{}: values nested deeper than {} levels", p.string(), kMaxConfigDepth));
    }
    return true;
  };
  nlohmann::json cfg;
  try {
    cfg = nlohmann::json::parse(text, depth_limit);
  } catch (const nlohmann::json::exception& e) {
    throw RunDirError(fmt::format("{}: not valid JSON (truncated?): {}", p.string(), e.what()));
  }
  try {
    return bridge::RunConfigFromJson(cfg, p.string());
  } catch (const std::runtime_error& e) {
    throw RunDirError(e.what());
  }
}

std::string NetFileOf(const bridge::RunConfig& cfg, const fs::path& cfg_path) {
  std::string net = cfg.session.net_file;
  if (net.empty()) {
    const auto& a = cfg.sumo_args;
    for (size_t i = 0; i + 1 < a.size(); ++i) {
      if (a[i] == "-n" || a[i] == "--net-file") net = a[i + 1];
    }
  }
  if (net.empty()) {
    throw RunDirError(fmt::format("{}: no network (neither session.net_file nor -n in sumo_args)", cfg_path.string()));
  }
  std::error_code ec;
  if (!fs::is_regular_file(net, ec)) {
    throw RunDirError(fmt::format("{}: network '{}' does not exist", cfg_path.string(), net));
  }
  return fs::absolute(net).string();
}

// vTypes of the run's route files (length, width, vClass); unreadable files are warnings.
std::vector<RecordedVType> VTypesOf(const bridge::RunConfig& cfg, std::vector<std::string>* warnings) {
  std::vector<RecordedVType> out;
  for (const std::string& path : cfg.session.route_files) {
    tinyxml2::XMLDocument doc;
    std::error_code ec;
    if (!fs::is_regular_file(path, ec) || doc.LoadFile(path.c_str()) != tinyxml2::XML_SUCCESS ||
        doc.RootElement() == nullptr) {
      warnings->push_back(fmt::format("{}: cannot read vehicle types ({}): default shapes used", path,
                                      doc.Error() ? doc.ErrorStr() : "not a file"));
      continue;
    }
    for (const auto* e = doc.RootElement()->FirstChildElement("vType"); e; e = e->NextSiblingElement("vType")) {
      RecordedVType t;
      t.id = AttrString(e, "id");
      if (e->Attribute("vClass")) t.vclass = e->Attribute("vClass");
      t.length_m = e->DoubleAttribute("length", -1.0);
      t.width_m = e->DoubleAttribute("width", -1.0);
      out.push_back(t);
    }
  }
  return out;
}

void ReadEgoLog(const fs::path& p, RunRecording* rec) {
  if (!fs::exists(p)) {
    rec->warnings.push_back(fmt::format("{}: missing: behavior states are shown only from plan_overlay.csv", p.string()));
    return;
  }
  const auto lines = CsvLines(p, &rec->warnings);
  if (lines.empty()) return;
  const auto header = bridge::SplitCsvLine(lines[0]);
  const int t = Column(header, "time_s"), b = Column(header, "behavior");
  if (t < 0 || b < 0) {
    rec->warnings.push_back(fmt::format("{}: no time_s/behavior columns: ignored", p.string()));
    return;
  }
  for (size_t i = 1; i < lines.size(); ++i) {
    const auto f = bridge::SplitCsvLine(lines[i]);
    if (static_cast<int>(f.size()) <= std::max(t, b)) continue;
    rec->behaviors.emplace_back(std::strtod(f[static_cast<size_t>(t)].c_str(), nullptr), f[static_cast<size_t>(b)]);
  }
}

}  // namespace

// --------------------------------------------------------------- ReadFcd --

FcdData ReadFcd(const std::string& path, bool allow_truncated, double from_s, double to_s) {
  const std::string s = ReadAll(path, "SUMO FCD output");
  if (s.find_first_not_of(" \t\r\n") == std::string::npos) throw RunDirError(fmt::format("{}: empty file", path));
  const size_t root = s.find("<fcd-export");
  if (root == std::string::npos) throw RunDirError(fmt::format("{}: not an FCD file (no <fcd-export>)", path));
  FcdData out;
  LineCounter lines{s};
  size_t pos = root;
  double last_time = std::nan("");
  while (true) {
    const size_t b = s.find("<timestep", pos);
    const size_t close_root = s.find("</fcd-export>", pos);
    if (b == std::string::npos || (close_root != std::string::npos && close_root < b)) {
      if (close_root == std::string::npos) out.truncated = true;
      break;
    }
    const size_t tag_end = s.find('>', b);
    if (tag_end == std::string::npos) {
      out.truncated = true;
      break;
    }
    size_t e = tag_end + 1;
    if (s[tag_end - 1] != '/') {
      const size_t c = s.find("</timestep>", tag_end);
      if (c == std::string::npos) {
        out.truncated = true;
        break;
      }
      e = c + std::strlen("</timestep>");
    }
    const double t = StartTagTime(s, b, tag_end);
    if (std::isnan(t) || (t >= from_s - 1e-9 && t <= to_s + 1e-9)) {
      const std::string where = fmt::format("{}:{}", path, lines.LineOf(b));
      out.frames.push_back(ParseTimestep(s, b, e, where));
      last_time = out.frames.back().time_s;
    } else if (!std::isnan(t)) {
      last_time = t;
    }
    if (t > to_s + 1e-9) {
      pos = e;
      out.truncated = false;
      // Later steps are not needed; the rest of the file is not checked.
      return out;
    }
    pos = e;
  }
  if (out.truncated && !allow_truncated) {
    throw RunDirError(fmt::format(
        "{}: truncated (the run ended while SUMO was writing it; last complete step t={} s, line {}): "
        "use --allow-truncated to replay the complete steps",
        path, std::isnan(last_time) ? std::string("none") : fmt::format("{:.2f}", last_time), lines.LineOf(pos)));
  }
  return out;
}

// ------------------------------------------------------- ReadPlanOverlay --

std::vector<OverlayFrame> ReadPlanOverlay(const std::string& path, std::vector<std::string>* warnings) {
  const auto lines = CsvLines(path, warnings);
  if (lines.empty()) throw RunDirError(fmt::format("{}: empty file (no header)", path));
  const auto header = bridge::SplitCsvLine(lines[0]);
  const int t = Column(header, "time_s"), b = Column(header, "behavior"), g = Column(header, "guide_points"),
            tr = Column(header, "trajectory_points");
  if (t < 0 || b < 0 || g < 0 || tr < 0) {
    throw RunDirError(fmt::format("{}:1: header must have time_s,behavior,guide_points,trajectory_points", path));
  }
  std::vector<OverlayFrame> out;
  for (size_t i = 1; i < lines.size(); ++i) {
    if (lines[i].empty()) continue;
    const std::string where = fmt::format("{}:{}", path, i + 1);
    const auto f = bridge::SplitCsvLine(lines[i]);
    if (f.size() != header.size()) {
      throw RunDirError(fmt::format("{}: {} fields, the header has {}", where, f.size(), header.size()));
    }
    OverlayFrame o;
    char* end = nullptr;
    o.time_s = std::strtod(f[static_cast<size_t>(t)].c_str(), &end);
    if (end == f[static_cast<size_t>(t)].c_str()) throw RunDirError(fmt::format("{}: bad time_s", where));
    o.behavior = f[static_cast<size_t>(b)];
    o.guide = ParsePoints(f[static_cast<size_t>(g)], where);
    o.trajectory = ParsePoints(f[static_cast<size_t>(tr)], where);
    out.push_back(std::move(o));
  }
  return out;
}

// --------------------------------------------------------- ReadRunConfig --

bridge::RunConfig ReadRunConfig(const std::string& run_dir) { return ReadConfig(fs::path(run_dir) / "config.json"); }

// ------------------------------------------------------ LoadRunRecording --

RunRecording LoadRunRecording(const std::string& run_dir, const LoadOptions& options) {
  const fs::path dir(run_dir);
  if (!bridge::IsDirectoryPath(dir.string())) throw RunDirError(fmt::format("{}: no such run directory", run_dir));
  RunRecording rec;
  rec.run_dir = run_dir;
  const fs::path cfg_path = dir / "config.json";
  const bridge::RunConfig cfg = ReadConfig(cfg_path);
  rec.net_file = NetFileOf(cfg, cfg_path);
  rec.step_s = cfg.session.step_s;
  if (!(rec.step_s > 0.0)) throw RunDirError(fmt::format("{}: session.step_s must be positive", cfg_path.string()));
  if (cfg.ego) {
    rec.ego_id = cfg.ego->id;
    rec.ego_length_m = cfg.ego->vehicle.length_m;
    rec.ego_width_m = cfg.ego->vehicle.width_m;
  }
  rec.vtypes = VTypesOf(cfg, &rec.warnings);
  rec.fcd = ReadFcd((dir / "fcd.xml").string(), options.allow_truncated, options.from_s, options.to_s);
  if (rec.fcd.truncated) {
    rec.warnings.push_back(fmt::format("{}: truncated: replaying its {} complete steps",
                                       (dir / "fcd.xml").string(), rec.fcd.frames.size()));
  }
  if (rec.fcd.frames.empty()) {
    throw RunDirError(fmt::format("{}: no timestep in the requested time range", (dir / "fcd.xml").string()));
  }
  const fs::path overlay = dir / "plan_overlay.csv";
  if (fs::exists(overlay)) {
    rec.overlay = ReadPlanOverlay(overlay.string(), &rec.warnings);
  } else {
    rec.warnings.push_back(fmt::format(
        "{}: missing (SUMO-driver run or older run): replay without guiding arc and trajectory", overlay.string()));
  }
  ReadEgoLog(dir / "ego_log.csv", &rec);
  bool ego_seen = false;
  for (const auto& f : rec.fcd.frames) {
    for (const auto& a : f.actors) ego_seen = ego_seen || a.id == rec.ego_id;
  }
  if (!ego_seen) rec.warnings.push_back(fmt::format("ego '{}' does not appear in fcd.xml", rec.ego_id));
  return rec;
}

}  // namespace autonovi::experiments
