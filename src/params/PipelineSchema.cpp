// Every key of the pipeline's params files, with its range and meaning (SPEC §1-§4).

#include <limits>

#include "params/Schema.h"

namespace fj::params {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
Range open(double lo, double hi) { return {lo, hi, false, false}; }
Range closed(double lo, double hi) { return {lo, hi, true, true}; }
Range above(double lo) { return {lo, kInf, false, false}; }
Range at_least(double lo) { return {lo, kInf, true, false}; }
Range left_open(double lo, double hi) { return {lo, hi, false, true}; }
// A strain amplitude: the moduli are asked of small strains (the paper's largest is 1e-2), and
// gamma(t) reaches 2 gamma0: more than 1 would shear the box by more than two sides. Below
// 1e-12 the stress response is at the rounding of the contact forces (a strain of 1e-12 moves
// a disk by 1e-12 d0 L; the paper's smallest is 1e-8).
Range strain_amplitude() { return closed(1e-12, 1); }
// An angular frequency of the shear, 1/tau: below 1e-8 one period is 6e8 tau (1e10 steps),
// above 10 one period is shorter than a contact time (~1.6 tau). The paper's are 1e-5 to 1e-1.
Range shear_frequency() { return closed(1e-8, 10); }
}  // namespace

const Schema& pipeline_schema() {
  static const Schema schema({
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
      {"generate.phi_I", Kind::kReal, open(0, 0.95), {}, "0.75",
       "packing fraction of the random placement"},
      {"generate.seeds", Kind::kIntegerList, closed(0, 1e18), {}, std::nullopt,
       "placement seeds, one sample each"},
      // compress (SPEC §4).
      {"compress.mu", Kind::kRealList, at_least(0), {}, std::nullopt,
       "friction coefficients; each has its own packings"},
      {"compress.delta_phi", Kind::kReal, left_open(0, 0.01), {}, "1.0e-4",
       "compression increment Delta phi"},
      {"compress.phi_max", Kind::kReal, open(0, 0.95), {}, std::nullopt,
       "last packing fraction of the compression"},
      {"compress.save_coarse", Kind::kReal, left_open(0, 0.1), {}, "0.01",
       "save the relaxed state every this much in phi (rounded to whole Delta phi steps)"},
      {"compress.save_fine", Kind::kRealList, open(0, 0.95), {}, "[0.83, 0.85]",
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
      // The figures (SPEC §5): which runs each needs; read by the plan (issue 5). The defaults
      // are the paper's.
      {"figures.fig1.phi", Kind::kReal, open(0, 0.95), {}, "0.87", "Fig 1: G vs gamma0 at this phi"},
      {"figures.fig1.mu", Kind::kRealList, at_least(0), {}, "[1.0e-2, 1.0e-3, 1.0e-4, 1.0e-5, 0.0]", "Fig 1: friction values"},
      {"figures.fig1.gamma0", Kind::kRealList, strain_amplitude(), {}, "[1.0e-8, 3.0e-8, 1.0e-7, 3.0e-7, 1.0e-6, 3.0e-6, 1.0e-5, 3.0e-5, 1.0e-4, 3.0e-4, 1.0e-3, 3.0e-3, 1.0e-2]", "Fig 1: amplitudes"},
      {"figures.fig2.phi", Kind::kReal, open(0, 0.95), {}, "0.87", "Fig 2: loops at this phi"},
      {"figures.fig2.gamma0", Kind::kReal, strain_amplitude(), {}, "1.0e-6", "Fig 2: amplitude"},
      {"figures.fig2.mu", Kind::kRealList, at_least(0), {}, "[1.0e-4, 1.0e-5, 1.0e-6, 0.0]", "Fig 2: friction values"},
      {"figures.fig3.mu", Kind::kReal, at_least(0), {}, "1.0e-2", "Fig 3: G vs phi at this mu"},
      {"figures.fig3.gamma0", Kind::kRealList, strain_amplitude(), {}, "[1.0e-6, 1.0e-5, 1.0e-4, 1.0e-3]", "Fig 3: amplitudes"},
      {"figures.fig3.phi", Kind::kRealList, open(0, 0.95), {}, "[0.83, 0.835, 0.838, 0.84, 0.842, 0.845, 0.85, 0.86, 0.87]",
       "Fig 3: packing fractions (saved states of the compression)"},
      {"figures.fig3.dphi", Kind::kRealList, open(0, 0.2), {}, "[]",
       "Fig 3: more states, at phi_c + dphi of the sample (the shears of Fig 4 at the same "
       "dphi, run once; []: none)",
       false, true},
      {"figures.fig3.cycles", Kind::kIntegerList, closed(1, 1000), {}, "[]",
       "Fig 3: shear.cycles of the shears at each figures.fig3.gamma0, one count per amplitude "
       "in its order (near phi_c the first cycles at a small amplitude are the start-up; []: "
       "shear.cycles for every one)",
       false, true},
      {"figures.fig4.mu", Kind::kRealList, above(0), {}, "[1.0e-3, 1.0e-2, 1.0e-1]", "Fig 4: friction values"},
      {"figures.fig4.gamma0", Kind::kRealList, strain_amplitude(), {}, "[1.0e-7, 1.0e-6, 1.0e-5, 1.0e-4, 1.0e-3]", "Fig 4: amplitudes"},
      {"figures.fig4.dphi", Kind::kRealList, open(0, 0.2), {}, "[1.0e-4, 2.0e-4, 5.0e-4, 1.0e-3, 1.0e-2]",
       "Fig 4 (and S8): phi - phi_c values"},
      {"figures.fig5.mu", Kind::kRealList, above(0), {}, "[0.01, 0.05, 0.1, 0.2, 0.3, 0.5, 0.7, 1.0]",
       "Figs 5, S5, S6, S7: friction values"},
      {"figures.fig5.dphi", Kind::kRealList, open(0, 0.2), {}, "[1.0e-4, 2.0e-4, 5.0e-4, 1.0e-3, 1.0e-2]",
       "Figs 5, S6, S8: phi - phi_c of the states whose G_lin enters G_lin = G0 + A dphi^a"},
      {"figures.fig5.gamma0", Kind::kRealList, strain_amplitude(), {}, "[1.0e-7, 2.0e-7, 5.0e-7]",
       "Figs 5, S6, S8: amplitudes sheared at each state to extrapolate G_lin (>= fit.gamma0_min)"},
      {"figures.S1.mu", Kind::kReal, above(0), {}, "1.0", "Figs S1, S2: friction"},
      {"figures.S1.gamma0", Kind::kReal, strain_amplitude(), {}, "1.0e-7", "Figs S1, S2: amplitude"},
      {"figures.S1.dphi", Kind::kRealList, open(0, 0.2), {}, "[0.03, 0.003, 0.0003]",
       "Figs S1, S2: phi - phi_c values"},
      {"figures.S1.omega", Kind::kRealList, shear_frequency(), {}, "[1.0e-5, 1.0e-4, 1.0e-3, 1.0e-2, 1.0e-1]",
       "Figs S1, S2: angular frequencies"},
      {"figures.S3.mu", Kind::kReal, above(0), {}, "1.0e-6", "Fig S3: friction"},
      {"figures.S3.phi", Kind::kReal, open(0, 0.95), {}, "0.87", "Fig S3: packing fraction"},
      {"figures.S3.gamma0", Kind::kRealList, strain_amplitude(), {}, "[3.0e-6, 1.0e-6, 1.0e-7]", "Fig S3: amplitudes"},
      {"figures.S3.frictionless_gamma0", Kind::kReal, closed(0, 1), {}, "3.0e-6",
       "Fig S3: amplitude of the dotted frictionless loop (0: none, for a preset without mu = 0)"},
      {"figures.S4.mu", Kind::kReal, at_least(0), {}, "1.0e-2", "Fig S4: G vs phi, two samples"},
      {"figures.S4.gamma0", Kind::kReal, strain_amplitude(), {}, "1.0e-7", "Fig S4: amplitude"},
      {"figures.S4.phi", Kind::kRealList, open(0, 0.95), {}, "[0.83, 0.835, 0.838, 0.84, 0.842, 0.845, 0.85, 0.86, 0.87]",
       "Fig S4: packing fractions"},
      {"figures.S4.dphi", Kind::kRealList, open(0, 0.2), {}, "[]",
       "Fig S4: more states, at phi_c + dphi of each sample ([]: none)", false, true},
      {"figures.S8.mu", Kind::kRealList, above(0), {}, "[0.01, 0.05, 0.1, 0.5, 1.0]", "Fig S8: friction values"},
      // The finite-size table of the report (issue 14): the same protocol at other N.
      {"finite_size.N", Kind::kIntegerList, closed(4, 1e7), {}, "[]",
       "other numbers of disks (even) whose phi_c, Z0, G0 and a the report sets beside the "
       "preset's, by the static method ([]: none)",
       true, true},
      {"finite_size.mu", Kind::kRealList, above(0), {}, "[0.01, 0.1, 1.0]",
       "friction values of the finite-size chains (each in compress.mu and figures.fig5.mu)"},
      {"finite_size.samples", Kind::kInteger, closed(0, 1e6), {}, "0",
       "samples of the finite-size chains (and of the protocol table at report.t_relax_N): the "
       "first this many of generate.seeds (0: every seed), where more seeds at the preset's N "
       "would cost their chains at every other N too"},
      // The report (SPEC §4: phi_c and Z0 depend on the relaxation protocol).
      {"report.t_relax_min", Kind::kRealList, at_least(0), {}, "[50.0]",
       "other relax.t_relax_min values: Figs 5/S5/S7's compressions and phi_c are rerun with "
       "each (under the cold rule), and the report sets their phi_c(mu) and Z0(mu) beside the "
       "preset's ([]: none)",
       false, true},
      {"report.rest_force_tol", Kind::kRealList, left_open(0, 1), {}, "[]",
       "other tolerances of the rule of rest, paired with report.rest_P_floor: the protocol "
       "table's compressions are rerun under relax.rule = rest with each pair (docs/rest.md)",
       false, true},
      {"report.rest_P_floor", Kind::kRealList, open(0, 1e-2), {}, "[]",
       "the relax.P_floor of each report.rest_force_tol", false, true},
      {"report.fire_force_tol", Kind::kRealList, left_open(0, 1), {}, "[]",
       "tolerances of the rule of rest relaxed by FIRE, paired with report.fire_P_floor: the "
       "protocol table's compressions (and their generate) are rerun under relax.method = fire, "
       "relax.rule = rest with each pair (the protocol figure)",
       false, true},
      {"report.fire_P_floor", Kind::kRealList, open(0, 1e-2), {}, "[]",
       "the relax.P_floor of each report.fire_force_tol", false, true},
      {"report.t_relax_N", Kind::kInteger, closed(0, 1e7), {}, "0",
       "the N the protocol table's compressions run at (0: generate.N); another N must be one "
       "of finite_size.N, whose chain under the preset's rule is then the table's row beside "
       "them (the old rule compared at an N that costs less than the preset's)",
       true},
      {"report.t_relax_mu", Kind::kRealList, at_least(0), {}, "[]",
       "the friction values rerun at each report.t_relax_min (each in figures.fig5.mu; []: every "
       "figures.fig5.mu)",
       false, true},
  }, pipeline_key_rules());
  return schema;
}

}  // namespace fj::params
