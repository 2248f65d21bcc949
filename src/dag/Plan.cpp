#include "dag/Plan.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "analysis/Format.h"
#include "dag/JobCost.h"
#include "pipeline/cli/CompressSettings.h"
#include "pipeline/paths/PlainPath.h"
#include "pipeline/cli/StageKeys.h"
#include "products/JobPlanner.h"
#include "products/ManifestWriter.h"
#include "products/Registry.h"
#include "store/CanonicalParams.h"
#include "store/StorePaths.h"

namespace fj::dag {

namespace fs = std::filesystem;
using params::ParamError;
using params::Params;
using params::real_text;

namespace {

using fj::analysis::fmt_g;

// Builds the jobs on demand, each key once, inputs before their users; each product of the
// registry asks for the jobs of its groups (ProductSpec::plan, src/products/).
class Builder final : public products::JobPlanner {
 public:
  using Chain = products::Chain;
  using ShearProtocol = products::ShearProtocol;

  explicit Builder(const PlanPaths& paths)
      : paths_(paths), p_(Params::load(paths.params, paths.sets, products::pipeline_schema())) {
    plan_.paths = paths;
    plan_.preset = p_.text("preset");
    plan_.disks = static_cast<std::size_t>(p_.integer("generate.N"));
    if (plan_.paths.figures.empty()) plan_.paths.figures = fs::path("figures") / plan_.preset;
    require_plain_path(plan_.paths.params, "the params file");
    require_plain_path(plan_.paths.root, "the results folder");
    require_plain_path(plan_.paths.figures, "the figures folder");
    require_plain_path(plan_.paths.scripts, "the scripts folder");
    seeds_ = p_.integers("generate.seeds");
    if (seeds_.empty()) throw ParamError(where("generate.seeds") + ": needs at least one seed");
  }

  // Every product in the registry's order, each manifest filled through its declaration, so it
  // holds no group or param the product does not declare.
  Plan build() {
    for (const products::ProductSpec* spec : products::all_products()) {
      if (spec->made && !spec->made(p_)) continue;
      Product pr;
      pr.name = spec->name;
      pr.manifest.preset = plan_.preset;
      if (spec->figure()) {
        pr.output = plan_.paths.figures / (spec->name + ".png");
        pr.script = plan_.paths.scripts / (spec->name + ".gp");
      } else {
        pr.output = plan_.paths.root / plan_.preset / (spec->name + ".md");
      }
      plan_.products.push_back(std::move(pr));
      products::ManifestWriter writer(*spec, plan_.products.back().manifest);
      if (spec->plan) spec->plan(*this, writer);
    }
    return std::move(plan_);
  }

  const Params& params() const override { return p_; }
  std::size_t samples() const override { return seeds_.size(); }
  std::int64_t disks() const override { return static_cast<std::int64_t>(plan_.disks); }
  ParamError error(const std::string& key, const std::string& what) const override {
    return ParamError(where(key) + ": " + what);
  }

  std::vector<double> mus(const std::string& key) override {
    const auto& v = p_.reals(key);
    for (double mu : v) require_mu(mu, key);
    return v;
  }
  void require_mu(double mu, const std::string& key) override {
    const auto& mus = p_.reals("compress.mu");
    if (std::none_of(mus.begin(), mus.end(), [&](double m) { return m == mu; }))
      throw ParamError(where(key) + ": mu = " + fmt_g(mu) +
                       " is not compressed; add it to compress.mu (" + p_.origin("compress.mu") +
                       ")");
  }
  std::vector<double> phis(const std::string& key) override {
    const auto& v = p_.reals(key);
    for (double phi : v) require_saved_phi(phi, key);
    return v;
  }
  void require_saved_phi(double phi, const std::string& key) override {
    const auto grid = pipeline::save_grid(p_.real("generate.phi_I"), p_);
    if (std::none_of(grid.begin(), grid.end(), [&](double s) { return std::fabs(s - phi) <= 1e-9; }))
      throw ParamError(where(key) + ": phi = " + fmt_g(phi) +
                       " is not a saved state of the compression (the save grid: every "
                       "compress.save_coarse from generate.phi_I, every compress.delta_phi in "
                       "compress.save_fine, and compress.phi_max)");
  }

