# quick: the default of `make figures`: every figure and the report from an empty results/ in
# ~15-25 min on 2 cores (README gives the last measured run), deciding SPEC §6 claims 1, 3, 5
# and 6 on a small system. The paper's protocol (params/paper.yaml) with these deviations:
#
# - N = 500 (paper 4000): every stage is ~8x cheaper; phi_c shifts and the sample spread grows
#   (finite size), which the report shows as the spread over the two samples.
# - compress.delta_phi = 5e-4 (paper 1e-4): 260 relaxed steps from phi_I = 0.75 instead of 1300;
#   Figs 5/S8 use phi - phi_c from 1e-3 to 2e-2 (paper 1e-4 to 1e-2): at N = 500 the two
#   samples' phi_c differ by ~2e-3, and below 1e-3 their G_lin differ by more than the trend
#   in phi - phi_c (measured at mu = 0.01).
# - relax.t_relax_min = 100 tau (the peer code's 1000 tau gave phi_c(mu = 1) = 0.8395; 50 tau a
#   transient 0.814); the report compares it with 20 tau (report.t_relax_min).
# - shear.omega = 2e-3 (paper 1e-4), 3 cycles (the last two give G's error; the first is the
#   start-up): claim 6 (G independent of omega below 1e-2) is
#   what makes this legitimate, and Figs S1/S2 check it on these very packings.
# - find_phic.method = static (paper: shears at gamma0 = 1e-7): phi_c is the smallest saved phi
#   with G_static > G_th (SPEC §7), the paper's criterion at gamma0 -> 0. At N = 500 the shears
#   cannot do it at the paper's gamma0: the kinetic stress of an unjammed state at T ~ T_th gives
#   |G| up to 2e-2 at gamma0 = 1e-7 (measured, seed 1: phi_c(mu = 1) came out as the noise-made
#   0.77), far above G_th. G_lin stays the paper's gamma0 -> 0 extrapolation of the shears; the
#   report's static-vs-dynamic table compares the two methods state by state.
# - Figure grids are thinned (fewer mu and phi values than the paper; see figures:): Fig 1 to
#   gamma0 = 0.1 (claim 1's ratio into the nonlinear regime), Fig 3 at the paper's four gamma0
#   (12 cycles at 1e-6, where the jump is judged), Fig 4 at dphi = 2e-3, 1e-2 (delta_phi = 5e-4
#   cannot reach the paper's 1e-4, 2e-4: the report says "not the paper's fit").
preset: quick
model:
  tangential_rule: frozen
integrator:
  dt: 0.05
  skin: 0.3
relax:
  T_th: 1.0e-8
  t_relax_min: 100.0
  max_steps: 50000000
generate:
  N: 500
  phi_I: 0.75
  seeds: [1, 2]
compress:
  mu: [0.0, 1.0e-4, 1.0e-2, 0.03, 0.1, 0.3, 1.0]
  delta_phi: 5.0e-4
  save_coarse: 0.01
  save_fine: [0.77, 0.88]  # from 0.77: FIRE (the protocol figure) jams below 0.80 at mu = 1 (docs/rest.md)
  phi_max: 0.88
shear:
  omega: 2.0e-3
  cycles: 3
  samples_per_cycle: 500
find_phic:
  method: static
  G_th: 1.0e-3
fit:
  gamma0_min: 1.0e-7
  lin_points: 3
  plateau_rtol: 0.05
  max_frictionless_ratio: 0.9
figures:
  fig1: {phi: 0.87, mu: [1.0e-2, 1.0e-4, 0.0], gamma0: [1.0e-7, 1.0e-6, 1.0e-5, 1.0e-4, 1.0e-3, 1.0e-2, 3.0e-2, 1.0e-1]}
  fig2: {phi: 0.87, gamma0: 1.0e-6, mu: [1.0e-4, 0.0]}
  fig3: {mu: 1.0e-2, gamma0: [1.0e-6, 1.0e-5, 1.0e-4, 1.0e-3], cycles: [12, 3, 3, 3], phi: [0.82, 0.825, 0.83, 0.835, 0.84, 0.845, 0.85, 0.86, 0.87]}
  fig4: {mu: [1.0e-2, 1.0e-1], gamma0: [1.0e-7, 1.0e-6, 1.0e-5, 1.0e-4, 1.0e-3], dphi: [2.0e-3, 1.0e-2]}
  fig5: {mu: [0.01, 0.03, 0.1, 0.3, 1.0], dphi: [1.0e-3, 2.0e-3, 5.0e-3, 1.0e-2, 2.0e-2], gamma0: [1.0e-7, 2.0e-7, 5.0e-7]}
  S1: {mu: 1.0, gamma0: 1.0e-7, dphi: [0.03, 0.003], omega: [1.0e-4, 1.0e-3, 1.0e-2, 1.0e-1]}
  S3: {mu: 1.0e-4, phi: 0.87, gamma0: [1.0e-6, 1.0e-7], frictionless_gamma0: 1.0e-6}
  S4: {mu: 1.0e-2, gamma0: 1.0e-7, phi: [0.82, 0.83, 0.84, 0.85, 0.86, 0.87]}
  S8: {mu: [0.01, 0.1, 1.0]}
report:
  t_relax_min: [20.0]
  # The protocol figure and table: each protocol at three mu across Fig 5's range (the cold rule
  # at 20 tau beside the preset's 100, the rule of rest and FIRE), not at all five.
  t_relax_mu: [0.01, 0.1, 1.0]
  # The rule of rest by the dynamics at docs/rest.md's tolerances: phi_c where each step relaxes
  # until the packing is at rest or unjammed, not for a fixed time.
  rest_force_tol: [1.0e-3]
  # Its pressure floor, paired with rest_force_tol.
  rest_P_floor: [1.0e-8]
  # The same rule and tolerances relaxed by FIRE (relax.method: fire): the same test of rest by
  # another method, and its work per step beside the dynamics'.
  fire_force_tol: [1.0e-3]
  # Its pressure floor, paired with fire_force_tol.
  fire_P_floor: [1.0e-8]
