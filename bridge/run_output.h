// Output writers of a run directory. Every row is flushed to the OS as it is
// written, so a crash (of this process or of SUMO) loses at most the row of
// the current step, and what was written stays a well-formed CSV.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace autonovi::bridge {

// Quotes a CSV field when it contains a comma, quote or newline (RFC 4180).
std::string CsvField(const std::string& s);
// Fixed-precision number for CSV ("%.6g" would lose centimetres at 1 km).
std::string CsvNumber(double v, int decimals = 4);

class CsvWriter {
 public:
  CsvWriter() = default;
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;
  ~CsvWriter() { Close(); }

  // Creates/truncates `path` and writes the header. Throws std::runtime_error
  // naming the path when it cannot be written.
  void Open(const std::string& path, const std::vector<std::string>& header);
  // Writes one row (fields are escaped) and flushes. Throws std::invalid_argument
  // when the number of fields differs from the header's.
  void Row(const std::vector<std::string>& fields);
  void Close();
  bool is_open() const { return f_ != nullptr; }
  const std::string& path() const { return path_; }

 private:
  std::FILE* f_ = nullptr;
  std::string path_;
  size_t columns_ = 0;
};

// Version of the run-directory layout (file names, CSV columns, JSON keys;
// experiments/run_dir.h lists them), written as config.json "schema_version".
// The rule: it is raised whenever a file gains a key or column, and the
// change is listed here. Readers accept every version from 1 to this one: a
// key added after a directory's version may be absent there and reads as
// unknown (n/a); a key of the directory's own version must be there. Any
// other version is refused with an error naming the file.
//   1  the layout when versioning began (directories without schema_version
//      are read as this)
//   2  metrics.json gains sumo_warnings, sumo_emergency_braking_warnings,
//      min_ttc_actor, min_ttc_time_s, ssm_min_ttc_foe, ssm_min_ttc_time_s
//      and comfort
//   3  config.json run_info gains ride (the ride envelope, --ride)
constexpr int kRunDirSchemaVersion = 3;

// Columns of ego_log.csv as the session writes it: these, then
// SessionConfig::ego_log_extra_columns. (collisions.csv and
// sumo_collisions.csv: bridge/session_files.h; experiments/run_dir.h lists
// every file; experiments/run_dir_schema.json repeats the columns for the
// scripts.)
inline const std::vector<std::string>& EgoLogBaseColumns() {
  static const std::vector<std::string> c = {"time_s",       "x_m",      "y_m",        "heading_rad", "speed_mps",
                                             "accel_mps2",   "steering_rad", "behavior", "planner_ms",  "lane"};
  return c;
}

// config.json's "schema_version" (`path` names the file in the error): 1
// when absent (a directory written before versioning); an integer from 1 to
// kRunDirSchemaVersion as it is; anything else throws std::runtime_error
// "<path>: schema_version <v> is not known (this build reads 1 to <k>)".
int CheckRunDirSchemaVersion(const nlohmann::json& config, const std::string& path);

// Splits one CSV line into its fields (RFC 4180: a quoted field may hold
// commas and doubled quotes; a trailing comma is a last empty field; '\r' is
// dropped). The one CSV splitter of the project's readers.
std::vector<std::string> SplitCsvLine(const std::string& line);

// A CSV file of a run directory, read whole: the header and every complete
// row, each with as many fields as the header.
struct CsvTable {
  std::string path;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<int> lines;  // the file's line (1-based) of each row

  // Index of column `name`; throws std::runtime_error "<path>:1: no column '<name>'".
  size_t Col(const std::string& name) const;
  // "<path>:<line>" of row i, for errors.
  std::string Where(size_t row) const;
  // Cell (row, col) as a finite number; throws std::runtime_error
  // "<path>:<line>: <column> '<cell>' is not a number".
  double Number(size_t row, size_t col) const;
  // Cell (row, col) as "0" or "1"; anything else throws as Number does.
  bool Flag(size_t row, size_t col) const;
};

// Reads `path` split by SplitCsvLine. Empty lines are skipped. A last line
// without '\n' (a run killed while writing it) is dropped, with a warning
// added to `warnings` when given. Throws std::runtime_error naming the file
// when it is missing or has no header, and naming the line when a row's
// number of fields differs from the header's.
CsvTable ReadCsvTable(const std::string& path, std::vector<std::string>* warnings = nullptr);

// Writes `text` to `path` via `path`.tmp and rename(2), so a reader (or a run
// killed meanwhile) sees either the old or the new complete file, never a
// part. Throws std::runtime_error naming the file when it cannot be written.
void WriteFileAtomically(const std::string& path, const std::string& text);

// Whether `path` names an existing file or directory (PathExists) or an
// existing directory (IsDirectoryPath). A path the system cannot look up
// (a name longer than NAME_MAX or PATH_MAX, a parent without search
// permission, a symlink loop) names nothing that can be opened, so it counts
// as absent: these never throw. A path from a user's file or command line is
// checked with these, so that its reader's error names the file and the option
// instead of std::filesystem's "status: File name too long".
bool PathExists(const std::string& path);
bool IsDirectoryPath(const std::string& path);

// `j` pretty-printed (2 spaces) with a final newline; strings may come from a
// user's files: invalid UTF-8 becomes U+FFFD instead of failing.
std::string JsonText(const nlohmann::json& j);

// WriteFileAtomically(path, JsonText(j)).
void WriteJsonFile(const std::string& path, const nlohmann::json& j);

// Precision of the measured numbers a run directory's JSON files hold
// (metrics.json, summary.json, the demand of sweep_run.json, exit.json,
// task_exit.json), by the unit their key names after its last '_':
//   s                      1 ms    (3 decimals)
//   ms                     1 us    (3 decimals)
//   m, mps, mps2, mps3     1 mm, 1 mm/s, ... (3 decimals)
//   rad, radps, radps2     0.1 mrad, 0.1 mrad/s, ... (4 decimals)
//   anything else          4 significant digits (ratios, unitless values)
// Each is finer than what a result can depend on: SUMO's step is a whole
// number of milliseconds, its outputs (fcd.xml) carry centimetres, and
// 0.1 mrad turns a point 10 m away by 1 mm. And each is coarse enough to
// drop the binary noise of a sum (113.70000000000002 s is written 113.7).
// Integers (counts) are written as they are. The inputs of a run (config.json, the
// sweep parameters of sweep_run.json) are not rounded: they reproduce it.
//
// `v` rounded to the precision of `unit_key`'s unit (correctly rounded
// decimal, then the nearest double; -0 becomes 0); NaN and infinities as
// they are.
double RoundForUnit(const std::string& unit_key, double v);
// `j` with every floating-point number rounded by RoundForUnit. A number's
// unit is named by its own key, else by the nearest enclosing key with a
// known unit ("min_gap_m": {"vehicle": ...} is in metres; array elements
// take their array's key); numbers under no unit key are unitless.
nlohmann::json RoundByUnit(const nlohmann::json& j);

}  // namespace autonovi::bridge
