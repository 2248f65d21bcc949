# n4000: the paper's system size, N = 4000, in ~2.8 CPU hours on a 2-core machine (2.6 measured) (issue 14; `make cost`).
# `make -j2 figures PRESET=n4000`; gallery in figures/gallery-n4000/. The paper's protocol
# (params/paper.yaml) with these deviations, each with the measurement that allows it (the
# numbers are quoted from this preset's own report, figures/gallery-n4000/report.md):
#
# - find_phic.method = static, fit.g_lin_method = static: phi_c (smallest saved phi with
#   G_static > G_th) and G_lin from the stiffness matrix (SPEC §7, docs/linear.md), the paper's
#   gamma0 -> 0, omega -> 0 limits without the ~1e10 particle-steps per point. The report's
#   static-vs-dynamic table compares G_static with the shears' G state by state.
# - shear.omega = 2e-3 (paper 1e-4), 3 cycles (the last two give G's error; the first is the
#   start-up): claim 6 (Fig S1 on these packings, omega from
#   1e-3 to 1e-1 against the static omega -> 0 line) and the static-vs-dynamic table.
# - compress.delta_phi = 1e-4 as in the paper; save_fine [0.80, 0.86] covers phi_c(mu) to
#   phi_c + 0.02 for every mu (phi_c from 0.80 to 0.84 at N = 4000).
# - relax.t_relax_min = 20 tau per step (paper preset: 1000 tau, ~50x the compression cost). Measured
#   on these seeds by hand (linear and find_phic on their t_relax_min = 5 compressions; README,
#   "Gallery at the paper's N"): phi_c(mu = 0.01) = 0.8298, 0.8325 at 5 tau and 0.8337, 0.8338 at 20 tau;
#   phi_c(mu = 1) = 0.8067, 0.8063 at 5 tau and 0.8069, 0.8094 at 20 tau. phi_c still rises with
#   t_relax_min (by 1-2 sample spreads from 5 to 20 tau; at N = 500 from 20 to 100 tau by 0.013 at
#   mu = 1): a cost compromise with a known bias toward lower phi_c, not a deviation shown to be
#   harmless. The report's protocol table (SPEC §4) sets t_relax_min = 5 beside 20 at mu = 0.01
#   and 1 (report.t_relax_min, report.t_relax_mu: the ends of fig5's mu; every fig5 mu would add
#   0.5 CPU h more).
# - Figure grids thinned to what the claims need and finite_size at N = 500, 1000, 2000 (mu = 0.01,
#   1), within 3 CPU h (Fig 1's mu = 1e-5 and 1e-4 for the second
#   plateau, Fig 4's three mu and five gamma0 at two samples, Fig 5 / S5-S8's eight mu);
#   Fig S1 without omega = 1e-4, 1e-5 (0.13 and 1.3 CPU h a point here).
preset: n4000
model:
  kn: 1.0
  kt: 1.0
  eta_n: 1.0
  eta_t: 1.0
  tangential_rule: frozen
integrator:
  dt: 0.05
  skin: 0.3
relax:
  T_th: 1.0e-8
  t_relax_min: 20.0
  max_steps: 100000000
generate:
  N: 4000
  phi_I: 0.75
  seeds: [1, 2]
compress:
  mu: [0.0, 1.0e-5, 1.0e-4, 1.0e-3, 1.0e-2, 0.05, 0.1, 0.2, 0.3, 0.5, 0.7, 1.0]
  delta_phi: 1.0e-4
  save_coarse: 0.01
  save_fine: [0.80, 0.86]
  phi_max: 0.87           # the last state any stage asks for (Figs 1, 2, S3, S4 at 0.87)
shear:
  omega: 2.0e-3
  cycles: 3
  samples_per_cycle: 500
find_phic:
  method: static
  G_th: 1.0e-3
fit:
  g_lin_method: static
figures:                    # the paper's grids (SPEC §5), thinned where the claims allow
  fig1: {phi: 0.87, mu: [1.0e-2, 1.0e-4, 1.0e-5, 0.0],
         gamma0: [1.0e-7, 1.0e-6, 1.0e-5, 1.0e-4, 1.0e-3]}
  fig2: {phi: 0.87, gamma0: 1.0e-6, mu: [1.0e-4, 1.0e-5, 0.0]}
  fig3: {mu: 1.0e-2, gamma0: [1.0e-6, 1.0e-4], phi: [0.83, 0.833, 0.835, 0.84, 0.845, 0.85, 0.87]}
  fig4: {mu: [1.0e-3, 1.0e-2, 1.0e-1], gamma0: [1.0e-7, 1.0e-6, 1.0e-5, 1.0e-4, 1.0e-3],
         dphi: [2.0e-4, 2.0e-3, 2.0e-2]}
  fig5: {mu: [0.01, 0.05, 0.1, 0.2, 0.3, 0.5, 0.7, 1.0]}
  S1: {mu: 1.0, gamma0: 1.0e-7, dphi: [0.03, 0.003], omega: [1.0e-3, 5.0e-3, 1.0e-2, 1.0e-1]}
  S3: {mu: 1.0e-4, phi: 0.87, gamma0: [1.0e-6, 1.0e-7], frictionless_gamma0: 1.0e-6}
  S4: {mu: 1.0e-2, gamma0: 1.0e-7, phi: [0.87]}
  S8: {mu: [0.01, 0.1, 1.0]}
finite_size:                # the report's finite-size table (issue 14): static phi_c, G_lin
  N: [500, 1000, 2000]
  mu: [0.01, 1.0]
report:
  t_relax_min: [5.0]
  t_relax_mu: [0.01, 1.0]
