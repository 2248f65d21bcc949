// finite_size (issue 14): phi_c, Z0, G0 and a against 1/sqrt(N), a series per mu that every N
// has samples for, from the groups N<n>.g0 (one fit_g0_dz per N) and N<n>.phic (its samples'
// find_phic).
#include <cmath>
#include <map>
#include <set>

#include "analysis/FiniteSize.h"
#include "analysis/Format.h"
#include "figures/TableRows.h"
#include "params/Ranges.h"
#include "pipeline/cli/InputError.h"
#include "pipeline/cli/StageKeys.h"
#include "pipeline/files/Manifest.h"
#include "products/G0Fit.h"
#include "products/JobPlanner.h"
#include "products/ManifestWriter.h"
#include "products/ProductSpec.h"

namespace fj::products {

namespace {

using figures::DataTable;

// "N4000.g0" -> 4000; InputError for a group that does not name N.
std::int64_t n_of_group(const figures::FigureInputs& in, const std::string& group) {
  const auto n = pipeline::finite_size_of_group(group);
  if (!n)
    throw pipeline::InputError(in.manifest_name() + ": group '" + group +
                               "' is not N<number>.g0 or N<number>.phic");
  return *n;
}

std::vector<DataTable> tables(const figures::FigureInputs& in) {
  std::set<std::string> groups;
  for (const auto& i : in.manifest().inputs) groups.insert(i.group);
  std::vector<analysis::SizeSample> samples;
  std::vector<analysis::SizeFit> fits;
  for (const std::string& g : groups) {
    const std::int64_t n = n_of_group(in, g);
    const std::string kind = g.substr(g.find('.') + 1);
    if (kind == "phic") {
      for (const store::Artifact* a : in.group(g, "find_phic")) {
        const pipeline::PhicInput p = pipeline::phic_input(*a);
        samples.push_back({n, p.mu, p.phi_c});
      }
    } else if (kind == "g0") {
      for (const store::Artifact* a : in.group(g, "fit_g0_dz"))
        for (const pipeline::G0MuRow& r : pipeline::g0_output(*a).per_mu)
          fits.push_back({n, r.mu, r.z0, r.z0_error, r.g0, r.g0_error, r.a, r.a_error,
                          r.converged == 1.0});
    } else {
      throw pipeline::InputError(in.manifest_name() + ": group '" + g +
                                 "' is not N<number>.g0 or N<number>.phic");
    }
  }
  // Only the mu that every N has phi_c samples for (the finite-size chains' finite_size.mu):
  // the preset's own fit has more.
  std::map<double, std::set<std::int64_t>> sizes_of_mu;
  std::set<std::int64_t> sizes;
  for (const auto& s : samples) sizes_of_mu[s.mu].insert(s.n), sizes.insert(s.n);
  DataTable t("finite_size",
              {"N", "inv_sqrt_N", "mu", "samples", "phi_c", "phi_c_error", "Z0", "Z0_error", "G0",
               "G0_error", "a", "a_error", "converged"},
              true);
  const auto points = analysis::finite_size_points(samples, fits);
  for (const auto& [mu, ns] : sizes_of_mu) {
    if (ns != sizes) continue;
    t.add_series(figures::mu_title(mu));
    for (const auto& p : points)
      if (p.mu == mu)
        t.add_row({static_cast<double>(p.n), 1.0 / std::sqrt(static_cast<double>(p.n)), p.mu,
                   static_cast<double>(p.samples), p.phi_c, p.phi_c_error, p.z0, p.z0_error, p.g0,
                   p.g0_error, p.a, p.a_error, p.converged ? 1.0 : 0.0});
  }
  return {t};
}

bool made(const params::Params& p) { return !p.integers("finite_size.N").empty(); }

// phi_c, Z0, G0 and a at each other N by the preset's protocol, static phi_c and G_lin (no
// shear), over every sample; the preset's own N is Fig 5's fit.
void plan(JobPlanner& jobs, ManifestWriter& f) {
  const params::Params& p = jobs.params();
  if (!pipeline::static_phi_c(p) || !pipeline::static_g_lin(p))
    throw jobs.error("finite_size.N",
                     "the finite-size chains use the static method; set find_phic.method and "
                     "fit.g_lin_method to static");
  for (std::int64_t n : p.integers("finite_size.N"))
    if (n == jobs.disks())
      throw jobs.error("finite_size.N", "N = " + std::to_string(n) +
                                            " is the preset's generate.N, whose chains the figures "
                                            "have already");
  const std::string own = "N" + std::to_string(jobs.disks());
  f.add(own + ".g0", g0_fit(jobs));
  for (double mu : jobs.mus("finite_size.mu"))
    for (std::size_t s = 0; s < jobs.samples(); ++s) f.add(own + ".phic", jobs.find_phic(mu, s, {}));
  const std::vector<double> g0_mus = g0_fit_mus(jobs);
  for (std::int64_t n : p.integers("finite_size.N")) {
    const Chain v{{}, n, {}};
    std::vector<std::string> phic, lin;
    for (double mu : jobs.mus("finite_size.mu")) {
      if (std::find(g0_mus.begin(), g0_mus.end(), mu) == g0_mus.end())
        throw jobs.error("finite_size.mu", "mu = " + analysis::fmt_g(mu) +
                                               " is not in " + kSweepMu + ", so the preset's own N "
                                               "has no G0 there");
      for (std::size_t s = 0; s < samples_at_other_n(jobs); ++s) {
        phic.push_back(jobs.find_phic(mu, s, v));
        lin.push_back(jobs.linear(mu, s, v));
      }
    }
    const std::string size = "N" + std::to_string(n);
    f.add(size + ".g0", jobs.fit_g0_dz({}, phic, lin, v));
    for (const auto& k : phic) f.add(size + ".phic", k);
  }
}

// The preset keys of the finite-size table (the same protocol at other N).
// clang-format off
std::vector<params::Rule> keys() {
  using namespace params;
  return {
      {"finite_size.N", Kind::kIntegerList, closed(4, 1e7), {}, "[]",
       "other numbers of disks (even) whose phi_c, Z0, G0 and a the report sets beside the "
       "preset's, by the static method ([]: none)",
       true, true},
      {"finite_size.mu", Kind::kRealList, above(0), {}, "[0.01, 0.1, 1.0]",
       "friction values of the finite-size chains (each in compress.mu and " + kSweepMu + ")"},
      {"finite_size.samples", Kind::kInteger, closed(0, 1e6), {}, "0",
       "samples of the finite-size chains (and of the protocol table at report.t_relax_N): the "
       "first this many of generate.seeds (0: every seed), where more seeds at the preset's N "
       "would cost their chains at every other N too"},
  };
}
// clang-format on

}  // namespace

const ProductSpec& finite_size_product() {
  static const ProductSpec spec{
      .name = "finite_size",
      .description = "phi_c, Z0, G0 and a against 1/sqrt(N), per mu",
      .groups = {{"N<n>.g0", "fit_g0_dz", "the fit_g0_dz of the chains at N = <n>"},
                 {"N<n>.phic", "find_phic", "the find_phic of the chains at N = <n>"}},
      .keys = keys(),
      .tables = tables,
      .made = made,
      .plan = plan,
      .report_sections = {{"N<n>.phic", ReportSection::finite_size_phic},
                          {"N<n>.g0", ReportSection::finite_size_g0}},
  };
  return spec;
}

}  // namespace fj::products
