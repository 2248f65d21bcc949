add_library(fj_interchange LammpsData.cpp)
target_include_directories(fj_interchange PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(fj_interchange PUBLIC fj_dem fj_params)
