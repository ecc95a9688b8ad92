// join_process_group in a build with MPI (FARLAB_MPI=ON): the only file that speaks MPI.
//
// Rank 0 keeps the queue of jobs. Each worker thread of another rank asks rank 0 for a job,
// handing in the line of the job it just finished (none the first time); rank 0 writes the line
// and answers with the next job, or with "no more". Only one thread of a process is inside MPI at
// a time (MPI_THREAD_SERIALIZED: a mutex), and waits poll with short sleeps, because Open MPI's
// blocking calls spin a core that the jobs want.

// The C API only: without these, Open MPI's (and MPICH's) mpi.h pulls in the old C++ bindings,
// which need libmpi_cxx at link time.
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdlib>
#include <mutex>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <thread>

#include "experiment/process_group.h"

namespace farlab::experiment {

namespace {

enum Tag : int {
  kAsk = 1,     // worker -> rank 0: the finished job's line (empty: none yet); wants a job
  kJob = 2,     // rank 0 -> worker: a job, as job_to_json
  kNoMore = 3,  // rank 0 -> worker: nothing left; the thread ends
  kFailed = 4,  // worker -> rank 0: a job failed (the reason); the thread ends
  kStopped = 5  // worker -> rank 0: stopped (a signal); the thread ends
};

constexpr auto kPoll = std::chrono::milliseconds(2);
constexpr int kInfoBytes = 512;

void check(int code, const char* call) {
  if (code == MPI_SUCCESS) return;
  char text[MPI_MAX_ERROR_STRING];
  int length = 0;
  MPI_Error_string(code, text, &length);
  throw std::runtime_error(fmt::format("{}: {}", call, std::string(text, static_cast<std::size_t>(length))));
}

void send(int to, Tag tag, const std::string& payload) {
  check(MPI_Send(payload.data(), static_cast<int>(payload.size()), MPI_CHAR, to, tag, MPI_COMM_WORLD), "MPI_Send");
}

struct Message {
  int from = 0;
  int tag = 0;
  std::string payload;
};

// The next message from `from` (or anyone), waiting without spinning.
Message receive(int from) {
  int ready = 0;
  MPI_Status status;
  for (;;) {
    check(MPI_Iprobe(from, MPI_ANY_TAG, MPI_COMM_WORLD, &ready, &status), "MPI_Iprobe");
    if (ready) break;
    std::this_thread::sleep_for(kPoll);
  }
  int count = 0;
  check(MPI_Get_count(&status, MPI_CHAR, &count), "MPI_Get_count");
  Message m{status.MPI_SOURCE, status.MPI_TAG, std::string(static_cast<std::size_t>(count), '\0')};
  check(
      MPI_Recv(m.payload.data(), count, MPI_CHAR, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE),
      "MPI_Recv");
  return m;
}

class MpiProcesses final : public ProcessGroup {
 public:
  explicit MpiProcesses(int threads) {
    int provided = 0;
    check(MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SERIALIZED, &provided), "MPI_Init_thread");
    if (provided < MPI_THREAD_SERIALIZED) {
      MPI_Finalize();
      throw std::runtime_error("the MPI library does not let threads take turns calling it (MPI_THREAD_SERIALIZED)");
    }
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
    // Rank 0 learns every process's host, cores and threads: the manifest lists them, and the
    // thread count says how many workers will ask for jobs.
    const ProcessInfo me = this_process(threads);
    std::array<char, kInfoBytes> mine{};
    const std::string text = nlohmann::json{{"host", me.host}, {"cores", me.cores}, {"threads", me.threads}}.dump();
    text.copy(mine.data(), std::min(text.size(), mine.size() - 1));
    std::vector<char> all(rank_ == 0 ? static_cast<std::size_t>(size_) * kInfoBytes : 0);
    check(MPI_Gather(mine.data(), kInfoBytes, MPI_CHAR, all.data(), kInfoBytes, MPI_CHAR, 0, MPI_COMM_WORLD),
          "MPI_Gather");
    if (rank_ != 0) {
      processes_.push_back(me);
      return;
    }
    for (int r = 0; r < size_; ++r) {
      const nlohmann::json j =
          nlohmann::json::parse(std::string(&all[static_cast<std::size_t>(r) * kInfoBytes]), nullptr, false);
      ProcessInfo p;
      if (j.is_object()) p = {j.value("host", ""), j.value("cores", 0), j.value("threads", 1)};
      processes_.push_back(p);
    }
  }
  ~MpiProcesses() override { MPI_Finalize(); }

  int rank() const override { return rank_; }
  int size() const override { return size_; }
  const std::vector<ProcessInfo>& processes() const override { return processes_; }

  void serve(JobQueue& queue) override {
    int working = 0;
    for (int r = 1; r < size_; ++r) working += std::max(1, processes_[static_cast<std::size_t>(r)].threads);
    while (working > 0) {
      const Message m = receive(MPI_ANY_SOURCE);
      switch (m.tag) {
        case kAsk: {
          if (!m.payload.empty()) queue.finish(m.payload);
          if (const auto next = queue.take()) {
            send(m.from, kJob, job_to_json(queue.job(*next)).dump());
          } else {
            send(m.from, kNoMore, {});
            --working;
          }
          break;
        }
        case kFailed:
          queue.fail(fmt::format("{} (on rank {})", m.payload, m.from));
          --working;
          break;
        case kStopped: --working; break;
        default: queue.fail(fmt::format("rank {} sent an unknown message (tag {})", m.from, m.tag)); break;
      }
    }
  }

  void work(int threads, const JobRunner& run, std::stop_token stop) override {
    std::mutex mpi;  // MPI_THREAD_SERIALIZED: one thread in MPI at a time
    const auto worker = [&] {
      std::string line;
      for (;;) {
        Message reply;
        {
          const std::lock_guard lock(mpi);
          send(0, kAsk, line);
          reply = receive(0);  // rank 0 answers each ask, and this thread's is the only one open
        }
        if (reply.tag != kJob) return;
        std::optional<std::string> finished;
        try {
          const nlohmann::json spec = nlohmann::json::parse(reply.payload, nullptr, false);
          if (spec.is_discarded()) throw std::invalid_argument("rank 0 sent a job that is not JSON");
          const JobSpec job = job_from_json(spec);
          try {
            finished = run(job, stop);
          } catch (const std::exception& e) {
            throw std::runtime_error(job_failure(job, e.what()));
          }
        } catch (const std::exception& e) {
          const std::lock_guard lock(mpi);
          send(0, kFailed, e.what());
          return;
        }
        if (!finished) {
          const std::lock_guard lock(mpi);
          send(0, kStopped, {});
          return;
        }
        line = std::move(*finished);
      }
    };
    std::vector<std::jthread> workers;
    for (int i = 0; i < threads; ++i) workers.emplace_back(worker);
  }

 private:
  int rank_ = 0;
  int size_ = 1;
  std::vector<ProcessInfo> processes_;
};

// Whether mpirun (Open MPI), a PMIx launcher such as srun --mpi=pmix, or a PMI one started us.
bool started_by_mpi() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK"})
    if (std::getenv(name)) return true;
  return false;
}

}  // namespace

std::unique_ptr<ProcessGroup> join_process_group(int threads) {
  // Run alone, the MPI build behaves as the one without: no MPI start-up, no singleton runtime.
  if (!started_by_mpi()) return single_process_group(threads);
  return std::make_unique<MpiProcesses>(threads);
}

}  // namespace farlab::experiment
