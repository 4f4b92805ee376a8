#include "experiments/cli_registry.h"

#include <cstdlib>

namespace autonovi {

std::vector<CommandSpec>& CommandRegistry() {
  static std::vector<CommandSpec> registry;
  return registry;
}

CommandRegistrar::CommandRegistrar(std::string name, std::string description, CommandSetup setup) {
  CommandRegistry().push_back({std::move(name), std::move(description), std::move(setup)});
}

std::string DataDir() {
  if (const char* d = std::getenv("AUTONOVI_DATA_DIR"); d != nullptr && *d != '\0') return d;
  return AUTONOVI_DATA_DIR;
}

}  // namespace autonovi
