#include "products/ReportReader.h"

#include <cmath>
#include <map>
#include <optional>

#include "pipeline/artifacts/CompressArtifact.h"
#include "pipeline/artifacts/G0Artifact.h"
#include "pipeline/artifacts/GLinTable.h"
#include "pipeline/artifacts/GenerateArtifact.h"
#include "pipeline/artifacts/LinearArtifact.h"
#include "pipeline/artifacts/PhicArtifact.h"
#include "pipeline/artifacts/RelaxationPerStep.h"
#include "pipeline/artifacts/ScalingArtifact.h"
#include "pipeline/artifacts/ShearArtifact.h"
#include "pipeline/cli/InputError.h"
#include "pipeline/paths/InputArtifact.h"
#include "products/ManifestCheck.h"
#include "products/Registry.h"
#include "report/Claims.h"

namespace fj::products {

namespace {

// The input artifacts, each read and verified once, by key.
class Reader {
 public:
  explicit Reader(std::filesystem::path root) : root_(std::move(root)) {}

  const store::Artifact& get(const std::string& key) {
    auto it = cache_.find(key);
    if (it == cache_.end()) it = cache_.emplace(key, pipeline::read_input(root_, key)).first;
    return it->second;
  }
  // N of the generate artifact under a compress artifact, NaN when it is not recorded.
  double particles_under(const std::string& compress) {
    const std::string& generate = pipeline::compress_input(get(compress)).generate;
    if (generate.empty()) return NAN;
    return pipeline::generated_n(get(generate)).value_or(NAN);
  }

