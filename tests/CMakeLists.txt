include(GoogleTest)
include_directories(${CMAKE_CURRENT_SOURCE_DIR})  # tests/common/

# The test files themselves at -O1: they set up and assert, and the physics they call is the
# libraries' (-O3). It takes a third off each test file's compile time, which is most of CI's
# build; the numbers do not change with -O, since no -O contracts or reassociates (CMakeLists.txt).
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  add_compile_options(-O1)
endif()

add_executable(dem_tests
  dem/test_restitution.cpp
  dem/test_single_contact.cpp
  dem/test_lees_edwards.cpp
  dem/test_affine_stress.cpp
  dem/test_sllod.cpp
  dem/test_energy_balance.cpp
  dem/test_neighbour_list.cpp
  dem/test_determinism.cpp
  dem/test_relaxation.cpp
  dem/test_rest.cpp
  dem/test_fire.cpp
  dem/test_coordination.cpp
  dem/test_kinetic_stress.cpp
  dem/test_mutable_particles.cpp
)
target_link_libraries(dem_tests PRIVATE fj_dem GTest::gtest_main)
gtest_discover_tests(dem_tests DISCOVERY_TIMEOUT 60)

add_executable(protocol_tests
  protocol/test_protocols.cpp
)
target_link_libraries(protocol_tests PRIVATE fj_protocol GTest::gtest_main)
gtest_discover_tests(protocol_tests DISCOVERY_TIMEOUT 60)

# The LAMMPS interchange: its own round trip, and against Debian's lammps (skipped without it).
add_executable(interchange_tests
  interchange/test_lammps_data.cpp
  interchange/test_lammps_real.cpp
)
target_link_libraries(interchange_tests PRIVATE fj_interchange GTest::gtest_main)
gtest_discover_tests(interchange_tests DISCOVERY_TIMEOUT 60)

# The store: the tests call the library, the audit executable and a helper writer process,
# found through their build paths.
add_executable(store_test_writer store/store_test_writer.cpp)
target_link_libraries(store_test_writer PRIVATE fj_store)

add_executable(store_tests
  store/test_sha256.cpp
  store/test_canonical_params.cpp
  store/test_state_io.cpp
  store/test_artifact.cpp
  store/test_event_log.cpp
  store/test_crash.cpp
  store/test_audit.cpp
  store/test_placement.cpp
  store/test_full_disk.cpp
  store/test_store_faults.cpp
  store/test_provenance_hash.cpp
  store/test_utf8.cpp
  store/test_units.cpp
)
target_link_libraries(store_tests PRIVATE fj_store HDF5::HDF5 GTest::gtest_main)
target_compile_definitions(store_tests PRIVATE
  FJ_AUDIT_EXE="$<TARGET_FILE:audit>"
  FJ_WRITER_EXE="$<TARGET_FILE:store_test_writer>")
add_dependencies(store_tests audit store_test_writer)
gtest_discover_tests(store_tests DISCOVERY_TIMEOUT 60)

add_executable(analysis_tests
  analysis/test_moduli.cpp
  analysis/test_linear_extrapolation.cpp
  analysis/test_nonlinear_least_squares.cpp
  analysis/test_scaling_fit.cpp
  analysis/test_g0_fit.cpp
  analysis/test_line_fit.cpp
  analysis/test_jamming_point.cpp
  analysis/test_finite_size.cpp
  analysis/test_jump_fit.cpp
)
target_link_libraries(analysis_tests PRIVATE fj_analysis GTest::gtest_main)
gtest_discover_tests(analysis_tests DISCOVERY_TIMEOUT 60)

