#include "app/sweep_command.hpp"

#include <unistd.h>

#include <atomic>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <map>
#include <thread>

#include "app/mpi_launch.hpp"
#include "core/errors.hpp"
#include "core/output_file.hpp"
#include "disciplines/all.hpp"
#include "optimizers/sweep/recorder.hpp"
#include "optimizers/sweep/refinement.hpp"
#include "optimizers/sweep/runner.hpp"
#include "optimizers/sweep/statistics.hpp"
#include "optimizers/sweep/study.hpp"
#if TANDEM_MPI
#include "optimizers/sweep/mpi_runner.hpp"
#endif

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

namespace {

void check_threads(const SweepCommandOptions& options) {
  if (options.threads && (*options.threads < 1 || *options.threads > kMaxThreads)) {
    throw InputError("-j", "the thread count must be in [1, " + std::to_string(kMaxThreads) +
                               "], got " + std::to_string(*options.threads));
  }
}

sweep::StudyOptions study_options_of(const SweepCommandOptions& options) {
  sweep::StudyOptions study_options;
  if (options.base_config) study_options.base_config = *options.base_config;
  return study_options;
}

#if TANDEM_MPI
// A worker of `mpirun -n N tandem sweep` (rank > 0): reads the study and runs the cases rank 0
// sends (sweep/mpi_runner.hpp). Rank 0 reports every error, this rank's included.
int serve_sweep(const SweepCommandOptions& options, sweep::mpi::Session& session) {
  const std::size_t threads =
      options.threads && *options.threads >= 1 && *options.threads <= kMaxThreads
          ? static_cast<std::size_t>(*options.threads)
          : session.default_threads();
  const Registry registry = make_registry();
  std::optional<sweep::Study> study;
  std::string error;
  try {
    study.emplace(sweep::read_study(registry, options.study_path, study_options_of(options)));
  } catch (const std::exception& e) {
    error = e.what();
  }
  return sweep::mpi::serve(session, study ? &*study : nullptr, error, threads, g_stop);
}
using MpiSession = sweep::mpi::Session;
using MpiDispatcher = sweep::mpi::Dispatcher;
#else
struct MpiSession {};
struct MpiDispatcher {};
#endif

// The study on this process's threads (`mpi` null), or, on rank 0 of an MPI job, on the workers.
int run_sweep(const SweepCommandOptions& options, MpiSession* mpi) {
  (void)mpi;  // without MPI, always null
  const Registry registry = make_registry();
  std::optional<sweep::Study> read;
  try {
    check_threads(options);
    read.emplace(sweep::read_study(registry, options.study_path, study_options_of(options)));
  } catch (...) {
#if TANDEM_MPI
    if (mpi != nullptr) sweep::mpi::Dispatcher::abandon(*mpi, &g_stop);
#endif
    throw;
  }
  const sweep::Study& study = *read;
  std::optional<MpiDispatcher> dispatcher;
#if TANDEM_MPI
  if (mpi != nullptr) dispatcher.emplace(*mpi, study, &g_stop);
#endif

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
  std::size_t threads =
      options.threads ? static_cast<std::size_t>(*options.threads)
                      : std::min<std::size_t>(std::max(1U, std::thread::hardware_concurrency()),
                                              static_cast<std::size_t>(kMaxThreads));
  // One process, or rank 0 and its workers (rank 0 evaluates no case: the workers' threads).
  std::size_t ranks = 1;
#if TANDEM_MPI
  if (dispatcher) {
    threads = dispatcher->threads();
    ranks = dispatcher->workers() + 1;
  }
#endif
  // With --csv - the CSV alone goes to standard output; the summary to standard error.
  std::ostream& report = csv && csv->is_standard_output() ? std::cerr : std::cout;

  if (g_stop.load()) {
    report << "interrupted before the first case; nothing was recorded\n";
    return kExitInterrupted;
  }
  sweep::Recorder recorder(db_path, study, options.restart, db_key);
  recorder.set_metadata({{"last_run_started_at", sweep::utc_now()},
                         {"last_run_threads", std::to_string(threads)},
                         {"last_run_ranks", std::to_string(ranks)},
                         {"state", "running"}});
#if TANDEM_MPI
  // mpirun's SIGKILL follows its SIGTERM within a second: the mark cannot wait for the workers.
  if (dispatcher) dispatcher->on_stop([&] { recorder.set_metadata("state", "interrupted"); });
#endif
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
  sweep::RunSummary summary;
  // The grid complete, its refinement near the requirements' boundaries (design/refine).
  sweep::RefinementSummary refined;
#if TANDEM_MPI
  if (dispatcher) {
    summary = dispatcher->run_study(study, recorder.recorded_hashes(), run);
    if (!summary.interrupted && study.refinement.levels > 0) {
      refined = dispatcher->refine_study(study, recorder, report);
    }
    dispatcher->end();  // the workers are done; what follows is rank 0's alone
  }
#endif
  if (!dispatcher) {
    summary = sweep::run_study(study, recorder.recorded_hashes(), run);
    if (!summary.interrupted && study.refinement.levels > 0) {
      refined = sweep::refine_study(study, recorder, threads, &g_stop, report);
    }
  }
  const bool interrupted = summary.interrupted || refined.interrupted;

  recorder.set_metadata({{"last_run_finished_at", sweep::utc_now()},
                         {"state", interrupted ? "interrupted" : "complete"}});
  if (csv) csv->write([&](std::ostream& out) { recorder.export_csv(out); });

  report << "study " << options.study_path << ": " << study.case_count << " cases ("
         << summary.skipped << " recorded before, " << summary.run << " run now, " << summary.failed
         << " of them failed) in " << summary.elapsed_s << " s on ";
  if (ranks > 1) {
    report << ranks << " ranks (" << ranks - 1 << (ranks == 2 ? " worker, " : " workers, ")
           << threads << (threads == 1 ? " thread)" : " threads)") << "\n";
  } else {
    report << threads << (threads == 1 ? " thread" : " threads") << "\n";
  }
  if (study.refinement.levels > 0 && !summary.interrupted) {
    report << "refinement: " << refined.run + refined.skipped << " cases (" << refined.skipped
           << " recorded before, " << refined.run << " run now, " << refined.failed
           << " of them failed)\n";
  }
  report << "database: " << db_path.string() << "\n";
#if TANDEM_MPI
  if (dispatcher) {
    for (const std::string& rank : dispatcher->unanswered()) {
      report << rank << " did not answer (it died, or its node was lost): its cases in flight "
             << "are not recorded, and the job is aborted\n";
    }
  }
#endif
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

}  // namespace

int sweep_command(const SweepCommandOptions& options) {
  // Under an MPI launcher, MPI first: its initialisation must not replace the stop handlers.
#if TANDEM_MPI
  std::optional<sweep::mpi::Session> mpi;
  if (launched_by_mpi()) mpi.emplace();
#else
  if (launched_size() > 1 || launched_rank() > 0) {
    throw InputError("mpirun",
                     "this tandem was built without MPI (TANDEM_MPI=OFF, or CMake "
                     "found no MPI), so each of the " +
                         std::to_string(launched_size()) +
                         " processes would run the whole study: run it as one process "
                         "(tandem sweep -j N), or build with Open MPI (docs/cluster.md)");
  }
#endif
  // From the start, so that Ctrl-C while the study is read or the database created stops the run
  // cleanly too (before any case starts, then).
  StopOnSignal stop_on_signal;
#if TANDEM_MPI
  if (mpi && mpi->size() > 1) {
    const int code = mpi->rank() == 0 ? run_sweep(options, &*mpi) : serve_sweep(options, *mpi);
    mpi->set_exit_code(code);
    return code;
  }
#endif
  return run_sweep(options, nullptr);
}

}  // namespace tandem::app