  std::string compress(double mu, std::size_t sample, const Chain& v) override {
    if (v.preset()) compressed_.insert({mu, sample});
    const std::string gen = generate(sample, v);
    const auto sets = v.sets();
    const Params& q = with(sets);
    Job j{"compress", "", {"--in", gen, "--mu", real_text(mu)}, sets, {gen},
          "compress mu=" + fmt_g(mu) + " seed=" + std::to_string(seeds_[sample]) + v.label(),
          compress_steps(q, mu), ""};
    j.step_rate = compress_step_rate(q);
    return add(j, pipeline::compress_key(q, mu, gen));
  }

  // The static response of every saved state of a compression (SPEC §7).
  std::string linear(double mu, std::size_t sample, const Chain& v) override {
    const std::string c = compress(mu, sample, v);
    const auto sets = v.sets();
    const Params& q = with(sets);
    Job j{"linear", "", {"--in", c}, sets, {c},
          "linear mu=" + fmt_g(mu) + " seed=" + std::to_string(seeds_[sample]) + v.label(), 0.0,
          ""};
    j.solve_seconds = linear_seconds(q, mu);
    return add(j, pipeline::linear_key(q, c));
  }

  std::string find_phic(double mu, std::size_t sample, const Chain& v) override {
    const std::string c = compress(mu, sample, v);
    const auto sets = v.sets();
    const Params& q = with(sets);
    const std::string label =
        "find_phic mu=" + fmt_g(mu) + " seed=" + std::to_string(seeds_[sample]) + v.label();
    if (pipeline::static_phi_c(q)) {  // from the linear artifact: no shear to run
      const std::string l = linear(mu, sample, v);
      Job j{"find_phic", "", {"--in", c, "--linear", l}, sets, {c, l}, label, 0.0, ""};
      return add(j, pipeline::find_phic_key(q, c, l, q.text("relax.rule")));
    }
    Job j{"find_phic", "", {"--in", c}, sets, {c}, label, find_phic_steps(q), ""};
    return add(j, pipeline::find_phic_key(q, c, "", q.text("relax.rule")));
  }

  std::string shear_at_phi(double mu, std::size_t sample, double phi, double gamma0,
                           const ShearProtocol& protocol) override {
    const std::string c = compress(mu, sample, {});
    const auto sets = protocol.sets();
    const Params& q = with(sets);
    Job j{"shear", "", {"--in", c, "--phi", real_text(phi), "--gamma0", real_text(gamma0)}, sets,
          {c},
          "shear mu=" + fmt_g(mu) + " seed=" + std::to_string(seeds_[sample]) +
              " phi=" + fmt_g(phi) + " gamma0=" + fmt_g(gamma0) + protocol.label(),
          shear_steps(q), ""};
    return add(j, pipeline::shear_key_at_phi(q, c, phi, gamma0));
  }

  std::string shear_at_dphi(double mu, std::size_t sample, double dphi, double gamma0,
                            const ShearProtocol& protocol) override {
    const std::string c = compress(mu, sample, {});
    const std::string f = find_phic(mu, sample, {});
    const auto sets = protocol.sets();
    const Params& q = with(sets);
    Job j{"shear", "",
          {"--in", c, "--phic", f, "--dphi", real_text(dphi), "--gamma0", real_text(gamma0)}, sets,
          {c, f},
          "shear mu=" + fmt_g(mu) + " seed=" + std::to_string(seeds_[sample]) +
              " phi_c+" + fmt_g(dphi) + " gamma0=" + fmt_g(gamma0) + protocol.label(),
          shear_steps(q), ""};
    return add(j, pipeline::shear_key_at_dphi(q, c, f, dphi, gamma0));
  }

  std::string fit_scaling(const std::vector<std::string>& shears, const std::vector<std::string>& phic,
                          const std::vector<std::string>& linear) override {
    return add_fit("fit_scaling", shears, phic, linear, {},
                   pipeline::fit_scaling_key(p_, shears, phic, linear));
  }
  std::string fit_g0_dz(const std::vector<std::string>& shears, const std::vector<std::string>& phic,
                        const std::vector<std::string>& linear, const Chain& v) override {
    return add_fit("fit_g0_dz", shears, phic, linear, v,
                   pipeline::fit_g0_dz_key(with(v.sets()), shears, phic, linear));
  }

