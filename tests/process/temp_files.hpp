// Files for the process tests: a fresh folder per test and reading a file back.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace swarm::process::testing {

/// A fresh empty folder under the system's temporary folder, named for the test and this process.
inline std::string freshTempDir(const std::string& tag) {
  const std::filesystem::path d =
      std::filesystem::temp_directory_path() / ("swarm-process-" + tag + "-" + std::to_string(getpid()));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d.string();
}

inline std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace swarm::process::testing
