#pragma once

// What the config tests (tests/core/test_config*.cpp) share: a fresh directory per test and
// writing a file into it.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace tandem::testing::config_tests {

namespace fs = std::filesystem;

// A fresh directory for the files of one test.
inline fs::path fresh_dir(const std::string& name) {
  const auto dir =
      fs::temp_directory_path() / ("tandem_config_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

inline fs::path write(const fs::path& dir, const std::string& name, const std::string& text) {
  const auto path = dir / name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

}  // namespace tandem::testing::config_tests
