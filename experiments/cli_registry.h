// Sub-command registry of the `autonovi` executable. Each sub-command lives in
// its own experiments/cmd_<name>.cc, compiled into the executable, and
// registers itself with a static CommandRegistrar:
//
//   static autonovi::CommandRegistrar reg("demo", "Run the bridge demo",
//       [](CLI::App& app) -> autonovi::CommandAction {
//         auto opts = std::make_shared<Options>();
//         app.add_option("--out", opts->out, "run directory");
//         return [opts] { return RunDemo(*opts); };
//       });
//
// Error contract: a command throws autonovi::UserError (or any std::exception)
// for bad input; main prints "autonovi <cmd>: error: <message>" and exits 2.
#pragma once

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace autonovi {

// Bad input from the user (unknown scenario, missing file, ...): exit code 2.
class UserError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

using CommandAction = std::function<int()>;
using CommandSetup = std::function<CommandAction(CLI::App&)>;

struct CommandSpec {
  std::string name;
  std::string description;
  CommandSetup setup;
};

std::vector<CommandSpec>& CommandRegistry();

struct CommandRegistrar {
  CommandRegistrar(std::string name, std::string description, CommandSetup setup);
};

// Directory holding networks/, routes/, experiments/scenarios, dynamics/profiles:
// $AUTONOVI_DATA_DIR if set, else the source tree the binary was built from.
std::string DataDir();

}  // namespace autonovi
