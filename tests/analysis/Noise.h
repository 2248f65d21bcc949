#pragma once
// Reproducible Gaussian noise for the analysis tests: std::mt19937_64 (its output is fixed by
// the C++ standard), an explicit 53-bit conversion to doubles, and Box-Muller (the standard
// library's distributions are implementation-defined).

#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

namespace fj::analysis::testing {

class Noise {
 public:
  explicit Noise(std::uint64_t seed) : engine_(seed) {}

  // Uniform in (0, 1): the top 53 bits, offset by half an ulp so that 0 never occurs.
  double uniform() { return (static_cast<double>(engine_() >> 11) + 0.5) * 0x1.0p-53; }

  double normal() {
    if (have_spare_) {
      have_spare_ = false;
      return spare_;
    }
    const double r = std::sqrt(-2.0 * std::log(uniform()));
    const double a = 2.0 * std::numbers::pi * uniform();
    spare_ = r * std::sin(a);
    have_spare_ = true;
    return r * std::cos(a);
  }

 private:
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool have_spare_ = false;
};

}  // namespace fj::analysis::testing
