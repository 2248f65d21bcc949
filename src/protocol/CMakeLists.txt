add_library(fj_protocol
  Generate.cpp
  Compress.cpp
  ShearRun.cpp
  RestCheck.cpp
)
target_include_directories(fj_protocol PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(fj_protocol PUBLIC fj_dem fj_linear)
