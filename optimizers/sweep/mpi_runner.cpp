#include "optimizers/sweep/mpi_runner.hpp"

#include <mpi.h>
#include <sched.h>
#include <unistd.h>

#include <algorithm>
#include <condition_variable>
#include <cstdlib>
#include <deque>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <unordered_map>

#include "core/errors.hpp"
#include "optimizers/sweep/mpi_wire.hpp"

namespace tandem::sweep::mpi {

namespace {

using Clock = std::chrono::steady_clock;
using wire::CaseToRun;

// The messages (docs/cluster.md, "How it works").
enum Tag : int {
  kHello = 1,   // worker -> 0: read the study? (ok, threads, host, hash or the error)
  kWork = 2,    // 0 -> worker: cases to run
  kStop = 3,    // 0 -> worker: start no new case; report the ones in flight, then `final`
  kEnd = 4,     // 0 -> worker: the job is over; finalize
  kReport = 5,  // worker -> 0: results, cases wanted, final (stopped, nothing in flight)
};

// A worker's report comes at least this often (the heartbeat rank 0 watches).
constexpr auto kHeartbeat = std::chrono::seconds(1);
// A worker reports results at least this often, and when it holds this many.
constexpr auto kReportInterval = std::chrono::milliseconds(50);
constexpr std::size_t kReportCases = 512;
// The cases a worker asks to hold: about this much of its own work, within these bounds.
constexpr double kBacklogSeconds = 0.2;
constexpr std::size_t kMaxBacklog = 16384;
// Rank 0 records at least this often (RunOptions::flush_interval) and when it holds this many.
constexpr std::size_t kMaxBatch = 8192;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// Sleeps between polls: short while messages come, up to 1 ms when nothing does.
class Idle {
 public:
  void reset() { wait_ = kShortest; }
  void sleep() {
    std::this_thread::sleep_for(wait_);
    wait_ = std::min(wait_ * 2, kLongest);
  }

 private:
  static constexpr std::chrono::microseconds kShortest{20};
  static constexpr std::chrono::microseconds kLongest{1000};
  std::chrono::microseconds wait_ = kShortest;
};

}  // namespace

// Non-blocking point-to-point messages in MPI_COMM_WORLD: sends are kept (with their bytes) until
// MPI completes them; receives take a message that has arrived, never wait for one.
class Link {
 public:
  static constexpr std::chrono::milliseconds kBodyLimit{200};

  Link() = default;
  Link(const Link&) = delete;
  Link& operator=(const Link&) = delete;
  ~Link() {
    // Sends left incomplete (a peer gone) are left to MPI_Abort; their buffers must outlive them.
    progress();
    for (auto& pending : sends_) {
      abandoned().push_back(std::make_unique<std::vector<char>>(std::move(pending.bytes)));
    }
  }

  void send(int rank, int tag, std::vector<char> bytes) {
    Pending pending{MPI_REQUEST_NULL, std::move(bytes)};
    MPI_Isend(pending.bytes.data(), static_cast<int>(pending.bytes.size()), MPI_BYTE, rank, tag,
              MPI_COMM_WORLD, &pending.request);
    sends_.push_back(std::move(pending));
    progress();
  }

  // Completes what MPI has sent; true when nothing is left in flight.
  bool progress() {
    std::erase_if(sends_, [](Pending& pending) {
      int done = 0;
      MPI_Test(&pending.request, &done, MPI_STATUS_IGNORE);
      return done != 0;
    });
    return sends_.empty();
  }

  // Waits (polling) until every send completed or `limit` passed; false on the limit.
  bool flush(std::chrono::milliseconds limit) {
    const auto deadline = Clock::now() + limit;
    Idle idle;
    while (!progress()) {
      if (Clock::now() >= deadline) return false;
      idle.sleep();
    }
    return true;
  }

