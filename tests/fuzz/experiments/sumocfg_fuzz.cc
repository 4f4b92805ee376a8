// libFuzzer target: the .sumocfg reader's parser of a (normalized, sectioned)
// configuration's XML text (experiments/sumocfg.h ParseSumoConfigXml), with
// paths resolving against the project's data directory (so shipped networks
// and route files exist). Errors must be runtime_errors naming the file.
#include <cstdint>
#include <stdexcept>
#include <string>

#include "experiments/sumocfg.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::string name = "fuzz.sumocfg";
  try {
    (void)autonovi::experiments::ParseSumoConfigXml(text, name, AUTONOVI_DATA_DIR);
  } catch (const std::runtime_error& e) {
    autonovi::fuzz::ExpectNamesFile(e, name + ":");
  }
  return 0;
}