add_executable(params_tests params/test_params.cpp params/test_number.cpp params/test_key_rules.cpp)
# fj_products: presets hold the keys the products own (products::pipeline_schema)
target_link_libraries(params_tests PRIVATE fj_params fj_products fj_store GTest::gtest_main)
target_compile_definitions(params_tests PRIVATE FJ_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(params_tests DISCOVERY_TIMEOUT 60)

# The artifact schemas of src/pipeline (docs/store.md, "Layouts") and the rules they share.
add_executable(pipeline_tests
  pipeline/test_artifact_schemas.cpp
  pipeline/test_sample_phi_c.cpp
  pipeline/test_number_option.cpp
  pipeline/test_product_files.cpp
  pipeline/test_keyed_reads.cpp
  pipeline/test_shear_measurement.cpp
  pipeline/test_plain_path.cpp
  pipeline/test_jamming_scan.cpp
  pipeline/test_layout.cpp
  pipeline/test_relaxation_per_step.cpp
)
target_link_libraries(pipeline_tests PRIVATE fj_pipeline fj_products GTest::gtest_main)
gtest_discover_tests(pipeline_tests DISCOVERY_TIMEOUT 60)

# The stages run by hand, as a user would, on the smoke preset; shear and linear on any state
# artifact (--state, convert's, a LAMMPS packing's).
add_executable(state_stage_tests stages/test_state_stages.cpp stages/test_state_inputs.cpp)
target_link_libraries(state_stage_tests PRIVATE fj_pipeline GTest::gtest_main)
target_compile_definitions(state_stage_tests PRIVATE
  FJ_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  FJ_SMOKE_PARAMS="${PROJECT_SOURCE_DIR}/params/smoke.yaml"
  FJ_GENERATE_EXE="$<TARGET_FILE:generate>"
  FJ_COMPRESS_EXE="$<TARGET_FILE:compress>"
  FJ_SHEAR_EXE="$<TARGET_FILE:shear>"
  FJ_LINEAR_EXE="$<TARGET_FILE:linear>"
  FJ_CONVERT_EXE="$<TARGET_FILE:convert>")
add_dependencies(state_stage_tests generate compress shear linear convert)
gtest_discover_tests(state_stage_tests DISCOVERY_TIMEOUT 60)

# Suites that run the stage executables: each knows every executable's path (FJ_<NAME>_EXE),
# the smoke params and the figure scripts, and depends on the executables being built.
set(fj_stage_executables generate compress check_rest linear shear find_phic fit_scaling fit_g0_dz convert audit
    plan render report)
function(fj_uses_stages target)
  set(defs FJ_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
           FJ_SMOKE_PARAMS="${PROJECT_SOURCE_DIR}/params/smoke.yaml"
           FJ_QUICK_PARAMS="${PROJECT_SOURCE_DIR}/params/quick.yaml"
           FJ_FIGURES_DIR="${PROJECT_SOURCE_DIR}/figures")
  foreach(exe ${fj_stage_executables})
    string(TOUPPER ${exe} name)
    list(APPEND defs FJ_${name}_EXE="$<TARGET_FILE:${exe}>")
  endforeach()
  target_compile_definitions(${target} PRIVATE ${defs})
  add_dependencies(${target} ${fj_stage_executables})
endfunction()

# The stages run by hand through their executables (smoke preset) and on synthetic artifacts.
add_executable(stage_tests
  stages/test_find_phic_stage.cpp
  stages/test_generate_stage.cpp
  stages/test_input_validation.cpp
  stages/test_fit_stages.cpp
  stages/test_smoke_chain.cpp
  stages/test_linear_stage.cpp
  stages/test_stage_store_faults.cpp
  stages/test_rest_stage.cpp
)
target_link_libraries(stage_tests PRIVATE fj_pipeline fj_products GTest::gtest_main)
fj_uses_stages(stage_tests)
gtest_discover_tests(stage_tests DISCOVERY_TIMEOUT 60)

# The static response against dynamic shears of the quick preset's states (~220 s): its own
# executable, so that its COST starts it first. ctest runs the dearest tests first when it has
# no timings yet (a clean clone, CI), so that the long ones do not end up last and alone.
add_executable(static_vs_dynamic_tests stages/test_static_vs_dynamic.cpp)
target_link_libraries(static_vs_dynamic_tests PRIVATE fj_pipeline GTest::gtest_main)
fj_uses_stages(static_vs_dynamic_tests)
gtest_discover_tests(static_vs_dynamic_tests DISCOVERY_TIMEOUT 60 PROPERTIES COST 250)

# render on smoke artifacts made by the stages (tests/figures). One ctest entry for the whole
# suite: the smoke artifacts are made once per process (~15 s), which per-test discovery would
# repeat for each test.
add_executable(figure_tests figures/test_render.cpp figures/test_phi_c_of_shear.cpp
  figures/test_scripts.cpp figures/test_key_text.cpp)
target_link_libraries(figure_tests PRIVATE fj_products GTest::gtest_main)
fj_uses_stages(figure_tests)
add_test(NAME figure_tests COMMAND figure_tests)
set_tests_properties(figure_tests PROPERTIES TIMEOUT 300 COST 100)

# The product registry (src/products/): scripts, table builders, declared groups, manifest checks.
add_executable(product_tests products/test_registry.cpp)
target_link_libraries(product_tests PRIVATE fj_products GTest::gtest_main)
target_compile_definitions(product_tests PRIVATE FJ_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(product_tests DISCOVERY_TIMEOUT 60)

# The report: its claim rules and Markdown on synthetic rows, and the stage end to end on
# smoke artifacts made by running the stages by hand.
add_executable(report_tests
  report/test_attribution.cpp
  report/test_onset_section.cpp
  report/test_claims.cpp
  report/test_markdown.cpp
  report/test_report_stage.cpp
  report/test_report_tables.cpp
  report/test_combine.cpp
)
target_link_libraries(report_tests PRIVATE fj_report fj_pipeline GTest::gtest_main)
target_compile_definitions(report_tests PRIVATE FJ_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
fj_uses_stages(report_tests)
gtest_discover_tests(report_tests DISCOVERY_TIMEOUT 60)

# The committed galleries against today's code: each report rendered again from its own tables,
# each PNG drawn again from its own data (tests/galleries; seconds).
add_executable(gallery_tests galleries/test_galleries.cpp)
target_link_libraries(gallery_tests PRIVATE fj_figures GTest::gtest_main)
fj_uses_stages(gallery_tests)
gtest_discover_tests(gallery_tests DISCOVERY_TIMEOUT 60)

# The DAG's promises, kept by make itself on the smoke preset (tests/dag): the suite runs
# `make -C <project> ... BUILD_DIR=<this build> NO_BUILD=1` on temporary roots and shares one
# uninterrupted `make figures` (~25 s), so it is one ctest entry.
add_executable(dag_tests dag/test_make_dag.cpp)
target_link_libraries(dag_tests PRIVATE fj_store HDF5::HDF5 GTest::gtest_main)
target_compile_definitions(dag_tests PRIVATE
  FJ_PROJECT_DIR="${PROJECT_SOURCE_DIR}"
  FJ_BUILD_DIR="${CMAKE_BINARY_DIR}")
fj_uses_stages(dag_tests)
add_test(NAME dag_tests COMMAND dag_tests)
set_tests_properties(dag_tests PROPERTIES TIMEOUT 600 COST 300)

# The wall-clock bounds of `make cost CORES=n` on plans made by hand, and the finite-size chains.
add_executable(critical_path_tests dag/test_critical_path.cpp dag/test_plan_finite_size.cpp
  dag/test_plan_protocol.cpp dag/test_plan_products.cpp)
target_link_libraries(critical_path_tests PRIVATE fj_dag GTest::gtest_main)
target_compile_definitions(critical_path_tests PRIVATE FJ_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(critical_path_tests DISCOVERY_TIMEOUT 60)

# The figure DAG on a real one-node Slurm (issue 13, tests/slurm): the suite starts munged,
# slurmctld and slurmd itself (as root, from a temporary folder) and stops them by PID; one ctest
# entry, because the cluster and the two make runs it compares are shared (~2 min).
add_executable(slurm_tests slurm/test_slurm_dag.cpp slurm/OneNodeSlurm.cpp)
target_link_libraries(slurm_tests PRIVATE fj_store HDF5::HDF5 GTest::gtest_main)
target_compile_definitions(slurm_tests PRIVATE
  FJ_PROJECT_DIR="${PROJECT_SOURCE_DIR}"
  FJ_BUILD_DIR="${CMAKE_BINARY_DIR}")
fj_uses_stages(slurm_tests)
add_test(NAME slurm_tests COMMAND slurm_tests)
set_tests_properties(slurm_tests PROPERTIES TIMEOUT 600 COST 150)

# The linear response (SPEC §7): against the engine, the energy, crystals by hand.
add_executable(linear_tests
  linear/test_stiffness_vs_engine.cpp
  linear/test_affine_modulus.cpp
  linear/test_crystals.cpp
  linear/test_floppy_modes.cpp
)
target_link_libraries(linear_tests PRIVATE fj_linear GTest::gtest_main)
gtest_discover_tests(linear_tests DISCOVERY_TIMEOUT 60)

# One precompiled header for every test target: GoogleTest, yaml-cpp, json and the standard
# library, parsed once instead of in each of ~80 test files (most of their compile time, and so
# of CI's build). The test targets share their flags (-O1 above), so one PCH serves them all; a
# target whose flags made it unusable would parse the headers as before (GCC checks), not fail.
# analysis_tests compiles without OpenMP (-fopenmp defines _REENTRANT), so it has its own.
target_precompile_headers(dem_tests PRIVATE common/Precompiled.h)
target_precompile_headers(analysis_tests PRIVATE common/Precompiled.h)
foreach(t protocol_tests interchange_tests store_tests params_tests pipeline_tests
          state_stage_tests stage_tests static_vs_dynamic_tests figure_tests report_tests dag_tests
          critical_path_tests slurm_tests linear_tests product_tests gallery_tests)
  target_precompile_headers(${t} REUSE_FROM dem_tests)
endforeach()
