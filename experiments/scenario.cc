#include "experiments/scenario.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "bridge/run_output.h"

namespace autonovi::experiments {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// Where in which file a value sits, for error messages.
struct Ctx {
  std::string file;
  std::string path;    // JSON path, e.g. "events[2].trigger"
  std::string suffix;  // e.g. " (variant 'adjacent')"

  Ctx Key(const std::string& k) const { return {file, path.empty() ? k : path + "." + k, suffix}; }
  Ctx Index(size_t i) const { return {file, path + "[" + std::to_string(i) + "]", suffix}; }
  [[noreturn]] void Fail(const std::string& msg) const {
    throw ScenarioError(file + ": " + (path.empty() ? "(top level)" : path) + suffix + ": " + msg);
  }
};

std::string TypeName(const json& j) { return j.type_name(); }

void CheckKeys(const json& obj, const Ctx& c, const std::set<std::string>& allowed) {
  if (!obj.is_object()) c.Fail("expected an object, got " + TypeName(obj));
  for (const auto& item : obj.items()) {
    if (allowed.count(item.key()) == 0) {
      std::string valid;
      for (const auto& a : allowed) valid += (valid.empty() ? "" : ", ") + a;
      c.Fail("unknown key '" + item.key() + "' (valid: " + valid + ")");
    }
  }
}

const json& Require(const json& obj, const std::string& key, const Ctx& c) {
  if (!obj.contains(key)) c.Fail("missing required key '" + key + "'");
  return obj.at(key);
}

double Number(const json& j, const Ctx& c) {
  if (!j.is_number()) c.Fail("expected a number, got " + TypeName(j));
  const double v = j.get<double>();
  if (!std::isfinite(v)) c.Fail("expected a finite number");
  return v;
}

double NumberOr(const json& obj, const std::string& key, const Ctx& c, double def) {
  return obj.contains(key) ? Number(obj.at(key), c.Key(key)) : def;
}

double NumberIn(const json& obj, const std::string& key, const Ctx& c, double def, double lo,
                double hi) {
  const double v = NumberOr(obj, key, c, def);
  if (v < lo || v > hi) {
    std::ostringstream os;
    os << "value " << v << " out of range [" << lo << ", " << hi << "]";
    c.Key(key).Fail(os.str());
  }
  return v;
}

// A lane index: a whole number in [0, 32].
int LaneIndex(const json& obj, const Ctx& c) {
  const double v = NumberIn(obj, "lane", c, 0.0, 0.0, 32.0);
  if (v != std::floor(v)) c.Key("lane").Fail("expected a whole lane index");
  return static_cast<int>(v);
}

std::string String(const json& j, const Ctx& c) {
  if (!j.is_string()) c.Fail("expected a string, got " + TypeName(j));
  return j.get<std::string>();
}

std::string StringOr(const json& obj, const std::string& key, const Ctx& c, std::string def) {
  return obj.contains(key) ? String(obj.at(key), c.Key(key)) : def;
}

std::vector<std::string> StringList(const json& obj, const std::string& key, const Ctx& c) {
  std::vector<std::string> out;
  if (!obj.contains(key)) return out;
  const json& a = obj.at(key);
  if (!a.is_array()) c.Key(key).Fail("expected an array of strings, got " + TypeName(a));
  for (size_t i = 0; i < a.size(); ++i) out.push_back(String(a[i], c.Key(key).Index(i)));
  return out;
}

Vec2 Point(const json& j, const Ctx& c) {
  if (!j.is_array() || j.size() != 2) c.Fail("expected a point [x, y] in metres");
  return Vec2(Number(j[0], c.Index(0)), Number(j[1], c.Index(1)));
}

double DegToRad(double deg) { return deg * kPi / 180.0; }

// ---- paths -----------------------------------------------------------------

std::string ResolveFile(const std::string& rel, const std::string& data_dir,
                        const std::string& scenario_file, const Ctx& c) {
  const fs::path p(rel);
  if (p.is_absolute()) {
    if (!bridge::PathExists(p.string())) c.Fail("file not found: " + rel);
    return p.lexically_normal().string();
  }
  const fs::path in_data = fs::path(data_dir) / p;
  if (bridge::PathExists(in_data.string())) return in_data.lexically_normal().string();
  const fs::path in_dir = fs::path(scenario_file).parent_path() / p;
  if (bridge::PathExists(in_dir.string())) return in_dir.lexically_normal().string();
  c.Fail("file not found: " + rel + " (looked in " + data_dir + " and next to the scenario file)");
}

std::vector<std::string> ResolveList(const std::vector<std::string>& rels, const std::string& key,
                                     const std::string& data_dir, const std::string& file,
                                     const Ctx& c) {
  std::vector<std::string> out;
  for (size_t i = 0; i < rels.size(); ++i) {
    out.push_back(ResolveFile(rels[i], data_dir, file, c.Key(key).Index(i)));
  }
  return out;
}

// ---- events ----------------------------------------------------------------

EventTrigger ParseTrigger(const json& j, const Ctx& c) {
  CheckKeys(j, c, {"time_s", "ego_distance_m", "to", "not_before_s", "after", "delay_s"});
  EventTrigger t;
  t.not_before_s = NumberIn(j, "not_before_s", c, 0.0, 0.0, 1e6);
  const bool has_time = j.contains("time_s");
  const bool has_dist = j.contains("ego_distance_m");
  const bool has_after = j.contains("after");
  if (int(has_time) + int(has_dist) + int(has_after) != 1) {
    c.Fail("needs exactly one of 'time_s', 'ego_distance_m' or 'after'");
  }
  if (!has_after && j.contains("delay_s")) c.Key("delay_s").Fail("'delay_s' only goes with 'after'");
  if (has_after) {
    t.after_event = String(j.at("after"), c.Key("after"));
    if (t.after_event.empty()) c.Key("after").Fail("empty event id");
    t.delay_s = NumberIn(j, "delay_s", c, 0.0, 0.0, 1e6);
    if (j.contains("to")) c.Key("to").Fail("'to' only goes with 'ego_distance_m'");
    return t;
  }
  if (has_time) {
    t.time_s = NumberIn(j, "time_s", c, 0.0, 0.0, 1e6);
    if (j.contains("to")) c.Key("to").Fail("'to' only goes with 'ego_distance_m'");
    return t;
  }
  t.ego_distance_m = NumberIn(j, "ego_distance_m", c, 0.0, 0.0, 1e4);
  const json& to = Require(j, "to", c);
  if (to.is_string()) {
    t.to_actor = to.get<std::string>();
    if (t.to_actor.empty()) c.Key("to").Fail("empty actor id");
  } else {
    t.to_point = Point(to, c.Key("to"));
  }
  return t;
}

void ParseMove(const json& j, const Ctx& c, EventSpec& e) {
  if (j.contains("from")) e.move.from = Point(j.at("from"), c.Key("from"));
  e.move.to = Point(Require(j, "to", c), c.Key("to"));
  if (j.contains("heading_deg")) {
    e.move.heading_rad = DegToRad(Number(j.at("heading_deg"), c.Key("heading_deg")));
  }
  if (e.type == EventType::kMoveVehicle) {
    Require(j, "duration_s", c);
    e.move.duration_s = NumberIn(j, "duration_s", c, 1.0, 1e-3, 600.0);
  } else {
    e.move.speed_mps = NumberIn(j, "speed_mps", c, 1.4, 0.05, 10.0);
  }
}

void ParseInsert(const json& j, const Ctx& c, EventSpec& e) {
  InsertVehicleParams& p = e.insert;
  p.vtype = StringOr(j, "vtype", c, p.vtype);
  Require(j, "route", c);
  p.route = StringList(j, "route", c);
  if (p.route.empty()) c.Key("route").Fail("needs at least one edge");
  p.lane = LaneIndex(j, c);
  p.pos_m = NumberIn(j, "pos_m", c, 0.0, 0.0, 1e5);
  p.speed_mps = NumberIn(j, "speed_mps", c, 0.0, 0.0, 100.0);
  if (j.contains("hold")) {
    if (!j.at("hold").is_boolean()) c.Key("hold").Fail("expected true or false");
    p.hold = j.at("hold").get<bool>();
  }
}

std::set<std::string> EventKeys(EventType t) {
  std::set<std::string> keys = {"id", "type", "actor", "trigger", "description"};
  std::vector<std::string> extra;
  switch (t) {
    case EventType::kStopVehicle: extra = {"decel_mps2"}; break;
    case EventType::kSetSpeed: extra = {"speed_mps", "accel_mps2"}; break;
    case EventType::kInsertVehicle:
      extra = {"vtype", "route", "lane", "pos_m", "speed_mps", "hold"};
      break;
    case EventType::kMoveVehicle: extra = {"from", "to", "heading_deg", "duration_s"}; break;
    case EventType::kJaywalk: extra = {"from", "to", "heading_deg", "speed_mps"}; break;
  }
  keys.insert(extra.begin(), extra.end());
  return keys;
}

EventSpec ParseEvent(const json& j, size_t index, const Ctx& c) {
  if (!j.is_object()) c.Fail("expected an object, got " + TypeName(j));
  EventSpec e;
  try {
    e.type = ParseEventType(String(Require(j, "type", c), c.Key("type")));
  } catch (const std::invalid_argument& ex) {
    c.Key("type").Fail(ex.what());
  }
  CheckKeys(j, c, EventKeys(e.type));
  e.id = StringOr(j, "id", c, std::string(ToString(e.type)) + "#" + std::to_string(index));
  e.actor = String(Require(j, "actor", c), c.Key("actor"));
  if (e.actor.empty()) c.Key("actor").Fail("empty actor id");
  e.trigger = ParseTrigger(Require(j, "trigger", c), c.Key("trigger"));
  switch (e.type) {
    case EventType::kStopVehicle:
      e.stop.decel_mps2 = NumberIn(j, "decel_mps2", c, e.stop.decel_mps2, 0.1, 20.0);
      break;
    case EventType::kSetSpeed:
      Require(j, "speed_mps", c);
      e.set_speed.speed_mps = NumberIn(j, "speed_mps", c, 0.0, 0.0, 100.0);
      e.set_speed.accel_mps2 = NumberIn(j, "accel_mps2", c, 0.0, 0.0, 20.0);
      break;
    case EventType::kInsertVehicle: ParseInsert(j, c, e); break;
    case EventType::kMoveVehicle:
    case EventType::kJaywalk: ParseMove(j, c, e); break;
  }
  return e;
}

std::vector<EventSpec> ParseEvents(const json& doc, const Ctx& c) {
  std::vector<EventSpec> out;
  if (!doc.contains("events")) return out;
  const json& a = doc.at("events");
  const Ctx ce = c.Key("events");
  if (!a.is_array()) ce.Fail("expected an array, got " + TypeName(a));
  std::set<std::string> ids;
  for (size_t i = 0; i < a.size(); ++i) {
    out.push_back(ParseEvent(a[i], i, ce.Index(i)));
    if (!ids.insert(out.back().id).second) ce.Index(i).Fail("duplicate event id '" + out.back().id + "'");
  }
  for (size_t i = 0; i < out.size(); ++i) {
    const std::string& after = out[i].trigger.after_event;
    if (!after.empty() && (ids.count(after) == 0 || after == out[i].id)) {
      ce.Index(i).Key("trigger").Key("after").Fail("no other event has the id '" + after + "'");
    }
  }
  return out;
}

// ---- ego, goals, document ----------------------------------------------------

EgoStart ParseEgo(const json& j, const Ctx& c) {
  CheckKeys(j, c, {"edge", "lane", "pos_m", "speed_mps", "depart_s", "desired_speed_mps"});
  EgoStart e;
  e.edge = String(Require(j, "edge", c), c.Key("edge"));
  e.lane = LaneIndex(j, c);
  e.pos_m = NumberIn(j, "pos_m", c, 0.0, 0.0, 1e5);
  e.speed_mps = NumberIn(j, "speed_mps", c, 0.0, 0.0, 100.0);
  e.depart_s = NumberIn(j, "depart_s", c, 0.0, 0.0, 1e6);
  if (j.contains("desired_speed_mps")) {
    e.desired_speed_mps = NumberIn(j, "desired_speed_mps", c, 0.0, 0.1, 100.0);
  }
  return e;
}

std::vector<Goal> ParseGoals(const json& doc, const Ctx& c) {
  const json& a = Require(doc, "goals", c);
  const Ctx cg = c.Key("goals");
  if (!a.is_array() || a.empty()) cg.Fail("expected a non-empty array of goals");
  std::vector<Goal> out;
  for (size_t i = 0; i < a.size(); ++i) {
    const Ctx ci = cg.Index(i);
    CheckKeys(a[i], ci, {"edge", "point", "radius_m"});
    Goal g;
    g.edge = StringOr(a[i], "edge", ci, "");
    if (a[i].contains("point")) g.point = Point(a[i].at("point"), ci.Key("point"));
    if (g.edge.empty() == !g.point) ci.Fail("needs exactly one of 'edge' or 'point'");
    g.radius_m = NumberIn(a[i], "radius_m", ci, g.radius_m, 0.5, 100.0);
    out.push_back(g);
  }
  return out;
}

// "expect": the declared outcome (experiments/outcome.h).
Expectation ParseExpect(const json& doc, const Ctx& c) {
  Expectation e;
  if (!doc.contains("expect")) return e;
  const json& j = doc.at("expect");
  const Ctx ce = c.Key("expect");
  CheckKeys(j, ce,
            {"reach_goals", "max_collisions_at_fault", "max_collisions", "obey_signals", "obey_stop_signs",
             "must_depart"});
  auto flag = [&](const char* key, bool def) {
    if (!j.contains(key)) return def;
    if (!j.at(key).is_boolean()) ce.Key(key).Fail("expected true or false, got " + TypeName(j.at(key)));
    return j.at(key).get<bool>();
  };
  auto count = [&](const char* key, double def) {
    const double v = NumberIn(j, key, ce, def, 0.0, 1000.0);
    if (v != std::floor(v)) ce.Key(key).Fail("expected a whole number");
    return static_cast<int>(v);
  };
  e.reach_goals = flag("reach_goals", e.reach_goals);
  e.max_collisions_at_fault = count("max_collisions_at_fault", e.max_collisions_at_fault);
  if (j.contains("max_collisions")) e.max_collisions = count("max_collisions", 0);
  e.obey_signals = flag("obey_signals", e.obey_signals);
  e.obey_stop_signs = flag("obey_stop_signs", e.obey_stop_signs);
  e.must_depart = flag("must_depart", e.must_depart);
  return e;
}

const std::set<std::string> kTopKeys = {
    "name",        "description", "network",   "route_files", "additional_files", "sumo_options",
    "step_length_s", "end_time_s", "mu",       "ego",         "goals",            "events",
    "expect",      "variants"};

Scenario ParseDocument(const json& doc, const Ctx& c, const std::string& data_dir) {
  CheckKeys(doc, c, kTopKeys);
  Scenario s;
  s.source_file = c.file;
  s.name = String(Require(doc, "name", c), c.Key("name"));
  s.description = StringOr(doc, "description", c, "");
  s.network = ResolveFile(String(Require(doc, "network", c), c.Key("network")), data_dir, c.file,
                          c.Key("network"));
  s.route_files = ResolveList(StringList(doc, "route_files", c), "route_files", data_dir, c.file, c);
  s.additional_files =
      ResolveList(StringList(doc, "additional_files", c), "additional_files", data_dir, c.file, c);
  s.sumo_options = StringList(doc, "sumo_options", c);
  s.step_length_s = NumberIn(doc, "step_length_s", c, s.step_length_s, 0.001, 1.0);
  s.end_time_s = NumberIn(doc, "end_time_s", c, s.end_time_s, 1.0, 86400.0);
  s.mu = NumberIn(doc, "mu", c, s.mu, 0.05, 1.5);
  s.ego = ParseEgo(Require(doc, "ego", c), c.Key("ego"));
  s.goals = ParseGoals(doc, c);
  s.events = ParseEvents(doc, c);
  s.expect = ParseExpect(doc, c);
  return s;
}

// ---- variants ----------------------------------------------------------------

// Merge-patches variant events into base events by id; unknown ids append.
json MergeEvents(json base_events, const json& patch_events, const Ctx& c) {
  if (!patch_events.is_array()) c.Fail("expected an array, got " + TypeName(patch_events));
  if (!base_events.is_array()) base_events = json::array();
  for (size_t i = 0; i < patch_events.size(); ++i) {
    const json& pe = patch_events[i];
    if (!pe.is_object()) c.Index(i).Fail("expected an object, got " + TypeName(pe));
    bool merged = false;
    if (pe.contains("id")) {
      for (auto& be : base_events) {
        if (be.is_object() && be.contains("id") && be.at("id") == pe.at("id")) {
          be.merge_patch(pe);
          merged = true;
        }
      }
    }
    if (!merged) base_events.push_back(pe);
  }
  return base_events;
}

json ApplyVariant(const json& base, const json& variant, const Ctx& c) {
  json doc = base;
  for (const auto& item : variant.items()) {
    const std::string& k = item.key();
    if (k == "name" || k == "description") continue;
    if (k == "variants") c.Key(k).Fail("a variant cannot have variants");
    if (kTopKeys.count(k) == 0) c.Fail("unknown key '" + k + "'");
    if (k == "events") {
      doc["events"] = MergeEvents(doc.value("events", json::array()), item.value(), c.Key(k));
    } else {
      json patch = json::object();
      patch[k] = item.value();
      doc.merge_patch(patch);
    }
  }
  return doc;
}

// Deepest nesting of a scenario file: the deepest field (a trigger's "to"
// point inside an event of a variant) is 7 levels down. Deeper values would
// only be copied and compared recursively (a stack overflow at some depth).
constexpr int kMaxJsonDepth = 32;

json ReadJson(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw ScenarioError(file + ": cannot open scenario file");
  const json::parser_callback_t depth_limit = [&file](int depth, json::parse_event_t, json&) {
    if (depth > kMaxJsonDepth) {
      throw ScenarioError(file + ": values nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
    }
    return true;
  };
  try {
    return json::parse(in, depth_limit, true, /*ignore_comments=*/true);
  } catch (const json::exception& e) {  // parse_error, out_of_range (a number beyond double)
    throw ScenarioError(file + ": invalid JSON: " + e.what());
  }
}

std::vector<Scenario> ExpandDocument(const json& root, const std::string& file,
                                     const std::string& data_dir) {
  const Ctx top{file, "", ""};
  if (!root.is_object()) top.Fail("expected an object, got " + TypeName(root));
  json base = root;
  base.erase("variants");
  Scenario plain = ParseDocument(base, top, data_dir);
  const std::string stem = fs::path(file).stem().string();
  if (plain.name != stem) top.Key("name").Fail("'" + plain.name + "' differs from the file name '" + stem + "'");
  if (!root.contains("variants")) return {plain};
  const json& vs = root.at("variants");
  const Ctx cv = top.Key("variants");
  if (!vs.is_array() || vs.empty()) cv.Fail("expected a non-empty array of variants");
  std::vector<Scenario> out;
  std::set<std::string> names;
  for (size_t i = 0; i < vs.size(); ++i) {
    const Ctx ci = cv.Index(i);
    if (!vs[i].is_object()) ci.Fail("expected an object, got " + TypeName(vs[i]));
    const std::string vname = String(Require(vs[i], "name", ci), ci.Key("name"));
    if (vname.empty() || vname.find_first_of(":/ ") != std::string::npos) {
      ci.Key("name").Fail("variant names are non-empty without ':', '/' or spaces");
    }
    if (!names.insert(vname).second) ci.Key("name").Fail("duplicate variant '" + vname + "'");
    const json doc = ApplyVariant(base, vs[i], ci);
    Scenario s = ParseDocument(doc, Ctx{file, "", " (variant '" + vname + "')"}, data_dir);
    s.variant = vname;
    const std::string vdesc = StringOr(vs[i], "description", ci, "");
    if (!vdesc.empty()) s.description += (s.description.empty() ? "" : " ") + vdesc;
    out.push_back(std::move(s));
  }
  return out;
}

std::string JoinNames(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

std::vector<std::string> ShippedFiles(const std::string& data_dir) {
  std::vector<std::string> files;
  const fs::path dir = ScenarioDir(data_dir);
  if (!bridge::IsDirectoryPath(dir.string())) return files;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() == ".json") files.push_back(entry.path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

std::string Scenario::FullName() const { return variant.empty() ? name : name + ":" + variant; }
std::string Scenario::RunId() const { return variant.empty() ? name : name + "-" + variant; }

std::string ScenarioDir(const std::string& data_dir) {
  return (fs::path(data_dir) / "experiments" / "scenarios").string();
}

std::vector<Scenario> LoadScenarioVariants(const std::string& file, const std::string& data_dir) {
  return ExpandDocument(ReadJson(file), file, data_dir);
}

std::vector<std::string> ScenarioNames(const std::string& data_dir) {
  std::vector<std::string> names;
  for (const Scenario& s : LoadAllScenarios(data_dir)) names.push_back(s.FullName());
  return names;
}

std::vector<Scenario> LoadAllScenarios(const std::string& data_dir) {
  std::vector<Scenario> all;
  for (const auto& f : ShippedFiles(data_dir)) {
    for (Scenario& s : LoadScenarioVariants(f, data_dir)) all.push_back(std::move(s));
  }
  return all;
}

Scenario LoadScenario(const std::string& name_or_file, const std::string& data_dir) {
  std::string base = name_or_file;
  std::string variant;
  const size_t colon = name_or_file.rfind(':');
  if (colon != std::string::npos) {
    base = name_or_file.substr(0, colon);
    variant = name_or_file.substr(colon + 1);
  }
  const bool is_file = base.find('/') != std::string::npos ||
                       (base.size() > 5 && base.compare(base.size() - 5, 5, ".json") == 0);
  std::string file = base;
  if (!is_file) {
    file = (fs::path(ScenarioDir(data_dir)) / (base + ".json")).string();
    if (base.empty() || !bridge::PathExists(file)) {
      throw ScenarioError("unknown scenario '" + name_or_file +
                          "' (valid: " + JoinNames(ScenarioNames(data_dir)) + ")");
    }
  } else if (!bridge::PathExists(file)) {
    throw ScenarioError(file + ": scenario file not found");
  }
  std::vector<Scenario> variants = LoadScenarioVariants(file, data_dir);
  if (variant.empty()) return variants.front();
  std::vector<std::string> valid;
  for (Scenario& s : variants) {
    if (s.variant == variant) return std::move(s);
    valid.push_back(s.FullName());
  }
  throw ScenarioError(file + ": unknown variant '" + variant + "' (valid: " + JoinNames(valid) + ")");
}

}  // namespace autonovi::experiments
