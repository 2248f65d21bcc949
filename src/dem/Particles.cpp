#include "dem/Particles.h"

#include <numbers>
#include <stdexcept>
#include <string>

namespace fj::dem {

void Particles::add(double x0, double y0, double d) {
  const double m = d * d;  // pi rho d^2 / 4 with rho = 4 / pi
  x.push_back(x0);
  y.push_back(y0);
  px.push_back(0.0);
  py.push_back(0.0);
  spin.push_back(0.0);
  diameter.push_back(d);
  mass.push_back(m);
  inertia.push_back(m * d * d / 8.0);
}

double Particles::disk_area() const {
  double a = 0.0;
  for (double d : diameter) a += d * d;
  return a * std::numbers::pi / 4.0;
}

Particles make_bidisperse(std::size_t n) {
  if (n < 2 || n % 2 != 0)
    throw std::invalid_argument("bidisperse packing needs an even number of disks >= 2, got " +
                                std::to_string(n));
  Particles p;
  for (std::size_t i = 0; i < n; ++i)
    p.add(0.0, 0.0, i < n / 2 ? kLargeDiameter : kLargeDiameter / kSizeRatio);
  return p;
}

}  // namespace fj::dem
