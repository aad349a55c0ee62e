// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The package's one parallel loop. Its jobs are independent (each writes its own output), so
// results never depend on the number of threads or on which thread ran which job.

#ifndef CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_SUPPORT_PARALLEL_FOR_H
#define CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_SUPPORT_PARALLEL_FOR_H

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <system_error>
#include <thread>
#include <vector>

namespace CGAL {
namespace Mesh_sequence_compression {
/// \cond SKIP_IN_MANUAL
namespace internal {

/// Runs `job(i)` for every i in [0, count) on up to `threads` threads (the calling thread
/// among them), each thread taking the next index. If jobs throw, the remaining jobs still
/// run, every thread is joined, and the first exception caught is rethrown. A thread that
/// cannot be started leaves its share to the others.
template <typename Job>
void parallel_for(std::size_t count, unsigned threads, const Job& job)
{
  std::atomic<std::size_t> next(0);
  std::exception_ptr error;
  std::mutex error_mutex;
  auto worker = [&]() {
    for(std::size_t i = next++; i < count; i = next++) {
      try {
        job(i);
      } catch(...) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if(!error) error = std::current_exception();
      }
    }
  };
  const std::size_t n = (std::min)(count, std::size_t((std::max)(1u, threads)));
  std::vector<std::thread> pool;
  for(std::size_t t = 1; t < n; ++t) {
    try {
      pool.emplace_back(worker);
    } catch(const std::system_error&) {
      break;
    }
  }
  worker();
  for(std::thread& t : pool) t.join();
  if(error) std::rethrow_exception(error);
}

} // namespace internal
/// \endcond
} // namespace Mesh_sequence_compression
} // namespace CGAL

#endif // CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_SUPPORT_PARALLEL_FOR_H
