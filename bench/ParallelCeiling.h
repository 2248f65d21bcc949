#pragma once
// The best 1 -> K thread speed-up this machine allows a compute-bound loop: every thread runs the
// same independent floating-point work (no shared data, no memory traffic, no synchronisation
// until the end). On cores of their own, K threads do K times the work of one in the same time;
// on vCPUs that share execution units (hyperthreads of one physical core under a hypervisor)
// they do less. The engine's speed-up is bounded by this number, so the benchmark prints both.

#include <omp.h>

#include <chrono>
#include <cstdint>

#include "dem/ThreadPinning.h"

namespace fj::bench {

// Multiply-add chains over 8 x 4 independent lanes: keeps the vector FP units busy.
inline double fp_work(std::uint64_t iterations, double seed) {
  double acc[32];
  for (int l = 0; l < 32; ++l) acc[l] = seed + 1e-3 * l;
  for (std::uint64_t it = 0; it < iterations; ++it)
    for (int l = 0; l < 32; ++l) acc[l] = acc[l] * 0.999999 + 1e-7;
  double s = 0.0;
  for (double a : acc) s += a;
  return s;
}

// Work per second of `threads` pinned threads divided by that of one pinned thread.
inline double parallel_ceiling(int threads, std::uint64_t iterations = 200000000 / 32) {
  volatile double sink = 0.0;  // keeps the work from being optimised away
  auto rate = [&](int k) {
    double sum = 0.0;
    const auto t0 = std::chrono::steady_clock::now();
#pragma omp parallel num_threads(k)
    {
      dem::pin_this_thread(omp_get_thread_num());
      const double r = fp_work(iterations, 1.0 + omp_get_thread_num());
#pragma omp atomic
      sum += r;
    }
    sink = sum;
    const auto t1 = std::chrono::steady_clock::now();
    return static_cast<double>(k) / std::chrono::duration<double>(t1 - t0).count();
  };
  rate(threads);  // warm-up: thread creation, frequency
  return rate(threads) / rate(1);
}

}  // namespace fj::bench
