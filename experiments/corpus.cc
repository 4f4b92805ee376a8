#include "experiments/corpus.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

#include "bridge/run_output.h"
#include "bridge/net_reader.h"
#include "controller/route.h"
#include "dynamics/vehicle_params.h"
#include "experiments/cli_registry.h"
#include "experiments/process_pool.h"

namespace autonovi::experiments {

namespace fs = std::filesystem;
using nlohmann::json;

const std::vector<uint64_t>& HeldOutCorpusSeeds() {
  static const std::vector<uint64_t> seeds = {7340017, 9001113, 31415927};
  return seeds;
}

std::string CorpusCase::SumocfgPath() const { return (fs::path(dir) / sumocfg).string(); }

// ------------------------------------------------------------ case.json ---

namespace {

template <typename T>
T Required(const json& j, const char* key, const std::string& file) {
  if (!j.contains(key)) throw UserError(fmt::format("{}: missing \"{}\"", file, key));
  try {
    return j.at(key).get<T>();
  } catch (const json::exception&) {
    throw UserError(fmt::format("{}: \"{}\" has the wrong type ({})", file, key, j.at(key).dump()));
  }
}

}  // namespace

CorpusCase ParseCaseJson(const json& j, const std::string& case_dir, const std::string& file) {
  if (!j.is_object()) throw UserError(fmt::format("{}: not a JSON object", file));
  CorpusCase c;
  c.dir = case_dir;
  c.name = j.value("name", fs::path(case_dir).filename().string());
  c.sumocfg = Required<std::string>(j, "sumocfg", file);
  c.from = Required<std::string>(j, "from", file);
  c.to = Required<std::string>(j, "to", file);
  c.depart_s = Required<double>(j, "depart", file);
  c.end_s = Required<double>(j, "end", file);
  c.vehicle = Required<std::string>(j, "vehicle", file);
  c.seed = Required<int>(j, "seed", file);
  c.route_length_m = j.value("route_length_m", 0.0);
  if (j.contains("generator")) c.generator = j.at("generator");
  if (c.from.empty() || c.to.empty()) throw UserError(fmt::format("{}: empty \"from\" or \"to\" edge", file));
  if (!std::isfinite(c.depart_s) || c.depart_s < 0.0) {
    throw UserError(fmt::format("{}: \"depart\" must be a finite time >= 0 (got {})", file, c.depart_s));
  }
  if (!std::isfinite(c.end_s) || c.end_s <= c.depart_s) {
    throw UserError(fmt::format("{}: \"end\" ({}) must be after \"depart\" ({})", file, c.end_s, c.depart_s));
  }
  try {
    dynamics::VehicleByName(c.vehicle);
  } catch (const std::exception& e) {
    throw UserError(fmt::format("{}: \"vehicle\": {}", file, e.what()));
  }
  if (!bridge::PathExists(c.SumocfgPath())) {
    throw UserError(fmt::format("{}: configuration '{}' does not exist", file, c.SumocfgPath()));
  }
  return c;
}

CorpusCase ReadCaseJson(const std::string& case_dir) {
  const std::string file = (fs::path(case_dir) / "case.json").string();
  std::ifstream f(file);
  if (!f) throw UserError(fmt::format("{}: cannot open", file));
  json j;
  try {
    j = json::parse(f);
  } catch (const json::parse_error& e) {
    throw UserError(fmt::format("{}: malformed JSON: {}", file, e.what()));
  }
  return ParseCaseJson(j, case_dir, file);
}

json CaseToJson(const CorpusCase& c) {
  json j;
  j["name"] = c.name;
  j["sumocfg"] = c.sumocfg;
  j["from"] = c.from;
  j["to"] = c.to;
  j["depart"] = c.depart_s;
  j["end"] = c.end_s;
  j["vehicle"] = c.vehicle;
  j["seed"] = c.seed;
  j["route_length_m"] = std::round(c.route_length_m * 10.0) / 10.0;
  j["generator"] = c.generator;
  return j;
}

std::vector<CorpusCase> LoadCorpus(const std::string& corpus_dir) {
  if (!bridge::IsDirectoryPath(corpus_dir)) throw UserError(fmt::format("{}: no such corpus directory", corpus_dir));
  std::vector<std::string> dirs;
  for (const auto& e : fs::directory_iterator(corpus_dir)) {
    if (e.is_directory() && fs::exists(e.path() / "case.json")) dirs.push_back(e.path().string());
  }
  std::sort(dirs.begin(), dirs.end());
  std::vector<CorpusCase> cases;
  for (const auto& d : dirs) cases.push_back(ReadCaseJson(d));
  if (cases.empty()) {
    throw UserError(fmt::format("{}: no case (a sub-directory with case.json); run `autonovi corpus generate`",
                                corpus_dir));
  }
  return cases;
}

// ----------------------------------------------------------- generation ---

uint64_t CaseSeed(uint64_t corpus_seed, int index, int attempt) {
  // SplitMix64 (Steele et al. 2014) over the three numbers: close inputs give
  // unrelated streams.
  uint64_t z = corpus_seed + 0x9E3779B97F4A7C15ull * (static_cast<uint64_t>(index) * 1000003ull +
                                                      static_cast<uint64_t>(attempt) + 1ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

std::string StripLeadingXmlComments(const std::string& xml) {
  size_t pos = 0;
  if (xml.compare(0, 5, "<?xml") == 0) {
    pos = xml.find("?>");
    if (pos == std::string::npos) return xml;
    pos += 2;
  }
  std::string out = xml.substr(0, pos);
  size_t i = pos;
  while (true) {
    size_t j = i;
    while (j < xml.size() && std::isspace(static_cast<unsigned char>(xml[j]))) ++j;
    if (xml.compare(j, 4, "<!--") != 0) break;
    const size_t end = xml.find("-->", j);
    if (end == std::string::npos) break;
    i = end + 3;
  }
  if (i == pos) return xml;
  out += "\n";
  size_t j = i;
  while (j < xml.size() && std::isspace(static_cast<unsigned char>(xml[j]))) ++j;
  out += xml.substr(j);
  return out;
}

namespace {

// A tool failed or the network is unusable: the case is retried with the next
// sub-seed.
class CaseFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

std::string FindExecutable(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::stringstream ss(path != nullptr ? path : "/usr/bin:/bin");
  std::string dir;
  while (std::getline(ss, dir, ':')) {
    const fs::path p = fs::path(dir.empty() ? "." : dir) / name;
    if (::access(p.c_str(), X_OK) == 0) return p.string();
  }
  throw UserError(fmt::format("corpus generate: '{}' not found on PATH (Debian package sumo)", name));
}

std::string SumoHome() {
  const char* h = std::getenv("SUMO_HOME");
  return h != nullptr && *h != '\0' ? h : "/usr/share/sumo";
}

std::string Slurp(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

std::string LastLines(const fs::path& log, int n) {
  std::vector<std::string> lines;
  std::stringstream ss(Slurp(log));
  std::string l;
  while (std::getline(ss, l)) {
    if (!l.empty()) lines.push_back(l);
  }
  std::string out;
  for (size_t i = lines.size() > static_cast<size_t>(n) ? lines.size() - static_cast<size_t>(n) : 0;
       i < lines.size(); ++i) {
    out += (out.empty() ? "" : " | ") + lines[i];
  }
  return out;
}

// Everything one case draws and the tools it ran.
struct CaseBuild {
  fs::path dir;  // where the files are written
  std::mt19937_64 rng;
  json gen = json::object();
  json commands = json::array();

  int Int(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); }
  double Real(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }
  bool Chance(double p) { return std::bernoulli_distribution(p)(rng); }
  template <typename T>
  T Pick(const std::vector<T>& v) {
    return v[static_cast<size_t>(Int(0, static_cast<int>(v.size()) - 1))];
  }
  // Seeds handed to the tools (they take 31-bit integers).
  int ToolSeed() { return Int(1, 2147483646); }

  void Run(const std::string& tool, std::vector<std::string> argv) {
    fs::create_directories(dir / "generate");
    const fs::path log = dir / "generate" / (tool + ".log");
    // Recorded relative to the case directory (the files are moved there).
    std::vector<std::string> shown;
    const std::string prefix = dir.string() + "/";
    for (const auto& a : argv) {
      std::string s = a;
      for (size_t p = s.find(prefix); p != std::string::npos; p = s.find(prefix)) s.erase(p, prefix.size());
      shown.push_back(s);
    }
    shown[0] = fs::path(shown[0]).filename().string();
    commands.push_back(shown);
    const auto r = RunChildren({{argv, log.string()}}, 1, nullptr);
    if (r[0].exit_code != 0) {
      throw CaseFailure(fmt::format("{} failed (exit {}, signal {}): {}", tool, r[0].exit_code, r[0].signal,
                                    LastLines(log, 3)));
    }
  }
};

void StripFile(const fs::path& p) {
  const std::string s = Slurp(p);
  const std::string t = StripLeadingXmlComments(s);
  if (t != s) std::ofstream(p, std::ios::trunc) << t;
}

double KmhToMps(double kmh) { return kmh / 3.6; }

std::string Num(double v) { return fmt::format("{:.2f}", v); }

// Drawn road parameters shared by the kinds.
struct RoadDraw {
  int lanes = 1;
  double speed_kmh = 50.0;
  std::string junction = "priority";
  bool tls_guess = false;
  bool sidewalks = false;
  bool bikelanes = false;
};

RoadDraw DrawRoad(CaseBuild& b, int max_lanes, std::vector<int> speeds_kmh) {
  RoadDraw d;
  d.lanes = b.Int(1, max_lanes);
  d.speed_kmh = b.Pick(speeds_kmh);
  // Yield-to-the-right and all-way stops exist on slow streets only: above
  // 60 km/h roads get lights or a priority road.
  const std::vector<std::string> slow = {"traffic_light", "priority", "right_before_left", "allway_stop"};
  const std::vector<std::string> fast = {"traffic_light", "priority"};
  d.junction = b.Pick(d.speed_kmh <= 60.0 ? slow : fast);
  d.tls_guess = d.junction == "priority" && b.Chance(0.5);
  d.sidewalks = b.Chance(0.7);
  d.bikelanes = b.Chance(0.35);
  b.gen["lanes"] = d.lanes;
  b.gen["speed_kmh"] = d.speed_kmh;
  b.gen["junction_type"] = d.junction;
  b.gen["tls_guess"] = d.tls_guess;
  b.gen["sidewalks_guess"] = d.sidewalks;
  b.gen["bikelanes_guess"] = d.bikelanes;
  return d;
}

// Options common to netgenerate and netconvert.
void AddGuessOptions(const RoadDraw& d, std::vector<std::string>& a) {
  if (d.tls_guess) a.push_back("--tls.guess");
  if (d.sidewalks) a.insert(a.end(), {"--sidewalks.guess", "--crossings.guess"});
  if (d.bikelanes) a.push_back("--bikelanes.guess");
}

void BuildNetgenerate(CaseBuild& b, const std::string& kind) {
  // Town speeds twice as likely as the others: SUMO guesses sidewalks (and so
  // pedestrians) only up to 50 km/h, and most of a town network is that slow.
  const RoadDraw d = DrawRoad(b, 3, {30, 30, 40, 40, 50, 50, 60, 70, 80, 90, 100, 120});
  std::vector<std::string> a = {FindExecutable("netgenerate")};
  if (kind == "grid") {
    const int nx = b.Int(3, 5), ny = b.Int(3, 5);
    const int lx = 10 * b.Int(10, 25), ly = 10 * b.Int(10, 25);
    b.gen["grid"] = {{"x_number", nx}, {"y_number", ny}, {"x_length_m", lx}, {"y_length_m", ly}};
    a.insert(a.end(), {"--grid", "--grid.x-number", std::to_string(nx), "--grid.y-number", std::to_string(ny),
                       "--grid.x-length", std::to_string(lx), "--grid.y-length", std::to_string(ly)});
  } else if (kind == "spider") {
    const int arms = b.Int(4, 7), circles = b.Int(2, 4), radius = 10 * b.Int(8, 15);
    const bool omit = b.Chance(0.3);
    b.gen["spider"] = {{"arms", arms}, {"circles", circles}, {"space_radius_m", radius}, {"omit_center", omit}};
    a.insert(a.end(), {"--spider", "--spider.arm-number", std::to_string(arms), "--spider.circle-number",
                       std::to_string(circles), "--spider.space-radius", std::to_string(radius)});
    if (omit) a.push_back("--spider.omit-center");
  } else {
    // About as many junctions as the grids and spiders: the demand scales
    // with the road length, and a run's cost with the traffic on it.
    const int iterations = b.Int(15, 30);
    b.gen["rand"] = {{"iterations", iterations}, {"min_distance_m", 100}, {"max_distance_m", 250}};
    a.insert(a.end(), {"--rand", "--rand.iterations", std::to_string(iterations), "--rand.min-distance", "100",
                       "--rand.max-distance", "250"});
  }
  a.insert(a.end(), {"--default.lanenumber", std::to_string(d.lanes), "--default.speed", Num(KmhToMps(d.speed_kmh)),
                     "--default-junction-type", d.junction});
  AddGuessOptions(d, a);
  a.insert(a.end(), {"--seed", std::to_string(b.ToolSeed()), "--output-file", (b.dir / "net.net.xml").string()});
  b.Run("netgenerate", a);
}

// Plain XML: nodes, edges and (optional) connections -> netconvert.
struct PlainNet {
  std::string nodes, edges, connections;
  void Node(const std::string& id, double x, double y, const std::string& type = "") {
    nodes += fmt::format("  <node id=\"{}\" x=\"{:.2f}\" y=\"{:.2f}\"{}/>\n", id, x, y,
                         type.empty() ? "" : fmt::format(" type=\"{}\"", type));
  }
  void Edge(const std::string& id, const std::string& from, const std::string& to, int lanes, double speed_mps,
            int priority, const std::string& extra = "") {
    edges += fmt::format("  <edge id=\"{}\" from=\"{}\" to=\"{}\" numLanes=\"{}\" speed=\"{:.2f}\" priority=\"{}\"{}/>\n",
                         id, from, to, lanes, speed_mps, priority, extra);
  }
  void Connection(const std::string& from, int from_lane, const std::string& to, int to_lane) {
    connections += fmt::format("  <connection from=\"{}\" to=\"{}\" fromLane=\"{}\" toLane=\"{}\"/>\n", from, to,
                               from_lane, to_lane);
  }
};

void BuildPlain(CaseBuild& b, const PlainNet& p, const RoadDraw& d, const std::vector<std::string>& extra) {
  std::ofstream(b.dir / "plain.nod.xml") << "<nodes>\n" << p.nodes << "</nodes>\n";
  std::ofstream(b.dir / "plain.edg.xml") << "<edges>\n" << p.edges << "</edges>\n";
  std::vector<std::string> a = {FindExecutable("netconvert"), "--node-files", (b.dir / "plain.nod.xml").string(),
                                "--edge-files", (b.dir / "plain.edg.xml").string()};
  if (!p.connections.empty()) {
    std::ofstream(b.dir / "plain.con.xml") << "<connections>\n" << p.connections << "</connections>\n";
    a.insert(a.end(), {"--connection-files", (b.dir / "plain.con.xml").string()});
  }
  AddGuessOptions(d, a);
  a.insert(a.end(), extra.begin(), extra.end());
  a.insert(a.end(), {"--seed", std::to_string(b.ToolSeed()), "--output-file", (b.dir / "net.net.xml").string()});
  b.Run("netconvert", a);
}

constexpr double kLaneWidthM = 3.2;  // SUMO's default lane width
// Motorway pieces: no pedestrians or cyclists (as on a real motorway).
const char* kMotorway = " disallow=\"pedestrian bicycle\"";

// Main road with an on-ramp joining it from the right. The ramp ends in an
// acceleration lane (the rightmost lane of "acc", which has no successor:
// whoever uses it must merge left before its end), then the road narrows
// back to its lane count.
void BuildOnRamp(CaseBuild& b) {
  RoadDraw d = DrawRoad(b, 3, {80, 90, 100, 110, 120});
  d.junction = "priority";
  d.tls_guess = d.sidewalks = d.bikelanes = false;
  const double ramp_kmh = b.Pick<double>({50, 60, 70});
  const double up = 10 * b.Int(30, 50), acc = 10 * b.Int(15, 25), down = 10 * b.Int(30, 50),
               ramp = 10 * b.Int(20, 30);
  b.gen["onramp"] = {{"ramp_speed_kmh", ramp_kmh}, {"up_m", up}, {"acceleration_lane_m", acc}, {"down_m", down},
                     {"ramp_m", ramp}};
  b.gen["junction_type"] = "priority";
  const int n = d.lanes;
  const double v = KmhToMps(d.speed_kmh), vr = KmhToMps(ramp_kmh);
  PlainNet p;
  p.Node("u", 0, 0);
  p.Node("m", up, 0);
  p.Node("a", up + acc, 0);
  p.Node("d", up + acc + down, 0);
  // The ramp comes in at about 9 degrees and runs alongside for its last 100 m,
  // ending next to the main road's rightmost lane.
  const double side = -n * kLaneWidthM;
  const double ramp_far = ramp - 100.0;
  p.Node("r", up - ramp, side - 0.16 * ramp_far);
  p.Edge("up", "u", "m", n, v, 3, kMotorway);
  p.Edge("acc", "m", "a", n + 1, v, 3, kMotorway);
  p.Edge("down", "a", "d", n, v, 3, kMotorway);
  p.Edge("ramp", "r", "m", 1, vr, 1,
         fmt::format("{} shape=\"{:.2f},{:.2f} {:.2f},{:.2f} {:.2f},{:.2f}\"", kMotorway, up - ramp,
                     side - 0.16 * ramp_far, up - 100.0, side, up, side));
  for (int i = 0; i < n; ++i) p.Connection("up", i, "acc", i + 1);
  p.Connection("ramp", 0, "acc", 0);
  for (int j = 1; j <= n; ++j) p.Connection("acc", j, "down", j - 1);
  BuildPlain(b, p, d, {"--no-turnarounds"});
}

// Main road with an off-ramp leaving to the right after a deceleration lane.
void BuildOffRamp(CaseBuild& b) {
  RoadDraw d = DrawRoad(b, 3, {80, 90, 100, 110, 120});
  d.junction = "priority";
  d.tls_guess = d.sidewalks = d.bikelanes = false;
  const double ramp_kmh = b.Pick<double>({50, 60, 70});
  const double up = 10 * b.Int(30, 50), dec = 10 * b.Int(15, 25), down = 10 * b.Int(30, 50),
               ramp = 10 * b.Int(20, 30);
  b.gen["offramp"] = {{"ramp_speed_kmh", ramp_kmh}, {"up_m", up}, {"deceleration_lane_m", dec},
                      {"down_m", down}, {"ramp_m", ramp}};
  b.gen["junction_type"] = "priority";
  const int n = d.lanes;
  const double v = KmhToMps(d.speed_kmh), vr = KmhToMps(ramp_kmh);
  PlainNet p;
  const double x_div = up + dec;
  p.Node("u", 0, 0);
  p.Node("m", up, 0);
  p.Node("s", x_div, 0);
  p.Node("d", x_div + down, 0);
  const double side = -n * kLaneWidthM;
  const double ramp_far = ramp - 100.0;
  p.Node("x", x_div + ramp, side - 0.16 * ramp_far);
  p.Edge("up", "u", "m", n, v, 3, kMotorway);
  p.Edge("dec", "m", "s", n + 1, v, 3, kMotorway);
  p.Edge("down", "s", "d", n, v, 3, kMotorway);
  p.Edge("exit", "s", "x", 1, vr, 1,
         fmt::format("{} shape=\"{:.2f},{:.2f} {:.2f},{:.2f} {:.2f},{:.2f}\"", kMotorway, x_div, side,
                     x_div + 100.0, side, x_div + ramp, side - 0.16 * ramp_far));
  // The deceleration lane opens to the right of the rightmost lane.
  p.Connection("up", 0, "dec", 0);
  for (int i = 0; i < n; ++i) p.Connection("up", i, "dec", i + 1);
  p.Connection("dec", 0, "exit", 0);
  for (int j = 1; j <= n; ++j) p.Connection("dec", j, "down", j - 1);
  BuildPlain(b, p, d, {"--no-turnarounds"});
}

// A one-way ring (counter-clockwise, right-hand traffic) with four two-way
// arms; netconvert recognizes it as a roundabout (entering traffic yields).
void BuildRoundabout(CaseBuild& b) {
  RoadDraw d = DrawRoad(b, 2, {30, 40, 50, 60, 70});
  d.junction = "priority";
  d.tls_guess = false;
  const double radius = 5 * b.Int(5, 9);  // 25-45 m
  // Ring speed: comfortable lateral acceleration v^2 / r <= 2 m/s^2.
  const double ring_v = std::min(KmhToMps(d.speed_kmh), std::sqrt(2.0 * radius));
  const int ring_lanes = b.Int(1, 2);
  std::vector<double> arm_m(4);
  for (double& m : arm_m) m = 10 * b.Int(20, 35);
  b.gen["roundabout"] = {{"radius_m", radius}, {"ring_lanes", ring_lanes}, {"ring_speed_mps", ring_v},
                         {"arm_m", arm_m}};
  b.gen["junction_type"] = "priority";
  PlainNet p;
  const double kPi = 3.14159265358979323846;
  for (int k = 0; k < 4; ++k) {
    const double th = k * kPi / 2.0;
    p.Node(fmt::format("n{}", k), radius * std::cos(th), radius * std::sin(th), "priority");
    p.Node(fmt::format("o{}", k), (radius + arm_m[static_cast<size_t>(k)]) * std::cos(th),
           (radius + arm_m[static_cast<size_t>(k)]) * std::sin(th));
  }
  const double v = KmhToMps(d.speed_kmh);
  for (int k = 0; k < 4; ++k) {
    const int k1 = (k + 1) % 4;
    std::string shape;
    for (int s = 0; s <= 8; ++s) {
      const double th = (k + s / 8.0) * kPi / 2.0;
      shape += fmt::format("{}{:.2f},{:.2f}", s == 0 ? "" : " ", radius * std::cos(th), radius * std::sin(th));
    }
    p.Edge(fmt::format("ring{}", k), fmt::format("n{}", k), fmt::format("n{}", k1), ring_lanes, ring_v, 3,
           fmt::format(" shape=\"{}\"", shape));
    p.Edge(fmt::format("in{}", k), fmt::format("o{}", k), fmt::format("n{}", k), d.lanes, v, 1);
    p.Edge(fmt::format("out{}", k), fmt::format("n{}", k), fmt::format("o{}", k), d.lanes, v, 1);
  }
  BuildPlain(b, p, d, {"--no-turnarounds", "--roundabouts.guess"});
}

// Demand densities: vehicles inserted per hour and km of road (randomTrips'
// --insertion-density). With trips of about a minute this keeps roughly
// 2, 5 and 10 cars per km of road on the network.
struct DensityLevel {
  const char* name;
  double cars, bikes, pedestrians;
};
const DensityLevel kDensities[] = {
    {"low", 100, 10, 30},
    {"medium", 250, 25, 80},
    {"high", 500, 50, 150},
};

struct NetFacts {
  bool sidewalks = false;  // a normal lane for pedestrians only
  bool bicycles = false;   // a normal lane allowing bicycles
};

NetFacts Facts(const RoadMap& map) {
  NetFacts f;
  for (const Lane& l : map.lanes()) {
    if (l.internal || map.edge(l.edge).function != EdgeFunction::kNormal) continue;
    if (l.allow.size() == 1 && l.allow[0] == "pedestrian") f.sidewalks = true;
    if (l.Allows("bicycle")) f.bicycles = true;
  }
  return f;
}

void RandomTrips(CaseBuild& b, const std::string& what, double density, double end_s, const fs::path& out) {
  std::vector<std::string> a = {fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : FindExecutable("python3"),
                                SumoHome() + "/tools/randomTrips.py", "--net-file",
                                (b.dir / "net.net.xml").string(), "--seed", std::to_string(b.ToolSeed()),
                                "--begin", "0", "--end", fmt::format("{:.0f}", end_s), "--insertion-density",
                                fmt::format("{:g}", density), "--validate", "--route-file", out.string(),
                                "--output-trip-file", (b.dir / "generate" / (what + ".trips.xml")).string()};
  if (what == "cars") {
    a.insert(a.end(), {"--prefix", "car", "--vehicle-class", "passenger", "--vclass", "passenger",
                       "--fringe-factor", "5", "--trip-attributes", "departLane=\"best\" departSpeed=\"max\""});
  } else if (what == "bikes") {
    a.insert(a.end(), {"--prefix", "bike", "--vehicle-class", "bicycle", "--vclass", "bicycle",
                       "--trip-attributes", "departLane=\"best\""});
  } else {
    a.insert(a.end(), {"--prefix", "ped", "--pedestrians"});
  }
  b.Run("randomTrips-" + what, a);
  StripFile(b.dir / "generate" / (what + ".trips.xml"));
  if (!fs::exists(out)) throw CaseFailure(fmt::format("randomTrips wrote no {}", out.filename().string()));
  StripFile(out);
}

struct EgoRoute {
  std::string from, to;
  double length_m = 0.0, free_flow_s = 0.0;
};

// Start and goal edges for a passenger car: normal edges whose lanes allow
// passenger, at least kMinStartEdgeM long, with a route of kMinEgoRouteM to
// kMaxEgoRouteM between them.
constexpr double kMinStartEdgeM = 20.0;  // the longest ego (5 m) plus SUMO's insertion gap, with margin
constexpr double kMaxEgoRouteM = 1500.0; // keeps a run to a few simulated minutes

// `from_ids` / `to_ids`: when not empty, the start / goal is one of these
// edges (the ramp kinds route the ego through the merge or the diverge).
std::optional<EgoRoute> PickEgoRoute(CaseBuild& b, const RoadMap& map, const std::vector<std::string>& from_ids,
                                     const std::vector<std::string>& to_ids) {
  const auto listed = [](const std::vector<std::string>& ids, const std::string& id) {
    return ids.empty() || std::find(ids.begin(), ids.end(), id) != ids.end();
  };
  std::vector<std::pair<EdgeId, LaneId>> starts, goals;
  for (EdgeId e = 0; e < static_cast<EdgeId>(map.edges().size()); ++e) {
    const Edge& edge = map.edge(e);
    if (edge.function != EdgeFunction::kNormal) continue;
    for (LaneId l : edge.lanes) {
      if (map.lane(l).Allows("passenger") && map.lane_length(l) >= kMinStartEdgeM) {
        if (listed(from_ids, edge.id)) starts.emplace_back(e, l);
        if (listed(to_ids, edge.id)) goals.emplace_back(e, l);
        break;
      }
    }
  }
  if (starts.empty() || goals.empty()) return std::nullopt;
  const Router router(map);
  for (int tries = 0; tries < 400; ++tries) {
    const auto& from = starts[static_cast<size_t>(b.Int(0, static_cast<int>(starts.size()) - 1))];
    const auto& to = goals[static_cast<size_t>(b.Int(0, static_cast<int>(goals.size()) - 1))];
    if (from.first == to.first) continue;
    LanePosition start;
    start.lane = from.second;
    start.s_m = 0.0;
    const auto plan = router.Plan(start, RouteGoal::AtEdge(to.first));
    if (!plan || plan->length_m < kMinEgoRouteM || plan->length_m > kMaxEgoRouteM) continue;
    EgoRoute r;
    r.from = map.edge(from.first).id;
    r.to = map.edge(to.first).id;
    r.length_m = plan->length_m;
    r.free_flow_s = plan->travel_time_s;
    return r;
  }
  return std::nullopt;
}

const char* const kKinds[] = {"grid", "onramp", "spider", "roundabout", "rand", "offramp", "grid", "rand"};

CorpusCase BuildCase(const fs::path& dir, const std::string& name, const std::string& kind, int index,
                     uint64_t corpus_seed, int attempt) {
  CaseBuild b;
  b.dir = dir;
  const uint64_t sub_seed = CaseSeed(corpus_seed, index, attempt);
  b.rng.seed(sub_seed);
  b.gen["kind"] = kind;
  b.gen["corpus_seed"] = corpus_seed;
  b.gen["index"] = index;
  b.gen["attempt"] = attempt;
  b.gen["sub_seed"] = sub_seed;
  fs::create_directories(dir / "generate");
  if (kind == "grid" || kind == "spider" || kind == "rand") {
    BuildNetgenerate(b, kind);
  } else if (kind == "onramp") {
    BuildOnRamp(b);
  } else if (kind == "offramp") {
    BuildOffRamp(b);
  } else {
    BuildRoundabout(b);
  }
  StripFile(dir / "net.net.xml");
  RoadMap map;
  try {
    map = bridge::ReadNet((dir / "net.net.xml").string());
  } catch (const std::exception& e) {
    throw CaseFailure(fmt::format("network not readable: {}", e.what()));
  }
  std::vector<std::string> from_ids, to_ids;
  if (kind == "onramp") {
    from_ids = {"up", "ramp"};
    to_ids = {"down"};
  } else if (kind == "offramp") {
    from_ids = {"up"};
    to_ids = {"down", "exit"};
  }
  const auto ego = PickEgoRoute(b, map, from_ids, to_ids);
  if (!ego) {
    throw CaseFailure(fmt::format("no passenger route of {:.0f}-{:.0f} m in the network", kMinEgoRouteM,
                                  kMaxEgoRouteM));
  }
  CorpusCase c;
  c.name = name;
  c.dir = dir.string();
  c.sumocfg = "case.sumocfg";
  c.from = ego->from;
  c.to = ego->to;
  c.route_length_m = ego->length_m;
  // A minute or more of traffic before the ego departs (a car crosses about
  // 600 m of town in a minute, so the network is filled); the end leaves three
  // times the free-flow time plus two minutes for lights, queues and yielding.
  c.depart_s = 60.0 + b.Int(0, 60);
  c.end_s = 10.0 * std::ceil((c.depart_s + 120.0 + 3.0 * ego->free_flow_s) / 10.0);
  c.vehicle = dynamics::VehicleNames()[static_cast<size_t>(index) % dynamics::VehicleNames().size()];
  c.seed = b.ToolSeed();
  b.gen["free_flow_time_s"] = std::round(ego->free_flow_s * 10.0) / 10.0;

  const DensityLevel& dens = kDensities[b.Int(0, 2)];
  b.gen["density"] = dens.name;
  const NetFacts facts = Facts(map);
  std::vector<std::string> routes;
  RandomTrips(b, "cars", dens.cars, c.end_s, dir / "cars.rou.xml");
  routes.push_back("cars.rou.xml");
  b.gen["cars_per_hour_km"] = dens.cars;
  if (facts.bicycles) {
    RandomTrips(b, "bikes", dens.bikes, c.end_s, dir / "bikes.rou.xml");
    routes.push_back("bikes.rou.xml");
    b.gen["bikes_per_hour_km"] = dens.bikes;
  }
  if (facts.sidewalks) {
    RandomTrips(b, "peds", dens.pedestrians, c.end_s, dir / "peds.rou.xml");
    routes.push_back("peds.rou.xml");
    b.gen["pedestrians_per_hour_km"] = dens.pedestrians;
  }
  b.gen["commands"] = b.commands;
  c.generator = b.gen;
  std::string route_list;
  for (const auto& r : routes) route_list += (route_list.empty() ? "" : ",") + r;
  std::ofstream(dir / "case.sumocfg") << fmt::format(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<!-- corpus case {}: {}, corpus seed {} (autonovi corpus generate) -->\n"
      "<configuration>\n"
      "    <input>\n"
      "        <net-file value=\"net.net.xml\"/>\n"
      "        <route-files value=\"{}\"/>\n"
      "    </input>\n"
      "    <time>\n"
      "        <begin value=\"0\"/>\n"
      "        <end value=\"{:.0f}\"/>\n"
      "    </time>\n"
      "</configuration>\n",
      name, kind, corpus_seed, route_list, c.end_s);
  std::ofstream(dir / "case.json") << CaseToJson(c).dump(2) << "\n";
  return c;
}

}  // namespace

GenerateSummary GenerateCorpus(const GenerateOptions& opt) {
  if (opt.out.empty()) throw UserError("corpus generate: --out is required");
  if (opt.count < 1) throw UserError(fmt::format("corpus generate: --count must be >= 1 (got {})", opt.count));
  if (opt.attempts < 1) throw UserError("corpus generate: attempts must be >= 1");
  std::error_code ec;
  fs::create_directories(opt.out, ec);
  if (ec || !fs::is_directory(opt.out)) {
    throw UserError(fmt::format("{}: cannot create the corpus directory: {}", opt.out, ec.message()));
  }
  // randomTrips imports sumolib from $SUMO_HOME/tools.
  if (std::getenv("SUMO_HOME") == nullptr) ::setenv("SUMO_HOME", SumoHome().c_str(), 1);
  GenerateSummary sum;
  json failures = json::array();
  for (int i = 0; i < opt.count; ++i) {
    const std::string kind = kKinds[static_cast<size_t>(i) % std::size(kKinds)];
    const std::string name = fmt::format("{:03d}-{}", i, kind);
    const fs::path final_dir = fs::path(opt.out) / name;
    const fs::path tmp = fs::path(opt.out) / (name + ".tmp");
    std::string last_error;
    bool ok = false;
    for (int attempt = 0; attempt < opt.attempts && !ok; ++attempt) {
      fs::remove_all(tmp);
      fs::create_directories(tmp);
      try {
        CorpusCase c = BuildCase(tmp, name, kind, i, opt.seed, attempt);
        fs::remove_all(final_dir);
        fs::rename(tmp, final_dir);
        ok = true;
        sum.generated.push_back(name);
        if (opt.verbose) {
          fmt::print("corpus: {} {} -> {} {:.0f} m, {} traffic, {}{}\n", name, c.from, c.to, c.route_length_m,
                     c.generator.value("density", "?"), c.vehicle,
                     attempt > 0 ? fmt::format(" (attempt {})", attempt + 1) : "");
          std::fflush(stdout);
        }
      } catch (const CaseFailure& e) {
        last_error = fmt::format("attempt {}: {}", attempt + 1, e.what());
        if (opt.verbose) fmt::print("corpus: {} {}; retrying with another sub-seed\n", name, last_error);
      }
    }
    if (!ok) {
      fs::remove_all(tmp);
      sum.failures.push_back(fmt::format("{}: {}", name, last_error));
      failures.push_back({{"case", name}, {"error", last_error}});
      fmt::print(stderr, "corpus: {} FAILED after {} attempts: {}\n", name, opt.attempts, last_error);
    }
  }
  json index;
  index["seed"] = opt.seed;
  index["count"] = opt.count;
  index["cases"] = sum.generated;
  index["failures"] = failures;
  std::ofstream(fs::path(opt.out) / "corpus.json") << index.dump(2) << "\n";
  return sum;
}

}  // namespace autonovi::experiments
