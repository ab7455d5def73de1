// ParallelFor: a work counter shared by short-lived std::threads; errors kept per index.
#include "runtime/parallel_for.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <system_error>
#include <thread>
#include <vector>

namespace tltl::rt {

unsigned ResolveThreadCount(unsigned requested) {
  if (requested != 0) return requested;
  return std::max(1u, std::thread::hardware_concurrency());
}

Status ParallelFor(std::size_t count, unsigned num_threads,
                   const std::function<Status(std::size_t)>& task) {
  std::vector<Status> results(count);
  std::atomic<std::size_t> next{0};
  const auto work = [&] {
    for (std::size_t i = next.fetch_add(1); i < count; i = next.fetch_add(1)) {
      try {
        results[i] = task(i);
      } catch (const std::exception& e) {
        results[i] = Status::Error(std::string("exception: ") + e.what());
      } catch (...) {
        results[i] = Status::Error("unknown exception");
      }
    }
  };
  const std::size_t threads =
      std::min<std::size_t>(ResolveThreadCount(num_threads), std::max<std::size_t>(count, 1));
  std::vector<std::thread> workers;
  workers.reserve(threads - 1);
  for (std::size_t k = 1; k < threads; ++k) {
    try {
      workers.emplace_back(work);
    } catch (const std::system_error&) {
      break;  // no more threads available: the ones running (and this one) do the rest
    }
  }
  work();
  for (std::thread& w : workers) w.join();
  for (const Status& s : results) {
    if (!s.ok()) return s;
  }
  return Status::Ok();
}

}  // namespace tltl::rt
