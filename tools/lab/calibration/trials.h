// Independent seeded trials run in parallel: trial i draws everything from its own seed, so the
// results do not depend on the number of threads or the order in which trials finish.
#ifndef ODOLAB_TOOLS_LAB_CALIBRATION_TRIALS_H_
#define ODOLAB_TOOLS_LAB_CALIBRATION_TRIALS_H_

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "sim/rng.h"
#include "tools/lab/cancel.h"

namespace odolab::tools {

// Returns the seed of trial 'index' of a run seeded 'seed' (splitmix64 of both).
inline std::uint64_t TrialSeed(std::uint64_t seed, int index) {
  return sim::Mix64(seed * sim::kGoldenGamma + static_cast<std::uint64_t>(index) + 1);
}

// Runs run(i) for i in [0, count) on 'jobs' threads (0: all cores); returns the results in
// index order. An exception in a trial is rethrown after all threads stop; once 'cancel' is
// cancelled no trial starts, and a cancelled one (Cancelled) is rethrown as Cancelled saying how
// many trials had finished.
template <typename Result>
std::vector<Result> RunTrials(int count, int jobs, const std::function<Result(int)>& run,
                              const CancelToken* cancel = nullptr) {
  std::vector<Result> results(count);
  if (jobs <= 0) jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  jobs = std::min(jobs, std::max(count, 1));
  std::atomic<int> next{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  std::atomic<int> done{0};
  std::optional<std::string> interrupted;
  const auto worker = [&] {
    for (int i = next++; i < count; i = next++) {
      try {
        if (IsCancelled(cancel)) throw Cancelled("before trial " + std::to_string(i));
        results[i] = run(i);
        ++done;
      } catch (const Cancelled& e) {
        std::lock_guard<std::mutex> lock(failure_mutex);
        if (!interrupted) interrupted = e.what();
        next = count;
      } catch (...) {
        std::lock_guard<std::mutex> lock(failure_mutex);
        if (!failure) failure = std::current_exception();
        next = count;
      }
    }
  };
  std::vector<std::thread> threads;
  for (int j = 1; j < jobs; ++j) threads.emplace_back(worker);
  worker();
  for (std::thread& t : threads) t.join();
  if (failure) std::rethrow_exception(failure);
  if (interrupted) {
    throw Cancelled("after " + std::to_string(done.load()) + " of " + std::to_string(count) +
                    " trials (one stopped " + *interrupted + ")");
  }
  return results;
}

}  // namespace odolab::tools

#endif  // ODOLAB_TOOLS_LAB_CALIBRATION_TRIALS_H_
