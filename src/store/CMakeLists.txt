# The artifact store, the event log and the audit (docs/store.md).

# Compiler and flags, known at configure time.
get_property(fj_compile_options DIRECTORY PROPERTY COMPILE_OPTIONS)
string(JOIN " " fj_compile_options_text ${fj_compile_options})
string(TOUPPER "${CMAKE_BUILD_TYPE}" fj_build_type_upper)
set(FJ_COMPILER_ID "${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}")
set(FJ_CXX_FLAGS
    "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${fj_build_type_upper}} ${fj_compile_options_text} -std=c++${CMAKE_CXX_STANDARD}")
string(STRIP "${FJ_CXX_FLAGS}" FJ_CXX_FLAGS)
set(fj_gen_dir ${CMAKE_CURRENT_BINARY_DIR}/generated)
configure_file(BuildConfig.h.in ${fj_gen_dir}/store/BuildConfig.h @ONLY)

# The git commit and dirty flag, refreshed on every build (the script rewrites the file only when
# they change). Also run once now so that the file exists before the first build.
set(fj_git_info ${fj_gen_dir}/GitInfo.cpp)
execute_process(COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                        -DOUTPUT=${fj_git_info} -P ${CMAKE_CURRENT_SOURCE_DIR}/GitInfo.cmake)
add_custom_target(fj_git_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${fj_git_info}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/GitInfo.cmake
  BYPRODUCTS ${fj_git_info}
  COMMENT "Reading the git commit and dirty flag"
  VERBATIM)

add_library(fj_store
  AtomicFile.cpp
  FileKind.cpp
  Utf8.cpp
  Sha256.cpp
  CanonicalParams.cpp
  Content.cpp
  Artifact.cpp
  Hdf5.cpp
  StateIO.cpp
  Table.cpp
  FitResult.cpp
  EventLog.cpp
  StorePaths.cpp
  StoreIndex.cpp
  StageRun.cpp
  Checkpoint.cpp
  Audit.cpp
  ProvenanceCheck.cpp
  AuditReport.cpp
  BuildInfo.cpp
  Placement.cpp
  ProvenanceHash.cpp
  ${fj_git_info}
)
add_dependencies(fj_store fj_git_info)
target_include_directories(fj_store PUBLIC ${PROJECT_SOURCE_DIR}/src PRIVATE ${fj_gen_dir})
target_link_libraries(fj_store
  PUBLIC fj_dem fj_params yaml-cpp nlohmann_json::nlohmann_json
  PRIVATE HDF5::HDF5 OpenSSL::Crypto)
