// libFuzzer target: the scenario JSON reader (experiments/scenario.h
// LoadScenarioVariants) with the project's data directory (relative paths of
// networks and route files resolve there). The file is named after the
// input's "name" when that is a plain file stem, so that inputs pass the
// name = file stem check and reach the variants.
#include <cctype>
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "experiments/scenario.h"
#include "tests/fuzz/fuzz_util.h"

namespace {

std::string StemOf(const uint8_t* data, size_t size) {
  const nlohmann::json j = nlohmann::json::parse(data, data + size, nullptr, /*allow_exceptions=*/false,
                                                 /*ignore_comments=*/true);
  if (!j.is_object() || !j.contains("name") || !j["name"].is_string()) return "fuzz";
  const std::string n = j["name"].get<std::string>();
  if (n.empty() || n.size() > 64) return "fuzz";
  for (const char c : n) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-') return "fuzz";
  }
  return n;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = (autonovi::fuzz::ScratchDir() / (StemOf(data, size) + ".json")).string();
  autonovi::fuzz::WriteFile(path, data, size);
  try {
    (void)autonovi::experiments::LoadScenarioVariants(path, AUTONOVI_DATA_DIR);
  } catch (const autonovi::experiments::ScenarioError& e) {
    autonovi::fuzz::ExpectNamesFile(e, path);
  }
  std::filesystem::remove(path);
  return 0;
}
