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

  // Minimum-image separation (dx, dy) = r_i - r_j for two positions inside the box.
  // `offset` is reduced_offset(); |dy| < L and |offset| <= L/2, so one shift each way suffices.
  static void minimum_image(double& dx, double& dy, double L, double offset) {
    const double half = 0.5 * L;
    if (dy >= half) {
      dy -= L;
      dx -= offset;
    } else if (dy < -half) {
      dy += L;
      dx += offset;
    }
    if (dx >= half)
      dx -= L;
    else if (dx < -half)
      dx += L;
  }
  void minimum_image(double& dx, double& dy) const { minimum_image(dx, dy, L, reduced_offset()); }

  // Maps a position that left the box by less than one box length back inside, applying the
  // Lees-Edwards shift when it crosses a y face.
  static void wrap(double& x, double& y, double L, double offset) {
    const double half = 0.5 * L;
    if (y >= half) {
      y -= L;
      x -= offset;
    } else if (y < -half) {
      y += L;
      x += offset;
    }
    if (x >= half)
      x -= L;
    else if (x < -half)
      x += L;
  }
  void wrap(double& x, double& y) const { wrap(x, y, L, reduced_offset()); }
};

}  // namespace fj::dem
