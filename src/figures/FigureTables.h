#pragma once
// What each product plots, as named data tables built from its manifest's artifacts
// (docs/figures.md lists the groups, params and columns per product). One function per
// product; the gnuplot script of that product reads exactly these tables.

#include <string>
#include <vector>

#include "figures/DataTable.h"
#include "figures/FigureInputs.h"

namespace fj::figures {

// The products render knows: fig1..fig5, S1..S8, finite_size.
const std::vector<std::string>& known_products();

// The tables of inputs.manifest().product; InputError (exit 2) for an unknown product, a
// missing group or param, or an input of the wrong stage.
std::vector<DataTable> figure_tables(const FigureInputs& inputs);

// A number for a legend: "0", "1e-2", "3e-6", "0.5", "1".
std::string legend_number(double v);

}  // namespace fj::figures
