#include "bridge/run_output.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <system_error>
#include <sstream>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>

namespace autonovi::bridge {

std::string CsvField(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::string CsvNumber(double v, int decimals) { return fmt::format("{:.{}f}", v, decimals); }

void CsvWriter::Open(const std::string& path, const std::vector<std::string>& header) {
  Close();
  f_ = std::fopen(path.c_str(), "w");
  if (!f_) throw std::runtime_error(fmt::format("{}: cannot write: {}", path, std::strerror(errno)));
  path_ = path;
  columns_ = header.size();
  Row(header);
}

void CsvWriter::Row(const std::vector<std::string>& fields) {
  if (!f_) throw std::logic_error("CsvWriter::Row on a closed writer");
  if (fields.size() != columns_) {
    throw std::invalid_argument(
        fmt::format("{}: row has {} fields, header has {}", path_, fields.size(), columns_));
  }
  std::string line;
  for (size_t i = 0; i < fields.size(); ++i) {
    if (i) line += ',';
    line += CsvField(fields[i]);
  }
  line += '\n';
  if (std::fwrite(line.data(), 1, line.size(), f_) != line.size() || std::fflush(f_) != 0) {
    throw std::runtime_error(fmt::format("{}: write failed: {}", path_, std::strerror(errno)));
  }
}

void CsvWriter::Close() {
  if (f_) std::fclose(f_);
  f_ = nullptr;
}

int CheckRunDirSchemaVersion(const nlohmann::json& config, const std::string& path) {
  if (!config.is_object() || !config.contains("schema_version")) return 1;
  const nlohmann::json& v = config["schema_version"];
  if (v.is_number_integer() && v.get<long>() >= 1 && v.get<long>() <= kRunDirSchemaVersion) {
    return static_cast<int>(v.get<long>());
  }
  throw std::runtime_error(fmt::format("{}: schema_version {} is not known (this build reads 1 to {})", path, v.dump(),
                                       kRunDirSchemaVersion));
}

std::vector<std::string> SplitCsvLine(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        out.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        out.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.emplace_back();
    } else if (c != '\r') {
      out.back() += c;
    }
  }
  return out;
}

size_t CsvTable::Col(const std::string& name) const {
  for (size_t i = 0; i < header.size(); ++i) {
    if (header[i] == name) return i;
  }
  throw std::runtime_error(fmt::format("{}:1: no column '{}'", path, name));
}

std::string CsvTable::Where(size_t row) const { return fmt::format("{}:{}", path, lines.at(row)); }

double CsvTable::Number(size_t row, size_t col) const {
  const std::string& cell = rows.at(row).at(col);
  char* end = nullptr;
  const double v = std::strtod(cell.c_str(), &end);
  if (cell.empty() || end != cell.c_str() + cell.size() || !std::isfinite(v)) {
    throw std::runtime_error(fmt::format("{}: {} '{}' is not a number", Where(row), header.at(col), cell));
  }
  return v;
}

bool CsvTable::Flag(size_t row, size_t col) const {
  const std::string& cell = rows.at(row).at(col);
  if (cell != "0" && cell != "1") {
    throw std::runtime_error(fmt::format("{}: {} '{}' is not 0 or 1", Where(row), header.at(col), cell));
  }
  return cell == "1";
}

CsvTable ReadCsvTable(const std::string& path, std::vector<std::string>* warnings) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error(fmt::format("{}: missing or unreadable", path));
  std::ostringstream ss;
  ss << f.rdbuf();
  const std::string all = ss.str();
  CsvTable t;
  t.path = path;
  size_t start = 0;
  int line = 0;
  bool have_header = false;
  while (start < all.size()) {
    const size_t nl = all.find('\n', start);
    if (nl == std::string::npos) {
      if (warnings != nullptr) {
        warnings->push_back(fmt::format("{}: last line is incomplete (run killed while writing): ignored", path));
      }
      break;
    }
    ++line;
    const std::string text = all.substr(start, nl - start);
    start = nl + 1;
    if (text.empty() || text == "\r") continue;
    std::vector<std::string> fields = SplitCsvLine(text);
    if (!have_header) {
      t.header = std::move(fields);
      have_header = true;
      continue;
    }
    if (fields.size() != t.header.size()) {
      throw std::runtime_error(
          fmt::format("{}:{}: {} fields, the header has {}", path, line, fields.size(), t.header.size()));
    }
    t.rows.push_back(std::move(fields));
    t.lines.push_back(line);
  }
  if (!have_header) throw std::runtime_error(fmt::format("{}: empty file (no header)", path));
  return t;
}

bool PathExists(const std::string& path) {
  std::error_code ec;
  return std::filesystem::exists(path, ec) && !ec;
}

bool IsDirectoryPath(const std::string& path) {
  std::error_code ec;
  return std::filesystem::is_directory(path, ec) && !ec;
}

void WriteFileAtomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(fmt::format("{}: cannot write: {}", path, std::strerror(errno)));
    out << text;
    if (!out.flush()) throw std::runtime_error(fmt::format("{}: write failed: {}", path, std::strerror(errno)));
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    throw std::runtime_error(fmt::format("{}: cannot rename to {}: {}", tmp, path, std::strerror(errno)));
  }
}

std::string JsonText(const nlohmann::json& j) {
  return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

void WriteJsonFile(const std::string& path, const nlohmann::json& j) { WriteFileAtomically(path, JsonText(j)); }

namespace {

// Decimals of `unit` (the text after a key's last '_'), -1 when it is not a
// unit: 4 significant digits.
int UnitDecimals(const std::string& unit) {
  static const std::pair<const char*, int> kUnits[] = {
      {"s", 3}, {"ms", 3}, {"m", 3}, {"mps", 3}, {"mps2", 3}, {"mps3", 3}, {"rad", 4}, {"radps", 4}, {"radps2", 4}};
  for (const auto& [name, decimals] : kUnits) {
    if (unit == name) return decimals;
  }
  return -1;
}

std::string UnitOf(const std::string& key) {
  const size_t u = key.rfind('_');
  return u == std::string::npos ? "" : key.substr(u + 1);
}

void RoundInto(nlohmann::json& j, const std::string& unit_key) {
  if (j.is_number_float()) {
    j = RoundForUnit(unit_key, j.get<double>());
  } else if (j.is_array()) {
    for (auto& e : j) RoundInto(e, unit_key);
  } else if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) {
      RoundInto(it.value(), UnitDecimals(UnitOf(it.key())) >= 0 ? it.key() : unit_key);
    }
  }
}

}  // namespace

double RoundForUnit(const std::string& unit_key, double v) {
  if (!std::isfinite(v)) return v;
  const int decimals = UnitDecimals(UnitOf(unit_key));
  // fmt prints the exact binary value correctly rounded to the decimals;
  // strtod returns the double nearest to that decimal.
  const std::string text = decimals >= 0 ? fmt::format("{:.{}f}", v, decimals) : fmt::format("{:.3e}", v);
  const double r = std::strtod(text.c_str(), nullptr);
  return r == 0.0 ? 0.0 : r;
}

nlohmann::json RoundByUnit(const nlohmann::json& j) {
  nlohmann::json out = j;
  RoundInto(out, "");
  return out;
}

}  // namespace autonovi::bridge
