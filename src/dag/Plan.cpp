#include "dag/Plan.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>

#include "analysis/Format.h"
#include "dag/JobCost.h"
#include "pipeline/paths/PlainPath.h"
#include "pipeline/cli/RelaxSettings.h"
#include "pipeline/cli/StageKeys.h"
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

// Builds the jobs on demand, each key once, inputs before their users.
class Builder {
 public:
  explicit Builder(const PlanPaths& paths)
      : paths_(paths), p_(Params::load(paths.params, paths.sets)) {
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

  Plan build();

 private:
  std::string where(const std::string& key) const { return p_.origin(key) + ": " + key; }

  // The params with extra overrides, as the stage will load them.
  const Params& with(const std::vector<std::string>& sets) {
    if (sets.empty()) return p_;
    std::string id;
    for (const auto& s : sets) id += s + "\n";
    auto it = variants_.find(id);
    if (it == variants_.end())
      it = variants_.emplace(id, Params::load(paths_.params, stage_sets(paths_.sets, sets))).first;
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

  // A fit's job (fit_scaling, fit_g0_dz): its shears, phi_c and linear artifacts as --in, --phic
  // and --linear, under the key its stage computes.
  std::string add_fit(const char* stage, const std::vector<std::string>& shears,
                      const std::vector<std::string>& phic, const std::vector<std::string>& linear,
                      const pipeline::RunKey& key) {
    Job j{stage, "", {}, {}, {}, stage, 0.0, ""};
    for (const auto& k : shears) j.args.insert(j.args.end(), {"--in", k});
    for (const auto& k : phic) j.args.insert(j.args.end(), {"--phic", k});
    for (const auto& k : linear) j.args.insert(j.args.end(), {"--linear", k});
    j.inputs = key.inputs;
    return add(j, key);
  }

  void require_mu(double mu, const std::string& key) {
    const auto& mus = p_.reals("compress.mu");
    if (std::none_of(mus.begin(), mus.end(), [&](double m) { return m == mu; }))
      throw ParamError(where(key) + ": mu = " + fmt_g(mu) +
                       " is not compressed; add it to compress.mu (" + p_.origin("compress.mu") +
                       ")");
  }

  void require_saved_phi(double phi, const std::string& key) {
    const auto grid = pipeline::save_grid(p_.real("generate.phi_I"), p_);
    if (std::none_of(grid.begin(), grid.end(), [&](double s) { return std::fabs(s - phi) <= 1e-9; }))
      throw ParamError(where(key) + ": phi = " + fmt_g(phi) +
                       " is not a saved state of the compression (the save grid: every "
                       "compress.save_coarse from generate.phi_I, every compress.delta_phi in "
                       "compress.save_fine, and compress.phi_max)");
  }

  // A rule of the relaxation other than the preset's (docs/rest.md): the cold rule, or the rule
  // of rest at another (force_tol, P_floor), by the dynamics or by FIRE (relax.method = fire).
  struct Rule {
    bool rest = false;
    double force_tol = 0.0, p_floor = 0.0;
    bool fire = false;
    // Beside a preset of relax.method = fire the other rules say relax.method = dynamics, so that
    // each chain relaxes by the method its label names.
    bool dynamics = false;
    // Whether the chain's generate relaxes otherwise than the preset's: FIRE's generate reads
    // the rule, and its key holds the method (pipeline::generate_key).
    bool own_generate() const { return fire || dynamics; }
  };
  // A chain's protocol beside the preset's own: another relaxation time or rule (the report's
  // protocol table) or another N (the finite-size table). Its overrides go into every key of
  // the chain.
  struct Variant {
    std::optional<double> t_relax;
    std::optional<std::int64_t> disks;
    std::optional<Rule> rule;
    std::vector<std::string> sets() const {
      std::vector<std::string> out;
      if (disks) out.push_back("generate.N=" + std::to_string(*disks));
      if (rule) out.push_back(rule->rest ? "relax.rule=rest" : "relax.rule=cold");
      if (rule && rule->rest) {
        out.push_back("relax.force_tol=" + real_text(rule->force_tol));
        out.push_back("relax.P_floor=" + real_text(rule->p_floor));
      }
      if (rule && rule->own_generate())
        out.push_back(rule->fire ? "relax.method=fire" : "relax.method=dynamics");
      if (t_relax) out.push_back("relax.t_relax_min=" + real_text(*t_relax));
      return out;
    }
    std::string label() const {
      const std::string rule_text =
          rule ? " " + pipeline::rule_label(rule->rest, rule->force_tol, rule->p_floor, rule->fire)
               : "";
      return (disks ? " N=" + std::to_string(*disks) : std::string()) + rule_text +
             (t_relax ? " t_relax_min=" + fmt_g(*t_relax) : std::string());
    }
    bool preset() const { return !t_relax && !disks && !rule; }
    // The chain as its generate sees it: its N, and its rule when that changes the generate.
    Variant generation() const {
      return {{}, disks, rule && rule->own_generate() ? rule : std::nullopt};
    }
  };

  std::string generate(std::size_t sample, const Variant& v = {}) {
    const Variant gv = v.generation();  // the preset's relaxation, or FIRE's; another N
    const std::vector<std::string> gen_sets = gv.sets();
    const Params& g = with(gen_sets);
    Job j{"generate", "", {"--seed", std::to_string(seeds_[sample])}, gen_sets, {},
          "generate seed=" + std::to_string(seeds_[sample]) + gv.label(), generate_steps(g), ""};
    return add(j, pipeline::generate_key(g, seeds_[sample]));
  }

  std::string compress(double mu, std::size_t sample, const Variant& v = {}) {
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
  std::string linear(double mu, std::size_t sample, const Variant& v = {}) {
    const std::string c = compress(mu, sample, v);
    const auto sets = v.sets();
    const Params& q = with(sets);
    Job j{"linear", "", {"--in", c}, sets, {c},
          "linear mu=" + fmt_g(mu) + " seed=" + std::to_string(seeds_[sample]) + v.label(), 0.0,
          ""};
    j.solve_seconds = linear_seconds(q, mu);
    return add(j, pipeline::linear_key(q, c));
  }

  std::string find_phic(double mu, std::size_t sample, const Variant& v = {}) {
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

  // A shear's protocol beside the preset's shear.*: another omega (Figs S1, S2) or more cycles
  // (Fig 3's small amplitudes, whose first cycles near phi_c are the start-up). Each override
  // goes into the job's sets, and so into its key and its cost.
  struct ShearProtocol {
    std::optional<double> omega;
    std::optional<std::int64_t> cycles;
    std::vector<std::string> sets() const {
      std::vector<std::string> out;
      if (omega) out.push_back("shear.omega=" + real_text(*omega));
      if (cycles) out.push_back("shear.cycles=" + std::to_string(*cycles));
      return out;
    }
    std::string label() const {
      return (omega ? " omega=" + fmt_g(*omega) : "") +
             (cycles ? " cycles=" + std::to_string(*cycles) : "");
    }
  };

  std::string shear_at_phi(double mu, std::size_t sample, double phi, double gamma0,
                           const ShearProtocol& protocol = {}) {
    const std::string c = compress(mu, sample);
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
                            const ShearProtocol& protocol = {}) {
    const std::string c = compress(mu, sample);
    const std::string f = find_phic(mu, sample);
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

  // figures.fig3.cycles: [] or one count per figures.fig3.gamma0. A count equal to shear.cycles
  // is no override, so that shear keeps the key it shares with Figs 4 and S4.
  std::vector<ShearProtocol> fig3_protocols() const {
    const auto& g0s = p_.reals("figures.fig3.gamma0");
    const auto cycles = p_.integers("figures.fig3.cycles");
    if (!cycles.empty() && cycles.size() != g0s.size())
      throw ParamError(where("figures.fig3.cycles") + ": " + std::to_string(cycles.size()) +
                       " counts for " + std::to_string(g0s.size()) +
                       " amplitudes; give one per figures.fig3.gamma0, in its order, or [] "
                       "(shear.cycles for every one)");
    std::vector<ShearProtocol> out(g0s.size());
    for (std::size_t i = 0; i < cycles.size(); ++i)
      if (cycles[i] != p_.integer("shear.cycles")) out[i].cycles = cycles[i];
    return out;
  }

  // A product of the registry (src/products/): its manifest is filled only through its
  // declaration, so it holds no group or param the product does not declare. The writer points
  // into plan_.products, a deque: adding the next product does not move it.
  products::ManifestWriter product(const std::string& name) {
    const products::ProductSpec& spec = products::product(name);
    Product pr;
    pr.name = name;
    pr.manifest.preset = plan_.preset;
    if (spec.figure()) {
      pr.output = plan_.paths.figures / (name + ".png");
      pr.script = plan_.paths.scripts / (name + ".gp");
    } else {
      pr.output = plan_.paths.root / plan_.preset / (name + ".md");
    }
    plan_.products.push_back(std::move(pr));
    return products::ManifestWriter(spec, plan_.products.back().manifest);
  }

  const PlanPaths& paths_;
  Params p_;
  Plan plan_;
  std::map<std::string, Params> variants_;
  std::vector<std::int64_t> seeds_;
  std::set<std::pair<double, std::size_t>> compressed_;  // (mu, sample) of the preset's protocol
};

Plan Builder::build() {
  const std::size_t all = seeds_.size();
  auto mus = [&](const std::string& key) {
    const auto& v = p_.reals(key);
    for (double mu : v) require_mu(mu, key);
    return v;
  };
  auto phis = [&](const std::string& key) {
    const auto& v = p_.reals(key);
    for (double phi : v) require_saved_phi(phi, key);
    return v;
  };

  {  // Fig 1: G vs gamma0 at one phi.
    const double phi = p_.real("figures.fig1.phi");
    require_saved_phi(phi, "figures.fig1.phi");
    auto f = product("fig1");
    f.param("phi", phi);
    for (double mu : mus("figures.fig1.mu"))
      for (double g0 : p_.reals("figures.fig1.gamma0")) f.add("shear", shear_at_phi(mu, 0, phi, g0));
  }
  {  // Fig 2: stress-strain loops at one gamma0.
    const double phi = p_.real("figures.fig2.phi"), g0 = p_.real("figures.fig2.gamma0");
    require_saved_phi(phi, "figures.fig2.phi");
    auto f = product("fig2");
    f.param("phi", phi);
    f.param("gamma0", g0);
    for (double mu : mus("figures.fig2.mu")) f.add("shear", shear_at_phi(mu, 0, phi, g0));
  }
  {  // Fig 3: G vs phi at one mu.
    const double mu = p_.real("figures.fig3.mu");
    require_mu(mu, "figures.fig3.mu");
    auto f = product("fig3");
    f.param("mu", mu);
    const auto& g0s = p_.reals("figures.fig3.gamma0");
    const auto protocols = fig3_protocols();
    for (std::size_t i = 0; i < g0s.size(); ++i) {
      for (double phi : phis("figures.fig3.phi"))
        f.add("shear", shear_at_phi(mu, 0, phi, g0s[i], protocols[i]));
      for (double dphi : p_.reals("figures.fig3.dphi"))
        f.add("shear", shear_at_dphi(mu, 0, dphi, g0s[i], protocols[i]));
    }
    f.add("phic", find_phic(mu, 0));
  }
  // Fig 4: the scaling fit over every sample (G_lin static: the samples' linear artifacts too).
  const bool static_g_lin = pipeline::static_g_lin(p_);
  std::vector<std::string> scaling_shears, scaling_phic, scaling_linear;
  for (double mu : mus("figures.fig4.mu"))
    for (std::size_t s = 0; s < all; ++s) {
      scaling_phic.push_back(find_phic(mu, s));
      if (static_g_lin) scaling_linear.push_back(linear(mu, s));
      for (double dphi : p_.reals("figures.fig4.dphi"))
        for (double g0 : p_.reals("figures.fig4.gamma0"))
          scaling_shears.push_back(shear_at_dphi(mu, s, dphi, g0));
    }
  product("fig4").add("scaling",
                      add_fit("fit_scaling", scaling_shears, scaling_phic, scaling_linear,
                              pipeline::fit_scaling_key(p_, scaling_shears, scaling_phic, scaling_linear)));
  // Figs 5, S6, S8: G_lin = G0 + A dphi^a per mu, then G0 vs Z0 - 3.
  std::vector<double> g0_mus = mus("figures.fig5.mu");
  for (double mu : mus("figures.S8.mu"))
    if (std::find(g0_mus.begin(), g0_mus.end(), mu) == g0_mus.end()) g0_mus.push_back(mu);
  // With the static G_lin the states at phi_c + dphi need no shear at all.
  std::vector<std::string> g0_shears, g0_phic, g0_linear;
  for (double mu : g0_mus)
    for (std::size_t s = 0; s < all; ++s) {
      g0_phic.push_back(find_phic(mu, s));
      if (static_g_lin) {
        g0_linear.push_back(linear(mu, s));
        continue;
      }
      for (double dphi : p_.reals("figures.fig5.dphi"))
        for (double g0 : p_.reals("figures.fig5.gamma0"))
          g0_shears.push_back(shear_at_dphi(mu, s, dphi, g0));
    }
  const std::string g0_fit = add_fit("fit_g0_dz", g0_shears, g0_phic, g0_linear,
                                     pipeline::fit_g0_dz_key(p_, g0_shears, g0_phic, g0_linear));
  product("fig5").add("g0", g0_fit);
  for (const char* name : {"S1", "S2"}) {  // G and G'' vs omega
    const double mu = p_.real("figures.S1.mu"), g0 = p_.real("figures.S1.gamma0");
    require_mu(mu, "figures.S1.mu");
    auto f = product(name);
    f.param("mu", mu);
    f.param("gamma0", g0);
    for (double dphi : p_.reals("figures.S1.dphi"))
      for (double omega : p_.reals("figures.S1.omega"))
        f.add("shear", shear_at_dphi(mu, 0, dphi, g0, {omega, {}}));
    f.add("phic", find_phic(mu, 0));
    f.add("linear", linear(mu, 0));  // G_static: the omega -> 0 line
  }
  {  // S3: loops at small mu, and one frictionless loop (none when its gamma0 is 0).
    const double mu = p_.real("figures.S3.mu"), phi = p_.real("figures.S3.phi");
    const double frictionless_g0 = p_.real("figures.S3.frictionless_gamma0");
    require_mu(mu, "figures.S3.mu");
    if (frictionless_g0 > 0.0) require_mu(0.0, "figures.S3.frictionless_gamma0");
    require_saved_phi(phi, "figures.S3.phi");
    auto f = product("S3");
    f.param("mu", mu);
    f.param("phi", phi);
    for (double g0 : p_.reals("figures.S3.gamma0")) f.add("shear", shear_at_phi(mu, 0, phi, g0));
    if (frictionless_g0 > 0.0) f.add("frictionless", shear_at_phi(0.0, 0, phi, frictionless_g0));
  }
  {  // S4: G vs phi for two samples (the one there is, in a preset of one seed).
    const double mu = p_.real("figures.S4.mu"), g0 = p_.real("figures.S4.gamma0");
    require_mu(mu, "figures.S4.mu");
    auto f = product("S4");
    f.param("mu", mu);
    f.param("gamma0", g0);
    for (std::size_t s = 0; s < std::min<std::size_t>(2, all); ++s) {
      for (double phi : phis("figures.S4.phi")) f.add("shear", shear_at_phi(mu, s, phi, g0));
      for (double dphi : p_.reals("figures.S4.dphi")) f.add("shear", shear_at_dphi(mu, s, dphi, g0));
      f.add("phic", find_phic(mu, s));
      f.add("linear", linear(mu, s));  // G_static of every saved state
    }
  }
  for (const char* name : {"S5", "S7"}) {  // phi_c and Z0 vs mu
    auto f = product(name);
    for (double mu : mus("figures.fig5.mu"))
      for (std::size_t s = 0; s < all; ++s) f.add("phic", find_phic(mu, s));
  }
  product("S6").add("g0", g0_fit);
  {
    auto f = product("S8");
    for (double mu : p_.reals("figures.S8.mu")) f.param("mu", mu);
    f.add("g0", g0_fit);
  }
  // The report: every figure's inputs, and the phi_c of other relaxation times.
  pipeline::Manifest report_manifest;
  products::ManifestWriter report(products::product("report"), report_manifest);
  for (const Product& f : plan_.products) {
    for (const auto& [name, value] : f.manifest.params) report.param(f.name + "." + name, value);
    for (const auto& in : f.manifest.inputs) report.add(f.name + "." + in.group, in.key);
  }
  std::vector<double> trelax_mus = mus("report.t_relax_mu");
  for (double mu : trelax_mus)
    if (const auto& fig5 = mus("figures.fig5.mu"); std::find(fig5.begin(), fig5.end(), mu) == fig5.end())
      throw ParamError(where("report.t_relax_mu") + ": mu = " + fmt_g(mu) +
                       " is not in figures.fig5.mu, whose phi_c(mu) the protocol table compares");
  if (trelax_mus.empty()) trelax_mus = mus("figures.fig5.mu");
  // The cold rule's t_relax_min (the old protocol, beside a preset of the rule of rest), and
  // the rule of rest at other tolerances.
  const bool rest_preset = p_.text("relax.rule") == "rest";
  // At another N (report.t_relax_N), one of the finite-size chains is the preset's own row.
  std::optional<std::int64_t> protocol_disks;
  if (const std::int64_t n = p_.integer("report.t_relax_N");
      n != 0 && n != static_cast<std::int64_t>(plan_.disks)) {
    const auto sizes = p_.integers("finite_size.N");
    if (std::find(sizes.begin(), sizes.end(), n) == sizes.end())
      throw ParamError(where("report.t_relax_N") + ": N = " + std::to_string(n) +
                       " is not in finite_size.N, whose chain would be the preset's own row");
    protocol_disks = n;
  }
  // The chains at another N run the first finite_size.samples seeds (0: all of them).
  const std::int64_t other_n_samples = p_.integer("finite_size.samples");
  const std::size_t other_n_all =
      other_n_samples == 0 ? all : std::min<std::size_t>(all, static_cast<std::size_t>(other_n_samples));
  const std::size_t protocol_all = protocol_disks ? other_n_all : all;
  // Beside a FIRE preset the other rules relax by the dynamics, and say so.
  const bool fire_preset = pipeline::fire_method(p_);
  std::vector<Variant> protocols;
  if (protocol_disks) protocols.push_back({{}, protocol_disks, {}});
  for (double t : p_.reals("report.t_relax_min")) {
    std::optional<Rule> cold;
    if (rest_preset) cold = Rule{false, 0.0, 0.0, false, fire_preset};
    protocols.push_back({t, protocol_disks, cold});
  }
  // Paired lists: the rule of rest at other (force_tol, P_floor), by the dynamics and by FIRE.
  const auto pairs = [&](const std::string& tol_key, const std::string& floor_key) {
    const std::vector<double> tols = p_.reals(tol_key), floors = p_.reals(floor_key);
    if (tols.size() != floors.size())
      throw ParamError(where(floor_key) + " must have one value per " + tol_key + " (" +
                       std::to_string(tols.size()) + "), not " + std::to_string(floors.size()));
    std::vector<std::pair<double, double>> out;
    for (std::size_t k = 0; k < tols.size(); ++k) out.emplace_back(tols[k], floors[k]);
    return out;
  };
  for (const auto& [tol, p_floor] : pairs("report.rest_force_tol", "report.rest_P_floor"))
    protocols.push_back({{}, protocol_disks, Rule{true, tol, p_floor, false, fire_preset}});
  for (const auto& [tol, p_floor] : pairs("report.fire_force_tol", "report.fire_P_floor"))
    protocols.push_back({{}, protocol_disks, Rule{true, tol, p_floor, true, false}});
  for (const Variant& v : protocols)
    for (double mu : trelax_mus)
      for (std::size_t s = 0; s < protocol_all; ++s) report.add("trelax.phic", find_phic(mu, s, v));
  {  // The protocol figure: phi_c against the relaxation per step, at one N. The preset's own
    // chains are S5's (every figures.fig5.mu), or at report.t_relax_N that N's finite-size
    // chains (the first variant); the variants are the report's trelax.phic. Each find_phic
    // with its compression, whose index holds the tau relaxed per step.
    auto f = product("protocol");
    const auto add_chain = [&](const std::string& group, double mu, std::size_t s,
                               const Variant& v) {
      f.add(group, find_phic(mu, s, v));
      f.add("compress", compress(mu, s, v));
    };
    if (!protocol_disks)
      for (double mu : mus("figures.fig5.mu"))
        for (std::size_t s = 0; s < all; ++s) add_chain("phic", mu, s, {});
    for (std::size_t k = 0; k < protocols.size(); ++k)
      for (double mu : trelax_mus)
        for (std::size_t s = 0; s < protocol_all; ++s)
          add_chain(protocol_disks && k == 0 ? "phic" : "trelax.phic", mu, s, protocols[k]);
    for (const auto& in : plan_.products.back().manifest.inputs)
      report.add("protocol." + in.group, in.key);
  }
  // The finite-size table and figure: phi_c, Z0, G0 and a at other N, the preset's protocol,
  // static phi_c and G_lin (no shear), every sample; the preset's own fit is the largest N.
  if (!p_.integers("finite_size.N").empty()) {
    if (!pipeline::static_phi_c(p_) || !static_g_lin)
      throw ParamError(where("finite_size.N") +
                       ": the finite-size chains use the static method; set find_phic.method "
                       "and fit.g_lin_method to static");
    for (std::int64_t n : p_.integers("finite_size.N"))
      if (n == static_cast<std::int64_t>(plan_.disks))
        throw ParamError(where("finite_size.N") + ": N = " + std::to_string(n) +
                         " is the preset's generate.N, whose chains the figures have already");
    auto f = product("finite_size");
    const std::string own = "N" + std::to_string(plan_.disks);
    f.add(own + ".g0", g0_fit);
    for (double mu : mus("finite_size.mu"))
      for (std::size_t s = 0; s < all; ++s) f.add(own + ".phic", find_phic(mu, s));
    for (std::int64_t n : p_.integers("finite_size.N")) {
      const Variant v{{}, n, {}};
      std::vector<std::string> phic, lin;
      for (double mu : mus("finite_size.mu")) {
        if (std::find(g0_mus.begin(), g0_mus.end(), mu) == g0_mus.end())
          throw ParamError(where("finite_size.mu") + ": mu = " + fmt_g(mu) +
                           " is not in figures.fig5.mu, so the preset's own N has no G0 there");
        for (std::size_t s = 0; s < other_n_all; ++s) {
          phic.push_back(find_phic(mu, s, v));
          lin.push_back(linear(mu, s, v));
        }
      }
      const auto sets = v.sets();
      Job j{"fit_g0_dz", "", {}, sets, {}, "fit_g0_dz" + v.label(), 0.0, ""};
      for (const auto& k : phic) j.args.insert(j.args.end(), {"--phic", k});
      for (const auto& k : lin) j.args.insert(j.args.end(), {"--linear", k});
      const auto key = pipeline::fit_g0_dz_key(with(sets), {}, phic, lin);
      j.inputs = key.inputs;
      const std::string size = "N" + std::to_string(n);
      f.add(size + ".g0", add(j, key));
      for (const auto& k : phic) f.add(size + ".phic", k);
    }
    for (const auto& in : plan_.products.back().manifest.inputs)
      report.add("finite_size." + in.group, in.key);
  }
  // The static response of every compression the figures use: the report sets G_static beside
  // the dynamic G of each sheared state (SPEC §7).
  const auto compressions = compressed_;
  for (const auto& [mu, s] : compressions) report.add("static.linear", linear(mu, s));
  report_manifest.preset = plan_.preset;
  product("report");
  plan_.products.back().manifest = report_manifest;
  return std::move(plan_);
}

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
