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

// Writes `j` (pretty-printed) to `path` via a temporary file and rename, so
// the file is always either the old or the new complete document.
void WriteJsonFile(const std::string& path, const nlohmann::json& j);

}  // namespace autonovi::bridge
