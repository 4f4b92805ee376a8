// Scenario definitions: the paper's benchmarks ("Experimental Evaluation")
// as JSON files in experiments/scenarios/<name>.json, loaded and validated
// here. The runner turns a Scenario into a SUMO session plus an ego vehicle.
//
// File schema (every key optional unless marked required; unknown keys are
// errors; paths are relative to the data dir, see DataDir()):
//   {
//     "name": "bicycle",                       required, = the file's stem
//     "description": "...",
//     "network": "networks/x/x.net.xml",        required
//     "route_files": ["routes/x.rou.xml"],      background demand (no ego)
//     "additional_files": [],
//     "sumo_options": ["--option", "value"],    extra SUMO command-line options
//     "step_length_s": 0.05, "end_time_s": 60, "mu": 1.0,
//     "ego": {                                  required
//       "edge": "e0", "lane": 0,               SUMO lane index (a sidewalk is 0)
//       "pos_m": 20, "speed_mps": 12,          front bumper position, speed
//       "depart_s": 0, "desired_speed_mps": 13 cruise speed (default: limits)
//     },
//     "goals": [{"edge": "e1"}, {"point": [x, y], "radius_m": 8}],  required,
//                                               visited in turn
//     "events": [ {"id", "type", "actor", "trigger": {...}, params...} ],
//                                               see experiments/events.h
//     "expect": {"reach_goals": true, "max_collisions_at_fault": 0, ...},
//                                               what passing means: experiments/outcome.h
//     "variants": [ {"name": "adjacent", "description": "...", <overrides>} ]
//   }
// A variant overrides top-level fields like a JSON merge patch (RFC 7386:
// objects merge recursively, other values replace, null removes), except
// "events": each event of the variant whose "id" matches a base event is
// merge-patched into it, others are appended. A file without variants has one
// implicit variant named "" (full name = the scenario name); with variants
// the full name is "<name>:<variant>" and the bare name means the first.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "controller/geometry.h"
#include "experiments/events.h"
#include "experiments/outcome.h"

namespace autonovi::experiments {

struct EgoStart {
  std::string edge;
  int lane = 0;            // SUMO lane index on `edge`
  double pos_m = 0.0;      // front bumper along the lane (SUMO departPos)
  double speed_mps = 0.0;
  double depart_s = 0.0;
  std::optional<double> desired_speed_mps;  // cruise speed cap, else lane limits
  // Set for --sumocfg runs: the rightmost lane of `edge` that allows passenger
  // cars, front bumper one vehicle length into it (lane and pos_m ignored).
  bool auto_lane_and_pos = false;
};

// A goal is an edge (reached on entering it) or a point (reached within radius_m).
struct Goal {
  std::string edge;
  std::optional<Vec2> point;
  double radius_m = 8.0;
};

struct Scenario {
  std::string name;         // file stem, e.g. "car_entering"
  std::string variant;      // "" when the file has no variants
  std::string description;  // scenario description, then the variant's
  std::string source_file;  // the JSON file it came from
  std::string network;      // absolute paths from here on
  std::string sumocfg;      // a user's .sumocfg (autonovi run --sumocfg), "" for shipped scenarios
  std::vector<std::string> route_files;
  std::vector<std::string> additional_files;
  std::vector<std::string> sumo_options;
  double step_length_s = 0.05;
  double begin_s = 0.0;           // SUMO's begin (a configuration's), the run's t_0
  double end_time_s = 60.0;
  // Where end_time_s comes from: "scenario", "configuration", "--end", or
  // "default" (the runner derives it from the route; see RunScenario).
  std::string end_time_source = "scenario";
  std::string step_length_note;   // why the step differs from a configuration's, if it does
  double mu = 1.0;
  EgoStart ego;
  std::vector<Goal> goals;
  std::vector<EventSpec> events;
  Expectation expect;       // what passing means ("expect", experiments/outcome.h)

  // "<name>" or "<name>:<variant>".
  std::string FullName() const;
  // File-system safe id: "<name>" or "<name>-<variant>".
  std::string RunId() const;
};

// Error in a scenario file; what() is "<file>: <json path>: <problem>".
class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Directory of the shipped scenario files: <data_dir>/experiments/scenarios.
std::string ScenarioDir(const std::string& data_dir);

// Every variant of one file, in file order. Relative paths inside resolve
// against data_dir; each referenced file must exist.
std::vector<Scenario> LoadScenarioVariants(const std::string& file, const std::string& data_dir);

// A name ("bicycle", "bicycle:adjacent") of a shipped scenario, or a path to a
// .json file (optionally followed by ":<variant>"). Unknown names throw a
// ScenarioError listing the valid full names; unknown variants list the file's.
Scenario LoadScenario(const std::string& name_or_file, const std::string& data_dir);

// Full names of every shipped scenario variant, sorted by file, then file order.
std::vector<std::string> ScenarioNames(const std::string& data_dir);
// Every shipped scenario variant (what the suite runs).
std::vector<Scenario> LoadAllScenarios(const std::string& data_dir);

}  // namespace autonovi::experiments
