#include "experiments/sumocfg.h"


#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <system_error>

#include <fmt/format.h>
#include <tinyxml2.h>

#include "bridge/run_output.h"
#include "experiments/cli_registry.h"
#include "experiments/process_pool.h"

namespace autonovi::experiments {

namespace fs = std::filesystem;

namespace {

// A configuration is a few dozen lines; anything far larger is not one.
constexpr size_t kMaxConfigBytes = 1 << 20;

std::vector<std::string> SplitList(const std::string& s) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s) {
    if (c == ',' || c == ' ' || c == '\t' || c == '\n') {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
    } else {
      cur.push_back(c);
    }
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

// SUMO time values: seconds ("100", "0.5") or h:m:s / d:h:m:s.
std::optional<double> ParseTime(const std::string& v) {
  std::vector<double> parts;
  std::stringstream ss(v);
  std::string tok;
  while (std::getline(ss, tok, ':')) {
    char* end = nullptr;
    const double x = std::strtod(tok.c_str(), &end);
    if (tok.empty() || end == tok.c_str() || *end != '\0' || !std::isfinite(x)) return std::nullopt;
    parts.push_back(x);
  }
  if (parts.empty() || parts.size() > 4) return std::nullopt;
  static const double kScale[] = {1.0, 60.0, 3600.0, 86400.0};
  double t = 0.0;
  for (size_t i = 0; i < parts.size(); ++i) t += parts[parts.size() - 1 - i] * kScale[i];
  return t;
}

std::string Resolve(const std::string& base_dir, const std::string& p) {
  fs::path path(p);
  if (path.is_relative()) path = fs::path(base_dir) / path;
  return path.lexically_normal().string();
}

// The line of `file` where option `name` is set, 0 when not found.
int LineOfOption(const std::string& file, const std::string& name) {
  std::ifstream f(file);
  std::string line;
  int n = 0;
  while (std::getline(f, line)) {
    ++n;
    if (line.find("<" + name) != std::string::npos) return n;
  }
  return 0;
}

std::string ReadSmallFile(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::string s;
  char buf[4096];
  while (f.read(buf, sizeof buf) || f.gcount() > 0) {
    s.append(buf, static_cast<size_t>(f.gcount()));
    if (s.size() > kMaxConfigBytes) break;
  }
  return s;
}

// SUMO's first error message in its output, and the user-file line it points at.
std::string SumoRejection(const std::string& cfg, const std::string& log) {
  std::vector<std::string> errors;
  std::stringstream ss(log);
  std::string line;
  while (std::getline(ss, line)) {
    if (line.rfind("Error: ", 0) == 0) errors.push_back(line.substr(7));
  }
  int line_no = 0;
  static const std::regex kAt(R"(At line/column (\d+)/(\d+))");
  static const std::regex kNoOption(R"(No option with the name '([^']+)' exists)");
  std::smatch m;
  std::string problem;
  for (const std::string& e : errors) {
    if (std::regex_search(e, m, kAt)) {
      line_no = std::stoi(m[1].str());
      continue;
    }
    if (e.rfind("Could not load configuration", 0) == 0 || e.empty()) continue;
    if (problem.empty()) problem = e;
    if (std::regex_search(e, m, kNoOption)) line_no = LineOfOption(cfg, m[1].str());
  }
  if (problem.empty()) problem = errors.empty() ? "SUMO rejects the configuration" : errors.front();
  return fmt::format("{}:{}: {}", cfg, line_no, problem);
}

// Every file the configuration names must exist; line_of(option) says where.
template <class LineOf>
void CheckFilesExist(const SumoConfig& c, const LineOf& line_of) {
  if (!bridge::PathExists(c.net_file)) {
    throw UserError(fmt::format("{}:{}: net-file '{}' does not exist", c.file, line_of("net-file"), c.net_file));
  }
  for (const auto& [option, list] : {std::make_pair("route-files", &c.route_files),
                                     std::make_pair("additional-files", &c.additional_files)}) {
    for (const std::string& p : *list) {
      if (!bridge::PathExists(p)) {
        throw UserError(fmt::format("{}:{}: {} entry '{}' does not exist", c.file, line_of(option), option, p));
      }
    }
  }
}

}  // namespace

SumoConfig ParseSumoConfigXml(const std::string& xml_text, const std::string& file,
                              const std::string& base_dir, bool check_files) {
  if (xml_text.size() > kMaxConfigBytes) {
    throw UserError(fmt::format("{}:0: larger than {} bytes; not a SUMO configuration", file, kMaxConfigBytes));
  }
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml_text.data(), xml_text.size()) != tinyxml2::XML_SUCCESS) {
    throw UserError(fmt::format("{}:{}: malformed XML: {}", file, doc.ErrorLineNum(), doc.ErrorStr()));
  }
  const tinyxml2::XMLElement* root = doc.RootElement();
  if (root == nullptr || std::strcmp(root->Name(), "configuration") != 0) {
    throw UserError(fmt::format("{}:{}: the root element is not <configuration>", file,
                                root != nullptr ? root->GetLineNum() : 1));
  }
  SumoConfig c;
  c.file = file;
  int net_line = 0;
  // Options are either sections' children or (flat style) the root's children.
  auto take = [&](const tinyxml2::XMLElement* opt) {
    const std::string name = opt->Name();
    const char* v = opt->Attribute("value");
    if (v == nullptr) return;
    const std::string value = v;
    auto need_time = [&](std::optional<double>* out) {
      const std::optional<double> t = ParseTime(value);
      if (!t) {
        throw UserError(fmt::format("{}:{}: <{}> value '{}' is not a time", file, opt->GetLineNum(), name, value));
      }
      *out = *t;
    };
    if (name == "net-file") {
      c.net_file = Resolve(base_dir, value);
      net_line = opt->GetLineNum();
    } else if (name == "route-files") {
      for (const auto& p : SplitList(value)) c.route_files.push_back(Resolve(base_dir, p));
    } else if (name == "additional-files") {
      for (const auto& p : SplitList(value)) c.additional_files.push_back(Resolve(base_dir, p));
    } else if (name == "begin") {
      need_time(&c.begin_s);
    } else if (name == "end") {
      need_time(&c.end_s);
    } else if (name == "step-length") {
      need_time(&c.step_length_s);
      if (!(*c.step_length_s > 0.0)) {
        throw UserError(fmt::format("{}:{}: <step-length> must be positive, got '{}'", file, opt->GetLineNum(), value));
      }
    } else if (name == "seed") {
      char* end = nullptr;
      const long s = std::strtol(value.c_str(), &end, 10);
      if (value.empty() || *end != '\0' || s < 0 || s > 2147483647L) {
        throw UserError(fmt::format("{}:{}: <seed> value '{}' is not a seed", file, opt->GetLineNum(), value));
      }
      c.seed = static_cast<int>(s);
    }
  };
  for (const tinyxml2::XMLElement* e = root->FirstChildElement(); e != nullptr; e = e->NextSiblingElement()) {
    if (e->Attribute("value") != nullptr) {
      take(e);
      continue;
    }
    for (const tinyxml2::XMLElement* o = e->FirstChildElement(); o != nullptr; o = o->NextSiblingElement()) take(o);
  }
  if (c.net_file.empty()) {
    throw UserError(fmt::format("{}:{}: the configuration names no net-file", file, root->GetLineNum()));
  }
  if (check_files) CheckFilesExist(c, [&](const char* option) { return option == std::string("net-file") ? net_line : 0; });
  return c;
}

