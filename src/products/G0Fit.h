#pragma once
// The one fit of G_lin = G0 + A dphi^a per mu, then G0 against Z0 - 3, that Figs 5, S6 and S8
// draw and the finite-size table holds at the preset's own N: one job, asked for by each.

#include <string>
#include <vector>

#include "products/JobPlanner.h"

namespace fj::products {

// Its mu: figures.fig5.mu, then those of figures.S8.mu not in it; each checked to be compressed.
std::vector<double> g0_fit_mus(JobPlanner& jobs);

// The fit_g0_dz over every sample of those mu. With the static G_lin the states at phi_c + dphi
// need no shear: the samples' linear artifacts instead.
std::string g0_fit(JobPlanner& jobs);

}  // namespace fj::products
