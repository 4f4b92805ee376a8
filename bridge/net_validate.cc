#include "bridge/net_validate.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <regex>
#include <sstream>
#include <vector>

#include <fmt/format.h>

extern char** environ;

namespace autonovi::bridge {
namespace {

namespace fs = std::filesystem;

std::string SumoBinary(const NetValidationOptions& o) {
  if (!o.sumo_binary.empty()) return o.sumo_binary;
  const char* home = std::getenv("SUMO_HOME");
  if (home && *home) {
    const fs::path p = fs::path(home) / "bin" / "sumo";
    if (::access(p.c_str(), X_OK) == 0) return p.string();
  }
  return "sumo";
}

struct ChildResult {
  int status = 0;       // waitpid status
  bool timed_out = false;
  std::string output;   // stdout + stderr
};

ChildResult RunChild(const std::vector<std::string>& args, double timeout_s) {
  int fds[2];
  if (::pipe(fds) != 0) throw NetValidationError(fmt::format("pipe failed: {}", std::strerror(errno)));
  std::vector<char*> argv;
  std::vector<std::string> a = args;
  for (auto& s : a) argv.push_back(s.data());
  argv.push_back(nullptr);
  // SUMO needs SUMO_HOME to find its schemas (without it, it looks them up on
  // the web).
  std::vector<std::string> env_store;
  for (char** e = environ; *e; ++e) env_store.emplace_back(*e);
  if (!std::getenv("SUMO_HOME")) env_store.emplace_back("SUMO_HOME=/usr/share/sumo");
  std::vector<char*> envp;
  for (auto& s : env_store) envp.push_back(s.data());
  envp.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_adddup2(&fa, fds[1], STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&fa, fds[1], STDERR_FILENO);
  posix_spawn_file_actions_addclose(&fa, fds[0]);
  posix_spawn_file_actions_addclose(&fa, fds[1]);
  posix_spawn_file_actions_addopen(&fa, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  pid_t pid = -1;
  const int rc = posix_spawnp(&pid, argv[0], &fa, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&fa);
  ::close(fds[1]);
  if (rc != 0) {
    ::close(fds[0]);
    throw NetValidationError(fmt::format("cannot start '{}' to check the network: {}", args[0], std::strerror(rc)));
  }
  ChildResult r;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  char buf[4096];
  // SUMO's messages for one network are short; keep the first 64 kB.
  constexpr size_t kMaxOutput = 64 * 1024;
  while (true) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      r.timed_out = true;
      ::kill(pid, SIGKILL);
      break;
    }
    pollfd p{fds[0], POLLIN, 0};
    const int n = ::poll(&p, 1, static_cast<int>(std::min<long long>(left.count(), 1000)));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) continue;
    const ssize_t got = ::read(fds[0], buf, sizeof buf);
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) break;  // EOF: the child closed its output (exited)
    if (r.output.size() < kMaxOutput) r.output.append(buf, static_cast<size_t>(got));
  }
  ::close(fds[0]);
  while (::waitpid(pid, &r.status, 0) < 0 && errno == EINTR) {
  }
  return r;
}

// SUMO's first error: "Error: MESSAGE\n In file 'F'\n At line/column L/C." -> (L, MESSAGE).
std::pair<int, std::string> FirstError(const std::string& out) {
  std::istringstream in(out);
  std::string line, message;
  int at_line = 0;
  bool in_error = false;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (!in_error) {
      if (line.rfind("Error: ", 0) == 0) {
        message = line.substr(7);
        in_error = true;
      }
      continue;
    }
    static const std::regex kAt(R"(^\s*At line/column (\d+)/\d+)");
    std::smatch m;
    if (std::regex_search(line, m, kAt)) {
      at_line = std::atoi(m[1].str().c_str());
      break;
    }
    if (line.rfind(" In file", 0) == 0) continue;
    break;
  }
  if (message.empty()) {
    // No "Error:" line: the last non-empty lines say what happened.
    std::string last;
    std::istringstream all(out);
    while (std::getline(all, line)) {
      if (!line.empty()) last = line;
    }
    message = last.empty() ? "SUMO gave no message" : last;
  }
  return {at_line, message};
}

}  // namespace

void ValidateNetForSumo(const std::string& net_file, const NetValidationOptions& options) {
  std::error_code ec;
  if (!fs::is_regular_file(net_file, ec)) {
    throw NetValidationError(fmt::format("{}:0: cannot open network file", net_file));
  }
  const double mb = static_cast<double>(fs::file_size(net_file, ec)) / 1e6;
  const double timeout_s = options.base_timeout_s + 10.0 * (ec ? 0.0 : mb);
  const std::vector<std::string> args = {
      SumoBinary(options), "--net-file", fs::absolute(net_file).string(), "--xml-validation.net", "always",
      "--begin", "0", "--end", "0", "--no-step-log", "true", "--duration-log.disable", "true",
      "--no-warnings", "true"};
  const ChildResult r = RunChild(args, timeout_s);
  if (r.timed_out) {
    throw NetValidationError(fmt::format("{}:0: SUMO did not finish loading the network within {:.0f} s",
                                         net_file, timeout_s));
  }
  if (WIFSIGNALED(r.status)) {
    const int sig = WTERMSIG(r.status);
    throw NetValidationError(fmt::format("{}:0: SUMO crashed loading the network (signal {}, {}); its last message: {}",
                                         net_file, sig, strsignal(sig), FirstError(r.output).second));
  }
  if (!WIFEXITED(r.status) || WEXITSTATUS(r.status) != 0) {
    if (WIFEXITED(r.status) && WEXITSTATUS(r.status) == 127) {
      throw NetValidationError(fmt::format("cannot run '{}' to check {} (exit 127): {}", args[0], net_file, r.output));
    }
    const auto [line, message] = FirstError(r.output);
    throw NetValidationError(fmt::format("{}:{}: SUMO rejects the network: {}", net_file, line, message));
  }
}

}  // namespace autonovi::bridge
