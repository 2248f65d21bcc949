# The library: one folder per concept.
#   dem/       the discrete-element engine (SPEC §1-§4)
add_subdirectory(dem)
