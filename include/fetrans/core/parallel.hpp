#pragma once
/// @file parallel.hpp
/// The one OpenMP helper. Builds and behaves the same without OpenMP (serially); exceptions
/// thrown inside a parallel loop are caught and the first one is rethrown after the loop.

#include <atomic>
#include <cstdint>
#include <exception>
#include <mutex>

#include "fetrans/core/errors.hpp"
#include "fetrans/core/types.hpp"

#if defined(_OPENMP)
#include <omp.h>
#endif

namespace fetrans {

/// True when the library was compiled with OpenMP.
inline constexpr bool has_openmp() {
#if defined(_OPENMP)
  return true;
#else
  return false;
#endif
}

/// The number of threads a parallel region would use by default (OMP_NUM_THREADS, or the
/// number of cores); 1 without OpenMP.
inline int available_threads() {
#if defined(_OPENMP)
  return omp_get_max_threads();
#else
  return 1;
#endif
}

/// Resolves a user's thread request: 0 means all available; a positive count is used as given
/// (capped at 1 without OpenMP); a negative one is an InvalidArgument.
inline int resolve_threads(int requested) {
  if (requested < 0)
    throw InvalidArgument("threads (" + std::to_string(requested) +
                          ") must be 0 (all available) or a positive count");
  if (!has_openmp()) return 1;
  return requested == 0 ? available_threads() : requested;
}

/// Calls body(i) for i in [begin, end) on `threads` threads (see resolve_threads), with a static
/// schedule. The body must not depend on which thread runs it. Once a call throws, the
/// iterations not yet started are skipped, and the first exception is rethrown after the loop.
template <class Body>
void parallel_for(Index begin, Index end, int threads, Body&& body) {
  const int team = resolve_threads(threads);
  std::exception_ptr first_error;
  std::mutex error_mutex;
  std::atomic<bool> failed{false};
  auto guarded = [&](Index i) {
    if (failed.load(std::memory_order_relaxed)) return;
    try {
      body(i);
    } catch (...) {
      std::lock_guard<std::mutex> lock(error_mutex);
      if (!first_error) first_error = std::current_exception();
      failed.store(true, std::memory_order_relaxed);
    }
  };
#if defined(_OPENMP)
  if (team > 1 && end - begin > 1) {
#pragma omp parallel for schedule(static) num_threads(team)
    for (Index i = begin; i < end; ++i) guarded(i);
  } else {
    for (Index i = begin; i < end; ++i) guarded(i);
  }
#else
  (void)team;
  for (Index i = begin; i < end; ++i) guarded(i);
#endif
  if (first_error) std::rethrow_exception(first_error);
}

}  // namespace fetrans
