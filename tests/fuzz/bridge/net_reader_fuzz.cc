// libFuzzer target: the .net.xml reader (bridge/net_reader.h) on arbitrary
// text. Every input either yields a finalized RoadMap or a runtime_error
// "NAME:LINE: problem"; anything else (crash, other exception, sanitizer
// report, hang, unbounded allocation) is a finding.
#include <cstdint>
#include <stdexcept>
#include <string>

#include "bridge/net_reader.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string xml(reinterpret_cast<const char*>(data), size);
  const std::string name = "fuzz.net.xml";
  try {
    const autonovi::RoadMap map = autonovi::bridge::ReadNetXml(xml, name);
    (void)map;
  } catch (const std::runtime_error& e) {
    autonovi::fuzz::ExpectNamesFile(e, name + ":");
  }
  return 0;
}
