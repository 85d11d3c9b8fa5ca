#pragma once

// `mpirun -n N tandem sweep STUDY.json` (issue 17, docs/cluster.md): a study's cases across MPI
// ranks. Rank 0 reads the study, walks its cases, hands them out in batches to the ranks that ask
// (each asks for about 0.2 s of its own work, so cheap and costly designs both balance), and is
// the only writer of the database: it records the results as the threaded runner does (batches
// sorted by case index, one transaction each). Rank 0 evaluates no case. Ranks 1..N-1 (the
// workers) read the study themselves (the model is assembled once per rank), check that it is
// rank 0's (the study hash), and run the cases they are sent on their own threads (-j).
//
// Stopping. A signal to any rank (SIGINT, SIGTERM; mpirun sends SIGTERM to every rank on Ctrl-C
// and when a rank dies or a node is lost) stops the study: rank 0 records every result it holds at
// once, marks the database interrupted, tells the workers to start no new case, records the
// results of the cases they finish within a grace period (about the longest case so far), and
// exits 130. Every write is one
// transaction, so a SIGKILL at any moment (mpirun's, a second after its SIGTERM) leaves whole
// cases only; the same command resumes. A worker silent for kSilenceLimit (a lost node that the
// launcher does not report) stops the study the same way, and the job is then aborted (Open MPI
// 4.1 cannot finalize without every rank).
//
// Only the thread that made the Session calls MPI (MPI_THREAD_FUNNELED); it never blocks in MPI
// (every wait is a poll with a short sleep), so it sees a stop request within a millisecond and
// leaves the cores to the evaluating threads.
#include <atomic>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <unordered_set>

#include "optimizers/sweep/recorder.hpp"
#include "optimizers/sweep/refinement.hpp"
#include "optimizers/sweep/runner.hpp"
#include "optimizers/sweep/study.hpp"

namespace tandem::sweep::mpi {

// Rank 0's or a worker's messages in flight (mpi_runner.cpp).
class Link;

// How long rank 0 waits, after a stop, for the cases in flight on the workers: 1.5 times the
// longest case so far and 0.3 s, at least 0.4 s and at most kStopGrace.
inline constexpr std::chrono::seconds kStopGrace{10};
// A worker reports at least every second; one silent this long is taken as lost
// (TANDEM_MPI_SILENCE_LIMIT, in seconds, changes it: docs/cluster.md).
inline constexpr std::chrono::seconds kSilenceLimit{60};
[[nodiscard]] std::chrono::milliseconds silence_limit();

// MPI for this process: MPI_Init_thread on construction, MPI_Finalize on destruction, or
// MPI_Abort (with the exit code set) when a rank was lost and the job cannot finalize. A program
// that initialised MPI itself (a Python script with mpi4py) keeps it: nothing is finalized. MPI
// cannot start again once finalized: one MPI sweep per process that does not own MPI already.
class Session {
 public:
  Session();
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  [[nodiscard]] int rank() const { return rank_; }
  [[nodiscard]] int size() const { return size_; }
  [[nodiscard]] const std::string& host() const { return host_; }
  // A worker's threads when -j is not given: the CPUs the launcher bound it to, or, unbound, the
  // node's CPUs shared among the workers on the node.
  [[nodiscard]] std::size_t default_threads() const { return default_threads_; }
  void set_exit_code(int code) { exit_code_ = code; }
  // A rank did not answer: the destructor aborts the job instead of finalizing.
  void mark_lost() { lost_ = true; }

 private:
  int rank_ = 0;
  int size_ = 1;
  std::string host_;
  std::size_t default_threads_ = 1;
  int exit_code_ = 0;
  bool lost_ = false;
  bool owner_ = true;  // it initialised MPI, and finalizes it
};

// A worker (rank > 0): reports how reading the study went (`study` null and `error` set when it
// failed), then runs the cases rank 0 sends on `threads` threads until rank 0 ends the job.
// `stop` (its signal handler's flag) makes it start no new case and report the ones in flight.
// Returns the process's exit code: 0 (rank 0 reports the study's outcome and every error).
[[nodiscard]] int serve(Session& session, const Study* study, const std::string& error,
                        std::size_t threads, const std::atomic<bool>& stop);

// Rank 0 of a job of two or more ranks.
class Dispatcher {
 public:
  // Waits for every worker's report on reading the study. A worker that could not read it, or
  // read another study (a different file or base config at the same path on its node), is an
  // InputError naming its rank and host; the workers are ended first.
  Dispatcher(Session& session, const Study& study, const std::atomic<bool>* stop);
  // Ends the workers; a Dispatcher destroyed by an exception ends them too.
  ~Dispatcher();
  Dispatcher(const Dispatcher&) = delete;
  Dispatcher& operator=(const Dispatcher&) = delete;

  // Rank 0 could not read the study: waits for the workers' reports and ends them.
  static void abandon(Session& session, const std::atomic<bool>* stop);

  [[nodiscard]] std::size_t workers() const { return workers_.size(); }
  // The evaluating threads, over every worker.
  [[nodiscard]] std::size_t threads() const;
  // Called once when the study starts to stop, after the results held are recorded (the command
  // marks the database interrupted there: mpirun's SIGKILL may follow within a second).
  void on_stop(std::function<void()> callback) { on_stop_ = std::move(callback); }

  // run_study (runner.hpp) across the workers: the same cases, results, sink batches (in case
  // order) and summary. options.threads is not used (each worker has its own).
  RunSummary run_study(const Study& study, const std::unordered_set<std::string>& recorded,
                       const RunOptions& options);
  // refine_study (refinement.hpp) across the workers: the same levels, cases and records.
  RefinementSummary refine_study(const Study& study, Recorder& recorder, std::ostream& log);

  // Ends the workers (they finalize and exit 0). Called by the destructor if not before.
  void end();
  // The workers that went silent, or did not report their last case after a stop (a rank that
  // died, a node lost): "rank 2 (node7)". The job is aborted at exit when there are any.
  [[nodiscard]] std::vector<std::string> unanswered() const;

 private:
  struct Worker {
    int rank = 0;
    std::size_t threads = 0;
    std::string host;
    std::uint64_t want = 0;  // cases asked for and not sent yet
    bool final = false;      // it has stopped and reported its last case
    bool lost = false;       // silent for kSilenceLimit
    std::chrono::steady_clock::time_point heard{};
  };
  struct Phase;
  // Runs one set of cases (a study's, or one refinement level's) to completion or to a stop;
  // true when it stopped.
  bool run_phase(Phase& phase);
  void begin_stop(Phase& phase);
  void handle_report(Phase& phase, Worker& worker, const std::vector<char>& bytes);

  Session& session_;
  const std::atomic<bool>* stop_;
  std::vector<Worker> workers_;
  std::unique_ptr<Link> link_;
  std::function<void()> on_stop_;
  bool stopping_ = false;
  bool worker_stopped_ = false;  // a worker stopped on its own (a signal to it)
  bool ended_ = false;
  std::chrono::steady_clock::time_point stop_deadline_{};
  double longest_case_s_ = 0.0;  // of the cases returned so far
};

}  // namespace tandem::sweep::mpi
