#pragma once
// The one fit of G_lin = G0 + A dphi^a per mu, then G0 against Z0 - 3, that Figs 5, S6 and S8
// draw and the finite-size table holds at the preset's own N: one job, asked for by each.

#include <string>
#include <vector>

#include "pipeline/cli/StageKeys.h"
#include "products/JobPlanner.h"

namespace fj::products {

// The preset keys of the friction sweep that Fig 5 declares (Fig5.cpp, with their ranges and
// defaults) and Figs S5-S8, the finite-size table and the protocol table read, each spelled here
// once. Its dphi is pipeline::kG0StaticDphiKey, which fit_g0_dz's key holds.
inline const std::string kSweepMu = "figures.fig5.mu";
inline const std::string kSweepGamma0 = "figures.fig5.gamma0";
inline const std::string& kSweepDphi = pipeline::kG0StaticDphiKey;
// Fig S8's series (S8.cpp declares it), which the one fit covers too.
inline const std::string kS8Mu = "figures.S8.mu";

// Its mu: kSweepMu, then those of kS8Mu not in it; each checked to be compressed.
std::vector<double> g0_fit_mus(JobPlanner& jobs);

// The fit_g0_dz over every sample of those mu. With the static G_lin the states at phi_c + dphi
// need no shear: the samples' linear artifacts instead.
std::string g0_fit(JobPlanner& jobs);

}  // namespace fj::products
