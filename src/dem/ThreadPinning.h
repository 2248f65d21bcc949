#pragma once
// Pins each OpenMP thread of a team to its own CPU. Unpinned, the scheduler of this 2-CPU
// machine moves the two threads between the CPUs, and every move empties the caches that the
// force loop lives in: measured, a step with 2 threads took 40% longer unpinned than pinned.
// Only teams of more than one thread are pinned, to the CPUs this process may run on, so two
// one-thread processes side by side are left to the scheduler.

namespace fj::dem {

// Pins thread k of a team of `threads` to the k-th CPU of the process's affinity mask (modulo
// its size). Returns false when the system refused (then nothing is pinned).
bool pin_openmp_threads(int threads);

// Pins the calling thread to the k-th CPU of the process's affinity mask (modulo its size).
bool pin_this_thread(int k);

}  // namespace fj::dem