  enum class Got { nothing, message, stalled };
  // Takes a message from `source` (MPI_ANY_SOURCE: any) if one has arrived. Its body is received
  // without blocking: a large message comes in pieces, and a sender killed or stopped half-way
  // would leave a blocking receive waiting for ever, deaf to the stop that follows. A body still
  // coming after `limit`, or kBodyLimit after `stop` is set (a live sender's takes microseconds),
  // is given up: Got::stalled, `from` naming the sender.
  Got poll(int source, int& from, int& tag, std::vector<char>& bytes, const std::atomic<bool>* stop,
           std::chrono::milliseconds limit) {
    int flag = 0;
    MPI_Message message = MPI_MESSAGE_NULL;
    MPI_Status status;
    MPI_Improbe(source, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &message, &status);
    if (!flag) return Got::nothing;
    from = status.MPI_SOURCE;
    tag = status.MPI_TAG;
    int count = 0;
    MPI_Get_count(&status, MPI_BYTE, &count);
    auto body = std::make_unique<std::vector<char>>(static_cast<std::size_t>(count));
    MPI_Request request = MPI_REQUEST_NULL;
    MPI_Imrecv(body->data(), count, MPI_BYTE, &message, &request);
    Idle idle;
    auto give_up = Clock::now() + limit;
    bool stop_seen = false;
    for (int done = 0;;) {
      MPI_Test(&request, &done, MPI_STATUS_IGNORE);
      if (done) break;
      const auto now = Clock::now();
      if (!stop_seen && stop != nullptr && stop->load()) {
        stop_seen = true;
        give_up = std::min(give_up, now + kBodyLimit);
      }
      if (now >= give_up) {
        abandoned().push_back(std::move(body));  // MPI may still write into it
        return Got::stalled;
      }
      idle.sleep();
    }
    bytes = std::move(*body);
    return Got::message;
  }

 private:
  // Buffers of messages given up, which MPI may still use until the job ends: kept until then.
  static std::vector<std::unique_ptr<std::vector<char>>>& abandoned() {
    static auto* const buffers = new std::vector<std::unique_ptr<std::vector<char>>>();
    return *buffers;
  }
  struct Pending {
    MPI_Request request;
    std::vector<char> bytes;  // a vector's heap buffer stays put when the vector moves
  };
  std::vector<Pending> sends_;
};

std::chrono::milliseconds silence_limit() {
  static const std::chrono::milliseconds limit = [] {
    const char* text = std::getenv("TANDEM_MPI_SILENCE_LIMIT");
    char* end = nullptr;
    const double seconds = text != nullptr ? std::strtod(text, &end) : 0.0;
    if (text == nullptr || end == text || *end != '\0' || !(seconds >= 1.0)) {
      return std::chrono::milliseconds(kSilenceLimit);
    }
    return std::chrono::milliseconds(static_cast<long long>(seconds * 1000.0));
  }();
  return limit;
}

// ---------------------------------------------------------------------------------------------
// Session

Session::Session() {
  int initialized = 0, finalized = 0;
  MPI_Initialized(&initialized);
  MPI_Finalized(&finalized);
  if (finalized) {
    throw std::runtime_error("MPI was finalized in this process: one MPI sweep per process");
  }
  int provided = 0;
  if (initialized) {
    owner_ = false;  // the program that embeds the engine (mpi4py, say) initialised MPI
    MPI_Query_thread(&provided);
  } else {
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  }
  if (provided < MPI_THREAD_FUNNELED) {
    if (owner_) PMPI_Finalize();
    throw std::runtime_error("the MPI library does not allow threads (MPI_THREAD_FUNNELED)");
  }
  // PMPI_Comm_rank, PMPI_Finalize: the sequential MUMPS that Ipopt links (libdmumps_seq) defines
  // stand-ins for MPI_Comm_rank, MPI_Finalize, MPI_Init and MPI_Wtime (rank 0 always, finalize
  // nothing), and whichever library the loader meets first provides them to the whole process.
  // MPI's profiling names are Open MPI's alone.
  PMPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  char name[MPI_MAX_PROCESSOR_NAME] = {};
  int length = 0;
  MPI_Get_processor_name(name, &length);
  host_.assign(name, static_cast<std::size_t>(std::max(length, 0)));

  // The workers on this node (rank 0, which evaluates nothing, does not count).
  MPI_Comm node = MPI_COMM_NULL;
  MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &node);
  int node_size = 1;
  MPI_Comm_size(node, &node_size);
  int has_rank0 = rank_ == 0 ? 1 : 0, node_has_rank0 = 0;
  MPI_Allreduce(&has_rank0, &node_has_rank0, 1, MPI_INT, MPI_MAX, node);
  MPI_Comm_free(&node);
  const long workers_here = std::max(1, node_size - node_has_rank0);
  cpu_set_t set;
  CPU_ZERO(&set);
  const long bound = sched_getaffinity(0, sizeof set, &set) == 0 ? CPU_COUNT(&set) : 1;
  const long online = std::max(1L, ::sysconf(_SC_NPROCESSORS_ONLN));
  // Bound by the launcher (mpirun's --bind-to, srun's --cpus-per-task): those CPUs are its own.
  // Unbound: the node's CPUs, shared with the node's other workers.
  const long threads = bound < online ? bound : std::max(1L, bound / workers_here);
  default_threads_ = static_cast<std::size_t>(std::max(1L, threads));
}

