// Helpers of the libFuzzer targets: the input goes to a file in a private
// temporary directory (the readers under test take paths), and a reader's
// error must name that file.
#pragma once

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

namespace autonovi::fuzz {

// A directory of this process, removed at exit.
inline const std::filesystem::path& ScratchDir() {
  static const std::filesystem::path dir = [] {
    const char* tmp = std::getenv("TMPDIR");
    std::string tmpl = std::string(tmp && *tmp ? tmp : "/tmp") + "/autonovi-fuzz-XXXXXX";
    if (mkdtemp(tmpl.data()) == nullptr) {
      std::perror("mkdtemp");
      std::abort();
    }
    static std::filesystem::path keep(tmpl);
    std::atexit([] {
      std::error_code ec;
      std::filesystem::remove_all(keep, ec);
    });
    return keep;
  }();
  return dir;
}

inline void WriteFile(const std::filesystem::path& p, const uint8_t* data, size_t size) {
  std::ofstream f(p, std::ios::binary | std::ios::trunc);
  f.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  if (!f) {
    std::fprintf(stderr, "cannot write %s\n", p.c_str());
    std::abort();
  }
}

inline void WriteFile(const std::filesystem::path& p, const std::string& text) {
  WriteFile(p, reinterpret_cast<const uint8_t*>(text.data()), text.size());
}

// A reader's error must start with the file's path: otherwise the user cannot
// tell which file is wrong. Aborts (a finding) when it does not.
inline void ExpectNamesFile(const std::exception& e, const std::string& path) {
  const std::string what = e.what();
  if (what.compare(0, path.size(), path) != 0) {
    std::fprintf(stderr, "error does not start with the file '%s': %s\n", path.c_str(), what.c_str());
    std::abort();
  }
}

}  // namespace autonovi::fuzz
