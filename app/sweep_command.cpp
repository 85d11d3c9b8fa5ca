#include "app/sweep_command.hpp"

#include <unistd.h>

#include <atomic>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <map>
#include <thread>

#include "core/errors.hpp"
#include "core/output_file.hpp"
#include "disciplines/all.hpp"
#include "optimizers/sweep/recorder.hpp"
#include "optimizers/sweep/refinement.hpp"
#include "optimizers/sweep/runner.hpp"
#include "optimizers/sweep/statistics.hpp"
#include "optimizers/sweep/study.hpp"

namespace tandem::app {

namespace {

std::atomic<bool> g_stop{false};
static_assert(std::atomic<bool>::is_always_lock_free, "the signal handler needs a lock-free flag");

extern "C" void request_stop(int /*signal*/) { g_stop.store(true); }

// Installs the stop handler for SIGINT and SIGTERM while a study runs; a second signal gets the
// default action (the database stays consistent: every write is a transaction).
class StopOnSignal {
 public:
  StopOnSignal() {
    g_stop.store(false);
    struct sigaction action {};
    action.sa_handler = request_stop;
    action.sa_flags = SA_RESETHAND;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, &old_int_);
    sigaction(SIGTERM, &action, &old_term_);
  }
  ~StopOnSignal() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }
  StopOnSignal(const StopOnSignal&) = delete;
  StopOnSignal& operator=(const StopOnSignal&) = delete;

 private:
  struct sigaction old_int_ {};
  struct sigaction old_term_ {};
};

}  // namespace

CLI::App* add_sweep_subcommand(CLI::App& app, SweepCommandOptions& options) {
  auto* command = app.add_subcommand(
      "sweep", "run a parameter study (grid, Latin hypercube, Sobol), recorded and resumable");
  command->add_option("study", options.study_path, "study file (JSON, see configs/studies/)")
      ->required();
  command->add_option("--base-config", options.base_config,
                      "run the study on this config instead of its \"base_config\" (one study "
                      "for every aircraft; default database STUDY_BASE.sqlite)");
  command->add_option("-j,--jobs", options.threads,
                      "threads, 1 to " + std::to_string(kMaxThreads) + " (default: every core)");
  command->add_flag("--restart", options.restart,
                    "delete the cases recorded for a changed study and start over");
  command->add_option("--db", options.database_path,
                      "SQLite database (default: the study's \"database\", else STUDY.sqlite)");
  command->add_option("--csv", options.csv_path, "also export every case as CSV here");
  const std::map<std::string, ProgressStyle> styles = {{"auto", ProgressStyle::automatic},
                                                       {"bar", ProgressStyle::bar},
                                                       {"lines", ProgressStyle::lines},
                                                       {"none", ProgressStyle::none}};
  command
      ->add_option("--progress", options.progress,
                   "auto (a bar on a terminal, lines otherwise), bar, lines or none")
      ->transform(CLI::CheckedTransformer(styles, CLI::ignore_case));
  return command;
}

