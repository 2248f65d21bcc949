#pragma once
// What the report reads from the artifacts, as plain rows (no HDF5 here), so that the claim
// rules can be tested on synthetic data. stages/report.cpp fills them from verified artifacts.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace fj::report {

// One shear artifact: results/moduli, its sample (compress key), omega, and the last cycle's
// stress-strain loop (observables/loop) for Fig 2.
struct Shear {
  std::string key, sample;
  double mu = 0.0, phi = 0.0, gamma0 = 0.0, omega = 0.0, g = 0.0, g_loss = 0.0;
  std::vector<double> loop_strain, loop_stress;
  std::vector<double> cycle_g;  // G of every cycle (observables/cycles), the last is g
};

// One saved state's static response (a row of a linear artifact, SPEC §7).
struct StaticState {
  std::string key, sample;  // the linear artifact, its compress artifact
  double mu = 0.0, phi = 0.0, g = 0.0, g_stuck = 0.0, sliding = 0.0;
  int status = 0;  // linear::ResponseStatus: 0 rigid, 1 unjammed, 3 flowing
};

// One find_phic artifact, with the t_relax_min of the compression it scanned.
struct Phic {
  std::string key, sample;
  double mu = 0.0, phi_c = 0.0, z0 = 0.0, t_relax_min = 0.0;
};

// One fit_scaling artifact: fit/scaling and the points table's mu and reason columns.
struct Scaling {
  std::string key;
  double b1 = 0, b1_error = 0, b2 = 0, b2_error = 0, a0 = 0, a0_error = 0, c = 0, c_error = 0;
  bool converged = false;
  double used = 0, points = 0, reduced_chi2 = 0;
  std::vector<double> point_mu, point_reason, point_g_frictionless;  // reason 1: second plateau
};

// One fit_g0_dz artifact: the per_mu table and fit/line.
struct G0Row {
  double mu = 0, states = 0, samples = 0, phi_c = 0, z0 = 0, g0 = 0, g0_error = 0, a = 0,
         a_error = 0;
  bool converged = false, in_line = false;
};
struct G0Dz {
  std::string key;
  std::vector<G0Row> per_mu;
  double slope = 0, slope_error = 0, r_squared = 0, r_squared_centered = 0;
  std::size_t n = 0;
};

// Everything the report reads, by figure group; an absent group is empty (or nullopt).
struct ReportData {
  std::vector<Shear> fig1, fig2, fig3, s1;
  std::vector<Shear> shears;          // every shear of the manifest, once
  std::vector<StaticState> statics;   // every state of the static.linear group
  std::vector<Phic> fig3_phic, s1_phic, s5, trelax;
  std::optional<Scaling> scaling;
  std::optional<G0Dz> g0;
  std::optional<double> fig1_phi, fig3_mu, s1_mu, s1_gamma0;
  double preset_t_relax_min = 0.0;  // of the S5 group (NaN when absent)
};

}  // namespace fj::report
