// The corpus (issue 10): networks nobody tuned the planner on, built with
// SUMO's own tools, each case an ordinary SUMO configuration plus the ego's
// route.
//
//   autonovi corpus generate --out DIR [--seed S] [--count N]
//
// A case is a directory DIR/<NNN>-<kind>/ holding
//   case.sumocfg      sectioned configuration, paths relative to the case
//   net.net.xml       the network (netgenerate, or netconvert from plain XML)
//   cars.rou.xml      background cars (randomTrips + duarouter)
//   bikes.rou.xml     cyclists, when the network has lanes allowing bicycles
//   peds.rou.xml      pedestrians, when the network has sidewalks
//   plain.nod.xml, plain.edg.xml, plain.con.xml   the plain-XML pieces (kinds
//                     onramp, offramp, roundabout)
//   case.json         from, to, depart, end, vehicle, seed, route length and
//                     "generator" (the kind, every drawn parameter, the tool
//                     command lines)
//   generate/*.log    what each tool printed
//
// Kinds: grid, spider, rand (netgenerate); onramp, offramp, roundabout (plain
// XML + netconvert). Every choice is drawn from a std::mt19937_64 seeded from
// (corpus seed, case index, attempt), and the tools get seeds drawn from it:
// the same --seed gives the same files (SUMO's "generated on <date>" header
// comments are removed, they are the only part that changes between runs).
//
// Failure contract: a tool that fails (non-zero exit) or a network without an
// ego route of at least kMinEgoRouteM is retried with the next attempt's
// sub-seed, up to GenerateOptions::attempts; a case that still fails is listed
// in DIR/corpus.json "failures" and in the returned summary, never dropped
// silently. Bad input (unwritable directory, count < 1) throws UserError.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace autonovi::experiments {

// The default corpus of the project (README, "Corpus"): seed and size.
inline constexpr uint64_t kDefaultCorpusSeed = 20261216;
inline constexpr int kDefaultCorpusCount = 60;
// Seeds of held-out corpora: never used while tuning the planner; they are
// for checking a change on networks it was not developed against.
const std::vector<uint64_t>& HeldOutCorpusSeeds();

// Shortest ego route of a case, along lane centre lines (issue 10).
inline constexpr double kMinEgoRouteM = 400.0;

struct CorpusCase {
  std::string name;      // directory name, e.g. "003-roundabout"
  std::string dir;       // the case directory
  std::string sumocfg;   // the configuration, relative to dir
  std::string from;      // ego start edge (allows passenger, not internal)
  std::string to;        // ego goal edge
  double depart_s = 0.0;
  double end_s = 0.0;
  std::string vehicle;   // hatchback, sports, suv
  int seed = 0;          // SUMO seed of the runs
  double route_length_m = 0.0;
  nlohmann::json generator = nlohmann::json::object();

  std::string SumocfgPath() const;  // dir / sumocfg
};

// case.json of a case: parsed and checked (every required field present with
// the right type, finite times, end > depart, a known vehicle, the
// configuration file exists). Errors throw UserError "<file>: <problem>".
CorpusCase ParseCaseJson(const nlohmann::json& j, const std::string& case_dir, const std::string& file);
CorpusCase ReadCaseJson(const std::string& case_dir);
nlohmann::json CaseToJson(const CorpusCase& c);

// Every case directory of a corpus (sub-directories holding case.json),
// sorted by name. UserError when DIR does not exist or holds no case.
std::vector<CorpusCase> LoadCorpus(const std::string& corpus_dir);

struct GenerateOptions {
  std::string out;
  uint64_t seed = kDefaultCorpusSeed;
  int count = kDefaultCorpusCount;
  int attempts = 4;        // sub-seeds tried per case before it is reported failed
  bool verbose = true;     // a line per case on stdout
};

struct GenerateSummary {
  std::vector<std::string> generated;  // case names
  std::vector<std::string> failures;   // "<case index>: <last error>"
};

GenerateSummary GenerateCorpus(const GenerateOptions& opt);

// Sub-seed of case `index`, attempt `attempt` of corpus `seed` (SplitMix64).
uint64_t CaseSeed(uint64_t corpus_seed, int index, int attempt);

// Removes the comments between the XML declaration and the root element
// (SUMO tools write their configuration and the date there). Returns the
// text unchanged when there are none.
std::string StripLeadingXmlComments(const std::string& xml);

}  // namespace autonovi::experiments
