#include "nhms/sweep/local_engine.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <optional>
#include <thread>

namespace nhms {

std::vector<SweepRow> RunLocally(const std::vector<SweepRun>& runs, const ControllerConfig& config,
                                 int jobs, const std::function<void()>& on_run_done) {
  std::vector<std::optional<SweepRow>> rows(runs.size());
  std::vector<std::exception_ptr> errors(runs.size());
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  const auto work = [&] {
    for (std::size_t i = next++; i < runs.size() && !failed; i = next++) {
      try {
        rows[i] = RunSweepRun(runs[i], config);
        if (on_run_done) on_run_done();
      } catch (...) {
        errors[i] = std::current_exception();
        failed = true;
      }
    }
  };
  const int threads = std::max(1, std::min<int>(jobs, static_cast<int>(runs.size())));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (std::thread& thread : pool) thread.join();
  for (const std::exception_ptr& error : errors) {
    if (error) std::rethrow_exception(error);
  }
  std::vector<SweepRow> out;
  out.reserve(rows.size());
  for (std::optional<SweepRow>& row : rows) out.push_back(std::move(*row));
  return out;
}

}  // namespace nhms
