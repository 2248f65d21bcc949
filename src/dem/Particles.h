#pragma once
// The disks of a 2D granular packing, structure-of-arrays (SPEC §1).
//
// Units: d0 = m0 = k_n = 1. A disk of diameter d has mass m = (pi rho d^2 / 4) with rho = 4/pi,
// i.e. m = d^2, and moment of inertia I = m d^2 / 8 (solid disk).

#include <cstddef>
#include <vector>

namespace fj::dem {

inline constexpr double kLargeDiameter = 1.0;
inline constexpr double kSizeRatio = 1.4;  // small diameter = d0 / 1.4

struct Particles {
  // State, as integrated: positions at integer steps, peculiar momenta and spins at half steps.
  std::vector<double> x, y;    // position in the box [-L/2, L/2)^2
  std::vector<double> px, py;  // peculiar momentum p_i (velocity minus the streaming gammadot*y*x_hat)
  std::vector<double> spin;    // angular velocity w_i (counter-clockwise positive)

  // Species, fixed for a run.
  std::vector<double> diameter, mass, inertia;

  std::size_t size() const { return x.size(); }

  // Appends one disk at rest of diameter d with the mass and inertia of SPEC §1.
  void add(double x0, double y0, double d);

  // Total area of the disks, sum_i pi d_i^2 / 4.
  double disk_area() const;
};

// N disks, the first N/2 of diameter d0 and the rest of diameter d0/1.4, all at the origin and
// at rest. N must be even.
Particles make_bidisperse(std::size_t n);

}  // namespace fj::dem
