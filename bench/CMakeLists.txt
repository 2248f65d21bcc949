add_executable(bench_engine bench_engine.cpp)
target_link_libraries(bench_engine PRIVATE fj_dem fj_interchange CLI11::CLI11)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")  # counts TSC cycles
  add_executable(bench_line_handoff bench_line_handoff.cpp)
  target_link_libraries(bench_line_handoff PRIVATE fj_dem CLI11::CLI11)
endif()
# The static linear response against the dynamic G point it replaces (docs/linear.md).
add_executable(bench_linear bench_linear.cpp)
target_link_libraries(bench_linear PRIVATE fj_linear fj_dag CLI11::CLI11)
# FIRE's iterations per compression step of a saved packing (docs/rest.md).
add_executable(bench_fire bench_fire.cpp)
target_link_libraries(bench_fire PRIVATE fj_pipeline fj_products CLI11::CLI11)
