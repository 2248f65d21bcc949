#pragma once
// The building blocks the products' table builders share (src/products/<Product>.cpp): a
// group's artifacts as rows, distinct values and ordering, the phi_c of a shear's sample, a
// shear's loop, legend numbers. Nothing here knows a product.

#include <algorithm>
#include <functional>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "figures/DataTable.h"
#include "figures/FigureInputs.h"
#include "pipeline/artifacts/G0Artifact.h"
#include "pipeline/artifacts/LinearArtifact.h"
#include "pipeline/artifacts/PhicArtifact.h"
#include "pipeline/artifacts/ShearArtifact.h"

namespace fj::figures {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The artifacts of a group read through their schemas (FigureInputs::group checks the stage).
std::vector<pipeline::ShearInput> shears(const FigureInputs& in, const std::string& group);
// G of every cycle of each shear of the group, in the order of shears(); empty for a shear that
// holds no cycles (a synthetic one: its convergence is then not known).
std::vector<std::vector<double>> shear_cycles(const FigureInputs& in, const std::string& group);
std::vector<pipeline::PhicInput> phics(const FigureInputs& in, const std::string& group,
                                       bool required);
std::vector<pipeline::LinearInput> linears(const FigureInputs& in, const std::string& group);
// The linear artifact of a sample (its compress key), or null.
const pipeline::LinearInput* linear_of(const std::vector<pipeline::LinearInput>& l,
                                       const std::string& sample);
// The one artifact of a group (the fits); InputError when the group holds another number.
const store::Artifact& single(const FigureInputs& in, const std::string& group,
                              const std::string& stage);

// Equal to 1e-9 relative.
bool same(double a, double b);
// Distinct values, sorted (descending when asked), equal to 1e-9 relative.
std::vector<double> distinct(std::vector<double> v, bool descending);

// The shears for which `keep` holds, ordered by the member `by` (ties keep the input order).
template <class Keep>
std::vector<pipeline::ShearInput> rows_where(const std::vector<pipeline::ShearInput>& s, Keep keep,
                                             double pipeline::ShearInput::*by) {
  std::vector<pipeline::ShearInput> rows;
  for (const auto& r : s)
    if (keep(r)) rows.push_back(r);
  std::stable_sort(rows.begin(), rows.end(),
                   [by](const auto& a, const auto& b) { return a.*by < b.*by; });
  return rows;
}

// The phi_c of a shear's sample (pipeline::phi_c_of: its own find_phic, else the mean at its mu,
// said on stderr); InputError naming the shear when no find_phic of its mu is in group 'phic'.
double phi_c_of_shear(const FigureInputs& in, const std::vector<pipeline::PhicInput>& phic,
                      const pipeline::ShearInput& s);

// The loop of one shear: sigma - sigma(0) against gamma over the last cycle, as rows
// strain stress_change gamma0 mu.
void add_loop_rows(DataTable& t, const store::Artifact& a, const pipeline::ShearInput& s);

// The find_phic rows: phi_c Z0 mu key.
DataTable phic_rows(const std::vector<pipeline::PhicInput>& phic);
// One row of named values.
DataTable one_row(const std::string& name, const std::vector<std::pair<std::string, double>>& v);
// The per_mu rows of a fit_g0_dz artifact, with the columns `row` gives.
DataTable per_mu_rows(const std::string& name, const pipeline::G0Output& g,
                      const std::vector<std::string>& cols,
                      const std::function<Row(const pipeline::G0MuRow&)>& row);
// A find_phic scalar per mu: mean over the samples, min, max, standard error; and every
// sample's value (table "samples").
std::vector<DataTable> per_mu_summary(const FigureInputs& in, const std::string& name,
                                      const std::function<double(const pipeline::PhicInput&)>& value);

// A legend's mu, in gnuplot's enhanced text: "μ = 0 (frictionless)", "μ = 10^{-2}".
std::string mu_title(double mu);
// A number in gnuplot's enhanced text, as a key shows it: "0", "10^{-2}", "3×10^{-6}", "0.5".
std::string key_number(double v);
// A number as plain text (messages): "0", "1e-2", "3e-6", "0.5", "1".
std::string legend_number(double v);

}  // namespace fj::figures
