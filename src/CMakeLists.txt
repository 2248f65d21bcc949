# The library: one folder per concept.
#   dem/       the discrete-element engine (SPEC §1-§4)
#   store/     content-hashed artifacts, the event log and the audit (docs/store.md)
add_subdirectory(dem)
add_subdirectory(store)
