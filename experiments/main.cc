// build/bin/autonovi: the project's command line. Sub-commands register
// themselves (experiments/cli_registry.h).
#include <algorithm>
#include <cstdio>
#include <exception>
#include <map>

#include <fmt/format.h>

#include "experiments/cli_registry.h"

int main(int argc, char** argv) {
  CLI::App app{"AutonoVi-SUMO: the AutonoVi planner driving an ego vehicle in SUMO"};
  app.require_subcommand(1);
  auto& registry = autonovi::CommandRegistry();
  std::sort(registry.begin(), registry.end(),
            [](const auto& a, const auto& b) { return a.name < b.name; });
  std::map<CLI::App*, autonovi::CommandAction> actions;
  std::map<CLI::App*, std::string> names;
  for (const auto& spec : registry) {
    CLI::App* sub = app.add_subcommand(spec.name, spec.description);
    actions[sub] = spec.setup(*sub);
    names[sub] = spec.name;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  }
  for (CLI::App* sub : app.get_subcommands()) {
    try {
      return actions.at(sub)();
    } catch (const std::exception& e) {
      std::fflush(stdout);
      fmt::print(stderr, "autonovi {}: error: {}\n", names.at(sub), e.what());
      return 2;
    }
  }
  return 2;
}
