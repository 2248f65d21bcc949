#pragma once
// The static limit beside the dynamic G, state by state (SPEC §7): for every sheared state of the
// report, the dynamic G at its smallest gamma0 (per omega, every cycle) against G_static of the
// same saved state. Where they differ, SPEC §7 names three causes to tell apart: the dynamic G
// has not converged over its cycles, omega is not small against the state's slowest relaxation
// (near phi_c), or gamma0 is outside the linear range.

#include <string>
#include <vector>

#include "report/Rows.h"

namespace fj::report {

struct StaticComparison {
  std::string sample;  // compress key
  double mu = 0, phi = 0, gamma0 = 0, omega = 0;
  std::vector<double> cycle_g;  // dynamic G per cycle; the last is the shear's G
  double g_static = 0, g_stuck = 0;
  int status = 0;
  bool unjammed_by_rule = false;  // the rule of rest classed the state unjammed (StaticState)
  double sliding = 0;
  double relative = 0;  // G_dynamic (last cycle) / G_static - 1; NaN when G_static = 0
  std::vector<std::string> keys;  // the shear and the linear artifact
};

// Sorted by (mu, sample, phi, omega); shears whose state has no static row are left out.
std::vector<StaticComparison> static_comparison(const std::vector<Shear>& shears,
                                                const std::vector<StaticState>& statics);

}  // namespace fj::report
