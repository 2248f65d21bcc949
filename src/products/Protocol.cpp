// protocol: phi_c against the relaxation per compression step below phi_c, one point per
// (mu, relaxation rule, t_relax_min): the preset's own chains beside the report's protocol
// variants (the cold rule at other t_relax_min, the rule of rest at other tolerances, FIRE).
// How long a protocol relaxes where the packing creeps is what moves phi_c (docs/rest.md).
#include <cmath>
#include <map>
#include <set>
#include <tuple>

#include "figures/TableRows.h"
#include "pipeline/artifacts/CompressArtifact.h"
#include "pipeline/artifacts/RelaxationPerStep.h"
#include "pipeline/cli/InputError.h"
#include "products/G0Fit.h"
#include "products/JobPlanner.h"
#include "products/ManifestWriter.h"
#include "products/ProductSpec.h"
#include "products/ProtocolChains.h"
#include "report/Stats.h"

namespace fj::products {

namespace {

using figures::DataTable;
using figures::kNaN;

// The method family a point's symbol shows: 0 the cold rule, 1 the rule of rest by the
// dynamics, 2 the rule of rest by FIRE.
double family_of(const pipeline::CompressInput& c) {
  if (c.relax_rule != "rest") return 0.0;
  return c.relax_method == "fire" ? 2.0 : 1.0;
}

// NaN as a map key (not recorded) orders before every value instead of breaking the order.
double ordered(double v) { return std::isfinite(v) ? v : -1.0; }

struct Sample {
  double mu, family, t_relax_min, force_tol, p_floor, phi_c, z0, relax;
  std::string key, compress;
};

using report::mean;    // the report's sample statistics: the figure's points are its rows
using report::spread;

std::vector<double> finite_only(const std::vector<double>& v) {
  std::vector<double> out;
  for (double x : v)
    if (std::isfinite(x)) out.push_back(x);
  return out;
}

std::vector<DataTable> tables(const figures::FigureInputs& in) {
  std::map<std::string, pipeline::CompressInput> compressions;
  for (const store::Artifact* a : in.group("compress", "compress")) {
    pipeline::CompressInput c = pipeline::compress_input(*a);
    compressions.emplace(c.key, std::move(c));
  }
  std::vector<Sample> samples;
  std::set<std::string> seen;  // a find_phic in both groups is one sample
  for (const char* group : {"phic", "trelax.phic"})
    for (const pipeline::PhicInput& p : figures::phics(in, group, std::string(group) == "phic")) {
      if (!seen.insert(p.key).second) continue;
      const auto c = compressions.find(p.sample);
      if (c == compressions.end())
        throw pipeline::InputError(in.manifest_name() + ": the compression " + p.sample +
                                   " of find_phic " + p.key + " (group '" + group +
                                   "') is not in group 'compress'");
      const pipeline::CompressInput& ci = c->second;
      samples.push_back({p.mu, family_of(ci), ci.t_relax_min,
                         ci.relax_rule == "rest" ? ci.force_tol : kNaN,
                         ci.relax_rule == "rest" ? ci.p_floor : kNaN, p.phi_c, p.z0,
                         pipeline::relaxation_per_step(ci.index, p.phi_c), p.key, ci.key});
    }
  // One point per (mu, family, t_relax_min, force_tol, P_floor): the rule label and t_relax_min.
  using Point = std::tuple<double, double, double, double, double>;
  std::map<double, std::map<Point, std::vector<const Sample*>>> by_mu;
  for (const Sample& s : samples)
    by_mu[s.mu][{s.mu, s.family, ordered(s.t_relax_min), ordered(s.force_tol), ordered(s.p_floor)}]
        .push_back(&s);
  DataTable points("protocol",
                   {"relax_per_step", "relax_per_step_spread", "phi_c", "phi_c_spread", "Z0",
                    "Z0_spread", "samples", "family", "mu", "t_relax_min", "force_tol", "P_floor",
                    "mu_index"},
                   true);
  DataTable rows("samples",
                 {"relax_per_step", "phi_c", "Z0", "family", "mu", "t_relax_min", "force_tol",
                  "P_floor", "mu_index", "key", "compress"},
                 false);
  double mu_index = 0.0;
  for (const auto& [mu, groups] : by_mu) {
    ++mu_index;
    points.add_series(figures::mu_title(mu));
    for (const auto& [point, ss] : groups) {
      std::vector<double> relax, phi_c, z0;
      for (const Sample* s : ss) {
        relax.push_back(s->relax);
        phi_c.push_back(s->phi_c);
        z0.push_back(s->z0);
        rows.add_row({s->relax, s->phi_c, s->z0, s->family, s->mu, s->t_relax_min, s->force_tol,
                      s->p_floor, mu_index, s->key, s->compress});
      }
      // A sample with no saved state below its phi_c has no relaxation per step: left out of
      // the mean, not counted as zero.
      const Sample& first = *ss.front();
      points.add_row({mean(finite_only(relax)), spread(finite_only(relax)), mean(phi_c),
                      spread(phi_c), mean(z0), spread(z0), static_cast<double>(ss.size()),
                      first.family, mu, first.t_relax_min, first.force_tol, first.p_floor,
                      mu_index});
    }
  }
  return {points, rows};
}

// The preset's own chains (S5's, or at report.t_relax_N that N's), then the protocol variants,
// each find_phic with its compression, whose index holds the tau relaxed per step.
void plan(JobPlanner& jobs, ManifestWriter& f) {
  const ProtocolChains pc = protocol_chains(jobs);
  const auto add_chain = [&](const std::string& group, double mu, std::size_t s, const Chain& v) {
    f.add(group, jobs.find_phic(mu, s, v));
    f.add("compress", jobs.compress(mu, s, v));
  };
  if (!pc.disks)
    for (double mu : jobs.mus(kSweepMu))
      for (std::size_t s = 0; s < jobs.samples(); ++s) add_chain("phic", mu, s, {});
  for (std::size_t k = 0; k < pc.chains.size(); ++k)
    for (double mu : pc.mus)
      for (std::size_t s = 0; s < pc.samples; ++s)
        add_chain(pc.disks && k == 0 ? "phic" : "trelax.phic", mu, s, pc.chains[k]);
}

}  // namespace

const ProductSpec& protocol_product() {
  static const ProductSpec spec{
      .name = "protocol",
      .description = "phi_c against the relaxation per compression step below phi_c, per mu and "
                     "relaxation rule",
      .groups = {{"phic", "find_phic",
                  "the preset's own chains: S5's find_phic (every " + kSweepMu + " and sample), "
                  "or at report.t_relax_N that N's finite-size chains"},
                 {"trelax.phic", "find_phic",
                  "the protocol variants, as the report's trelax.phic (report.t_relax_min, "
                  "report.rest_force_tol / rest_P_floor, report.fire_force_tol / fire_P_floor)"},
                 {"compress", "compress",
                  "the compression of every find_phic of both groups: its rule and the tau "
                  "relaxed at each saved state"}},
      .tables = tables,
      .plan = plan,
  };
  return spec;
}

}  // namespace fj::products
