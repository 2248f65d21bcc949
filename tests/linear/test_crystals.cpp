// Issue 10, test 3: square crystals of equal disks (diameter d = 1, spacing a < 1, every disk
// touching its four neighbours with F_n = k_n (1 - a), zero tangential force), where the static
// response is known by hand.
//
// Derivation. Every disk is a centre of inversion, so under a strain gamma the forces on a disk
// from opposite neighbours cancel and the disks follow the affine field; with friction they also
// turn, all by the same theta. A contact along n (length r = a) under the affine shear has
// Delta = gamma r n_y x_hat, so n.Delta = gamma r n_x n_y and t.Delta = -gamma r n_y^2, and
//   d sigma_xy = -(1/L^2) sum_c [Delta_x F_y + r_x dF_y]
//              = (gamma/L^2) sum_c [k_n r^2 n_x^2 n_y^2 - F_n r n_y^4 + k_t r n_x^2 (d delta)/gamma]
// with d delta = t.Delta - d theta (equal disks). Torque balance, sum over a disk's contacts of
// d delta = 0, gives d theta = -gamma r <n_y^2> = -gamma r / 2 for both crystals here, so
// d delta = gamma r (n_x^2 - n_y^2) / 2.
//
// Square crystal (bonds along x and y, one disk per area a^2, two bonds per disk):
//   x bond: n = (1, 0): 0 - 0 + k_t r^2 / 2;   y bond: n = (0, 1): 0 - F_n r + 0
//   mu > 0:  G = k_t / 2 - F_n / a, of which the affine part (theta = 0, d delta = t.Delta) is
//            -F_n / a and the non-affine part (the turning) k_t / 2. One floppy mode: the disks
//            are gears, and a checkerboard of opposite turns keeps every contact.
//   mu = 0:  no spring carries the shear; rows of disks slide rigidly along x (and columns along
//            y): 2 side floppy modes, 2 side - 2 of them non-trivial, and the affine strain is
//            one of them (c_gamma = 0 for every bond), so the crystal is unjammed: G = 0.
// Crystal turned by 45 degrees (bonds along the diagonals, area a^2 per disk):
//   n_x^2 n_y^2 = n_y^4 = 1/4 for both bonds, d delta = 0:  G = k_n / 2 - F_n / (2 a) for mu = 0
//   and mu > 0 alike. Without friction it is all affine; with friction the affine part has
//   d delta = t.Delta = -gamma r / 2 on every bond, -k_t / 2 in G, which the turning cancels.
//   The crystal has floppy modes (rows along a diagonal), but the xy shear stretches the bonds,
//   so it is not one of them.

#include <gtest/gtest.h>

#include <cmath>

#include "LinearTestStates.h"
#include "linear/StaticResponse.h"

namespace fj::linear {
namespace {

constexpr std::size_t kSide = 6;
constexpr double kSpacing = 0.99, kFn = 1.0 - kSpacing;  // k_n = k_t = 1

TEST(Crystal, FrictionalSquareCrystalTurnsAndHasGEqualKtOverTwoMinusPrestress) {
  const dem::SystemState s = testing::square_crystal(kSide, kSpacing, false);
  ASSERT_EQ(s.contacts.size(), 2 * kSide * kSide);
  const StaticResult r = static_response(s, testing::law_with(0.5));
  ASSERT_EQ(r.response.status, ResponseStatus::kRigid) << r.response.message;
  EXPECT_EQ(r.rattlers, 0u);
  EXPECT_EQ(r.sliding, 0u);
  // The disks are gears: neighbours turning in opposite senses (a checkerboard of +theta and
  // -theta, possible because every cycle of the crystal is even) keep every contact. The strain
  // does not drive it.
  EXPECT_EQ(r.response.floppy.floppy_modes, 1u);
  EXPECT_FALSE(r.response.floppy.shear_floppy);
  EXPECT_NEAR(r.response.g, 0.5 - kFn / kSpacing, 1e-12);
  EXPECT_NEAR(r.response.g_affine, -kFn / kSpacing, 1e-12);
  EXPECT_NEAR(r.response.g_nonaffine, 0.5, 1e-12);
  EXPECT_LT(r.response.residual, 1e-12);
}

TEST(Crystal, FrictionlessSquareCrystalIsUnjammedWithItsRowModes) {
  const dem::SystemState s = testing::square_crystal(kSide, kSpacing, false);
  const StaticResult r = static_response(s, testing::law_with(0.0));
  EXPECT_EQ(r.response.status, ResponseStatus::kUnjammed);
  EXPECT_EQ(r.response.g, 0.0);
  EXPECT_EQ(r.response.floppy.floppy_modes, 2 * kSide - 2);
  EXPECT_EQ(r.response.floppy.self_stresses, 2 * kSide);  // the straight lines of bonds
  EXPECT_TRUE(r.response.floppy.shear_floppy);
}

TEST(Crystal, TurnedSquareCrystalHasTheAffineModulusWithAndWithoutFriction) {
  const dem::SystemState s = testing::square_crystal(kSide, kSpacing, true);
  ASSERT_EQ(s.particles.size(), 2 * kSide * kSide);
  ASSERT_EQ(s.contacts.size(), 4 * kSide * kSide);
  for (double mu : {0.0, 0.5}) {
    const StaticResult r = static_response(s, testing::law_with(mu));
    ASSERT_EQ(r.response.status, ResponseStatus::kRigid) << "mu = " << mu;
    EXPECT_GT(r.response.floppy.floppy_modes, 0u) << "rows along a diagonal slide freely";
    EXPECT_FALSE(r.response.floppy.shear_floppy);
    EXPECT_NEAR(r.response.g, 0.5 - kFn / (2.0 * kSpacing), 1e-12) << "mu = " << mu;
    EXPECT_NEAR(r.response.g_affine, (mu > 0.0 ? 0.0 : 0.5) - kFn / (2.0 * kSpacing), 1e-12)
        << "mu = " << mu;
  }
}

}  // namespace
}  // namespace fj::linear
