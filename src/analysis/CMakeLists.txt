# The analysis library: moduli from a stress series, G_lin, the fits and the phi_c scan (SPEC §4).
add_library(fj_analysis
  Moduli.cpp
  LinearExtrapolation.cpp
  NonlinearLeastSquares.cpp
  ScalingFit.cpp
  G0Fit.cpp
  LineFit.cpp
  JumpFit.cpp
  OnsetWindow.cpp
  JammingPoint.cpp
  FiniteSize.cpp
)
target_include_directories(fj_analysis PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(fj_analysis PUBLIC GSL::gsl)
