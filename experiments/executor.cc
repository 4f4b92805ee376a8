#include "experiments/executor.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "bridge/run_output.h"
#include "experiments/cli_registry.h"
#include "experiments/run_dir.h"
#include "experiments/suite_report.h"

namespace autonovi::experiments {

namespace fs = std::filesystem;
using nlohmann::json;

// ------------------------------------------------------------- options --

void AddExecutorOptions(CLI::App& app, ExecutorOptions* o) {
  app.add_option("--executor", o->kind, "Where the runs execute: local (this machine) or slurm (a job array)")
      ->capture_default_str();
  app.add_option("--slurm-partition", o->slurm.partition, "Slurm partition (default: the cluster's default)");
  app.add_option("--slurm-time", o->slurm.time,
                 "Time limit of each run's array task, e.g. 00:10:00 (default: the partition's)");
  app.add_option("--slurm-collect-time", o->slurm.collect_time,
                 "Time limit of the collect job (default: --slurm-time; it reads every run directory)");
  app.add_option("--slurm-max-parallel", o->slurm.max_parallel,
                 "At most K array tasks at once (--array=...%K; default: no limit)");
  app.add_option("--slurm-extra", o->slurm.extra,
                 "More sbatch options, e.g. \"--account=proj --mem=2G\" (one #SBATCH line each)");
  app.add_option("--slurm-array-size", o->slurm.max_array_size,
                 "Tasks per job array (default: the cluster's MaxArraySize)")
      ->group("");
}

void ValidateExecutor(const ExecutorOptions& o) {
  if (o.kind != "local" && o.kind != "slurm") {
    throw UserError(fmt::format("unknown executor '{}' (valid: local, slurm)", o.kind));
  }
  if (o.kind == "local") return;
  if (o.slurm.max_parallel < 0) throw UserError("--slurm-max-parallel must be >= 0");
  for (const std::string* t : {&o.slurm.time, &o.slurm.collect_time}) {
    for (char c : *t) {
      if (!(std::isdigit(static_cast<unsigned char>(c)) || c == ':' || c == '-')) {
        throw UserError(fmt::format("--slurm-time '{}': expected [days-]hours:minutes:seconds or minutes", *t));
      }
    }
  }
  for (char c : o.slurm.partition) {
    if (std::isspace(static_cast<unsigned char>(c)) || c == '\'' || c == '"') {
      throw UserError(fmt::format("--slurm-partition '{}': no spaces or quotes", o.slurm.partition));
    }
  }
}

// --------------------------------------------------------------- local --

std::vector<ChildResult> RunTasksLocally(const std::vector<Task>& tasks, int jobs,
                                         const std::function<void(size_t, const ChildResult&)>& on_done) {
  std::vector<ChildJob> children;
  children.reserve(tasks.size());
  for (const Task& t : tasks) children.push_back({t.argv, t.log_file});
  const int n = jobs > 0 ? jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return RunChildren(children, n, on_done);
}

// ------------------------------------------------------------ helpers --

int RunCapture(const std::vector<std::string>& argv, std::string* output, bool merge_stderr) {
  int pipefd[2];
  if (pipe2(pipefd, O_CLOEXEC) != 0) throw std::runtime_error(fmt::format("pipe: {}", std::strerror(errno)));
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error(fmt::format("fork: {}", std::strerror(errno)));
  if (pid == 0) {
    dup2(pipefd[1], STDOUT_FILENO);
    if (merge_stderr) dup2(pipefd[1], STDERR_FILENO);
    execvp(args[0], args.data());
    _exit(127);
  }
  close(pipefd[1]);
  std::string out;
  char buf[4096];
  for (;;) {
    const ssize_t n = read(pipefd[0], buf, sizeof(buf));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    out.append(buf, static_cast<size_t>(n));
  }
  close(pipefd[0]);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (output != nullptr) *output = out;
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

namespace {

std::string Trim(std::string s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
  size_t i = 0;
  while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
  return s.substr(i);
}

// Single-quoted for bash.
std::string ShellQuote(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'') {
      out += "'\\''";
    } else {
      out += c;
    }
  }
  return out + "'";
}

// Splits "--a=1 --b='x y'" into words, honouring single and double quotes.
std::vector<std::string> SplitWords(const std::string& s) {
  std::vector<std::string> out;
  std::string cur;
  bool have = false;
  char quote = 0;
  for (char c : s) {
    if (quote != 0) {
      if (c == quote) {
        quote = 0;
      } else {
        cur += c;
      }
    } else if (c == '\'' || c == '"') {
      quote = c;
      have = true;
    } else if (std::isspace(static_cast<unsigned char>(c))) {
      if (have) out.push_back(cur);
      cur.clear();
      have = false;
    } else {
      cur += c;
      have = true;
    }
  }
  if (quote != 0) throw UserError(fmt::format("--slurm-extra '{}': unbalanced quote", s));
  if (have) out.push_back(cur);
  return out;
}

void WriteText(const fs::path& path, const std::string& text) { bridge::WriteFileAtomically(path.string(), text); }

json TaskJson(const Task& t) {
  json j{{"id", t.id}, {"argv", t.argv}, {"run_dir", t.run_dir}, {"log", t.log_file}};
  if (!t.exit_file.empty()) j["exit_file"] = t.exit_file;
  return j;
}

std::string ExitFile(const Task& t) {
  return t.exit_file.empty() ? (fs::path(t.run_dir) / "task_exit.json").string() : t.exit_file;
}

Task TaskFrom(const json& j) {
  Task t;
  t.id = j.at("id").get<std::string>();
  t.argv = j.at("argv").get<std::vector<std::string>>();
  t.run_dir = j.at("run_dir").get<std::string>();
  t.log_file = j.at("log").get<std::string>();
  t.exit_file = j.value("exit_file", "");
  return t;
}

constexpr size_t kIdxWidth = 20;  // decimal digits per tasks.idx line (plus '\n')

// The cluster's MaxArraySize (scontrol show config); 1001 (Slurm's default) when unknown.
size_t ClusterMaxArraySize() {
  std::string out;
  if (RunCapture({"scontrol", "show", "config"}, &out, false) == 0) {
    std::istringstream ss(out);
    for (std::string line; std::getline(ss, line);) {
      if (line.rfind("MaxArraySize", 0) != 0) continue;
      const size_t eq = line.find('=');
      if (eq == std::string::npos) break;
      const long v = std::strtol(line.c_str() + eq + 1, nullptr, 10);
      if (v > 0) return static_cast<size_t>(v);
    }
  }
  return 1001;
}

// sbatch --parsable SCRIPT: the job id.
std::string Sbatch(const std::string& script) {
  std::string out;
  const int rc = RunCapture({"sbatch", "--parsable", script}, &out, true);
  if (rc != 0) {
    throw std::runtime_error(fmt::format("sbatch {} failed (exit {}): {}", script, rc, Trim(out)));
  }
  // "<id>" or "<id>;<cluster>", possibly after warning lines.
  std::string last;
  std::istringstream ss(out);
  for (std::string line; std::getline(ss, line);) {
    if (!Trim(line).empty()) last = Trim(line);
  }
  const std::string id = last.substr(0, last.find(';'));
  if (id.empty() || !std::all_of(id.begin(), id.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); })) {
    throw std::runtime_error(fmt::format("sbatch {}: unexpected answer '{}'", script, Trim(out)));
  }
  return id;
}

