// libtraci backend: starts a `sumo` (or `sumo-gui`) server process itself,
// so it knows the pid (to reap it, to report how it died, and so tests can
// kill it), then connects over TCP with libtraci.
#include <libsumo/libtraci.h>

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstring>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "bridge/sumo_backend_impl.h"

extern char** environ;

namespace autonovi::bridge {
namespace {

struct LibtraciApi {
  using Simulation = libtraci::Simulation;
  using Vehicle = libtraci::Vehicle;
  using VehicleType = libtraci::VehicleType;
  using Route = libtraci::Route;
  using Person = libtraci::Person;
  using TrafficLight = libtraci::TrafficLight;
};

// A TCP port that was free a moment ago (bind to port 0, read it back).
int FreePort() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) throw std::runtime_error("libtraci: cannot create a socket to find a free port");
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  addr.sin_port = 0;
  socklen_t len = sizeof(addr);
  if (::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) != 0 ||
      ::getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len) != 0) {
    ::close(fd);
    throw std::runtime_error("libtraci: cannot find a free TCP port");
  }
  ::close(fd);
  return ntohs(addr.sin_port);
}

std::string Tail(const std::string& path, size_t max_chars = 600) {
  std::ifstream in(path);
  std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (all.size() > max_chars) all = "..." + all.substr(all.size() - max_chars);
  for (char& c : all) {
    if (c == '\n') c = ' ';
  }
  return all;
}

std::string DescribeStatus(int status) {
  if (WIFEXITED(status)) return fmt::format("exited with code {}", WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return fmt::format("killed by signal {}", WTERMSIG(status));
  return "stopped";
}

class LibtraciBackend final : public detail::SumoBackendBase<LibtraciApi> {
 public:
  explicit LibtraciBackend(LibtraciOptions opts) : opts_(std::move(opts)) {
    std::signal(SIGPIPE, SIG_IGN);
  }
  ~LibtraciBackend() override { Close(); }

  void Start(const std::vector<std::string>& args, const std::string& log_path) override {
    log_path_ = log_path;
    const int port = FreePort();
    Spawn(args, port);
    ++calls_;
    Connect(port);
    running_ = true;
  }

  void Close() noexcept override {
    if (running_) {
      running_ = false;
      try {
        libtraci::Simulation::close();  // server writes and closes its outputs, then exits
      } catch (...) {
      }
    }
    Reap(/*wait_s=*/10.0);
  }

  bool running() const override { return running_; }
  int server_pid() const override { return pid_; }

 protected:
  [[noreturn]] void Fatal(const std::string& what) override {
    running_ = false;
    try {
      libtraci::Simulation::close();
    } catch (...) {
    }
    const std::string how = Reap(/*wait_s=*/2.0);
    throw SumoDied(fmt::format("SUMO connection lost at t={:.2f} s: {}{}{}", last_time_s_,
                                         what, how.empty() ? "" : "; SUMO process ", how));
  }

 private:
  void Spawn(const std::vector<std::string>& args, int port) {
    std::vector<std::string> argv_s = {opts_.binary};
    argv_s.insert(argv_s.end(), args.begin(), args.end());
    argv_s.insert(argv_s.end(), {"--remote-port", std::to_string(port)});
    std::vector<char*> argv;
    for (std::string& a : argv_s) argv.push_back(a.data());
    argv.push_back(nullptr);
    const std::string out = opts_.stdout_path.empty() ? "/dev/null" : opts_.stdout_path;
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&fa, STDOUT_FILENO, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&fa, STDOUT_FILENO, STDERR_FILENO);
    pid_t pid = -1;
    const int rc = posix_spawnp(&pid, opts_.binary.c_str(), &fa, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&fa);
    if (rc != 0) {
      throw std::runtime_error(fmt::format("cannot start SUMO binary '{}': {}", opts_.binary, std::strerror(rc)));
    }
    pid_ = pid;
  }

  // Polls: one connection attempt every 50 ms until the server accepts, dies,
  // or the timeout passes.
  void Connect(int port) {
    const auto deadline = std::chrono::steady_clock::now() +
                          std::chrono::milliseconds(static_cast<long>(opts_.connect_timeout_s * 1000));
    while (true) {
      int status = 0;
      if (::waitpid(pid_, &status, WNOHANG) == pid_) {
        pid_ = -1;
        const std::string log = Tail(log_path_).empty() ? Tail(opts_.stdout_path) : Tail(log_path_);
        throw std::runtime_error(fmt::format("SUMO ({}) failed to start: it {}: {}", opts_.binary,
                                             DescribeStatus(status), log));
      }
      try {
        libtraci::Simulation::init(port, /*numRetries=*/0, "localhost", Label());
        return;
      } catch (const std::exception&) {
      }
      if (std::chrono::steady_clock::now() > deadline) {
        ::kill(pid_, SIGKILL);
        Reap(2.0);
        throw std::runtime_error(fmt::format("SUMO ({}) did not accept a TraCI connection on port {} within {} s",
                                             opts_.binary, port, opts_.connect_timeout_s));
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  }

  std::string Label() const { return fmt::format("autonovi_{}", pid_); }

  // Waits up to wait_s for the server to exit (then kills it); returns how it
  // ended, "" if there was no process.
  std::string Reap(double wait_s) noexcept {
    if (pid_ <= 0) return "";
    int status = 0;
    const auto deadline = std::chrono::steady_clock::now() +
                          std::chrono::milliseconds(static_cast<long>(wait_s * 1000));
    while (::waitpid(pid_, &status, WNOHANG) == 0) {
      if (std::chrono::steady_clock::now() > deadline) {
        ::kill(pid_, SIGKILL);
        ::waitpid(pid_, &status, 0);
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    pid_ = -1;
    return DescribeStatus(status);
  }

  LibtraciOptions opts_;
  bool running_ = false;
  int pid_ = -1;
  std::string log_path_;
};

}  // namespace

std::unique_ptr<SumoBackend> MakeLibtraciBackend(const LibtraciOptions& opts) {
  return std::make_unique<LibtraciBackend>(opts);
}

}  // namespace autonovi::bridge
