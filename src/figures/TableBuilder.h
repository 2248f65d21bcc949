#pragma once
// A product's data tables from its manifest's inputs: each figure product declares one
// (src/products/<Product>.cpp), and its gnuplot script reads exactly these tables.

#include <vector>

#include "figures/DataTable.h"
#include "figures/FigureInputs.h"

namespace fj::figures {

using TableBuilder = std::vector<DataTable> (*)(const FigureInputs&);

}  // namespace fj::figures