Session::~Session() {
  if (lost_) {
    // MPI_Finalize would wait for the lost rank for ever.
    MPI_Abort(MPI_COMM_WORLD, exit_code_ != 0 ? exit_code_ : 1);
  }
  if (owner_) PMPI_Finalize();
}

// ---------------------------------------------------------------------------------------------
// A worker's threads

namespace {

// Runs the cases it is given on its own threads; results are taken by the communicating thread.
class Pool {
 public:
  Pool(const Study& study, std::size_t threads, const std::atomic<bool>& stop)
      : study_(study), stop_(stop), thread_count_(std::max<std::size_t>(threads, 1)) {
    for (std::size_t t = 0; t < thread_count_; ++t) threads_.emplace_back([this] { work(); });
  }
  ~Pool() {
    {
      const std::lock_guard lock(mutex_);
      shutdown_ = true;
      queue_.clear();
    }
    wake_.notify_all();
    for (auto& thread : threads_) thread.join();
  }
  Pool(const Pool&) = delete;
  Pool& operator=(const Pool&) = delete;

  void add(std::vector<CaseToRun>&& cases) {
    {
      const std::lock_guard lock(mutex_);
      for (auto& c : cases) queue_.push_back(std::move(c));
    }
    wake_.notify_all();
  }
  // Drops the cases not started: none starts after this (a stop).
  void drop_queue() {
    const std::lock_guard lock(mutex_);
    dropped_ = true;
    queue_.clear();
  }
  void take_results(std::vector<CaseResult>& out) {
    const std::lock_guard lock(mutex_);
    std::move(done_.begin(), done_.end(), std::back_inserter(out));
    done_.clear();
  }
  [[nodiscard]] std::size_t queued() {
    const std::lock_guard lock(mutex_);
    return queue_.size();
  }
  // Cases queued or running, and results not taken yet.
  [[nodiscard]] std::size_t busy() {
    const std::lock_guard lock(mutex_);
    return queue_.size() + running_ + done_.size();
  }
  [[nodiscard]] std::size_t threads() const { return thread_count_; }

 private:
  void work() {
    std::vector<double> scratch;
    std::vector<CaseToRun> mine;
    std::vector<CaseResult> local;
    std::unique_lock lock(mutex_);
    for (;;) {
      wake_.wait(lock, [&] { return shutdown_ || !queue_.empty(); });
      if (shutdown_) return;
      // A few at a time: fewer lock round trips for cheap cases, and the rest left to the other
      // threads for costly ones.
      const std::size_t take = std::clamp<std::size_t>(queue_.size() / thread_count_, 1, 16);
      for (std::size_t i = 0; i < take; ++i) {
        mine.push_back(std::move(queue_.front()));
        queue_.pop_front();
      }
      running_ += mine.size();
      lock.unlock();
      for (const CaseToRun& c : mine) {
        if (stop_.load() || dropped_.load()) break;  // a stop: these cases are left for later
        local.push_back(run_case(study_, static_cast<std::size_t>(c.index), c.inputs, scratch));
      }
      lock.lock();
      running_ -= mine.size();
      mine.clear();
      std::move(local.begin(), local.end(), std::back_inserter(done_));
      local.clear();
    }
  }

