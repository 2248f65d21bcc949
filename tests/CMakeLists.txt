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

add_executable(protocol_tests
  protocol/test_protocols.cpp
)
target_link_libraries(protocol_tests PRIVATE fj_protocol GTest::gtest_main)
gtest_discover_tests(protocol_tests DISCOVERY_TIMEOUT 60)

add_executable(interchange_tests
  interchange/test_lammps_data.cpp
)
target_link_libraries(interchange_tests PRIVATE fj_interchange GTest::gtest_main)
gtest_discover_tests(interchange_tests DISCOVERY_TIMEOUT 60)
