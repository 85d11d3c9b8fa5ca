#pragma once

#include <CLI/CLI.hpp>
#include <cstddef>
#include <optional>
#include <string>

namespace tandem::app {

// The most threads a sweep starts (-j); more is refused rather than clamped, so the metadata
// records what ran.
inline constexpr long long kMaxThreads = 1024;

// Exit code of a study stopped by Ctrl-C (SIGINT) or SIGTERM: 128 + SIGINT, as shells report.
inline constexpr int kExitInterrupted = 130;

enum class ProgressStyle { automatic, bar, lines, none };

struct SweepCommandOptions {
  std::string study_path;
  std::optional<std::string> base_config;    // --base-config: run the study on this config
  std::optional<long long> threads;          // -j N in [1, kMaxThreads]; default: every core
  bool restart = false;                      // --restart: delete recorded cases, start over
  std::optional<std::string> database_path;  // --db: else the study's "database", else
                                             // <study name>.sqlite in the working directory
  std::optional<std::string> csv_path;       // --csv: export every case after the run
  ProgressStyle progress = ProgressStyle::automatic;  // automatic: a bar on a terminal
};

// `tandem sweep STUDY.json`: runs the study's cases that the database does not hold yet, on N
// threads, recording each in the database; Ctrl-C stops cleanly (cases in flight are finished and
// written, the rest is left for the next run). Returns 0 when every case is recorded (failing
// cases included: they are results with their status), 130 when interrupted; InputError
// propagates (exit 2) before the database is touched.
[[nodiscard]] int sweep_command(const SweepCommandOptions& options);

// Declares `sweep STUDY.json [--base-config FILE] [-j N] [--restart] [--db FILE] [--csv FILE]
// [--progress STYLE]` on `app`, filling `options` when parsed.
CLI::App* add_sweep_subcommand(CLI::App& app, SweepCommandOptions& options);

}  // namespace tandem::app
