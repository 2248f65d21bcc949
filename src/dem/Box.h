#pragma once
// Square periodic box [-L/2, L/2)^2 with Lees-Edwards boundaries (SPEC §3).
//
// Across the y faces an image is shifted in x by the offset gamma * L: the image of a particle
// at (x, y) above the top face is (x + gamma L, y + L). Peculiar momenta are unchanged by a
// crossing; that is what makes SLLOD consistent with Lees-Edwards.

#include <cmath>

namespace fj::dem {

struct Box {
  double L = 1.0;       // side length
  double strain = 0.0;  // gamma; the Lees-Edwards offset is strain * L

  double area() const { return L * L; }

  // Lees-Edwards offset reduced to [-L/2, L/2): all that matters for images.
  double reduced_offset() const {
    const double off = strain * L;
    return off - L * std::nearbyint(off / L);
  }

  // The one Lees-Edwards image (SPEC §3): a separation, or a position, off by less than one box
  // length each way, brought into [-L/2, L/2)^2, x shifted by `offset` (reduced_offset()) when y
  // crosses a face. Selects, not branches, so that the SIMD loops of PairForces.h and Leapfrog.h
  // call it and still vectorise; `half` = L / 2, hoisted by those loops.
  static void image(double& x, double& y, double L, double half, double offset) {
    const double sy = y >= half ? 1.0 : (y < -half ? -1.0 : 0.0);
    y -= sy * L;
    x -= sy * offset;
    const double sx = x >= half ? 1.0 : (x < -half ? -1.0 : 0.0);
    x -= sx * L;
  }

  // Minimum-image separation (dx, dy) = r_i - r_j of two positions inside the box.
  static void minimum_image(double& dx, double& dy, double L, double offset) {
    image(dx, dy, L, 0.5 * L, offset);
  }
  void minimum_image(double& dx, double& dy) const { minimum_image(dx, dy, L, reduced_offset()); }

  // A position that left the box by less than one box length, mapped back inside.
  static void wrap(double& x, double& y, double L, double offset) { image(x, y, L, 0.5 * L, offset); }
  void wrap(double& x, double& y) const { wrap(x, y, L, reduced_offset()); }
};

}  // namespace fj::dem