std::string Header(const std::string& job_name, const SlurmOptions& o, bool with_time) {
  std::string s = "#!/bin/bash\n";
  s += fmt::format("#SBATCH --job-name={}\n", job_name);
  if (!o.partition.empty()) s += fmt::format("#SBATCH --partition={}\n", o.partition);
  if (with_time && !o.time.empty()) s += fmt::format("#SBATCH --time={}\n", o.time);
  s += "#SBATCH --nodes=1\n#SBATCH --ntasks=1\n#SBATCH --cpus-per-task=1\n";
  for (const auto& w : SplitWords(o.extra)) {
    // sbatch reads "#SBATCH --opt=\"a b\"" with the quotes.
    if (w.find_first_of(" \t") == std::string::npos) {
      s += fmt::format("#SBATCH {}\n", w);
    } else if (const size_t eq = w.find('='); eq != std::string::npos) {
      s += fmt::format("#SBATCH {}=\"{}\"\n", w.substr(0, eq), w.substr(eq + 1));
    } else {
      s += fmt::format("#SBATCH \"{}\"\n", w);
    }
  }
  return s;
}

// What every node needs from the submitting shell's environment.
std::string Environment() {
  std::string s;
  const char* sumo = std::getenv("SUMO_HOME");
  s += fmt::format("export SUMO_HOME=\"${{SUMO_HOME:-{}}}\"\n", sumo != nullptr ? sumo : "/usr/share/sumo");
  s += fmt::format("export AUTONOVI_DATA_DIR=\"${{AUTONOVI_DATA_DIR:-{}}}\"\n", DataDir());
  return s;
}

}  // namespace

