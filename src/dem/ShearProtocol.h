#pragma once
// Imposed strain gamma(t) = gamma0 (1 - cos(omega t)) (SPEC §3). gamma0 = 0 means no shear.

#include <cmath>

namespace fj::dem {

struct ShearProtocol {
  double gamma0 = 0.0;
  double omega = 0.0;

  // 1 - cos(x) = 2 sin^2(x/2), without the cancellation of 1 - cos at small omega t.
  double strain(double t) const {
    const double s = std::sin(0.5 * omega * t);
    return 2.0 * gamma0 * s * s;
  }
  double rate(double t) const { return gamma0 * omega * std::sin(omega * t); }
  bool active() const { return gamma0 != 0.0; }
};

}  // namespace fj::dem
