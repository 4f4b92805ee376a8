#include "experiments/process_pool.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <climits>
#include <cstdio>
#include <cstring>
#include <map>
#include <stdexcept>

#include <fmt/format.h>

namespace autonovi::experiments {

std::string SelfExecutable() {
  char buf[PATH_MAX];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof(buf) - 1);
  if (n <= 0) throw std::runtime_error("cannot resolve /proc/self/exe");
  buf[n] = '\0';
  return buf;
}

namespace {

pid_t Spawn(const ChildJob& job) {
  const int fd = open(job.log_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) {
    throw std::runtime_error(fmt::format("cannot open {}: {}", job.log_file, std::strerror(errno)));
  }
  std::vector<char*> argv;
  for (const std::string& a : job.argv) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid < 0) {
    close(fd);
    throw std::runtime_error(fmt::format("fork failed: {}", std::strerror(errno)));
  }
  if (pid == 0) {
    dup2(fd, STDOUT_FILENO);
    dup2(fd, STDERR_FILENO);
    execvp(argv[0], argv.data());  // a bare name is looked up on PATH
    _exit(127);
  }
  close(fd);
  return pid;
}

}  // namespace

std::vector<ChildResult> RunChildren(const std::vector<ChildJob>& jobs, int max_parallel,
                                     const std::function<void(size_t, const ChildResult&)>& on_done) {
  using Clock = std::chrono::steady_clock;
  std::vector<ChildResult> results(jobs.size());
  std::map<pid_t, std::pair<size_t, Clock::time_point>> running;
  size_t next = 0;
  if (max_parallel < 1) max_parallel = 1;
  while (next < jobs.size() || !running.empty()) {
    while (next < jobs.size() && static_cast<int>(running.size()) < max_parallel) {
      running[Spawn(jobs[next])] = {next, Clock::now()};
      ++next;
    }
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(fmt::format("waitpid failed: {}", std::strerror(errno)));
    }
    auto it = running.find(pid);
    if (it == running.end()) continue;
    ChildResult r;
    if (WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
    if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
    r.wall_s = std::chrono::duration<double>(Clock::now() - it->second.second).count();
    const size_t index = it->second.first;
    running.erase(it);
    results[index] = r;
    if (on_done) on_done(index, r);
  }
  return results;
}

namespace {
volatile sig_atomic_t g_supervised_child = 0;
void ForwardSignal(int sig) {
  if (g_supervised_child > 0) kill(static_cast<pid_t>(g_supervised_child), sig);
}
}  // namespace

SupervisedResult RunSupervised(const std::function<int()>& fn, const std::string& error_prefix,
                               size_t tail_bytes) {
  std::fflush(stdout);
  std::fflush(stderr);
  int fds[2];
  if (pipe(fds) != 0) throw std::runtime_error(fmt::format("pipe failed: {}", std::strerror(errno)));
  const pid_t pid = fork();
  if (pid < 0) {
    close(fds[0]);
    close(fds[1]);
    throw std::runtime_error(fmt::format("fork failed: {}", std::strerror(errno)));
  }
  if (pid == 0) {
    close(fds[0]);
    dup2(fds[1], STDERR_FILENO);
    close(fds[1]);
    int rc = 2;
    try {
      rc = fn();
    } catch (const std::exception& e) {
      std::fflush(stdout);
      std::fprintf(stderr, "%s: error: %s\n", error_prefix.c_str(), e.what());
    }
    std::fflush(stdout);
    std::fflush(stderr);
    _exit(rc);  // no static destructors of the child's libraries
  }
  close(fds[1]);
  g_supervised_child = pid;
  struct sigaction sa {}, old_int {}, old_term {};
  sa.sa_handler = ForwardSignal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, &old_int);
  sigaction(SIGTERM, &sa, &old_term);
  SupervisedResult r;
  char buf[4096];
  for (;;) {
    const ssize_t n = read(fds[0], buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    (void)!write(STDERR_FILENO, buf, static_cast<size_t>(n));
    r.stderr_tail.append(buf, static_cast<size_t>(n));
    if (r.stderr_tail.size() > 2 * tail_bytes) r.stderr_tail.erase(0, r.stderr_tail.size() - tail_bytes);
  }
  close(fds[0]);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  g_supervised_child = 0;
  sigaction(SIGINT, &old_int, nullptr);
  sigaction(SIGTERM, &old_term, nullptr);
  if (r.stderr_tail.size() > tail_bytes) r.stderr_tail.erase(0, r.stderr_tail.size() - tail_bytes);
  if (WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
  return r;
}

}  // namespace autonovi::experiments
