#pragma once

#include <memory>
#include <stop_token>
#include <string>
#include <vector>

#include "experiment/job_queue.h"
#include "experiment/worker_threads.h"

namespace farlab::experiment {

// A process taking part in an experiment.
struct ProcessInfo {
  std::string host;
  int cores = 0;    // std::thread::hardware_concurrency() there
  int threads = 0;  // its worker threads
};

// The processes sharing an experiment: this one alone, or the ranks of an MPI job (started by
// mpirun or srun, in a build with FARLAB_MPI=ON). Rank 0 plans the experiment, owns
// results.jsonl and writes the report; the other ranks only run the jobs rank 0 hands them,
// one at a time per worker thread as each asks (a dynamic work queue), and send it their lines.
class ProcessGroup {
 public:
  virtual ~ProcessGroup() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;
  // Every process, by rank (on rank 0; the others know only their own).
  virtual const std::vector<ProcessInfo>& processes() const = 0;
  // Rank 0, beside its own workers: hands the queue's jobs to the other ranks' worker threads and
  // their finished lines to the queue, until every one of those threads has stopped. Returns at
  // once in a group of one. Rank 0 must call it even when it has nothing to run, or the others
  // wait for ever.
  virtual void serve(JobQueue& queue) = 0;
  // The other ranks: `threads` worker threads run the jobs rank 0 hands out until it has no more.
  virtual void work(int threads, const JobRunner& run, std::stop_token stop) = 0;
};

// This process alone, running `threads` worker threads.
std::unique_ptr<ProcessGroup> single_process_group(int threads);

// Joins the MPI job this process was started in, if it was (environment of mpirun or srun) and
// the build has MPI; else this process alone. A build without MPI started as one of several
// processes throws std::runtime_error, rather than have each run the whole experiment.
std::unique_ptr<ProcessGroup> join_process_group(int threads);

// This machine's name and cores, with `threads` workers.
ProcessInfo this_process(int threads);

}  // namespace farlab::experiment
