// libFuzzer target: the sweep JSON reader (experiments/sweep.h ReadSweepFile).
#include <cstdint>
#include <stdexcept>
#include <string>

#include "experiments/sweep.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = (autonovi::fuzz::ScratchDir() / "sweep.json").string();
  autonovi::fuzz::WriteFile(path, data, size);
  try {
    (void)autonovi::experiments::ReadSweepFile(path);
  } catch (const std::runtime_error& e) {
    autonovi::fuzz::ExpectNamesFile(e, path);
  }
  return 0;
}
