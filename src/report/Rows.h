#pragma once
// What the report reads from the artifacts, as plain rows (no HDF5 here), so that the claim
// rules can be tested on synthetic data. stages/report.cpp fills them from verified artifacts.

#include <cmath>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "analysis/FiniteSize.h"

namespace fj::report {

// How much a shear's G still moved over its last cycle, |G_n - G_n-1|, from G of every cycle. The
// first cycle holds the start-up from rest and is never compared with the last: NaN (not known)
// with fewer than 3 cycles. The error of a shear's G (Shear::g_error) and whether it converged
// (the static-vs-dynamic table) both come from here.
inline double last_cycle_change(const std::vector<double>& cycle_g) {
  return cycle_g.size() >= 3 ? std::fabs(cycle_g.back() - cycle_g[cycle_g.size() - 2]) : NAN;
}

// One shear artifact: results/moduli, its sample (compress key), omega, G per cycle, and the
// last cycle's stress-strain loop (observables/loop) for claim 2's loop.
struct Shear {
  std::string key, sample;
  double mu = 0.0, phi = 0.0, gamma0 = 0.0, omega = 0.0, g = 0.0, g_loss = 0.0;
  std::vector<double> loop_strain, loop_stress;
  std::vector<double> cycle_g;  // G of every cycle (observables/cycles), the last is g

  // The error of G: its last-cycle change, a bound on the convergence of the dynamic G taken as
  // its standard error (NaN with fewer than 3 cycles).
  double g_error() const { return last_cycle_change(cycle_g); }
};

// One saved state's static response (a row of a linear artifact, SPEC §7).
struct StaticState {
  std::string key, sample;  // the linear artifact, its compress artifact
  double mu = 0.0, phi = 0.0, g = 0.0, g_stuck = 0.0, sliding = 0.0;
  int status = 0;  // linear::ResponseStatus: 0 rigid, 1 unjammed, 3 flowing
  // The rule of rest classed the saved state unjammed (P below relax.P_floor): below phi_c
  // whatever its G, as find_phic takes it (pipeline/runs/JammingScan.h).
  bool unjammed_by_rule = false;
};

// One find_phic artifact, with the relaxation rule and t_relax_min of the compression it scanned.
struct Phic {
  std::string key, sample;
  double mu = 0.0, phi_c = 0.0, z0 = 0.0, t_relax_min = 0.0;
  double phi_c_error = 0.0;  // the grid step at phi_c / sqrt(12): phi_c is known to a step
  double g_th = NAN;         // find_phic.G_th (phi_c: the first saved phi with G > G_th)
  std::string rule = "cold";  // CompressInput::rule_label() of the compression
  double disks = NAN;         // its N (generate.N of its chain); NaN: not read
  // tau relaxed per compression step just below phi_c (pipeline/artifacts/RelaxationPerStep.h); NaN: none
  double relax_per_step = NAN;
};

// One fit_scaling artifact: fit/scaling (errors include phi_c's) and the points table's mu and
// reason columns.
struct Scaling {
  std::string key;
  double b1 = 0, b1_error = 0, b2 = 0, b2_error = 0, a0 = 0, a0_error = 0, c = 0, c_error = 0;
  bool converged = false;
  double used = 0, points = 0, reduced_chi2 = 0;
  std::vector<double> point_mu, point_reason, point_g_frictionless;  // reason 1: second plateau
  std::vector<std::string> point_sample;  // compress key of each point
  std::vector<double> point_phi, point_dphi, point_gamma0;
  std::vector<double> point_f;  // G / G_lin of each point
};

// One row of a fit_g0_dz artifact's per_mu table (errors include phi_c's).
struct G0Row {
  double mu = 0, states = 0, samples = 0, phi_c = 0, z0 = 0, z0_error = 0, g0 = 0, g0_error = 0,
         a = 0, a_error = 0, dof = 0;
  bool converged = false;
};
// fit/line: G0 = intercept + slope (Z0 - 3) over the converged mu > 0, the one line Fig S6 draws.
struct G0Line {
  double slope = NAN, slope_error = NAN, intercept = NAN, intercept_error = NAN, dof = NAN, n = 0;
};
// A state of the g_lin table that is in its mu's G0 fit (used = 1).
struct G0State {
  std::string sample;
  double mu = 0, phi = 0;
};
struct G0Dz {
  std::string key;
  std::vector<G0Row> per_mu;
  G0Line line;
  std::vector<G0State> used;
};

// How our data were made, where the paper's protocol could differ (each row says which of
// these its number depends on).
struct Methods {
  double n = NAN;                  // generate.N
  double omega = NAN;              // shear.omega of the shears
  std::string phi_c;               // "static" or "dynamic"
  double phi_c_gamma0 = NAN;       // find_phic.gamma0 (dynamic)
  std::string g_lin;               // "static" or "extrapolated"
  double delta_phi = NAN;          // compress.delta_phi
  double t_relax_min = NAN;        // relax.t_relax_min of the figures' compressions
};

// The finite-size table (issue 14): each N's samples' phi_c and its fit_g0_dz per_mu rows
// (groups finite_size.N<n>.phic and finite_size.N<n>.g0; the preset's own N among them).
struct FiniteSize {
  std::vector<analysis::SizeSample> samples;
  std::vector<analysis::SizeFit> fits;
};

// The manifest groups each section is read from ("<figure>.<group>"), for the rows' "how computed":
// the products name them (products::report_sources), so that no claim spells a figure's name.
// Empty: not named (synthetic data in tests).
struct Sources {
  std::string linear_regime, loops, jump, omega, jump_phic, mu_phic, protocol_phic, scaling, g0;
  std::string jump_mu;  // the param ReportData::jump_mu is read from ("<figure>.<param>")
};

// Everything the report reads, by section (the products feed them: products::ReportSection,
// each product's report_sections); an absent section is empty (or nullopt).
struct ReportData {
  std::vector<Shear> linear_regime;  // G vs gamma0 at one phi, per mu (claims 1, 2)
  std::vector<Shear> loops;          // stress-strain loops, kept whole (claim 2's loop)
  std::vector<Shear> jump;           // G vs phi at one mu (claim 3)
  std::vector<Shear> omega;          // G, G'' vs omega (claim 6)
  std::vector<Shear> shears;         // every shear of the manifest, once
  std::vector<StaticState> statics;  // every state of the static.linear group
  std::vector<Phic> jump_phic, omega_phic;  // the phi_c of the jump's and the omega sweep's states
  std::vector<Phic> mu_phic;        // phi_c and Z0 per mu and sample (claim 5, the jamming point)
  std::vector<Phic> protocol_phic;  // phi_c of other relaxation protocols (the protocol table)
  std::optional<Scaling> scaling;
  std::optional<G0Dz> g0;
  std::optional<double> linear_regime_phi, jump_mu, omega_mu, omega_gamma0;
  Methods methods;
  FiniteSize finite_size;
  Sources sources;

  // Of every section, in the order jump_phic, omega_phic, mu_phic, protocol_phic.
  std::vector<Phic> every_phic() const;
};

}  // namespace fj::report
