#pragma once
// The finite_size product (issue 14): phi_c, Z0, G0 and a against 1/sqrt(N), a series per mu,
// from the groups N<n>.g0 (one fit_g0_dz per N) and N<n>.phic (its samples' find_phic).

#include <vector>

#include "figures/DataTable.h"
#include "figures/FigureInputs.h"

namespace fj::figures {

std::vector<DataTable> finite_size_tables(const FigureInputs& inputs);

}  // namespace fj::figures
