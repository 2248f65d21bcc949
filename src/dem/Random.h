#pragma once
// A seeded random stream whose numbers are fixed by the C++ standard (mt19937_64 and an
// explicit 53-bit conversion), so a seed gives the same packing with any compiler or library.

#include <cstdint>
#include <random>

namespace fj::dem {

class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }  // [0, 1)

 private:
  std::mt19937_64 engine_;
};

}  // namespace fj::dem
