# The linear response of a saved state (SPEC §7, docs/linear.md): the frictional stiffness
# matrix, its floppy modes and the static shear modulus. Reads the engine's state and contact
# law; the engine knows nothing of it, and it knows no files.
#
# Eigen's SparseLU solves K q = b (pure Eigen: the same bits whatever BLAS the machine has);
# SuiteSparseQR (Debian's libsuitesparse-dev, through Eigen's SPQRSupport) gives the ranks of the
# compatibility matrix, 40x faster than Eigen's SparseQR at N = 500 (docs/linear.md).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_path(SUITESPARSE_INCLUDE_DIR SuiteSparseQR.hpp PATH_SUFFIXES suitesparse REQUIRED)
find_library(SPQR_LIBRARY spqr REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
find_library(SUITESPARSECONFIG_LIBRARY suitesparseconfig REQUIRED)
add_library(fj_linear
  ContactNetwork.cpp
  StiffnessMatrix.cpp
  FloppyModes.cpp
  LinearSolve.cpp
  StaticResponse.cpp
)
target_include_directories(fj_linear PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_include_directories(fj_linear SYSTEM PRIVATE ${SUITESPARSE_INCLUDE_DIR})
# GCC 12 warns of uninitialised AVX-512 registers inside Eigen's vectorised kernels (a known
# false positive with -march=native); the rest of the project keeps the warning.
target_compile_options(fj_linear PRIVATE -Wno-maybe-uninitialized)
# Eigen's vectorised reductions (dot products, the supernodal kernels of SparseLU) sum in packets
# as wide as the machine's vector unit, so with -march=native their bits depend on the CPU: an
# AVX-512 host and an AVX2 one gave static G differing in the 16th digit and different content
# hashes of linear and find_phic (2026-12-21). Scalar Eigen sums in one order everywhere. PUBLIC:
# every target that sees an Eigen type of these headers compiles it the same way.
target_compile_definitions(fj_linear PUBLIC EIGEN_DONT_VECTORIZE)
target_link_libraries(fj_linear PUBLIC fj_dem Eigen3::Eigen
  PRIVATE ${SPQR_LIBRARY} ${CHOLMOD_LIBRARY} ${SUITESPARSECONFIG_LIBRARY})
