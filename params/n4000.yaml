# n4000: the paper's system size, N = 4000, on a 2-core machine (issue 14). DRAFT: the compress
# protocol below is fixed (its artifacts are being made); the figure grids follow.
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
  mu: [0.0, 1.0e-6, 1.0e-5, 1.0e-4, 1.0e-3, 1.0e-2, 0.05, 0.1, 0.2, 0.3, 0.5, 0.7, 1.0]
  delta_phi: 1.0e-4
  save_coarse: 0.01
  save_fine: [0.80, 0.86]
  phi_max: 0.88
shear:
  omega: 2.0e-3
  cycles: 2
  samples_per_cycle: 500
find_phic:
  method: static
  G_th: 1.0e-3
fit:
  g_lin_method: static
figures:
  fig5: {mu: [0.01, 0.05, 0.1, 0.2, 0.3, 0.5, 0.7, 1.0]}
report:
  t_relax_min: [5.0]