  std::vector<std::pair<double, std::size_t>> preset_compressions() const override {
    return {compressed_.begin(), compressed_.end()};
  }
  std::vector<const pipeline::Manifest*> planned() const override {
    std::vector<const pipeline::Manifest*> out;
    for (std::size_t k = 0; k + 1 < plan_.products.size(); ++k) out.push_back(&plan_.products[k].manifest);
    return out;
  }

 private:
  std::string where(const std::string& key) const { return p_.origin(key) + ": " + key; }

  // The params with extra overrides, as the stage will load them.
  const Params& with(const std::vector<std::string>& sets) {
    if (sets.empty()) return p_;
    std::string id;
    for (const auto& s : sets) id += s + "\n";
    auto it = variants_.find(id);
    if (it == variants_.end()) {
      Params q = Params::load(paths_.params, stage_sets(paths_.sets, sets), products::pipeline_schema());
      it = variants_.emplace(id, std::move(q)).first;
    }
    return it->second;
  }

  std::string add(Job job, const pipeline::RunKey& key) {
    const std::string k = key.key();
    job.key = k;
    job.params_yaml = store::params_yaml(key.params);
    if (plan_.job_of_key.count(k) == 0) {
      plan_.job_of_key[k] = plan_.jobs.size();
      plan_.jobs.push_back(std::move(job));
    }
    return k;
  }

  // A fit's job: its shears, phi_c and linear artifacts as --in, --phic and --linear, under the
  // key its stage computes.
  std::string add_fit(const char* stage, const std::vector<std::string>& shears,
                      const std::vector<std::string>& phic, const std::vector<std::string>& linear,
                      const Chain& v, const pipeline::RunKey& key) {
    Job j{stage, "", {}, v.sets(), {}, stage + v.label(), 0.0, ""};
    for (const auto& k : shears) j.args.insert(j.args.end(), {"--in", k});
    for (const auto& k : phic) j.args.insert(j.args.end(), {"--phic", k});
    for (const auto& k : linear) j.args.insert(j.args.end(), {"--linear", k});
    j.inputs = key.inputs;
    return add(j, key);
  }

  std::string generate(std::size_t sample, const Chain& v) {
    const Chain gv = v.generation();  // the preset's relaxation, or FIRE's; another N
    const std::vector<std::string> gen_sets = gv.sets();
    const Params& g = with(gen_sets);
    Job j{"generate", "", {"--seed", std::to_string(seeds_[sample])}, gen_sets, {},
          "generate seed=" + std::to_string(seeds_[sample]) + gv.label(), generate_steps(g), ""};
    return add(j, pipeline::generate_key(g, seeds_[sample]));
  }

  const PlanPaths& paths_;
  Params p_;
  Plan plan_;
  std::map<std::string, Params> variants_;
  std::vector<std::int64_t> seeds_;
  std::set<std::pair<double, std::size_t>> compressed_;  // (mu, sample) of the preset's protocol
};

}  // namespace

void require_plain_path(const fs::path& path, const std::string& what) {
  if (!pipeline::is_plain_canonical_path(path))
    throw ParamError(what + " '" + path.string() +
                     "' must be a plain path: only [A-Za-z0-9_./-] and no '..', because it is "
                     "written into make rules");
}

fs::path Plan::artifact(const Job& j) const { return store::artifact_path(paths.root, j.stage, j.key); }
fs::path Plan::manifest_file(const Product& p) const {
  return paths.root / preset / "manifests" / (p.name + ".txt");
}
fs::path Plan::dag_file() const { return paths.root / preset / "dag.mk"; }

std::vector<std::string> stage_sets(const std::vector<std::string>& plan_sets,
                                    const std::vector<std::string>& job_sets) {
  const auto key_of = [](const std::string& s) { return s.substr(0, s.find('=')); };
  std::set<std::string> job_keys;
  for (const auto& s : job_sets) job_keys.insert(key_of(s));
  std::vector<std::string> out;
  for (const auto& s : plan_sets)
    if (!job_keys.count(key_of(s))) out.push_back(s);
  out.insert(out.end(), job_sets.begin(), job_sets.end());
  return out;
}

Plan make_plan(const PlanPaths& paths) { return Builder(paths).build(); }

}  // namespace fj::dag
