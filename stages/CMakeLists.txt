# One small main() per executable; each parses its command line and calls src/.
add_executable(audit audit.cpp)
target_link_libraries(audit PRIVATE fj_store CLI11::CLI11)

foreach(stage generate compress shear)
  add_executable(${stage} ${stage}.cpp)
  target_link_libraries(${stage} PRIVATE fj_pipeline)
endforeach()

# find_phic, fit_scaling, fit_g0_dz (docs/fit-stages.md).
foreach(stage find_phic fit_scaling fit_g0_dz)
  add_executable(${stage} ${stage}.cpp)
  target_link_libraries(${stage} PRIVATE fj_pipeline)
endforeach()
