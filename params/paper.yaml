# paper: the protocol of Otsuki & Hayakawa, PRE 95, 062902 (2017), as SPEC §1-§5 states it.
# Far too large for a 2-core machine (`plan` will print its cost); the first stages run.
preset: paper
model:
  kn: 1.0
  kt: 1.0
  eta_n: 1.0                # sqrt(m0 kn): restitution e = 0.043 for two large disks
  eta_t: 1.0
  tangential_rule: frozen   # the paper's rule: delta frozen while slipping
integrator:
  dt: 0.05
  skin: 0.3
relax:
  T_th: 1.0e-8
  t_relax_min: 1000.0       # SPEC §4: 50 tau gives transient packings at mu = 1
  max_steps: 100000000
generate:
  N: 4000
  phi_I: 0.75
  seeds: [1, 2, 3, 4]
compress:
  mu: [0.0, 1.0e-6, 1.0e-5, 1.0e-4, 1.0e-3, 1.0e-2, 0.05, 0.1, 0.2, 0.3, 0.5, 0.7, 1.0]
  delta_phi: 1.0e-4
  save_coarse: 0.01
  save_fine: [0.82, 0.86]
  phi_max: 0.9
shear:
  omega: 1.0e-4
  cycles: 3
  samples_per_cycle: 1000
find_phic:
  gamma0: 1.0e-7
  G_th: 1.0e-3
fit:
  gamma0_min: 1.0e-7
  lin_points: 3
  plateau_rtol: 0.05
  max_frictionless_ratio: 0.9
figures:                    # SPEC §5
  fig1: {phi: 0.87, mu: [1.0e-2, 1.0e-3, 1.0e-4, 1.0e-5, 0.0],
         gamma0: [1.0e-8, 3.0e-8, 1.0e-7, 3.0e-7, 1.0e-6, 3.0e-6, 1.0e-5, 3.0e-5, 1.0e-4, 3.0e-4, 1.0e-3, 3.0e-3, 1.0e-2]}
  fig2: {phi: 0.87, gamma0: 1.0e-6, mu: [1.0e-4, 1.0e-5, 1.0e-6, 0.0]}
  fig3: {mu: 1.0e-2, gamma0: [1.0e-6, 1.0e-5, 1.0e-4, 1.0e-3]}
  fig4: {mu: [1.0e-3, 1.0e-2, 1.0e-1], gamma0: [1.0e-7, 1.0e-6, 1.0e-5, 1.0e-4, 1.0e-3],
         dphi: [1.0e-4, 2.0e-4, 5.0e-4, 1.0e-3, 1.0e-2]}
  fig5: {mu: [0.01, 0.05, 0.1, 0.2, 0.3, 0.5, 0.7, 1.0]}
  S1: {mu: 1.0, gamma0: 1.0e-7, dphi: [0.03, 0.003, 0.0003], omega: [1.0e-5, 1.0e-4, 1.0e-3, 1.0e-2, 1.0e-1]}
  S3: {mu: 1.0e-6, phi: 0.87, gamma0: [3.0e-6, 1.0e-6, 1.0e-7], frictionless_gamma0: 3.0e-6}
  S4: {mu: 1.0e-2, gamma0: 1.0e-7}
  S8: {mu: [0.01, 0.05, 0.1, 0.5, 1.0]}
