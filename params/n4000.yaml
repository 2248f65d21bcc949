# n4000: the paper's N = 4000 on packings at rest. `make -j2 gallery PRESET=n4000` (README,
# "Gallery at the paper's N"). The paper's protocol (params/paper.yaml) with these deviations,
# each for the reason given; the runs and budgets behind them are in docs/presets.md.
#
# - relax.rule = rest, (force_tol, P_floor) = (1e-3, 1e-8), 100 tau verification: every saved
#   state balanced or unjammed (docs/rest.md). phi_c still rises with the time relaxed per step
#   (docs/rest.md, "Is there a quasi-static limit?"): the protocol table shows the cold rule beside.
# - find_phic and G_lin from the stiffness matrix (SPEC §7): the paper's gamma0, omega -> 0.
# - shear.omega = 2e-3 (paper 1e-4: ~8 CPU min a G point here), 3 cycles; claim 6 (Fig S1, on
#   these packings) licenses it. 12 cycles at Fig 3's gamma0 <= 1e-6: next to phi_c the first
#   cycles are the start-up.
# - mu = 0, 0.01, 1 (paper: twelve): each more mu is two compressions (~0.5 CPU h each); the
#   paper's mu sweep is issue 41. Two seeds at N = 4000 (mu = 0: seed 1, for the figures at
#   phi = 0.87), so per-mu means have dof 1.
# - Figure grids: Fig 1 at eight gamma0 to 0.1; Fig 3 at the paper's gamma0 and 1e-8 on states
#   from the last unjammed one to 0.87; Fig 4 at the paper's dphi grid with gamma0 up to 1e-2 (the
#   crossover at both mu); S1 omega 2e-3 to 0.1 (1e-4, 1e-5: 0.4 and 4 CPU h a point).
# - finite_size at N = 500, 1000, 2000 (seed 1): the report's finite-size table.
# - Budget: `make cost` 4.2 CPU h, ~2 h on 2 cores of an AVX-512 EPYC; ~2.5x that on the AVX2
#   EPYC (cut N = 2000 first there, then seed 2). 3.3 CPU h at the engine's rate after issue 42
#   (pair forces written once, +22% there; the AVX2 host not measured since).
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
  rule: rest
  T_th: 1.0e-8
  t_relax_min: 1.0
  force_tol: 1.0e-3
  P_floor: 1.0e-8
  t_verify: 100.0
  verify_rtol: 1.0e-3
  max_steps: 100000000
generate:
  N: 4000
  phi_I: 0.75
  seeds: [1, 2]
compress:
  mu: [0.0, 1.0e-2, 1.0]   # mu = 0: seed 1 only (the figures at phi = 0.87 read the first sample)
  delta_phi: 1.0e-4
  save_coarse: 0.01
  save_fine: [0.80, 0.86]
  phi_max: 0.87           # the last state any stage asks for (Figs 1, 2, 3, S3 at 0.87)
shear:
  omega: 2.0e-3
  cycles: 3
  samples_per_cycle: 500
find_phic:
  method: static
  G_th: 1.0e-3
fit:
  g_lin_method: static
figures:                    # the states the claims read (see above); shared shears run once
  fig1: {phi: 0.87, mu: [0.0, 1.0e-2], gamma0: [1.0e-6, 1.0e-5, 1.0e-4, 1.0e-3, 3.0e-3, 1.0e-2, 3.0e-2, 1.0e-1]}
  fig2: {phi: 0.87, gamma0: 1.0e-6, mu: [0.0, 1.0e-2]}
  fig3: {mu: 1.0e-2, gamma0: [1.0e-8, 1.0e-6, 1.0e-5, 1.0e-4, 1.0e-3], cycles: [12, 12, 3, 3, 3], phi: [0.8446, 0.8447, 0.8449, 0.87], dphi: [5.0e-4, 1.0e-3, 1.0e-2]}
  fig4: {mu: [1.0e-2, 1.0], gamma0: [1.0e-6, 1.0e-4, 1.0e-3, 1.0e-2], dphi: [1.0e-4, 2.0e-4, 5.0e-4, 1.0e-3, 1.0e-2]}
  fig5: {mu: [0.01, 1.0]}
  S1: {mu: 1.0, gamma0: 1.0e-6, dphi: [0.01, 0.002], omega: [2.0e-3, 5.0e-3, 1.0e-2, 1.0e-1]}
  S3: {mu: 1.0e-2, phi: 0.87, gamma0: [1.0e-3, 1.0e-6], frictionless_gamma0: 1.0e-6}
  S4: {mu: 1.0e-2, gamma0: 1.0e-7, phi: [0.8446, 0.8447, 0.8449, 0.87], dphi: [5.0e-4, 1.0e-3, 1.0e-2]}
  S8: {mu: [0.01, 1.0]}
finite_size:                # the report's finite-size table: static phi_c, G_lin, same rule
  N: [500, 1000, 2000]
  mu: [0.01, 1.0]
  samples: 1                # seed 1 at the other N (seed 2 there would add ~0.5 CPU h)
report:
  t_relax_min: [20.0]       # the old rule: cold, 20 tau per step
  t_relax_mu: [0.01, 1.0]
  t_relax_N: 1000           # beside the rule's own N = 1000 chains (finite_size)