  const Study& study_;
  const std::atomic<bool>& stop_;
  const std::size_t thread_count_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<CaseToRun> queue_;
  std::vector<CaseResult> done_;
  std::size_t running_ = 0;
  bool shutdown_ = false;
  std::atomic<bool> dropped_{false};
  std::vector<std::thread> threads_;
};

}  // namespace

int serve(Session& session, const Study* study, const std::string& error, std::size_t threads,
          const std::atomic<bool>& stop) {
  Link link;
  {
    wire::Writer hello;
    hello.u64(study != nullptr ? 1 : 0);
    hello.u64(threads);
    hello.text(session.host());
    hello.text(study != nullptr ? study->study_hash : error);
    link.send(0, kHello, hello.take());
  }
  std::optional<Pool> pool;
  if (study != nullptr) pool.emplace(*study, threads, stop);

  bool asked = false;     // a request for cases is out, not answered yet
  bool stopping = false;  // rank 0 said stop, or a signal came
  bool final_sent = false;
  double mean_seconds = 0.0;  // of a case here, from the results so far (0: none yet)
  std::vector<CaseResult> results;
  auto last_report = Clock::now();
  Idle idle;
  std::vector<char> bytes;
  for (bool ended = false; !ended;) {
    bool active = false;
    int from = 0, tag = 0;
    while (!ended && link.poll(0, from, tag, bytes, &stop, silence_limit()) == Link::Got::message) {
      active = true;
      if (tag == kWork) {
        wire::Reader in(bytes);
        std::vector<CaseToRun> cases = wire::read_cases(in);
        if (pool && !stopping) pool->add(std::move(cases));
        asked = false;
      } else if (tag == kStop) {
        stopping = true;
      } else if (tag == kEnd) {
        ended = true;
      }
    }
    if (ended || !pool) {
      if (!active) idle.sleep();
      continue;  // without a study: wait for rank 0 to end the job
    }
    if (stop.load()) stopping = true;
    if (stopping) pool->drop_queue();
    const std::size_t before = results.size();
    pool->take_results(results);
    if (results.size() > before) {
      active = true;
      double sum = 0.0;
      for (std::size_t i = before; i < results.size(); ++i) sum += results[i].seconds;
      const double batch_mean = sum / static_cast<double>(results.size() - before);
      mean_seconds = mean_seconds == 0.0 ? batch_mean : 0.8 * mean_seconds + 0.2 * batch_mean;
    }
    if (final_sent) {
      if (!active) idle.sleep();
      continue;
    }
    // About kBacklogSeconds of work queued here: a round trip to rank 0 never leaves a thread
    // idle, and the last cases of a study are not all queued on one rank.
    const std::size_t n = pool->threads();
    const double per_second =
        mean_seconds > 0.0 ? static_cast<double>(n) / mean_seconds : static_cast<double>(n);
    const std::size_t target = std::clamp<std::size_t>(
        static_cast<std::size_t>(per_second * kBacklogSeconds), n + 1, kMaxBacklog);
    const std::size_t queued = pool->queued();
    std::uint64_t want = 0;
    if (!stopping && !asked && queued * 2 <= target) want = target - queued;
    const bool final = stopping && pool->busy() == 0;
    const auto now = Clock::now();
    if (want > 0 || final || results.size() >= kReportCases ||
        (!results.empty() && now - last_report >= kReportInterval) ||
        now - last_report >= kHeartbeat) {
      wire::Writer report;
      report.u64(want);
      report.u64(final ? 1 : 0);
      wire::write_results(report, results);
      link.send(0, kReport, report.take());
      results.clear();
      last_report = now;
      asked = asked || want > 0;
      final_sent = final;
      active = true;
    }
    link.progress();
    if (active) {
      idle.reset();
    } else {
      idle.sleep();
    }
  }
  pool.reset();
  (void)link.flush(std::chrono::seconds(2));
  return 0;
}

// ---------------------------------------------------------------------------------------------
// Rank 0

