#include "dem/ThreadPinning.h"

#include <omp.h>
#include <sched.h>

#include <vector>

namespace fj::dem {

namespace {

// The CPUs this process may run on, in order.
std::vector<int> allowed_cpus() {
  cpu_set_t allowed;
  CPU_ZERO(&allowed);
  std::vector<int> cpus;
  if (sched_getaffinity(0, sizeof allowed, &allowed) != 0) return cpus;
  for (int c = 0; c < CPU_SETSIZE; ++c)
    if (CPU_ISSET(c, &allowed)) cpus.push_back(c);
  return cpus;
}

bool pin(const std::vector<int>& cpus, int k) {
  if (cpus.empty()) return false;
  cpu_set_t one;
  CPU_ZERO(&one);
  CPU_SET(cpus[static_cast<std::size_t>(k) % cpus.size()], &one);
  return sched_setaffinity(0, sizeof one, &one) == 0;  // 0: the calling thread
}

}  // namespace

bool pin_this_thread(int k) { return pin(allowed_cpus(), k); }

bool pin_openmp_threads(int threads) {
  if (threads <= 1) return true;
  const std::vector<int> cpus = allowed_cpus();
  if (cpus.size() < 2) return false;
  bool ok = true;
#pragma omp parallel num_threads(threads) reduction(&& : ok)
  ok = pin(cpus, omp_get_thread_num());
  return ok;
}

}  // namespace fj::dem
