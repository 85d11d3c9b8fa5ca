#pragma once

// Runs the `tandem` executable from a test, as a user would, and captures what it printed.
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace tandem::testing {

struct CliResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

inline std::string source_path(const std::string& relative) {
  return std::string(TANDEM_SOURCE_DIR) + "/" + relative;
}

inline std::string read_file(const std::filesystem::path& path) {
  std::ifstream file(path);
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

// `arguments` is appended to the path of the binary (CTest sets TANDEM_BIN) as shell words.
inline CliResult run_tandem(const std::string& arguments) {
  const char* bin = std::getenv("TANDEM_BIN");
  const std::string binary =
      bin != nullptr ? bin : std::string(TANDEM_SOURCE_DIR) + "/build/app/tandem";
  static int counter = 0;
  const auto dir = std::filesystem::temp_directory_path();
  const std::string stem =
      "tandem_cli_" + std::to_string(::getpid()) + "_" + std::to_string(counter++);
  const auto out_path = dir / (stem + ".out");
  const auto err_path = dir / (stem + ".err");
  const std::string command = binary + " " + arguments + " > " + out_path.string() + " 2> " +
                              err_path.string() + " < /dev/null";
  const int status = std::system(command.c_str());
  CliResult result;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.out = read_file(out_path);
  result.err = read_file(err_path);
  std::filesystem::remove(out_path);
  std::filesystem::remove(err_path);
  return result;
}

// Writes `text` to a fresh temporary file and returns its path.
inline std::string write_temp(const std::string& text, const std::string& suffix = ".json") {
  static int counter = 0;
  const auto path =
      std::filesystem::temp_directory_path() /
      ("tandem_input_" + std::to_string(::getpid()) + "_" + std::to_string(counter++) + suffix);
  std::ofstream(path) << text;
  return path.string();
}

}  // namespace tandem::testing