SumoConfig ReadSumoConfig(const std::string& path, const std::string& scratch_dir,
                          const std::string& sumo_binary) {
  if (!bridge::PathExists(path)) throw UserError(fmt::format("{}: no such file", path));
  std::error_code size_error;
  const std::uintmax_t bytes = fs::file_size(path, size_error);
  if (size_error) throw UserError(fmt::format("{}: not a readable file ({})", path, size_error.message()));
  if (bytes > kMaxConfigBytes) {
    throw UserError(fmt::format("{}:0: larger than {} bytes; not a SUMO configuration", path, kMaxConfigBytes));
  }
  const std::string cfg = fs::absolute(path).lexically_normal().string();
  fs::create_directories(scratch_dir);
  const std::string copy = (fs::absolute(scratch_dir) / "normalized.sumocfg").string();
  const std::string log = (fs::absolute(scratch_dir) / "normalize.log").string();
  fs::remove(copy);
  const ChildJob job{{sumo_binary, "-c", cfg, "--save-configuration", copy}, log};
  const int rc = RunChildren({job}, 1, nullptr).front().exit_code;
  if (rc == 127) throw std::runtime_error(fmt::format("cannot run '{}' to read {}", sumo_binary, cfg));
  if (rc != 0 || !bridge::PathExists(copy)) throw UserError(SumoRejection(cfg, ReadSmallFile(log)));
  // SUMO rewrote every path relative to the copy; errors still name the user's file.
  SumoConfig c = ParseSumoConfigXml(ReadSmallFile(copy), cfg, fs::path(copy).parent_path().string(),
                                    /*check_files=*/false);
  c.file = cfg;
  CheckFilesExist(c, [&](const char* option) { return LineOfOption(cfg, option); });
  return c;
}

}  // namespace autonovi::experiments
