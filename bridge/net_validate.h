// Checks a SUMO network before SUMO loads it (issue 16): SUMO 1.15 reads a
// network without schema validation by default and can crash on a broken one
// (a truncated file, garbage in an attribute, a deleted or duplicated line);
// inside `autonovi run` that crash would take the run with it.
//
// ValidateNetForSumo(path) loads the network in a child `sumo` process (the
// simulation's own loader) with --xml-validation.net always (the schema
// $SUMO_HOME/data/xsd/net_file.xsd) and no demand, for zero steps. The file is
// accepted when that child exits 0; otherwise it throws NetValidationError
// "FILE:LINE: problem" with SUMO's first error (LINE 0 when SUMO names none),
// or "FILE: SUMO crashed loading the network (signal N)" / "... did not
// finish loading within S s". Only SUMO's errors reject a file; its warnings
// do not. No SUMO header is included; the process is started with
// posix_spawn.
#pragma once

#include <stdexcept>
#include <string>

namespace autonovi::bridge {

class NetValidationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct NetValidationOptions {
  // The sumo binary; "" = $SUMO_HOME/bin/sumo when it exists, else "sumo" on PATH.
  std::string sumo_binary;
  // Loading is given this long plus 10 s per MB of network before it counts
  // as hung (SUMO loads about 10 MB/s on this project's machines; the margin
  // is tenfold).
  double base_timeout_s = 60.0;
};

void ValidateNetForSumo(const std::string& net_file, const NetValidationOptions& options = {});

}  // namespace autonovi::bridge
