#pragma once
// What the claim rules share: building rows, the mean G of a (mu, gamma0) cell with its error,
// ratios, the phi_c of a state's sample, trends in ln mu, and the notes that say where our
// method differs from the paper's.

#include <map>
#include <string>
#include <vector>

#include "pipeline/artifacts/SamplePhiC.h"
#include "report/Claims.h"
#include "report/Rows.h"
#include "report/Verdict.h"

namespace fj::report {

ClaimRow make_row(std::string quantity, std::string paper, std::string ours, Verdict v,
                  std::string how, std::vector<std::string> keys, std::string method = {});
// A row whose group was not run in this preset.
ClaimRow absent_row(std::string quantity, std::string paper, const std::string& group,
                    std::string how);

template <class T>
std::vector<std::string> keys_of(const std::vector<T>& rows) {
  std::vector<std::string> k;
  for (const auto& r : rows) k.push_back(r.key);
  return k;
}

bool same_value(double a, double b);  // equal to 1e-9 relative

// Whether a shear's G converged: its last two cycles differ by at most cycle_converged of the
// last (Thresholds.h); not known with fewer than 3 cycles (the first, the start-up, is never
// compared). The static table says so per shear, and a slope leaves out a shear that did not.
enum class Convergence { kConverged, kNotConverged, kNotKnown };
Convergence convergence(const std::vector<double>& cycle_g);
std::string mu_text(double mu);        // "mu = 0.01"

// G of one (mu, gamma0): the mean over samples; its error the standard error over samples
// (dof = samples - 1) when there are several, else the shear's own convergence error
// (Shear::g_error, Gaussian).
using Grid = std::map<double, std::map<double, Estimate>>;  // mu -> gamma0 -> G
Grid grid_of(const std::vector<Shear>& shears);

// a / b with the relative errors added in quadrature; dof the smaller of the two.
Estimate ratio(const Estimate& a, const Estimate& b);
// a - b with the errors added in quadrature; dof the smaller of the two.
Estimate difference(const Estimate& a, const Estimate& b);

// The shears at one phi (all when no phi is given).
std::vector<Shear> at_phi(const std::vector<Shear>& shears, const std::optional<double>& phi);

// phi_c of a state's sample: pipeline::phi_c_of (pipeline/artifacts/SamplePhiC.h) over report::Phic rows,
// the one rule the fits and the figures use too (docs/report.md).
using PhiC = pipeline::SamplePhiC;
using pipeline::phi_c_of;

// A trend d y / d ln mu by the weighted line (errors when all are > 0), with its dof.
Estimate trend_in_ln_mu(const std::vector<double>& mu, const std::vector<double>& y,
                        const std::vector<double>& y_error);

// Where our protocol differs from the paper's, for the aspects a row depends on.
enum Aspect : unsigned {
  kSize = 1u << 0,         // N
  kOmega = 1u << 1,        // shear.omega
  kPhiCMethod = 1u << 2,   // how phi_c was found
  kGLinMethod = 1u << 3,   // how G_lin was found
  kCompression = 1u << 4,  // delta_phi, t_relax_min
};
std::string differs(const Methods& m, unsigned aspects);

}  // namespace fj::report