// ---------------------------------------------------------- task lists --

std::string NewSubmissionDir(const std::string& out_dir) {
  const fs::path base = fs::absolute(fs::path(out_dir) / "slurm").lexically_normal();
  fs::create_directories(base);
  for (;;) {
    long next = 1;
    for (const auto& e : fs::directory_iterator(base)) {
      const std::string n = e.path().filename().string();
      if (!n.empty() && std::all_of(n.begin(), n.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); })) {
        next = std::max(next, std::stol(n) + 1);
      }
    }
    const fs::path dir = base / std::to_string(next);
    if (fs::create_directory(dir)) {  // false: another submission took it
      fs::create_directories(dir / "logs");
      return dir.string();
    }
  }
}

std::vector<std::string> SubmissionDirs(const std::string& out_dir) {
  std::vector<std::pair<long, std::string>> dirs;
  const fs::path base = fs::path(out_dir) / "slurm";
  std::error_code ec;
  if (!fs::is_directory(base, ec)) return {};
  for (const auto& e : fs::directory_iterator(base)) {
    const std::string n = e.path().filename().string();
    if (!n.empty() && std::all_of(n.begin(), n.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); }) &&
        fs::exists(e.path() / "tasks.jsonl")) {
      dirs.emplace_back(std::stol(n), e.path().string());
    }
  }
  std::sort(dirs.begin(), dirs.end());
  std::vector<std::string> out;
  for (auto& d : dirs) out.push_back(d.second);
  return out;
}

Task ReadTask(const std::string& dir, size_t index) {
  const fs::path idx = fs::path(dir) / "tasks.idx", list = fs::path(dir) / "tasks.jsonl";
  std::ifstream fi(idx);
  if (!fi) throw std::runtime_error(fmt::format("{}: cannot open", idx.string()));
  fi.seekg(static_cast<std::streamoff>(index * (kIdxWidth + 1)));
  std::string line;
  if (!std::getline(fi, line) || line.size() != kIdxWidth) {
    throw std::runtime_error(fmt::format("{}: no task {} (the list is shorter)", idx.string(), index));
  }
  std::ifstream fl(list);
  if (!fl) throw std::runtime_error(fmt::format("{}: cannot open", list.string()));
  fl.seekg(static_cast<std::streamoff>(std::stoull(line)));
  std::string task;
  if (!std::getline(fl, task)) throw std::runtime_error(fmt::format("{}: task {} missing", list.string(), index));
  try {
    return TaskFrom(json::parse(task));
  } catch (const json::exception& e) {
    throw std::runtime_error(fmt::format("{}: task {}: {}", list.string(), index, e.what()));
  }
}