namespace {

struct Hello {
  bool ok = false;
  std::size_t threads = 0;
  std::string host;
  std::string text;  // the study hash, or the error
  bool heard = false;
};

// Every worker's hello, in rank order; a stop gives up after a short wait (the ones not heard
// from keep heard = false).
std::vector<Hello> collect_hellos(Link& link, int size, const std::atomic<bool>* stop) {
  std::vector<Hello> hellos(static_cast<std::size_t>(std::max(size - 1, 0)));
  std::size_t remaining = hellos.size();
  std::optional<Clock::time_point> give_up;
  Idle idle;
  std::vector<char> bytes;
  while (remaining > 0) {
    int from = 0, tag = 0;
    const Link::Got got = link.poll(MPI_ANY_SOURCE, from, tag, bytes, stop, silence_limit());
    if (got == Link::Got::stalled) break;  // a worker that stopped half-way: the job is lost
    if (got == Link::Got::message) {
      idle.reset();
      if (tag != kHello || from < 1 || from >= size) continue;  // nothing else comes first
      Hello& hello = hellos[static_cast<std::size_t>(from - 1)];
      wire::Reader in(bytes);
      hello.ok = in.u64() != 0;
      hello.threads = static_cast<std::size_t>(in.u64());
      hello.host = in.text();
      hello.text = in.text();
      if (!hello.heard) --remaining;
      hello.heard = true;
      continue;
    }
    if (stop != nullptr && stop->load()) {
      if (!give_up) give_up = Clock::now() + std::chrono::seconds(2);
      if (Clock::now() >= *give_up) break;
    }
    idle.sleep();
  }
  return hellos;
}

void end_workers(Link& link, int size, Session& session) {
  for (int rank = 1; rank < size; ++rank) link.send(rank, kEnd, {});
  if (!link.flush(std::chrono::seconds(2))) session.mark_lost();
}

std::string rank_name(int rank, const std::string& host) {
  return "rank " + std::to_string(rank) + " (" + host + ")";
}

}  // namespace

void Dispatcher::abandon(Session& session, const std::atomic<bool>* stop) {
  Link link;
  const std::vector<Hello> hellos = collect_hellos(link, session.size(), stop);
  if (std::any_of(hellos.begin(), hellos.end(), [](const Hello& h) { return !h.heard; })) {
    session.mark_lost();
  }
  end_workers(link, session.size(), session);
}

Dispatcher::Dispatcher(Session& session, const Study& study, const std::atomic<bool>* stop)
    : session_(session), stop_(stop), link_(std::make_unique<Link>()) {
  const std::vector<Hello> hellos = collect_hellos(*link_, session.size(), stop);
  std::optional<InputError> error;
  for (std::size_t i = 0; i < hellos.size(); ++i) {
    const Hello& hello = hellos[i];
    const int rank = static_cast<int>(i) + 1;
    // One not heard from (a stop came first) cannot finalize with the others.
    workers_.push_back({rank, hello.threads, hello.host, 0, false, !hello.heard, Clock::now()});
    if (!hello.heard) {
      session_.mark_lost();
    } else if (error) {
      continue;  // the first error is the one reported
    } else if (!hello.ok) {
      error.emplace(rank_name(rank, hello.host), "cannot read the study: " + hello.text);
    } else if (hello.text != study.study_hash) {
      error.emplace(rank_name(rank, hello.host),
                    "reads another study than rank 0 (study hash " + hello.text + ", rank 0's " +
                        study.study_hash +
                        "): the study file and its base config must be the same files at the same "
                        "paths on every node (a shared file system, or copies of one version)");
    }
  }
  if (error) {
    end();
    throw *error;
  }
}

Dispatcher::~Dispatcher() {
  try {
    end();
  } catch (...) {  // NOLINT(bugprone-empty-catch): ending the job must not throw on unwinding
  }
}

std::size_t Dispatcher::threads() const {
  std::size_t sum = 0;
  for (const auto& w : workers_) sum += w.threads;
  return sum;
}

void Dispatcher::end() {
  if (ended_) return;
  ended_ = true;
  // A worker that was told to stop and never reported its last case, or went silent, cannot
  // finalize with the others.
  for (const auto& w : workers_) {
    if (w.lost || (stopping_ && !w.final)) session_.mark_lost();
  }
  end_workers(*link_, session_.size(), session_);
}

