# One small main() per executable; each parses its command line and calls src/.
add_executable(audit audit.cpp)
target_link_libraries(audit PRIVATE fj_store CLI11::CLI11)

# The stages (README "Running the stages by hand"; the fits: docs/fit-stages.md).
foreach(stage generate compress linear shear find_phic fit_scaling fit_g0_dz convert report
              check_rest)
  add_executable(${stage} ${stage}.cpp)
  # fj_products: the schema of a preset holds the keys the products own (and the report's reading)
  target_link_libraries(${stage} PRIVATE fj_pipeline fj_interchange fj_report fj_products)
endforeach()

# The DAG of a preset (docs/dag.md).
add_executable(plan plan.cpp)
target_link_libraries(plan PRIVATE fj_dag)
# Figures from manifests (docs/figures.md).
add_executable(render render.cpp)
target_link_libraries(render PRIVATE fj_products)
