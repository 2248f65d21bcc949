# quick: the default of `make figures`. Sizes are chosen with the figure DAG (issue 5); until
# then this preset runs the same protocol as paper.yaml on a small system.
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
  mu: [0.0, 1.0e-4, 1.0e-2, 0.1, 1.0]
  delta_phi: 1.0e-3
  save_coarse: 0.01
  save_fine: [0.82, 0.86]
  phi_max: 0.88
shear:
  omega: 1.0e-3
  cycles: 2
  samples_per_cycle: 500
find_phic:
  gamma0: 1.0e-7
  G_th: 1.0e-3
fit:
  gamma0_min: 1.0e-7
  lin_points: 3
  plateau_rtol: 0.05
  max_frictionless_ratio: 0.9
figures:                    # the paper's figures on the quick sizes (issue 5 tunes them)
  fig1: {phi: 0.87, mu: [1.0e-2, 1.0e-4, 0.0], gamma0: [1.0e-7, 1.0e-6, 1.0e-5, 1.0e-4, 1.0e-3, 1.0e-2]}
  fig2: {phi: 0.87, gamma0: 1.0e-6, mu: [1.0e-4, 0.0]}
  fig3: {mu: 1.0e-2, gamma0: [1.0e-6, 1.0e-4]}
  fig4: {mu: [1.0e-2, 1.0e-1], gamma0: [1.0e-7, 1.0e-5, 1.0e-3], dphi: [1.0e-3, 1.0e-2]}
  fig5: {mu: [0.01, 0.1, 1.0]}
  S1: {mu: 1.0, gamma0: 1.0e-7, dphi: [0.03, 0.003], omega: [1.0e-3, 1.0e-2, 1.0e-1]}
  S3: {mu: 1.0e-4, phi: 0.87, gamma0: [1.0e-6, 1.0e-7], frictionless_gamma0: 1.0e-6}
  S4: {mu: 1.0e-2, gamma0: 1.0e-7}
  S8: {mu: [0.01, 0.1, 1.0]}
