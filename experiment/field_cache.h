#pragma once

#include <fmt/format.h>

#include <functional>
#include <future>
#include <map>
#include <mutex>
#include <string>

#include "experiment/job.h"

namespace farlab::experiment {

// The job's field, whoever flies it: its identity without its planner.
inline std::string field_key(const JobIdentity& id) {
  return fmt::format("{} {}-{}-{} {} seed {}", id.preset, id.configuration.pois, id.configuration.fires,
                     id.configuration.obstacles, id.scenario_file, id.seed);
}

// A value of a field computed once in this process: the first job to ask computes it; the others
// of that field wait for it, on any thread.
template <class T>
class FieldCache {
 public:
  T of(const std::string& key, const std::function<T()>& compute) {
    std::promise<T> promise;
    std::shared_future<T> value;
    bool first = false;
    {
      const std::lock_guard lock(mutex_);
      const auto [it, inserted] = values_.try_emplace(key);
      if (inserted) it->second = promise.get_future().share();
      value = it->second;
      first = inserted;
    }
    if (first) {
      try {
        promise.set_value(compute());
      } catch (...) {
        promise.set_exception(std::current_exception());
      }
    }
    return value.get();
  }

 private:
  std::mutex mutex_;
  std::map<std::string, std::shared_future<T>> values_;
};

}  // namespace farlab::experiment
