#pragma once

// What the sweep tests share: one registry of every discipline for the process (a study's
// problem keeps pointers into it), and a fresh temporary directory per call.
#include <unistd.h>

#include <filesystem>
#include <string>

#include "disciplines/all.hpp"

namespace tandem::testing {

inline const Registry& shared_registry() {
  static const Registry registry = make_registry();
  return registry;
}

// TMPDIR/<prefix>_<pid>_<n>, empty, n counting the calls. A directory already there is a
// leftover of an earlier process with the same (reused) pid, and is removed first: a test must
// not find another run's database in it.
inline std::filesystem::path fresh_temp_dir(const std::string& prefix) {
  static int counter = 0;
  const auto dir = std::filesystem::temp_directory_path() /
                   (prefix + "_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace tandem::testing
