// The keys of the stages' params (SPEC §1-§4), with their ranges and meaning. The keys a
// product owns (figures.<name>.*, finite_size.*, report.*) are declared in its own file
// (src/products/) and joined to these by products::pipeline_schema().

#include "params/Ranges.h"
#include "params/Schema.h"

namespace fj::params {

std::vector<Rule> stage_rules() {
  return {
      {"preset", Kind::kName, {}, {}, std::nullopt, "name of the preset (smoke, quick, paper)"},
      // Model (SPEC §1-§2). The paper's values are the defaults.
      {"model.kn", Kind::kReal, above(0), {}, "1.0", "normal spring k_n (unit of force/length)"},
      {"model.kt", Kind::kReal, above(0), {}, "1.0", "tangential spring k_t"},
      {"model.eta_n", Kind::kReal, at_least(0), {}, "1.0", "normal dashpot eta_n"},
      {"model.eta_t", Kind::kReal, at_least(0), {}, "1.0", "tangential dashpot eta_t"},
      {"model.tangential_rule", Kind::kChoice, {}, {"frozen", "rescale"}, "frozen",
       "slip rule: frozen (the paper: delta kept while slipping) or rescale (LAMMPS)"},
      // Integration (SPEC §3).
      {"integrator.dt", Kind::kReal, left_open(0, 0.1), {}, "0.05",
       "time step in tau; must stay well below the contact time (~1.6 tau for two small "
       "disks)"},
      {"integrator.skin", Kind::kReal, left_open(0, 1.0), {}, "0.3",
       "neighbour-list skin in d0"},
      // Relaxation (SPEC §4).
      {"relax.T_th", Kind::kReal, above(0), {}, "1.0e-8",
       "relaxed when T = sum p^2/(2 m N) < T_th (k_n d0^2)"},
      {"relax.t_relax_min", Kind::kReal, at_least(0), {}, std::nullopt,
       "relax at least this long (tau) after each compression step; the protocol depends on "
       "it (SPEC §4)"},
      {"relax.rule", Kind::kChoice, {}, {"cold", "rest"}, "cold",
       "when a compression step is relaxed: cold (t_relax_min, then T < T_th) or rest (also a "
       "network in force balance or unjammed, docs/rest.md)"},
      {"relax.method", Kind::kChoice, {}, {"dynamics", "fire"}, "dynamics",
       "what moves the disks while they relax: dynamics (the damped dynamics of the law) or "
       "fire (FIRE on the springs and Coulomb limits, no dashpots; needs relax.rule = rest; "
       "docs/rest.md)"},
      {"relax.fire_dt_max", Kind::kReal, left_open(0, 1), {}, "0.25",
       "method fire: the largest FIRE step (tau)"},
      {"relax.force_tol", Kind::kReal, left_open(0, 1), {}, "1.0e-3",
       "rule rest: largest static net force (or torque / radius) on a network disk, in units "
       "of the mean contact force"},
      {"relax.P_floor", Kind::kReal, open(0, 1e-2), {}, "1.0e-8",
       "rule rest: a state with static pressure below this (k_n / d0) is unjammed"},
      {"relax.t_check", Kind::kReal, left_open(0, 1000), {}, "1.0",
       "rule rest: tau between two force tests once T < T_th"},
      {"relax.t_verify", Kind::kReal, closed(0, 1e6), {}, "100.0",
       "rule rest: verification window (tau) at each saved state; 0: none"},
      {"relax.verify_rtol", Kind::kReal, open(0, 1), {}, "1.0e-3",
       "rule rest: a saved state's static pressure may change by this fraction over the window"},
      {"relax.max_steps", Kind::kInteger, closed(1, 1e12), {}, "100000000",
       "step cap of one relaxation; reaching it is an error naming the T reached"},
      // generate (SPEC §4).
      {"generate.N", Kind::kInteger, closed(4, 1e7), {}, std::nullopt,
       "number of disks, half large (d0) and half small (d0/1.4)", true},
      {"generate.phi_I", Kind::kReal, packing_fraction(), {}, "0.75",
       "packing fraction of the random placement"},
      {"generate.seeds", Kind::kIntegerList, closed(0, 1e18), {}, std::nullopt,
       "placement seeds, one sample each"},
      // compress (SPEC §4).
      {"compress.mu", Kind::kRealList, at_least(0), {}, std::nullopt,
       "friction coefficients; each has its own packings"},
      {"compress.delta_phi", Kind::kReal, left_open(0, 0.01), {}, "1.0e-4",
       "compression increment Delta phi"},
      {"compress.phi_max", Kind::kReal, packing_fraction(), {}, std::nullopt,
       "last packing fraction of the compression"},
      {"compress.save_coarse", Kind::kReal, left_open(0, 0.1), {}, "0.01",
       "save the relaxed state every this much in phi (rounded to whole Delta phi steps)"},
      {"compress.save_fine", Kind::kRealList, packing_fraction(), {}, "[0.83, 0.85]",
       "[lo, hi]: save every relaxed state with lo <= phi <= hi (around phi_c)"},
      {"compress.coarse_delta_phi", Kind::kReal, closed(0, 0.01), {}, "0",
       "rule rest: coarse step below the first balanced state and fine_above past it "
       "(a multiple of delta_phi; 0: every step is delta_phi)"},
      {"compress.fine_above", Kind::kReal, left_open(0, 0.2), {}, "0.01",
       "with coarse_delta_phi: fine steps up to this far past the first balanced state"},
      // shear (SPEC §4).
      {"shear.omega", Kind::kReal, shear_frequency(), {}, "1.0e-4",
       "angular frequency of gamma(t) = gamma0 (1 - cos omega t), 1/tau"},
      {"shear.cycles", Kind::kInteger, closed(1, 1000), {}, "2", "periods of shear; G from the last"},
      {"shear.samples_per_cycle", Kind::kInteger, closed(16, 1e8), {}, "1000",
       "stress samples per period"},
      // find_phic (SPEC §4).
      {"find_phic.gamma0", Kind::kReal, strain_amplitude(), {}, "1.0e-7", "strain amplitude of the G test"},
      {"find_phic.G_th", Kind::kReal, above(0), {}, "1.0e-3", "jammed when G > G_th (k_n)"},
      {"find_phic.method", Kind::kChoice, {}, {"dynamic", "static"}, "dynamic",
       "G of the jamming test: dynamic (a shear at find_phic.gamma0, the paper's) or static "
       "(the stiffness matrix of every saved state, the limit gamma0, omega -> 0: SPEC §7)"},
      // linear (SPEC §7, docs/linear.md).
      {"linear.max_residual", Kind::kReal, left_open(0, 1e-2), {}, "1.0e-8",
       "largest relative residual |K q - b| / |b| of an exact static solve"},
      // fit_scaling, fit_g0_dz (SPEC §4, docs/fit-stages.md).
      {"fit.gamma0_min", Kind::kReal, strain_amplitude(), {}, "1.0e-7",
       "G_lin = G extrapolated to gamma0 -> 0 from the amplitudes >= this"},
      {"fit.lin_points", Kind::kInteger, closed(3, 100), {}, "3",
       "G_lin from this many smallest amplitudes >= fit.gamma0_min (a line in gamma0)"},
      {"fit.g_lin_method", Kind::kChoice, {}, {"extrapolated", "static"}, "extrapolated",
       "G_lin: extrapolated from the shears to gamma0 -> 0 (the paper's), or static (the "
       "stiffness matrix of the state: SPEC §7)"},
      {"fit.plateau_rtol", Kind::kReal, open(0, 1), {}, "0.05",
       "second plateau: G within this relative distance of G(mu = 0) at the same phi, gamma0"},
      {"fit.max_frictionless_ratio", Kind::kReal, left_open(0, 1), {}, "0.9",
       "second plateau only where G(mu = 0) <= this times G_lin (the plateaus are distinct)"},
  };
}

}  // namespace fj::params
