#pragma once
// The allowed ranges a key's rule is written with (Schema.h), shared by the stages' keys
// (PipelineSchema.cpp) and the keys each product owns (src/products/), so that one quantity has
// one range wherever a key or an option gives it.

#include <limits>

#include "params/Schema.h"

namespace fj::params {

inline Range open(double lo, double hi) { return {lo, hi, false, false}; }
inline Range closed(double lo, double hi) { return {lo, hi, true, true}; }
inline Range above(double lo) { return {lo, std::numeric_limits<double>::infinity(), false, false}; }
inline Range at_least(double lo) { return {lo, std::numeric_limits<double>::infinity(), true, false}; }
inline Range left_open(double lo, double hi) { return {lo, hi, false, true}; }

// A strain amplitude: the moduli are asked of small strains (the paper's largest is 1e-2), and
// gamma(t) reaches 2 gamma0: more than 1 would shear the box by more than two sides. Below
// 1e-12 the stress response is at the rounding of the contact forces (a strain of 1e-12 moves
// a disk by 1e-12 d0 L; the paper's smallest is 1e-8).
inline Range strain_amplitude() { return closed(1e-12, 1); }
// An angular frequency of the shear, 1/tau: below 1e-8 one period is 6e8 tau (1e10 steps),
// above 10 one period is shorter than a contact time (~1.6 tau). The paper's are 1e-5 to 1e-1.
inline Range shear_frequency() { return closed(1e-8, 10); }
// A packing fraction of a saved state (the paper's densest is 0.87).
inline Range packing_fraction() { return open(0, 0.95); }
// phi - phi_c of a state above jamming (the paper's largest is 1e-2).
inline Range distance_to_jamming() { return open(0, 0.2); }

}  // namespace fj::params
