# One small main() per executable; each parses its command line and calls src/.
add_executable(audit audit.cpp)
target_link_libraries(audit PRIVATE fj_store CLI11::CLI11)

foreach(stage generate compress shear convert)
  add_executable(${stage} ${stage}.cpp)
  target_link_libraries(${stage} PRIVATE fj_pipeline fj_interchange)
endforeach()