std::vector<std::string> Dispatcher::unanswered() const {
  std::vector<std::string> ranks;
  for (const auto& w : workers_) {
    if (w.lost || (stopping_ && !w.final)) ranks.push_back(rank_name(w.rank, w.host));
  }
  return ranks;
}

// One set of cases: where they come from, where their results go.
struct Dispatcher::Phase {
  // The next case to hand out and its hash; false when there is none.
  std::function<bool(CaseToRun&, std::string&)> next;
  std::function<void(std::vector<CaseResult>&&)> results;
  std::function<void()> tick;     // every pass of the loop (recording, progress)
  std::function<void()> stopped;  // at the start of a stop: record what is held
  std::unordered_map<std::uint64_t, std::string> out;  // handed out, not returned: index, hash
};

void Dispatcher::handle_report(Phase& phase, Worker& worker, const std::vector<char>& bytes) {
  worker.heard = Clock::now();
  wire::Reader in(bytes);
  const std::uint64_t want = in.u64();
  const bool final = in.u64() != 0;
  std::vector<CaseResult> results = wire::read_results(in);
  for (const CaseResult& r : results) {
    const auto it = phase.out.find(r.index);
    if (it == phase.out.end() || it->second != r.hash) {
      throw std::runtime_error(rank_name(worker.rank, worker.host) + " returned case " +
                               std::to_string(r.index) + " (hash " + r.hash +
                               "), which it was not sent");
    }
    phase.out.erase(it);
    longest_case_s_ = std::max(longest_case_s_, r.seconds);
  }
  if (!results.empty()) phase.results(std::move(results));
  if (final) {
    worker.final = true;
    worker.want = 0;
    if (!stopping_) worker_stopped_ = true;  // a signal to that worker: the study stops
  } else if (want > 0) {
    worker.want = want;
  }
}

void Dispatcher::begin_stop(Phase& phase) {
  stopping_ = true;
  // About as long as the longest case so far took: enough for the cases in flight, and, when a
  // worker died (mpirun's SIGTERM, SIGKILL a second later), short enough for rank 0 to report.
  const double grace_s =
      std::clamp(1.5 * longest_case_s_ + 0.3, 0.4, static_cast<double>(kStopGrace.count()));
  stop_deadline_ = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                      std::chrono::duration<double>(grace_s));
  if (phase.stopped) phase.stopped();
  if (on_stop_) on_stop_();
  for (Worker& w : workers_) {
    w.want = 0;
    if (!w.final && !w.lost) link_->send(w.rank, kStop, {});
  }
}

bool Dispatcher::run_phase(Phase& phase) {
  CaseToRun next;
  std::string next_hash;
  bool have_next = !stopping_ && phase.next(next, next_hash);
  Idle idle;
  std::vector<char> bytes;
  for (;;) {
    bool active = false;
    // Every message that has arrived, within 20 ms (then the loop records and reports).
    bool drained = false, stalled = false;
    const auto until = Clock::now() + std::chrono::milliseconds(20);
    for (;;) {
      int from = 0, tag = 0;
      const Link::Got got = link_->poll(MPI_ANY_SOURCE, from, tag, bytes, stop_, silence_limit());
      if (got == Link::Got::nothing) {
        drained = true;
        break;
      }
      if (got == Link::Got::stalled) {
        // Its message began and never ended: a worker killed or stopped half-way through it.
        if (from >= 1 && from <= static_cast<int>(workers_.size())) {
          Worker& w = workers_[static_cast<std::size_t>(from - 1)];
          if (!w.lost) {
            w.lost = true;
            stalled = true;
            session_.mark_lost();
          }
        }
        break;
      }
      active = true;
      if (tag == kReport && from >= 1 && from <= static_cast<int>(workers_.size())) {
        handle_report(phase, workers_[static_cast<std::size_t>(from - 1)], bytes);
      }
      if (Clock::now() >= until) break;
    }
    bool lost = stalled;
    if (drained) {
      const auto now = Clock::now();
      for (Worker& w : workers_) {
        if (!w.final && !w.lost && now - w.heard > silence_limit()) {
          w.lost = true;
          lost = true;
          session_.mark_lost();
        }
      }
    }
    if (!stopping_ && ((stop_ != nullptr && stop_->load()) || worker_stopped_ || lost)) {
      begin_stop(phase);
    }
    if (!stopping_) {
      for (Worker& w : workers_) {
        if (!have_next) break;
        if (w.want == 0 || w.final || w.lost) continue;
        std::vector<CaseToRun> batch;
        while (have_next && batch.size() < w.want) {
          phase.out.emplace(next.index, std::move(next_hash));
          batch.push_back(std::move(next));
          next = {};
          next_hash.clear();
          have_next = phase.next(next, next_hash);
        }
        wire::Writer work;
        wire::write_cases(work, batch);
        link_->send(w.rank, kWork, work.take());
        w.want = 0;
        active = true;
      }
    }
    if (phase.tick) phase.tick();
    link_->progress();
    if (!stopping_ && !have_next && phase.out.empty()) return false;
    if (stopping_) {
      const bool waiting = std::any_of(workers_.begin(), workers_.end(),
                                       [](const Worker& w) { return !w.final && !w.lost; });
      if (!waiting || Clock::now() >= stop_deadline_) return true;
    }
    if (active) {
      idle.reset();
    } else {
      idle.sleep();
    }
  }
}

