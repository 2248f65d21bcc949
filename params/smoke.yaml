# smoke: a tiny system that runs every stage in seconds; used by the tests.
preset: smoke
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
  t_relax_min: 5.0        # short: the smoke packings are not meant to be physics
  max_steps: 2000000
generate:
  N: 64
  phi_I: 0.75
  seeds: [1, 2]
compress:
  mu: [0.0, 0.01, 2.0e-2]  # the last is fig2's alone (tests/dag changes it)
  delta_phi: 2.0e-3
  save_coarse: 0.02
  save_fine: [0.83, 0.86]
  phi_max: 0.86
shear:
  omega: 1.0e-2
  cycles: 2
  samples_per_cycle: 200
find_phic:
  # Not the paper's 1e-7: in 64 disks the kinetic stress of an unjammed state (T ~ T_th) gives
  # |G| ~ 0.1 at gamma0 = 1e-7 and ~1e-3 at 1e-5, above G_th; at 1e-4 it is ~1e-4.
  gamma0: 1.0e-4
  G_th: 1.0e-3
fit:
  gamma0_min: 1.0e-7
  lin_points: 3
  plateau_rtol: 0.05
  max_frictionless_ratio: 0.9
figures:                    # a token of each figure, for the DAG tests
  fig1: {phi: 0.86, mu: [1.0e-2, 0.0], gamma0: [1.0e-6, 1.0e-4]}
  fig2: {phi: 0.86, gamma0: 1.0e-6, mu: [2.0e-2, 0.0]}
  fig3: {mu: 1.0e-2, gamma0: [1.0e-4], phi: [0.84, 0.85, 0.86]}
  fig4: {mu: [1.0e-2], gamma0: [1.0e-6, 1.0e-5, 1.0e-4], dphi: [2.0e-3, 4.0e-3]}
  fig5: {mu: [1.0e-2], dphi: [2.0e-3, 4.0e-3], gamma0: [1.0e-6, 1.0e-5, 1.0e-4]}
  S1: {mu: 1.0e-2, gamma0: 1.0e-4, dphi: [2.0e-3], omega: [1.0e-2, 3.0e-2]}
  S3: {mu: 1.0e-2, phi: 0.86, gamma0: [1.0e-4], frictionless_gamma0: 1.0e-4}
  S4: {mu: 1.0e-2, gamma0: 1.0e-4, phi: [0.84, 0.86]}
  S8: {mu: [1.0e-2]}
report:
  t_relax_min: [2.0]        # the protocol comparison of the report, at smoke size
  # One FIRE chain per sample (the rule of rest by FIRE beside smoke's cold rule), so that the
  # DAG tests run the protocol figure's every method family; FIRE is cheap at 64 disks.
  fire_force_tol: [1.0e-3]
  fire_P_floor: [1.0e-8]
