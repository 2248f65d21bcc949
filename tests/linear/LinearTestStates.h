#pragma once
// States shared by the linear-response tests: relaxed packings with tangential forces, and
// crystals of equal disks whose moduli are known by hand.

#include <cmath>
#include <cstddef>
#include <cstdint>

#include "dem/RandomPlacement.h"
#include "dem/Relaxation.h"
#include "dem/Simulation.h"

namespace fj::linear::testing {

inline dem::ContactLaw law_with(double mu) {
  dem::ContactLaw law;
  law.mu = mu;
  return law;
}

// n disks at phi: random placement, frictionless damped dynamics, then with friction mu a
// quarter cycle of shear (so that contacts build tangential springs, some to the Coulomb limit)
// and damped dynamics again. A jammed packing well above phi_c, nearly but not exactly relaxed.
inline dem::SystemState sheared_packing(std::size_t n, double phi, double mu, std::uint64_t seed) {
  dem::Simulation start(dem::random_placement(n, phi, seed), dem::ContactLaw{}, {},
                        {0.05, 0.3, 1});
  start.run(4000);
  const double omega = 1e-2;
  dem::Simulation sim(start.state(), law_with(mu), {1e-2, omega}, {0.05, 0.3, 1});
  sim.run(static_cast<std::uint64_t>(0.5 * M_PI / omega / 0.05));
  dem::SystemState s = sim.state();
  dem::Simulation rest(s, law_with(mu), {}, {0.05, 0.3, 1});
  rest.run(4000);
  s = rest.state();
  s.time_origin = 0.0;
  s.step = 0;
  return s;
}

// A square crystal of side x side equal disks of diameter 1, spaced a < 1 (so every disk touches
// its four neighbours with overlap 1 - a), in a box of side side * a. With `rotated`, the
// crystal is turned by 45 degrees: disks at (i s, j s) with i + j even, s = a / sqrt 2, in a box
// of side 2 side s (2 side^2 disks).
inline dem::SystemState square_crystal(std::size_t side, double a, bool rotated) {
  dem::SystemState s;
  if (!rotated) {
    s.box.L = static_cast<double>(side) * a;
    for (std::size_t i = 0; i < side; ++i)
      for (std::size_t j = 0; j < side; ++j)
        s.particles.add(-0.5 * s.box.L + (static_cast<double>(i) + 0.5) * a,
                        -0.5 * s.box.L + (static_cast<double>(j) + 0.5) * a, 1.0);
  } else {
    const double step = a / std::sqrt(2.0);
    s.box.L = 2.0 * static_cast<double>(side) * step;
    for (std::size_t i = 0; i < 2 * side; ++i)
      for (std::size_t j = 0; j < 2 * side; ++j)
        if ((i + j) % 2 == 0)
          s.particles.add(-0.5 * s.box.L + (static_cast<double>(i) + 0.5) * step,
                          -0.5 * s.box.L + (static_cast<double>(j) + 0.5) * step, 1.0);
  }
  // The contact list, with zero tangential springs, as the engine finds it.
  dem::Simulation sim(s, law_with(0.5), {}, {0.05, 0.3, 1});
  return sim.state();
}

}  // namespace fj::linear::testing
