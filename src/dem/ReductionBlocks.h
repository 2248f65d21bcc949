#pragma once
// Fixed reduction blocks (ARCHITECTURE.md, "Speed and determinism together"): sums are taken
// block by block in order, so they do not depend on how OpenMP shares the blocks among threads.
// Internal to the Simulation's passes (Simulation.cpp, SimulationFire.cpp).

#include <omp.h>

#include <algorithm>
#include <cstddef>

namespace fj::dem::reduction {

constexpr std::size_t kParticleBlock = 64;
constexpr std::size_t kPairBlock = 256;
inline std::size_t count(std::size_t n, std::size_t block) { return (n + block - 1) / block; }

// The blocks [first, last) of the calling thread: whole blocks, split where the *items* split
// evenly. (OpenMP's static schedule splits the blocks evenly, which gives the first thread the
// whole extra block: 2048 of 4000 particles, and the other thread waits 5% of every pass.)
struct BlockRange {
  std::size_t first, last;
};
inline BlockRange of_this_thread(std::size_t items, std::size_t block) {
  const std::size_t t = static_cast<std::size_t>(omp_get_thread_num());
  const std::size_t team = static_cast<std::size_t>(omp_get_num_threads());
  auto start = [&](std::size_t k) {
    return std::min(count(items, block), (k * items / team + block / 2) / block);
  };
  return {start(t), t + 1 == team ? count(items, block) : start(t + 1)};
}

}  // namespace fj::dem::reduction
