#pragma once
// Independent jobs spread over the cores: job(i) for every i < count, each on
// the calling thread or on one of up to (cores - 1) helpers that take the next
// job when they finish one. A job that throws does not stop the others; the
// first exception is rethrown once all are done. Threads that cannot be
// started leave their share to the others.
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <new>
#include <system_error>
#include <thread>
#include <vector>

namespace dancevo {

template <typename Job>
void for_each_in_parallel(std::size_t count, const Job& job) {
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;
  std::mutex failure_lock;
  const auto work = [&]() noexcept {
    for (std::size_t i = next++; i < count; i = next++) {
      try {
        job(i);
      } catch (...) {
        const std::lock_guard lock(failure_lock);
        if (!failure) failure = std::current_exception();
      }
    }
  };
  {
    const std::size_t cores = std::max(1u, std::thread::hardware_concurrency());
    const std::size_t helpers = std::min(cores, count) - std::min<std::size_t>(1, count);
    std::vector<std::jthread> threads;
    try {
      threads.reserve(helpers);
      for (std::size_t i = 0; i < helpers; ++i) threads.emplace_back(work);
    } catch (const std::system_error&) {
      // Fewer helpers than hoped; the work queue still gets done.
    } catch (const std::bad_alloc&) {
    }
    work();
  }  // the jthreads join here
  if (failure) std::rethrow_exception(failure);
}

}  // namespace dancevo
