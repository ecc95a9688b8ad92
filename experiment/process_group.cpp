#include "experiment/process_group.h"

#include <unistd.h>

#include <stdexcept>
#include <thread>

namespace farlab::experiment {

namespace {

class SingleProcess final : public ProcessGroup {
 public:
  explicit SingleProcess(int threads) : processes_{this_process(threads)} {}
  int rank() const override { return 0; }
  int size() const override { return 1; }
  const std::vector<ProcessInfo>& processes() const override { return processes_; }
  void serve(JobQueue&) override {}
  void work(int, const JobRunner&, std::stop_token) override {
    throw std::logic_error("a single process is rank 0: it serves, it does not work for another");
  }

 private:
  std::vector<ProcessInfo> processes_;
};

}  // namespace

ProcessInfo this_process(int threads) {
  char host[256] = {};
  if (::gethostname(host, sizeof host - 1) != 0) host[0] = '\0';
  return {host, static_cast<int>(std::thread::hardware_concurrency()), threads};
}

std::unique_ptr<ProcessGroup> single_process_group(int threads) { return std::make_unique<SingleProcess>(threads); }

}  // namespace farlab::experiment
