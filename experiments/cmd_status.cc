// `autonovi status OUT`: progress of a sweep, suite or corpus from its run
// directories, plus its Slurm jobs' queue state when squeue is available.
// `autonovi task DIR I` (hidden) is what a Slurm array task runs: task I of
// the submission directory DIR (experiments/executor.h).
#include <memory>

#include <fmt/format.h>

#include "experiments/cli_registry.h"
#include "experiments/executor.h"

namespace autonovi::experiments {
namespace {

const CommandRegistrar kStatus(
    "status", "Progress of a sweep, suite or corpus output directory (and its Slurm jobs)",
    [](CLI::App& app) -> CommandAction {
      auto out = std::make_shared<std::string>();
      app.add_option("out", *out, "Output directory of the sweep, suite or corpus")->required();
      return [out] {
        fmt::print("{}", StatusReport(*out));
        return 0;
      };
    });

struct TaskArgs {
  std::string dir;
  size_t index = 0;
};

const CommandRegistrar kTask(
    "task", "(internal) run task I of a Slurm submission directory",
    [](CLI::App& app) -> CommandAction {
      app.group("");  // hidden from --help
      auto a = std::make_shared<TaskArgs>();
      app.add_option("dir", a->dir)->required();
      app.add_option("index", a->index)->required();
      return [a] { return RunTask(a->dir, a->index); };
    });

}  // namespace
}  // namespace autonovi::experiments
