#pragma once
// Where G(phi) crosses G_th for good. phi_c of the static method (SPEC §4, §7) is the first saved
// phi with G > G_th; a packing relaxed for a finite time per step can lose rigidity again on
// further compression, so that states above and below G_th alternate up to the state from which
// every saved state is above it. The onset window [first, steady) is that stretch: empty
// (first == steady) when G(phi) is a step, the assumption of the jump fit (JumpFit.h).

#include <cmath>
#include <cstddef>
#include <span>

namespace fj::analysis {

struct OnsetWindow {
  double first = NAN;   // the smallest phi with G > G_th (phi_c); NaN: none
  double steady = NAN;  // the smallest phi from which every saved state has G > G_th; NaN: none
  std::size_t states = 0;  // saved states in [first, steady) (to the last one when never steady)
  std::size_t above = 0;   // of those, with G > G_th
  bool is_step() const { return std::isfinite(first) && steady == first; }
};

// `phi` and `g` of one compression's saved states, any order, equal lengths (throws
// std::invalid_argument otherwise, or on a non-finite phi). A non-finite G counts as not above.
OnsetWindow onset_window(std::span<const double> phi, std::span<const double> g, double g_th);

}  // namespace fj::analysis
