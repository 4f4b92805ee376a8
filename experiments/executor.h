// Where the runs of a sweep, suite or corpus execute (issue 13).
//
// A caller turns its grid into a list of Tasks (one process each: argv, its
// run directory and its log file) and hands the list to an executor:
//
//   local  (the default) RunTasksLocally: N child processes at a time on this
//          machine (experiments/process_pool.h); the caller aggregates after.
//   slurm  SubmitToSlurm: the task list goes into a submission directory
//          OUT/slurm/<n>/ on the shared filesystem, one job array runs it
//          (array task i runs `autonovi task OUT/slurm/<n> i`: task i of the
//          list, one process and one SUMO), and a collect job that depends on
//          the whole array (--dependency=afterany) runs the caller's collect
//          command, which writes the same aggregates the local executor
//          writes. Nothing of ours stays running: no daemon, no polling.
//
// Submission directory OUT/slurm/<n>/ (n = 1, 2, ...: one per submission, so
// tasks of an earlier submission that still run keep reading their own list):
//   tasks.jsonl      one JSON object per line: {"id", "argv", "run_dir", "log"}
//   tasks.idx        byte offset of line i of tasks.jsonl, a fixed-width
//                    decimal per line, so task i is found with two seeks
//   array.sbatch     the job array script (arrays.sbatch.<k> when the list is
//                    longer than the cluster's MaxArraySize allows: chunks)
//   collect.sbatch   the collect job script
//   submission.json  {"tasks", "array_job_ids", "collect_job_id", "created"}
//   logs/            Slurm's own output of each array task (what happened
//                    before the run's own log was opened)
// Each run directory gets task_exit.json {"exit_code", "signal", "wall_s",
// "slurm_job"} from `autonovi task` when its process ends (Task::exit_file
// names another file).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "experiments/process_pool.h"

namespace CLI {
class App;
}

namespace autonovi::experiments {

struct Task {
  std::string id;                 // the run's name (status lines, logs)
  std::vector<std::string> argv;  // argv[0]: the executable (absolute path under slurm)
  std::string run_dir;
  std::string log_file;           // stdout + stderr of the process
  // Where `autonovi task` records how the process ended; "": RUN_DIR/task_exit.json.
  std::string exit_file;
};

struct SlurmOptions {
  std::string partition;       // --partition; "": the cluster's default partition
  std::string time;            // --time of each array task; "": the partition's default
  std::string collect_time;    // --time of the collect job; "": the same as `time`
  int max_parallel = 0;        // K of --array=0-(n-1)%K; <= 0: no limit of ours
  std::string extra;           // further sbatch options ("--account=a --qos=b"), one #SBATCH line each
  std::string job_name = "autonovi";
  int max_array_size = 0;      // tasks per array; <= 0: the cluster's MaxArraySize
  std::string self_executable; // the autonovi binary the jobs run; "": this executable
};

struct ExecutorOptions {
  std::string kind = "local";  // "local" or "slurm"
  int jobs = 0;                // local: processes at a time; <= 0: the number of cores
  SlurmOptions slurm;
};

// Adds --executor, --slurm-partition, --slurm-time, --slurm-max-parallel,
// --slurm-extra (and the hidden --slurm-array-size) to a sub-command.
void AddExecutorOptions(CLI::App& app, ExecutorOptions* options);
// Throws UserError for an unknown executor or bad slurm option.
void ValidateExecutor(const ExecutorOptions& options);

// Local: every task, at most `jobs` at a time (<= 0: the number of cores);
// on_done(k, result) as task k ends. Returns the results in task order.
std::vector<ChildResult> RunTasksLocally(const std::vector<Task>& tasks, int jobs,
                                         const std::function<void(size_t, const ChildResult&)>& on_done);

// A new, empty submission directory OUT/slurm/<n>/ (absolute path). The
// caller may put what its collect command needs there (the grid) before
// calling SubmitToSlurm.
std::string NewSubmissionDir(const std::string& out_dir);

struct SlurmSubmission {
  std::string dir;                         // the submission directory
  std::vector<std::string> array_job_ids;  // one per chunk of at most max_array_size tasks
  std::string collect_job_id;
  std::vector<std::string> array_scripts;
  std::string collect_script;
  size_t tasks = 0;
};

// Writes the task list and the scripts into `submission_dir`, removes stale
// task_exit.json files, submits the array(s) and the collect job running
// `collect_argv` (after every array task ended, whatever its outcome; with
// no task, at once). Throws std::runtime_error with sbatch's message when a
// submission fails.
SlurmSubmission SubmitToSlurm(const std::string& submission_dir, const std::vector<Task>& tasks,
                              const std::vector<std::string>& collect_argv, const SlurmOptions& options);

// The sbatch script of one array (what SubmitToSlurm writes; README shows one).
std::string ArrayScript(const std::string& submission_dir, size_t first, size_t count,
                        const SlurmOptions& options, const std::string& self_executable);

// Task `index` of a submission directory's list (std::runtime_error naming
// the file when it is missing or shorter).
Task ReadTask(const std::string& submission_dir, size_t index);
// Every task of a submission directory, in order.
std::vector<Task> ReadTasks(const std::string& submission_dir);
// The submission directories of OUT, oldest first.
std::vector<std::string> SubmissionDirs(const std::string& out_dir);

// `autonovi task DIR I`: runs task I of DIR's list as a child process (stdout
// and stderr to its log), forwards SIGTERM / SIGINT (scancel, time limit) to
// it, waits, writes RUN_DIR/task_exit.json and returns the child's exit code
// (128 + signal when killed).
int RunTask(const std::string& submission_dir, size_t index);

// How a run's process ended: RUN_DIR/task_exit.json (written by `autonovi
// task`) and RUN_DIR/exit.json (written by `corpus run` for each local child)
// hold the same object, {"exit_code", "signal", "wall_s"} and, for an array
// task, where it ran ("slurm_job", "host", "task", "submission"). wall_s is
// rounded to 1 ms (bridge::RoundByUnit).
struct TaskExit {
  ChildResult result;
  bool array_task = false;  // the fields below are written only for an array task
  std::string slurm_job, host, submission;
  size_t task = 0;
};
// Writes `path` atomically.
void WriteTaskExit(const std::string& path, const TaskExit& exit);
// RUN_DIR/task_exit.json (else RUN_DIR/exit.json) as a ChildResult; nullopt
// when absent or unreadable.
std::optional<ChildResult> ReadTaskExit(const std::string& run_dir);

// `autonovi status OUT`: progress from the run directories (OUT/runs/* and
// every submission's task list), failed runs with their error, and the queue
// state of OUT's Slurm jobs when squeue is on PATH. Returns the text.
std::string StatusReport(const std::string& out_dir);

// Runs argv (no shell), returns its exit code and stdout (+ stderr when
// merge_stderr). Exit code 127 when it cannot be executed.
int RunCapture(const std::vector<std::string>& argv, std::string* output, bool merge_stderr = true);

}  // namespace autonovi::experiments
