add_library(fj_dem
  Particles.cpp
  NeighbourList.cpp
  Simulation.cpp
  Observables.cpp
  Relaxation.cpp
  SimulationFire.cpp
  RandomPlacement.cpp
  Rest.cpp
  SpatialOrder.cpp
  ThreadPinning.cpp
)
target_include_directories(fj_dem PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(fj_dem PUBLIC OpenMP::OpenMP_CXX)