std::vector<Task> ReadTasks(const std::string& dir) {
  const fs::path list = fs::path(dir) / "tasks.jsonl";
  std::ifstream f(list);
  if (!f) throw std::runtime_error(fmt::format("{}: cannot open", list.string()));
  std::vector<Task> out;
  size_t n = 0;
  for (std::string line; std::getline(f, line);) {
    ++n;
    try {
      out.push_back(TaskFrom(json::parse(line)));
    } catch (const json::exception& e) {
      throw std::runtime_error(fmt::format("{}:{}: {}", list.string(), n, e.what()));
    }
  }
  return out;
}

std::string ArrayScript(const std::string& dir, size_t first, size_t count, const SlurmOptions& o,
                        const std::string& exe) {
  std::string s = Header(o.job_name, o, true);
  const std::string range = count == 1 ? "0" : fmt::format("0-{}", count - 1);
  s += fmt::format("#SBATCH --array={}{}\n", range, o.max_parallel > 0 ? fmt::format("%{}", o.max_parallel) : "");
  s += fmt::format("#SBATCH --output={}/logs/%A_%a.out\n", dir);
  s += fmt::format("# Array task i runs task {} + i of {}/tasks.jsonl: one run, one process, one SUMO.\n", first,
                   dir);
  s += Environment();
  s += fmt::format("exec {} task {} $(( {} + SLURM_ARRAY_TASK_ID ))\n", ShellQuote(exe), ShellQuote(dir), first);
  return s;
}

namespace {
void SubmitScripts(SlurmSubmission& sub, size_t ntasks, const std::vector<std::string>& collect_argv,
                   const SlurmOptions& o);
}  // namespace

SlurmSubmission SubmitToSlurm(const std::string& dir_in, const std::vector<Task>& tasks,
                              const std::vector<std::string>& collect_argv, const SlurmOptions& o) {
  SlurmSubmission sub;
  sub.dir = fs::absolute(dir_in).lexically_normal().string();
  sub.tasks = tasks.size();
  const fs::path dir(sub.dir);
  fs::create_directories(dir / "logs");
  // The task list and its index.
  {
    std::string list, idx;
    for (const Task& t : tasks) {
      idx += fmt::format("{:0{}d}\n", list.size(), kIdxWidth);
      list += TaskJson(t).dump() + "\n";
      std::error_code ec;
      fs::create_directories(t.run_dir);
      fs::create_directories(fs::path(t.log_file).parent_path(), ec);
      fs::remove(ExitFile(t), ec);  // from an earlier submission
    }
    WriteText(dir / "tasks.jsonl", list);
    WriteText(dir / "tasks.idx", idx);
  }
  try {
    SubmitScripts(sub, tasks.size(), collect_argv, o);
  } catch (...) {
    // Nothing half-submitted stays behind: cancel what was queued, drop the directory.
    std::vector<std::string> ids = sub.array_job_ids;
    if (!sub.collect_job_id.empty()) ids.push_back(sub.collect_job_id);
    if (!ids.empty()) {
      ids.insert(ids.begin(), "scancel");
      RunCapture(ids, nullptr);
    }
    std::error_code ec;
    fs::remove_all(dir, ec);
    throw;
  }
  bridge::WriteJsonFile((dir / "submission.json").string(),
                        json{{"tasks", sub.tasks},
                             {"array_job_ids", sub.array_job_ids},
                             {"collect_job_id", sub.collect_job_id},
                             {"array_scripts", sub.array_scripts},
                             {"collect_script", sub.collect_script},
                             {"created", static_cast<long long>(std::time(nullptr))}});
  return sub;
}