RunSummary Dispatcher::run_study(const Study& study,
                                 const std::unordered_set<std::string>& recorded,
                                 const RunOptions& options) {
  const auto start = Clock::now();
  RunSummary summary;
  CaseCursor cursor(study);
  std::size_t skipped = 0;
  std::uint64_t index = 0;
  std::vector<double> inputs;

  std::vector<CaseResult> batch;
  auto last_flush = Clock::now();
  auto last_progress = Clock::now() - options.progress_interval;
  auto report = [&](bool finished) {
    if (!options.progress) return;
    options.progress(progress_of(study, summary, skipped, seconds_since(start), finished));
  };
  // As the threaded runner: each batch in case order, one sink call (transaction) each.
  auto flush = [&] {
    last_flush = Clock::now();
    if (batch.empty()) return;
    hand_to_sink(batch, options, summary);
  };

  Phase phase;
  phase.next = [&](CaseToRun& c, std::string& hash) {
    while (cursor.next(index, inputs)) {
      hash = case_hash(study, index, inputs);
      if (recorded.contains(hash)) {
        ++skipped;
        continue;
      }
      c.index = index;
      c.inputs = inputs;
      return true;
    }
    return false;
  };
  phase.results = [&](std::vector<CaseResult>&& results) {
    std::move(results.begin(), results.end(), std::back_inserter(batch));
  };
  phase.tick = [&] {
    if (batch.size() >= kMaxBatch || Clock::now() - last_flush >= options.flush_interval) flush();
    if (Clock::now() - last_progress >= options.progress_interval) {
      report(false);
      last_progress = Clock::now();
    }
  };
  phase.stopped = flush;
  (void)run_phase(phase);
  flush();
  summary.skipped = skipped;
  summary.interrupted = summary.run + summary.skipped < study.case_count;
  summary.elapsed_s = seconds_since(start);
  report(true);
  return summary;
}

RefinementSummary Dispatcher::refine_study(const Study& study, Recorder& recorder,
                                           std::ostream& log) {
  // refine_levels (refinement.hpp), with each level's cases run by the workers.
  const LevelRunner on_workers = [&](const RefinementLevel& level, std::vector<CaseResult>& results,
                                     std::vector<char>& ran, const std::function<void()>& save) {
    std::size_t j = 0;
    Phase phase;
    phase.next = [&](CaseToRun& c, std::string& hash) {
      if (j == level.to_run.size()) return false;
      const std::size_t k = level.to_run[j++];
      c.index = level.first_index + k;
      c.inputs = level.points[k];
      hash = case_hash(study, c.index, c.inputs);
      return true;
    };
    phase.results = [&](std::vector<CaseResult>&& arrived) {
      for (auto& r : arrived) {
        const std::size_t at = r.index - level.first_index;
        results[at] = std::move(r);
        ran[at] = 1;
      }
    };
    phase.stopped = save;
    (void)run_phase(phase);
  };
  return refine_levels(study, recorder, on_workers, log);
}

}  // namespace tandem::sweep::mpi
