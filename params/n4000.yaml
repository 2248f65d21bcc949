# n4000: the paper's N = 4000 on packings at rest (issue 22). `make -j2 figures PRESET=n4000`;
# gallery in figures/gallery-n4000/. The paper's protocol (params/paper.yaml) with the deviations
# below, each with the measurement behind it (docs/rest.md; the report's tables).
#
# - relax.rule = rest at (force_tol, P_floor) = (1e-3, 1e-8), t_relax_min = 1, verification
#   100 tau to 1e-3 (the defaults; issue 20, docs/rest.md): every saved state is balanced (static
#   forces to 1e-3 of the mean contact force, P steady over the window) or unjammed (P < 1e-8).
#   At N = 4000, seed 1, check_rest kept class and G_static to 1% on every balanced state of the
#   claims at mu = 0.01, but at mu = 1 only from phi_c + 3e-4 on: phi_c and the next two states
#   of this gallery's trajectory moved by +4.7%, +1.4%, +1.2% in 5000 tau. Seed 2: every
#   balanced state from phi_c to phi_c + 3e-4 kept G_static to 0.5% at mu = 0.01, and to 1.4%
#   at mu = 1 (phi_c + 1e-4: +1.43%, the all-stuck G the same). Not the packing: P
#   stays to 1e-6, and what changes G_static is network contacts of next to no force (overlap
#   < 2% of the mean) made or broken, each a whole spring k_n; at N = 1000 G_static steps up and
#   down with them and does not converge with time (docs/rest.md, "What moves G_static at
#   mu = 1"). The changes (< 8.3e-4 in G) are 36x below G0(1)'s error. The step-by-step
#   schedule (coarse_delta_phi = 0).
#   The old rule (cold, 20 tau per step, this preset's gallery before issue 22) is in the
#   report's protocol table (report.t_relax_min), at N = 1000 (report.t_relax_N) beside the
#   rule's own N = 1000 chains: see the budget below.
# - find_phic.method = static, fit.g_lin_method = static: phi_c (the first balanced state with
#   G_static > G_th) and G_lin from the stiffness matrix (SPEC §7, docs/linear.md), the paper's
#   gamma0 -> 0, omega -> 0 limits; the report's static-vs-dynamic table compares G_static with
#   every shear's G.
# - shear.omega = 2e-3 (paper 1e-4), 3 cycles (the last two give G's error): claim 6 on these
#   packings (Fig S1) is what licenses it. Fig 3's gamma0 = 1e-8 shears run 12 cycles
#   (figures.fig3.cycles): next to phi_c their first cycles are the start-up. By hand on the
#   gallery before this (seed 1, mu = 0.01), 12 cycles stay within 0.3553-0.3596 from cycle 6 at
#   phi_c + 2e-4 (G_static 0.3583) and climb to 0.31-0.33 at phi_c (G_static 0.339), where
#   3 cycles read 0.364 and 0.196.
# - The budget. One compression under the rule cost ~1 CPU h on the first host (seed 1: 62 CPU
#   min at mu = 0.01, 50 at mu = 1; most of it the unjammed steps creeping to the floor just below
#   phi_c; 29 and 20 min on the later one), generating the gas 31 CPU min (11): in one sitting
#   on 2 cores (~1 h 45 min) on the first host that is one seed and two mu, and the rest of the
#   paper's study is cut, each cut with what it costs.
#   The first run of this preset (2026-12-21, AMD EPYC, 2 vCPUs, from an empty results/) took
#   1 h 50 min wall and 3.51 CPU h, over both marks of issue 22; two cuts followed, each below.
#   The rerun with them on a quiet machine (2026-12-21, later host: the same trajectories ran
#   2.1-2.8x faster) took 44 min and 1.33 CPU h, which `make cost` (calibrated on that run,
#   src/dag/JobCost.cpp) predicts; finite_size N = 2000 was then added back: from an empty
#   results/ the preset took 48 min 31 s and 1.61 CPU h there (clean build 3b3d74b).
#   On the earlier host the preset with N = 2000 would take ~4 CPU h (job rates 2.5x lower):
#   there, `make cost` says so, and N = 2000 is the cut to make (it weakens only the
#   finite-size table). Seed 2 at N = 4000 was then added (issue 22: two samples per mu): from
#   an empty results/ the preset took 1 h 16 min 54 s and 2.55 CPU h on the later host (clean
#   build b781e9c; `make cost` 2.79). mu = 0 (seed 1) and Fig 1 at six gamma0 were then added:
#   from an empty results/ the preset took 1 h 36 min 51 s and 3.19 CPU h (clean build e34a26b;
#   `make cost` 3.24), and Fig 3 at gamma0 = 1e-8, added after it, 1 min 38 s and 178 CPU s more
#   (0080049): 1 h 38 min 29 s and 3.24 CPU h in all (`make cost` 3.28). Fig 3's gamma0 = 1e-8
#   at 12 cycles followed: from an empty results/ the preset took 1 h 37 min 56 s and 3.24 CPU h
#   in one sitting (clean build 200b5b7; `make cost` 3.39). On the earlier host that
#   is ~8 CPU h: there cut mu = 0 first (claim 1 then not tested), then seed 2
#   (generate.seeds [1]), then N = 2000.
#   The old grids under this rule: 29.6 CPU h.
#   - the protocol table at N = 1000, not 4000 (report.t_relax_N): the old rule's two N = 4000
#     compressions and their stiffness solves cost ~0.28 CPU h (~1000 CPU s measured), all on
#     the second core while the first compresses mu = 0.01, so they lengthened the run by the
#     shears they delayed. At N = 1000 the same comparison costs ~0.04 CPU h and runs while the
#     N = 4000 gas is generated. It weakens nothing a claim reads (no claim uses the old rule);
#     the table's shift is then N = 1000's. The N = 4000 shift is in this preset's gallery
#     before the rerun (git history): phi_c 0.8337 -> 0.8447 (mu = 0.01), 0.8069 -> 0.8353.
#   - Figs 3 and S4 at phi_c + 2e-3 and 1e-2 by dphi (figures.fig3.dphi): those are Fig 4's
#     shears, run once; by their absolute phi they were four shears of the same states.
#   - mu = 0, 0.01 and 1 only (paper: 0 to 1, twelve values): claim 5's phi_c(mu), Z0(mu), G0(mu)
#     and claim 4's scaling fit (b1 from two points in mu) have two mu. mu = 0 is compressed for
#     seed 1 alone, for the figures that read the first sample at phi = 0.87: Fig 1 (claim 1's
#     ratio to the frictionless G; gamma0 1e-6 to 1e-2, six amplitudes, so that claim 2's second
#     plateau has candidates), Fig 2 (the loops) and Fig S3's frictionless loop. It costs one more
#     compression to phi = 0.87 (~0.47 CPU h; `make cost` 3.24 CPU h in all, at least 1 h 37 min
#     on 2 cores). No mu = 1e-6, 1e-5, 1e-4 (Fig 2's small mu, claim 2's second plateau at the
#     paper's mu): each another compression, and with one the run passes 3.5 CPU h.
#   - two seeds (generate.seeds [1, 2]) at N = 4000, where the claims average over samples
#     (phi_c and Z0 per mu, Fig 4's fit over both, Fig S4's two samples); the sample spread has
#     one degree of freedom (Student-t 13.97 at the report's 2 sigma), so phi_c(0.01) = 0.8447,
#     0.8457 is not resolved against 0.84 ± 0.005. The other N run seed 1 only
#     (finite_size.samples 1): seed 2 there would add ~0.5 CPU h (`make cost`: 3.28 CPU h in
#     all), and their rows have no sample error.
#   - the grids are the states the claims read, around the measured phi_c of this seed
#     (0.8447 at mu = 0.01, 0.8353 at mu = 1: the first run), each shear shared where it can
#     be: Fig 3 at the paper's gamma0 = 1e-6 (the jump) and 1e-3 (the exponent), and at 1e-8 (claim 3's
#     jump below 1e-6, which is not linear at phi_c: G 0.041 there against G_static 0.339), on six states
#     from the last unjammed one (0.8446) to 0.87 (two of them by dphi); Fig 4 at gamma0 = 1e-6, 1e-4, 1e-3 and
#     dphi = 2e-3, 1e-2 (claim 4's fit has 12 points for its 4 parameters, the fewest it takes
#     is 10); Figs 1, 2, S3, S4 on Fig 3's shears (Fig 1 adds mu = 0 and
#     gamma0 = 1e-5, 1e-4, 3e-3, 1e-2); Fig S1 at
#     gamma0 = 1e-6, dphi = 1e-2 and 2e-3 (Fig 4's states), omega = 2e-3, 5e-3, 1e-2, 1e-1
#     (no 1e-4, 1e-5: 0.4 and 4 CPU h a point here): claim 6's slope spans 1.7 decades of
#     omega, and two omegas lie below 1e-2.
#   - finite_size at N = 500, 1000 and 2000 on the same rule: the finite-size table has four N
#     (phi_c, Z0, G0 at each), with b1, b2, c at N = 4000 only (their 12 shears are per N).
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