 private:
  std::filesystem::path root_;
  std::map<std::string, store::Artifact> cache_;
};

report::Shear shear_row(const store::Artifact& a, bool with_loop) {
  const pipeline::ShearInput in = pipeline::shear_input(a);
  report::Shear s{in.key, in.sample, in.mu, in.phi, in.gamma0, in.omega, in.g, in.g_loss, {}, {},
                  pipeline::shear_cycle_g(a)};
  if (with_loop) {
    pipeline::ShearLoop loop = pipeline::shear_loop(a);
    s.loop_strain = std::move(loop.strain);
    s.loop_stress = std::move(loop.stress_change);
  }
  return s;
}

// The per_mu rows of a fit_g0_dz artifact, as the report reads them.
std::vector<report::G0Row> g0_rows(const pipeline::G0Output& g0) {
  std::vector<report::G0Row> rows;
  for (const pipeline::G0MuRow& r : g0.per_mu)
    rows.push_back({r.mu, r.states, r.samples, r.phi_c, r.z0, r.z0_error, r.g0, r.g0_error, r.a,
                    r.a_error, r.dof, r.converged == 1.0});
  return rows;
}

// The N of a finite-size group (N<n>.phic, N<n>.g0: products/FiniteSize.cpp).
std::int64_t finite_size_n(const std::string& group) {
  const auto n = pipeline::finite_size_of_group(group);
  if (!n) throw pipeline::InputError("group " + group + " is not N<number>.phic or .g0");
  return *n;
}

std::string date_range(std::set<std::string> dates) {
  if (dates.empty()) return "unknown";
  return *dates.begin() == *dates.rbegin() ? *dates.begin() : *dates.begin() + " to " + *dates.rbegin();
}

std::string joined(const std::set<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s.empty() ? "unknown" : s;
}

}  // namespace

ReportRead read_report_input(const std::filesystem::path& root, const pipeline::Manifest& m,
                             const std::string& manifest_file) {
  Reader reader(root);
  report::ReportData d;
  std::set<std::string> dates, commits, n_particles, shear_keys;
  std::map<std::string, double> n_of;  // N by its text in n_particles: no text read back
  auto add_n = [&](double n) {
    n_particles.insert(report::fmt(n));
    n_of.emplace(report::fmt(n), n);
  };
  for (const auto& [name, value] : m.params) {
    const auto feeds = report_param(name);
    if (!feeds) continue;
    switch (*feeds) {
      case ReportParam::linear_regime_phi: d.linear_regime_phi = value; break;
      case ReportParam::jump_mu: d.jump_mu = value; break;
      case ReportParam::omega_mu: d.omega_mu = value; break;
      case ReportParam::omega_gamma0: d.omega_gamma0 = value; break;
    }
  }

  // Every input verified before anything is written: a bad input writes nothing. The manifest
  // holds only what the report declares (src/products/Report.cpp), each group its one stage.
  check_manifest(product("report"), m, manifest_file);
  std::set<std::string> unused_groups;
  for (const auto& in : m.inputs) {
    const store::Artifact& a = reader.get(in.key);
    if (a.provenance.stage != in.stage)
      throw pipeline::InputError("manifest " + manifest_file + ": " + in.key + " in group " + in.group +
                                 " is a " + a.provenance.stage + " artifact, not " + in.stage);
    dates.insert(a.provenance.end_time.substr(0, 10));
    commits.insert(a.provenance.git_commit.substr(0, 12) + (a.provenance.git_dirty ? " (dirty)" : ""));

    // Each group routed by the product that declares it (src/products/); a group no section
    // reads is verified only, but every shear joins the static-vs-dynamic table.
    const std::optional<ReportFeed> feed = report_feed(in.group);
    const std::optional<ReportSection> section =
        feed ? std::optional<ReportSection>(feed->section) : std::nullopt;
    if (in.stage == "shear") {
      const report::Shear s = shear_row(a, section == ReportSection::loop_shears);
      if (shear_keys.insert(in.key).second) d.shears.push_back(s);
      if (section == ReportSection::linear_regime_shears) {
        d.methods.omega = s.omega;
        d.linear_regime.push_back(s);
      } else if (section == ReportSection::loop_shears) {
        d.loops.push_back(s);
      } else if (section == ReportSection::jump_shears) {
        d.jump.push_back(s);
      } else if (section == ReportSection::omega_shears) {
        d.omega.push_back(s);
      }
    }
    if (!section) {
      unused_groups.insert(in.group);
      continue;
    }
    switch (*section) {
      case ReportSection::finite_size_phic: {  // another N: only the finite-size table reads it
        const pipeline::PhicInput p = pipeline::phic_input(a);
        d.finite_size.samples.push_back({finite_size_n(feed->group), p.mu, p.phi_c});
        break;
      }
      case ReportSection::finite_size_g0:
        for (const report::G0Row& r : g0_rows(pipeline::g0_output(a)))
          d.finite_size.fits.push_back({finite_size_n(feed->group), r.mu, r.z0, r.z0_error, r.g0,
                                        r.g0_error, r.a, r.a_error, r.converged, r.samples, r.dof});
        break;
      case ReportSection::jump_phic:
      case ReportSection::omega_phic:
      case ReportSection::mu_phic:
      case ReportSection::protocol_phic: {
        const pipeline::PhicInput p = pipeline::phic_input(a);
        // t_relax_min is a compress parameter; N a generate parameter, one step further up.
        const pipeline::CompressInput compress = pipeline::compress_input(reader.get(p.sample));
        const double t_relax = compress.t_relax_min;
        const double n = reader.particles_under(p.sample);
        const report::Phic row{p.key,     p.sample,    p.mu,   p.phi_c,
                               p.z0,      t_relax,     p.phi_c_error, p.g_th,
                               compress.rule_label(), n,
                               pipeline::relaxation_per_step(compress.index, p.phi_c)};
        if (*section == ReportSection::protocol_phic) {  // maybe another N or protocol
          d.protocol_phic.push_back(row);
          break;
        }
        // How phi_c was found and at which N (the figures' own compressions).
        if (std::isfinite(n)) add_n(n);
        d.methods.phi_c = p.method;
        d.methods.phi_c_gamma0 = p.method_gamma0;
        d.methods.t_relax_min = t_relax;
        d.methods.delta_phi = compress.delta_phi;
        if (*section == ReportSection::jump_phic) d.jump_phic.push_back(row);
        else if (*section == ReportSection::omega_phic) d.omega_phic.push_back(row);
        else d.mu_phic.push_back(row);
        break;
      }
      case ReportSection::statics: {
        const pipeline::LinearInput l = pipeline::linear_input(a);
        for (const auto& st : l.states)
          d.statics.push_back({l.key, l.sample, l.mu, st.phi, st.g, st.g_stuck, st.sliding,
                               static_cast<int>(st.status), st.unjammed_by_rule});
        break;
      }
      case ReportSection::scaling: {
        const pipeline::ScalingOutput f = pipeline::scaling_output(a);
        report::Scaling sc;
        sc.key = f.key;
        sc.b1 = f.b1.value, sc.b1_error = f.b1.error;
        sc.b2 = f.b2.value, sc.b2_error = f.b2.error;
        sc.a0 = f.a0.value, sc.a0_error = f.a0.error;
        sc.c = f.c.value, sc.c_error = f.c.error;
        sc.converged = f.converged;
        sc.used = f.used;
        sc.points = f.points;
        sc.reduced_chi2 = f.reduced_chi2;
        for (const pipeline::ScalingRow& r : f.rows) {
          const auto k = static_cast<std::size_t>(r.sample);
          sc.point_sample.push_back(k < f.samples.size() ? f.samples[k] : std::string());
          sc.point_phi.push_back(r.phi);
          sc.point_dphi.push_back(r.dphi);
          sc.point_gamma0.push_back(r.gamma0);
          sc.point_f.push_back(r.g_over_g_lin);
          sc.point_mu.push_back(r.mu);
          sc.point_reason.push_back(static_cast<double>(static_cast<int>(r.reason)));
          sc.point_g_frictionless.push_back(r.g_frictionless);
        }
        d.scaling = sc;
        // The fit's shears join the static-vs-dynamic table (and the method's median of claim 4).
        for (const std::string& k : a.provenance.input_keys) {
          const store::Artifact& in_shear = reader.get(k);
          if (in_shear.provenance.stage == "shear" && shear_keys.insert(k).second)
            d.shears.push_back(shear_row(in_shear, false));
        }
        break;
      }
      case ReportSection::g0: {
        const pipeline::G0Output g0 = pipeline::g0_output(a);
        report::G0Dz z;
        z.key = g0.key;
        z.per_mu = g0_rows(g0);
        const pipeline::GLinTable t = pipeline::g_lin_table_of(a);
        for (const pipeline::GLinRow& r : t.rows) {
          const auto k = static_cast<std::size_t>(r.sample);
          if (r.used == 1.0 && k < t.samples.size()) z.used.push_back({t.samples[k], r.mu, r.phi});
        }
        z.line = {g0.line.slope, g0.line.slope_error, g0.line.intercept, g0.line.intercept_error,
                  static_cast<double>(g0.line.dof), static_cast<double>(g0.line.n)};
        d.methods.g_lin = g0.g_lin_method;
        d.g0 = z;
        break;
      }
      case ReportSection::linear_regime_shears:
      case ReportSection::loop_shears:
      case ReportSection::jump_shears:
      case ReportSection::omega_shears:
        break;  // read above, with every shear
    }
  }
  // Shears also name N: their compress input's generate input.
  if (n_particles.empty())
    for (const auto* v : {&d.linear_regime, &d.jump, &d.omega, &d.loops})
      for (const auto& s : *v) {
        const double n = reader.particles_under(s.sample);
        if (!std::isfinite(n)) continue;
        add_n(n);
        break;
      }
  if (!n_particles.empty()) d.methods.n = n_of.at(*n_particles.begin());
  report::Header h{m.preset, date_range(dates), joined(n_particles), joined(commits), m.all_keys().size()};
  return {{h, std::move(d)}, std::move(unused_groups)};
}

}  // namespace fj::products
