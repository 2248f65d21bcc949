include(GoogleTest)

add_executable(dem_tests
  dem/test_restitution.cpp
)
target_link_libraries(dem_tests PRIVATE fj_dem GTest::gtest_main)
gtest_discover_tests(dem_tests DISCOVERY_TIMEOUT 60)
