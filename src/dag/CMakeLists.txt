# The figure DAG of a preset: plan, make rules, cost, staleness, garbage collection (docs/dag.md).
add_library(fj_dag Plan.cpp MakeRules.cpp JobCost.cpp Cost.cpp CriticalPath.cpp Staleness.cpp Collect.cpp)
target_include_directories(fj_dag PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(fj_dag PUBLIC fj_products fj_pipeline fj_params fj_store fj_dem)