int sweep_command(const SweepCommandOptions& options) {
  // From the start, so that Ctrl-C while the study is read or the database created stops the run
  // cleanly too (before any case starts, then).
  StopOnSignal stop_on_signal;
  if (options.threads && (*options.threads < 1 || *options.threads > kMaxThreads)) {
    throw InputError("-j", "the thread count must be in [1, " + std::to_string(kMaxThreads) +
                               "], got " + std::to_string(*options.threads));
  }
  const Registry registry = make_registry();
  sweep::StudyOptions study_options;
  if (options.base_config) study_options.base_config = *options.base_config;
  const sweep::Study study = sweep::read_study(registry, options.study_path, study_options);

  std::string db_key = "--db";
  std::string db_name;
  if (options.database_path) {
    db_name = *options.database_path;
  } else if (options.base_config) {
    // The study's "database" names the file of its own base; another base gets its own file.
    db_name = std::filesystem::path(options.study_path).stem().string() + "_" +
              std::filesystem::path(*options.base_config).stem().string() + ".sqlite";
  } else if (study.database) {
    db_name = *study.database;
    db_key = options.study_path + ": /database";
  } else {
    db_name = std::filesystem::path(options.study_path).stem().string() + ".sqlite";
  }
  // The outputs may be none of the run's inputs: the database is neither the study nor its base
  // config, and the CSV is none of these nor the database (or its lock file).
  std::vector<RunInput> inputs =
      config_chain_inputs(study.base_files, "the base config of the study");
  inputs.push_back({"the study file", options.study_path});
  const OutputFile database(db_key, db_name, inputs, StandardOutput::refused);
  const std::filesystem::path& db_path = database.path();
  std::optional<OutputFile> csv;
  if (options.csv_path) {
    inputs.push_back({"the study database", db_path});
    inputs.push_back({"the lock file of the study database", sweep::Recorder::lock_path(db_path)});
    csv.emplace("--csv", *options.csv_path, inputs, StandardOutput::allowed);
  }
  const std::size_t threads =
      options.threads ? static_cast<std::size_t>(*options.threads)
                      : std::min<std::size_t>(std::max(1U, std::thread::hardware_concurrency()),
                                              static_cast<std::size_t>(kMaxThreads));
  // With --csv - the CSV alone goes to standard output; the summary to standard error.
  std::ostream& report = csv && csv->is_standard_output() ? std::cerr : std::cout;

  if (g_stop.load()) {
    report << "interrupted before the first case; nothing was recorded\n";
    return kExitInterrupted;
  }
  sweep::Recorder recorder(db_path, study, options.restart, db_key);
  recorder.set_metadata("last_run_started_at", sweep::utc_now());
  recorder.set_metadata("last_run_threads", std::to_string(threads));
  recorder.set_metadata("state", "running");
  // An uncertainty study's statistics describe every case; they are made again at the end.
  if (study.uncertainty) sweep::drop_report(recorder);

  const bool terminal = ::isatty(STDERR_FILENO) == 1;
  const bool bar = options.progress == ProgressStyle::bar ||
                   (options.progress == ProgressStyle::automatic && terminal);
  const bool lines = options.progress == ProgressStyle::lines ||
                     (options.progress == ProgressStyle::automatic && !terminal);

  sweep::RunOptions run;
  run.threads = threads;
  run.stop = &g_stop;
  run.sink = [&](std::span<const sweep::CaseResult> cases) { recorder.write(cases); };
  auto last_line = std::chrono::steady_clock::now();
  run.progress = [&](const sweep::Progress& p) {
    if (bar) {
      std::cerr << "\r" << sweep::progress_text(p, true) << "\033[K" << (p.finished ? "\n" : "")
                << std::flush;
    } else if (lines) {
      const auto now = std::chrono::steady_clock::now();
      if (p.finished || now - last_line >= std::chrono::seconds(5)) {
        std::cerr << sweep::progress_text(p, false) << "\n";
        last_line = now;
      }
    }
  };
  const sweep::RunSummary summary = sweep::run_study(study, recorder.recorded_hashes(), run);
  // The grid complete, its refinement near the requirements' boundaries (design/refine).
  sweep::RefinementSummary refined;
  if (!summary.interrupted && study.refinement.levels > 0) {
    refined = sweep::refine_study(study, recorder, threads, &g_stop, report);
  }
  const bool interrupted = summary.interrupted || refined.interrupted;

  recorder.set_metadata("last_run_finished_at", sweep::utc_now());
  recorder.set_metadata("state", interrupted ? "interrupted" : "complete");
  if (csv) csv->write([&](std::ostream& out) { recorder.export_csv(out); });

  report << "study " << options.study_path << ": " << study.case_count << " cases ("
         << summary.skipped << " recorded before, " << summary.run << " run now, " << summary.failed
         << " of them failed) in " << summary.elapsed_s << " s on " << threads
         << (threads == 1 ? " thread" : " threads") << "\n";
  if (study.refinement.levels > 0 && !summary.interrupted) {
    report << "refinement: " << refined.run + refined.skipped << " cases (" << refined.skipped
           << " recorded before, " << refined.run << " run now, " << refined.failed
           << " of them failed)\n";
  }
  report << "database: " << db_path.string() << "\n";
  if (csv) report << "csv: " << csv->describe() << "\n";
  if (refined.interrupted) {
    report << "interrupted during the refinement; run the same command again to complete it\n";
    return kExitInterrupted;
  }
  if (summary.interrupted) {
    report << "interrupted: " << study.case_count - summary.skipped - summary.run
           << " cases left; run the same command again to complete the study"
           << (study.uncertainty ? " and compute its statistics" : "") << "\n";
    return kExitInterrupted;
  }
  if (study.uncertainty) {
    const std::vector<sweep::CaseResult> cases = recorder.read_cases();
    const sweep::UncertaintyReport statistics = sweep::analyse(study, cases);
    sweep::write_report(recorder, statistics);
    report << sweep::summary_text(statistics);
  }
  return 0;
}

}  // namespace tandem::app
