# The library: one folder per concept.
#   dem/       the discrete-element engine (SPEC §1-§4)
#   analysis/  moduli from sigma(t), G_lin, the scaling and G0 fits, phi_c scan (SPEC §4)
add_subdirectory(dem)
add_subdirectory(analysis)
