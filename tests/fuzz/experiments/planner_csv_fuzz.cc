// libFuzzer target: planner.csv of run directories as the sweep results read
// it (experiments/sweep.h ReadPlannerStats).
#include <cstdint>
#include <stdexcept>
#include <string>

#include "experiments/sweep.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = (autonovi::fuzz::ScratchDir() / "planner.csv").string();
  autonovi::fuzz::WriteFile(path, data, size);
  try {
    (void)autonovi::experiments::ReadPlannerStats(path);
  } catch (const std::runtime_error& e) {
    autonovi::fuzz::ExpectNamesFile(e, path);
  }
  return 0;
}
