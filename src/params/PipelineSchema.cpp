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
      // shear (SPEC §4).
      {"shear.omega", Kind::kReal, left_open(0, 1.0), {}, "1.0e-4",
       "angular frequency of gamma(t) = gamma0 (1 - cos omega t), 1/tau"},
      {"shear.cycles", Kind::kInteger, closed(1, 1000), {}, "2", "periods of shear; G from the last"},
      {"shear.samples_per_cycle", Kind::kInteger, closed(16, 1e8), {}, "1000",
       "stress samples per period"},
      // find_phic (SPEC §4).
      {"find_phic.gamma0", Kind::kReal, above(0), {}, "1.0e-7", "strain amplitude of the G test"},
      {"find_phic.G_th", Kind::kReal, above(0), {}, "1.0e-3", "jammed when G > G_th (k_n)"},
      // fit_scaling, fit_g0_dz (SPEC §4, docs/fit-stages.md).
      {"fit.gamma0_min", Kind::kReal, above(0), {}, "1.0e-7",
       "G_lin = G extrapolated to gamma0 -> 0 from the amplitudes >= this"},
      {"fit.lin_points", Kind::kInteger, closed(3, 100), {}, "3",
       "G_lin from this many smallest amplitudes >= fit.gamma0_min (a line in gamma0)"},
      {"fit.plateau_rtol", Kind::kReal, open(0, 1), {}, "0.05",
       "second plateau: G within this relative distance of G(mu = 0) at the same phi, gamma0"},
      {"fit.max_frictionless_ratio", Kind::kReal, left_open(0, 1), {}, "0.9",
       "second plateau only where G(mu = 0) <= this times G_lin (the plateaus are distinct)"},
  });
  return schema;
}

}  // namespace fj::params