namespace {

void SubmitScripts(SlurmSubmission& sub, size_t ntasks, const std::vector<std::string>& collect_argv,
                   const SlurmOptions& o) {
  const fs::path dir(sub.dir);
  const std::string exe = o.self_executable.empty() ? SelfExecutable() : o.self_executable;
  // Arrays of at most MaxArraySize tasks. With a parallel limit K and more
  // than one array, each array waits for the one before (afterany), so K holds
  // for the whole list (Slurm's %K is per array).
  const size_t chunk = o.max_array_size > 0 ? static_cast<size_t>(o.max_array_size) : ClusterMaxArraySize();
  for (size_t first = 0, k = 0; first < ntasks; first += chunk, ++k) {
    const size_t count = std::min(chunk, ntasks - first);
    const bool chunked = ntasks > chunk;
    const fs::path script = dir / (chunked ? fmt::format("array.sbatch.{}", k) : std::string("array.sbatch"));
    std::string text = ArrayScript(sub.dir, first, count, o, exe);
    if (chunked && o.max_parallel > 0 && !sub.array_job_ids.empty()) {
      text.insert(text.find("#SBATCH --array"), fmt::format("#SBATCH --dependency=afterany:{}\n", sub.array_job_ids.back()));
    }
    WriteText(script, text);
    sub.array_scripts.push_back(script.string());
    sub.array_job_ids.push_back(Sbatch(script.string()));
  }
  // The collect job.
  {
    SlurmOptions co = o;
    if (!o.collect_time.empty()) co.time = o.collect_time;
    std::string s = Header(o.job_name + "-collect", co, true);
    if (!sub.array_job_ids.empty()) {
      std::string dep = "afterany";
      for (const auto& id : sub.array_job_ids) dep += ":" + id;
      s += fmt::format("#SBATCH --dependency={}\n", dep);
    }
    s += fmt::format("#SBATCH --output={}/collect.out\n", sub.dir);
    s += "# Runs after every array task ended (done, failed or cancelled): writes the aggregates.\n";
    s += Environment();
    std::string cmd = "exec";
    for (const auto& a : collect_argv) cmd += " " + ShellQuote(a);
    s += cmd + "\n";
    sub.collect_script = (dir / "collect.sbatch").string();
    WriteText(sub.collect_script, s);
    sub.collect_job_id = Sbatch(sub.collect_script);
  }
}

}  // namespace

// ---------------------------------------------------------------- task --

namespace {
volatile sig_atomic_t g_child = 0;
void Forward(int sig) {
  if (g_child > 0) kill(static_cast<pid_t>(g_child), sig);
}
}  // namespace

int RunTask(const std::string& dir, size_t index) {
  const Task t = ReadTask(dir, index);
  if (t.argv.empty()) throw std::runtime_error(fmt::format("{}: task {} has no command", dir, index));
  fs::create_directories(t.run_dir);
  std::error_code ec;
  fs::create_directories(fs::path(t.log_file).parent_path(), ec);
  const int fd = open(t.log_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error(fmt::format("cannot open {}: {}", t.log_file, std::strerror(errno)));
  std::vector<char*> argv;
  for (const auto& a : t.argv) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const auto t0 = std::chrono::steady_clock::now();
  struct sigaction sa {};
  sa.sa_handler = Forward;
  sigemptyset(&sa.sa_mask);
  for (int sig : {SIGTERM, SIGINT, SIGHUP, SIGUSR1, SIGUSR2}) sigaction(sig, &sa, nullptr);
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error(fmt::format("fork: {}", std::strerror(errno)));
  if (pid == 0) {
    for (int sig : {SIGTERM, SIGINT, SIGHUP, SIGUSR1, SIGUSR2}) signal(sig, SIG_DFL);
    dup2(fd, STDOUT_FILENO);
    dup2(fd, STDERR_FILENO);
    execv(argv[0], argv.data());
    const std::string msg = fmt::format("cannot execute {}: {}\n", t.argv[0], std::strerror(errno));
    (void)!write(STDERR_FILENO, msg.data(), msg.size());
    _exit(127);
  }
  g_child = pid;
  close(fd);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) throw std::runtime_error(fmt::format("waitpid: {}", std::strerror(errno)));
  }
  ChildResult r;
  if (WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::string job;
  if (const char* a = std::getenv("SLURM_ARRAY_JOB_ID")) {
    const char* i = std::getenv("SLURM_ARRAY_TASK_ID");
    job = fmt::format("{}_{}", a, i != nullptr ? i : "?");
  } else if (const char* j = std::getenv("SLURM_JOB_ID")) {
    job = j;
  }
  char host[256] = {0};
  gethostname(host, sizeof(host) - 1);
  WriteTaskExit(ExitFile(t), {r, true, job, host, dir, index});
  return r.signal != 0 ? 128 + r.signal : r.exit_code;
}

