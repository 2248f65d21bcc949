# The library: one folder per concept.
#   dem/          the discrete-element engine (SPEC §1-§4)
#   linear/       the static linear response of a saved state: stiffness matrix, G (SPEC §7)
#   protocol/     the protocols of SPEC §4 built from the engine: generate, compress, shear
#   store/        content-hashed artifacts, the event log and the audit (docs/store.md)
#   analysis/     moduli from sigma(t), G_lin, the scaling and G0 fits, phi_c scan (SPEC §4)
#   interchange/  states to and from other codes' formats (LAMMPS data files)
#   params/       strict params files: the schema of every key, loading, --set overrides
#   pipeline/     what the stage executables share: options, inputs, keys, manifests, exit codes
#   figures/      the figures' machinery: a manifest's artifacts by group, data tables, gnuplot
#   products/     what each product is: its manifest's groups and params, its table builder;
#                 the registry that lists them (above figures/, below dag/ and the stages)
#   dag/          a preset as make rules: the plan, its cost, staleness, garbage collection
#   report/       the report's claim rules and its Markdown (docs/report.md)
add_subdirectory(dem)
add_subdirectory(linear)
add_subdirectory(protocol)
add_subdirectory(store)
add_subdirectory(analysis)
add_subdirectory(interchange)
add_subdirectory(params)
add_subdirectory(pipeline)
add_subdirectory(figures)
add_subdirectory(products)
add_subdirectory(dag)
add_subdirectory(report)
