include(GoogleTest)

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
  dem/test_coordination.cpp
)
target_link_libraries(dem_tests PRIVATE fj_dem GTest::gtest_main)
gtest_discover_tests(dem_tests DISCOVERY_TIMEOUT 60)

add_executable(analysis_tests
  analysis/test_moduli.cpp
  analysis/test_linear_extrapolation.cpp
  analysis/test_nonlinear_least_squares.cpp
  analysis/test_scaling_fit.cpp
  analysis/test_g0_fit.cpp
  analysis/test_line_through_origin.cpp
  analysis/test_jamming_point.cpp
)
target_link_libraries(analysis_tests PRIVATE fj_analysis GTest::gtest_main)
gtest_discover_tests(analysis_tests DISCOVERY_TIMEOUT 60)