void WriteTaskExit(const std::string& path, const TaskExit& e) {
  json j{{"exit_code", e.result.exit_code}, {"signal", e.result.signal}, {"wall_s", e.result.wall_s}};
  if (e.array_task) {
    j["slurm_job"] = e.slurm_job;
    j["host"] = e.host;
    j["task"] = e.task;
    j["submission"] = e.submission;
  }
  bridge::WriteJsonFile(path, bridge::RoundByUnit(j));
}

std::optional<ChildResult> ReadTaskExit(const std::string& run_dir) {
  std::ifstream f(fs::path(run_dir) / "task_exit.json");
  if (!f) f.open(fs::path(run_dir) / "exit.json");
  if (!f) return std::nullopt;
  try {
    const json j = json::parse(f);
    ChildResult r;
    r.exit_code = j.at("exit_code").get<int>();
    r.signal = j.at("signal").get<int>();
    r.wall_s = j.value("wall_s", 0.0);
    return r;
  } catch (const json::exception&) {
    return std::nullopt;
  }
}

// -------------------------------------------------------------- status --

namespace {

bool LockHeld(const fs::path& lock) {
  const int fd = open(lock.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  const bool held = flock(fd, LOCK_EX | LOCK_NB) != 0;
  close(fd);
  return held;
}

struct RunState {
  std::string state;  // done, running, interrupted, failed, not started
  std::string error;
};

RunState StateOf(const std::string& run_dir) {
  const fs::path d(run_dir);
  const std::optional<RunStatus> status = ReadRunStatus(run_dir);
  const std::optional<ChildResult> exit = ReadTaskExit(run_dir);
  auto how = [&]() {
    if (!exit) return std::string();
    return exit->signal != 0 ? fmt::format("killed by signal {}", exit->signal)
                             : fmt::format("exit code {}", exit->exit_code);
  };
  const std::string st = status ? status->state : "";
  if (st == "done" && RunFinished(run_dir)) return {"done", ""};
  if (st == "failed") {
    std::string e = status->error;
    if (exit) e += " (" + how() + ")";
    return {"failed", e};
  }
  if (st == "interrupted") {  // SIGINT/SIGTERM (Slurm's at the time limit) stopped it
    return {"interrupted", (status->error.empty() ? std::string("interrupted") : status->error) + "; the next submission redoes it"};
  }
  if (st == "running") {
    if (LockHeld(d / ".sweep.lock")) return {"running", ""};
    if (exit) return {"failed", "ended while running, " + how()};
    if (fs::exists(d / ".sweep.lock")) return {"interrupted", "its process is gone (killed?); the next submission redoes it"};
    return {"running", ""};
  }
  if (exit && (exit->exit_code != 0 || exit->signal != 0)) {
    return {"failed", "ended before the run started, " + how() + "; see " + (d / "stdout.log").string()};
  }
  return {"not started", ""};
}

}  // namespace

std::string StatusReport(const std::string& out_dir) {
  if (!bridge::IsDirectoryPath(out_dir)) throw UserError(fmt::format("{}: no such output directory", out_dir));
  // Every run directory: OUT/runs/* and the task lists of the submissions.
  std::vector<std::string> dirs;
  std::set<std::string> seen;
  auto add = [&](const fs::path& p) {
    const std::string key = fs::weakly_canonical(p).string();
    if (seen.insert(key).second) dirs.push_back(p.string());
  };
  std::error_code ec;
  if (fs::is_directory(fs::path(out_dir) / "runs", ec)) {
    std::vector<fs::path> runs;
    for (const auto& e : fs::directory_iterator(fs::path(out_dir) / "runs")) {
      if (e.is_directory()) runs.push_back(e.path());
    }
    std::sort(runs.begin(), runs.end());
    for (const auto& r : runs) add(r);
  }
  const std::vector<std::string> subs = SubmissionDirs(out_dir);
  for (const auto& s : subs) {
    try {
      for (const Task& t : ReadTasks(s)) add(t.run_dir);
    } catch (const std::exception&) {
    }
  }
  std::map<std::string, int> count;
  std::vector<std::pair<std::string, RunState>> bad;
  for (const auto& d : dirs) {
    const RunState r = StateOf(d);
    ++count[r.state];
    if (r.state == "failed" || r.state == "interrupted") bad.emplace_back(d, r);
  }
  std::string out = fmt::format("{}: {} runs: {} done, {} running, {} failed, {} interrupted, {} not started\n",
                                out_dir, dirs.size(), count["done"], count["running"], count["failed"],
                                count["interrupted"], count["not started"]);
  for (const auto& [d, r] : bad) out += fmt::format("  {} {}: {}\n", r.state == "failed" ? "FAILED" : "INTERRUPTED", fs::path(d).filename().string(), r.error);
  if (subs.empty()) return out;
  // The queue, when this machine can ask Slurm.
  std::map<std::string, std::string> job_sub;  // job id -> submission dir
  std::map<std::string, std::string> collect_of;
  for (const auto& s : subs) {
    try {
      std::ifstream f(fs::path(s) / "submission.json");
      const json j = json::parse(f);
      for (const auto& id : j.at("array_job_ids")) job_sub[id.get<std::string>()] = s;
      const std::string c = j.value("collect_job_id", "");
      if (!c.empty()) {
        job_sub[c] = s;
        collect_of[s] = c;
      }
    } catch (const std::exception&) {
    }
  }
  std::string ids;
  for (const auto& [id, s] : job_sub) ids += (ids.empty() ? "" : ",") + id;
  std::string q;
  const int rc = ids.empty() ? 1 : RunCapture({"squeue", "-h", "-r", "-j", ids, "-o", "%i|%T|%r"}, &q, false);
  if (rc == 127) return out + "slurm: squeue is not on PATH here; queue state unknown\n";
  std::map<std::string, std::map<std::string, int>> states;  // submission -> state -> count
  std::map<std::string, std::string> collect_state;
  std::istringstream ss(q);
  for (std::string line; std::getline(ss, line);) {
    std::vector<std::string> f;
    std::stringstream ls(line);
    for (std::string c; std::getline(ls, c, '|');) f.push_back(c);
    if (f.size() < 2) continue;
    const std::string base = f[0].substr(0, f[0].find('_'));
    auto it = job_sub.find(base);
    if (it == job_sub.end()) continue;
    if (collect_of[it->second] == base) {
      collect_state[it->second] = f[1] + (f.size() > 2 && f[2] != "None" ? " (" + f[2] + ")" : "");
    } else {
      ++states[it->second][f[1]];
    }
  }
  for (const auto& s : subs) {
    std::string line;
    for (const auto& [st, n] : states[s]) line += fmt::format("{}{} {}", line.empty() ? "" : ", ", n, st);
    if (line.empty()) line = "no array task queued";
    const std::string c = collect_state.count(s) ? collect_state[s] : "not queued (finished)";
    out += fmt::format("slurm {}: {}; collect job {} {}\n", s, line, collect_of[s], c);
  }
  return out;
}

}  // namespace autonovi::experiments
