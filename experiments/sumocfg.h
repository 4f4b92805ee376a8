// A user's SUMO configuration (.sumocfg), read the way SUMO reads it.
//
// SUMO accepts configurations in two styles: sectioned
// (<configuration><input><net-file value=.../></input>...) and flat (the
// options directly under the root element), with comma-separated file lists
// and paths relative to the configuration's own directory. Instead of a
// second option parser, ReadSumoConfig asks SUMO itself to write a normalized
// copy (`sumo -c FILE --save-configuration COPY`): SUMO validates every option,
// rejects what it would reject at start-up, and writes the sectioned form with
// paths relative to the copy. ParseSumoConfigXml then reads that normalized
// text; it is SUMO-free and also accepts a sectioned file written by hand.
//
// Errors are UserError "FILE:LINE: problem" (the line of the user's file:
// taken from SUMO's "At line/column" report for XML errors, or found by
// searching the file for the option SUMO names).
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace autonovi::experiments {

struct SumoConfig {
  std::string file;                           // the user's configuration, absolute
  std::string net_file;                       // absolute
  std::vector<std::string> route_files;       // absolute, in the configuration's order
  std::vector<std::string> additional_files;  // absolute
  std::optional<double> begin_s, end_s, step_length_s;
  std::optional<int> seed;
};

// Parses a configuration's XML text (sectioned, or flat). `file` names it in
// errors; relative paths resolve against `base_dir`. Requires a net-file;
// with check_files every referenced file must exist. Size is bounded (a
// configuration is small): larger input is rejected, never read without limit.
SumoConfig ParseSumoConfigXml(const std::string& xml_text, const std::string& file,
                              const std::string& base_dir, bool check_files = true);

// Normalizes `path` with SUMO (binary `sumo_binary`, default "sumo" on PATH)
// into `scratch_dir`/normalized.sumocfg and parses it. `file` of the result is
// `path` made absolute.
SumoConfig ReadSumoConfig(const std::string& path, const std::string& scratch_dir,
                          const std::string& sumo_binary = "sumo");

}  // namespace autonovi::experiments
